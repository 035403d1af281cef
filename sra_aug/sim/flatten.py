"""Flatten a resolved model into one list of scalar residual equations.

Component equations come from each type's equation function; node equations come from the
domain table: across variables equal at every port of a node, through variables sum to zero,
a signal input equals the output that feeds it. An unconnected physical port carries zero
through variable; an unconnected signal input takes its port default.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError
from sra_aug.library.domains import DOMAINS
from sra_aug.netlist.resolved import ResolvedModel, derivative_of
from sra_aug.sim.templates import Instantiator


@dataclass
class FlatSystem:
    """Residual equations with where each came from, and the model's named quantities.

    ``variables`` maps every unknown's name to its owning component; ``params`` holds the SI
    value of every runtime (real) parameter and ``tables`` of every table parameter; ``starts``
    the start value of every variable, ``start_given`` the names with an explicit ``init``.
    """

    equations: list[ex.Expr]
    origins: list[str]
    variables: dict[str, str]
    params: dict[str, float]
    tables: dict[str, np.ndarray]
    starts: dict[str, float]
    start_given: set[str]
    start_fixed: set[str]
    across_node: dict[str, str] = field(default_factory=dict)
    component_vars: list[str] = field(default_factory=list)
    reinits: list[tuple[ex.Expr, str]] = field(default_factory=list)  # event actions (expr.reinit), origins
    #: whether an expression is a runtime parameter's or a table's symbol (of order 0): the
    #: membership test of the set of their symbols, a C call (the passes after flatten ask it
    #: about every symbol of their equations, some 50 times per mass of a chain)
    is_parameter: Callable[[ex.Expr], bool] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        node = ex.intern_node
        self.is_parameter = frozenset([node("sym", (n, 0)) for n in (*self.params, *self.tables)]).__contains__


def structure_hash(model: ResolvedModel, outputs: list[str] | None = None) -> str:
    """Hash of what decides the compiled code: types, structural parameters, connections,
    which parameters and start values exist; never their runtime values."""
    # the text of every part, encoded and hashed at once (the digest of the concatenation)
    text: list[str] = []
    type_keys: dict[int, str] = {}
    for c in model.components.values():
        tk = type_keys.get(id(c.type))
        if tk is None:
            tk = type_keys[id(c.type)] = _type_key(c.type)
        text += [c.name, "\x1f", tk, "\x1f", _sorted_repr(c.structural.items()), "\x1f", _sorted_repr(c.params),
                 "\x1f", _sorted_repr(c.init), "\x1f", _sorted_repr(c.init_fixed), "\x1e"]
    text += [repr(sorted(node)) for node in model.nodes]
    text += [repr(list(outputs if outputs is not None else model.outputs)), repr(sorted(model.aliases.items())),
             repr(sorted(model.computed.items()))]
    return hashlib.blake2b("".join(text).encode(), digest_size=16).hexdigest()


def _sorted_repr(items) -> str:
    """``repr(sorted(items))`` ("[]" for none, the commonest), the items distinct (keys or
    (key, value) pairs of a mapping, so that no two compare their values)."""
    return repr(sorted(items)) if items else "[]"


def _type_key(t) -> str:
    """A type's identity for the cache: its name and the shape of its definition (two test or
    generated types that share a name but not their equations must not share code)."""
    fns = [f"{f.__module__}.{f.__qualname__}:{f.__code__.co_firstlineno}" for f in t.equation_fns]
    return repr((t.name, [p.name for p in t.parameters], [v.name for v in t.variables],
                 [(p.name, p.domain) for p in t.ports], fns))


@dataclass
class RuntimeValues:
    """The runtime values of a model by full name: real parameters (SI), tables ((n, 2) arrays)
    and every variable's start value (its ``init`` or the type's start; 0 for port variables);
    ``missing`` the error for the first real parameter without a value (None where all have one)."""

    params: dict[str, float]
    tables: dict[str, np.ndarray]
    starts: dict[str, float]
    missing: str | None = None


def runtime_values(model: ResolvedModel, strict: bool = True) -> RuntimeValues:
    """The model's runtime values. A real parameter without a value is an error where ``strict``
    (compiling), else NaN (the values of a model whose structure came from a cache, or that
    :func:`flatten` is given: it raises ``missing``)."""
    params: dict[str, float] = {}
    tables: dict[str, np.ndarray] = {}
    starts: dict[str, float] = {}
    missing = None
    per_type: dict[int, tuple] = {}  # per type: runtime parameters, variables' names and starts, port variables
    for c in model.components.values():
        t = c.type
        info = per_type.get(id(t))
        if info is None:
            info = per_type[id(t)] = ([p for p in t.parameters if not p.structural], [v.name for v in t.variables],
                                      [v.start for v in t.variables],
                                      [pv for port in t.ports for pv in port.variables()])
        head = c.name + "."
        for par in info[0]:
            val = c.params.get(par.name, par.default)
            full = head + par.name
            if par.kind == "table":
                tables[full] = np.asarray(val, dtype=float).reshape(-1, 2)
            elif val is not None:
                params[full] = float(val)
            else:
                missing = missing or f"component '{c.name}': parameter '{par.name}' has no value"
                if strict:
                    raise ModelStructureError(missing)
                params[full] = float("nan")
        init, guess = c.init, c.guess
        if init or guess:
            for name, start in zip(info[1], info[2]):
                starts[head + name] = float(init.get(name, guess.get(name, start)))
            for pv in info[3]:
                starts[head + pv] = float(init.get(pv, guess.get(pv, 0.0)))
            starts.update({head + k: float(v) for k, v in init.items() if derivative_of(k) is not None})
        else:  # the type's starts, 0 for port variables
            starts.update(zip([head + name for name in info[1]], map(float, info[2])))
            starts.update(dict.fromkeys([head + pv for pv in info[3]], 0.0))
    return RuntimeValues(params, tables, starts, missing)


def flatten(model: ResolvedModel, values: RuntimeValues | None = None) -> FlatSystem:
    """All residuals of the model; raises ModelStructureError for an ill-formed connection.
    ``values`` are the model's :func:`runtime_values` where the caller has them already."""
    eqs: list[ex.Expr] = []
    origins: list[str] = []
    variables: dict[str, str] = {}
    given: set[str] = set()
    fixed: set[str] = set()
    component_vars: list[str] = []
    reinits: list[tuple[ex.Expr, str]] = []
    # the equations that may name something unknown, with their origins: not those of a template,
    # whose symbols are all the instance's own (runtime parameters, variables, port variables),
    # nor the node equations (port variables of the components they name)
    unchecked: list[tuple[ex.Expr, str]] = []

    if values is None:
        values = runtime_values(model)
    elif values.missing:
        raise ModelStructureError(values.missing)
    instances = Instantiator()
    local: dict[int, tuple] = {}  # per type: its variables' then its ports' variables' names, how many
    # are its own, which are given
    for c in model.components.values():
        t = c.type
        names = local.get(id(t))
        if names is None:
            names = local[id(t)] = ([v.name for v in t.variables] + [pv for port in t.ports for pv in port.variables()],
                                    len(t.variables), [v.name for v in t.variables if v.given])
        head = c.name + "."
        full = [head + name for name in names[0]]
        component_vars += full[:names[1]]
        variables.update(dict.fromkeys(full, c.name))
        if names[2]:
            given.update([head + name for name in names[2]])
        if c.init:
            given.update([head + k for k in c.init])
            for k in c.init:
                inner = derivative_of(k)
                if inner is not None:  # init der(x): a variable for the derivative, given like any init
                    variables[head + k] = c.name
                    eqs.append(ex.sym(head + k) - ex.der(ex.sym(head + inner)))
                    origins.append(f"component '{c.name}' ({t.name}): init {k}")
                    unchecked.append((eqs[-1], origins[-1]))
        if c.init_fixed:
            fixed.update([head + k for k in c.init_fixed])
        made, plain = instances.equations(t, c.name, c.structural)
        where = f"component '{c.name}' ({t.name}) equation "
        if plain:  # residuals only, naming the instance's own symbols
            eqs += made
            origins += [f"{where}{k}" for k in range(1, len(made) + 1)]
            continue
        for k, e in enumerate(made, 1):
            if ex.is_event_action(e):
                reinits.append((e, where + str(k)))
                continue
            eqs.append(e)
            origins.append(where + str(k))
            unchecked.append((e, origins[-1]))

    connected: set[tuple[str, str]] = set()
    across_node: dict[str, str] = {}
    ports_of: dict[int, dict] = {}
    for node in model.nodes:
        _node_equations(model, node, eqs, origins, across_node, ports_of, instances.placed)
        connected.update(node)

    for c in model.components.values():
        for port in c.type.ports:
            if (c.name, port.name) in connected:
                continue
            d = DOMAINS[port.domain]
            where = f"unconnected port {c.name}.{port.name}"
            if d.is_signal:
                if port.causality == "input":
                    if port.default is None:
                        raise ModelStructureError(
                            f"signal input {c.name}.{port.name} is not connected and has no default")
                    eqs.append(ex.sym(f"{c.name}.{port.name}") - port.default)
                    origins.append(f"{where}: takes its default {port.default:g}")
                    unchecked.append((eqs[-1], origins[-1]))
            else:
                if port.required:
                    raise ModelStructureError(f"port {c.name}.{port.name} must be connected")
                eqs.append(ex.sym(f"{c.name}.{port.name}.{d.through}"))
                origins.append(f"{where}: {d.through} = 0")
                unchecked.append((eqs[-1], origins[-1]))

    params, tables = values.params, values.tables

    def known(name: str) -> bool:
        return name in variables or name in params or name in tables or name == "time"

    actions = [(x, o) for r, o in reinits for x in (r.args[1][:2] if ex.is_halt(r) else [r])]  # not a halt's message
    named = unchecked + actions
    symbols = frozenset().union(*[ex.free_symbols(e) for e, _ in named])
    if not all(known(s.args[0]) for s in symbols):  # the first unknown name, in the order of the equations
        for e, o in named:
            for s in ex.free_symbols(e):
                if not known(s.args[0]):
                    raise ModelStructureError(f"{o}: unknown symbol '{s.args[0]}'")
    return FlatSystem(eqs, origins, variables, params, tables, values.starts, given, fixed, across_node, component_vars,
                      reinits)


def _node_equations(model: ResolvedModel, node, eqs, origins, across_node, ports_of: dict, placed: dict) -> None:
    """The equations of one node; a port's variables are the symbols its component's template
    put (``Instantiator.placed``), else looked up by name."""
    ports = []
    for comp, pname in node:
        c = model.components.get(comp)
        if c is None:
            raise ModelStructureError(f"connection names unknown component '{comp}'")
        by_name = ports_of.get(id(c.type))
        if by_name is None:  # a type's ports by name, the first of a name (as ComponentType.port finds it)
            by_name = ports_of[id(c.type)] = {}
            for p in c.type.ports:
                by_name.setdefault(p.name, p)
        p = by_name.get(pname)
        if p is None:
            raise ModelStructureError(f"component '{comp}' has no port '{pname}'")
        ports.append((comp, p))
    domains = {p.domain for _, p in ports}
    refs = [f"{c}.{p}" for c, p in node]  # "component.port", as each port is named in the label
    label = ", ".join(refs)
    if len(domains) != 1:
        raise ModelStructureError(f"node {label} joins ports of different domains: {', '.join(sorted(domains))}")
    d = DOMAINS[domains.pop()]
    intern = ex.intern_node
    if d.is_signal:
        outs = [(c, p) for c, p in ports if p.causality == "output"]
        if len(outs) != 1:
            what = "no output" if not outs else f"{len(outs)} outputs ({', '.join(f'{c}.{p.name}' for c, p in outs)})"
            raise ModelStructureError(f"signal node {label} has {what}; it needs exactly one")
        src = ex.sym(f"{outs[0][0]}.{outs[0][1].name}")
        for c, p in ports:
            if p.causality == "input":
                eqs.append(ex.sym(f"{c}.{p.name}") - src)
                origins.append(f"node {label}: {c}.{p.name} = {outs[0][0]}.{outs[0][1].name}")
        return
    across_tail, through_tail = "." + d.across, "." + d.through
    names = [r + across_tail for r in refs]
    across, through = [], []
    for (c, p), r, n in zip(ports, refs, names):
        got = placed.get(c)
        at = got[1].get(p.name) if got is not None else None
        if at is None:
            across.append(intern("sym", (n, 0)))
            through.append((1.0, intern("sym", (r + through_tail, 0))))
        else:  # the port's variables (across, through), as Port.variables lists them
            across.append(got[0][at[0]])
            through.append((1.0, got[0][at[1]]))
    across_node.update(dict.fromkeys(names, label))
    first = across[0]
    where = f"node {label}: equal {d.across}"
    if len(set(refs)) == len(refs):  # distinct ports: distinct terms, a - first by one comparison
        k = first.key
        for a in across[1:]:
            eqs.append(intern("add", (0.0, ((1.0, a), (-1.0, first)) if a.key <= k else ((-1.0, first), (1.0, a)))))
            origins.append(where)
        eqs.append(_sum(through))
    else:
        for a in across[1:]:
            eqs.append(ex.combine(0.0, ((1.0, a), (-1.0, first))))  # a - first, without the node -first
            origins.append(where)
        eqs.append(ex.combine(0.0, through))  # the through variables' sum
    origins.append(f"node {label}: sum of {d.through} = 0")


def _sum(pairs: list[tuple[float, ex.Expr]]) -> ex.Expr:
    """``ex.combine(0.0, pairs)`` of nonzero coefficients and distinct symbols, without its
    dictionary: the terms in key order (stable), one with coefficient 1 the symbol itself."""
    if len(pairs) == 1 and pairs[0][0] == 1.0:
        return pairs[0][1]
    return ex.intern_node("add", (0.0, ex.sorted_terms(pairs)))
