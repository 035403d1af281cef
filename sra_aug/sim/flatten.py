"""Flatten a resolved model into one list of scalar residual equations.

Component equations come from each type's equation function; node equations come from the
domain table: across variables equal at every port of a node, through variables sum to zero,
a signal input equals the output that feeds it. An unconnected physical port carries zero
through variable; an unconnected signal input takes its port default.
"""

from __future__ import annotations

import hashlib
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

    def is_parameter(self, s: ex.Expr) -> bool:
        return s.kind == "sym" and s.args[1] == 0 and (s.args[0] in self.params or s.args[0] in self.tables)


def structure_hash(model: ResolvedModel, outputs: list[str] | None = None) -> str:
    """Hash of what decides the compiled code: types, structural parameters, connections,
    which parameters and start values exist; never their runtime values."""
    h = hashlib.blake2b(digest_size=16)
    type_keys: dict[int, str] = {}
    for c in model.components.values():
        tk = type_keys.get(id(c.type))
        if tk is None:
            tk = type_keys[id(c.type)] = _type_key(c.type)
        parts = [c.name, tk, repr(sorted(c.structural.items(), key=lambda kv: kv[0])),
                 repr(sorted(c.params)), repr(sorted(c.init)), repr(sorted(c.init_fixed))]
        h.update("\x1f".join(parts).encode())
        h.update(b"\x1e")
    for node in model.nodes:
        h.update(repr(sorted(node)).encode())
    h.update(repr(list(outputs if outputs is not None else model.outputs)).encode())
    h.update(repr(sorted(model.aliases.items())).encode())
    h.update(repr(sorted(model.computed.items())).encode())
    return h.hexdigest()


def _type_key(t) -> str:
    """A type's identity for the cache: its name and the shape of its definition (two test or
    generated types that share a name but not their equations must not share code)."""
    fns = [f"{f.__module__}.{f.__qualname__}:{f.__code__.co_firstlineno}" for f in t.equation_fns]
    return repr((t.name, [p.name for p in t.parameters], [v.name for v in t.variables],
                 [(p.name, p.domain) for p in t.ports], fns))


def node_label(node: list[tuple[str, str]]) -> str:
    return ", ".join(f"{c}.{p}" for c, p in node)


@dataclass
class RuntimeValues:
    """The runtime values of a model by full name: real parameters (SI), tables ((n, 2) arrays)
    and every variable's start value (its ``init`` or the type's start; 0 for port variables)."""

    params: dict[str, float]
    tables: dict[str, np.ndarray]
    starts: dict[str, float]


def runtime_values(model: ResolvedModel, strict: bool = True) -> RuntimeValues:
    """The model's runtime values. A real parameter without a value is an error where ``strict``
    (compiling), else NaN (the values of a model whose structure came from a cache)."""
    params: dict[str, float] = {}
    tables: dict[str, np.ndarray] = {}
    starts: dict[str, float] = {}
    for c in model.components.values():
        t = c.type
        for par in t.parameters:
            if par.structural:
                continue
            val = c.params.get(par.name, par.default)
            full = f"{c.name}.{par.name}"
            if par.kind == "table":
                tables[full] = np.asarray(val, dtype=float).reshape(-1, 2)
            elif val is not None:
                params[full] = float(val)
            elif strict:
                raise ModelStructureError(f"component '{c.name}': parameter '{par.name}' has no value")
            else:
                params[full] = float("nan")
        for v in t.variables:
            starts[f"{c.name}.{v.name}"] = float(c.init.get(v.name, c.guess.get(v.name, v.start)))
        for port in t.ports:
            for pv in port.variables():
                starts[f"{c.name}.{pv}"] = float(c.init.get(pv, c.guess.get(pv, 0.0)))
        starts.update({f"{c.name}.{k}": float(v) for k, v in c.init.items() if derivative_of(k) is not None})
    return RuntimeValues(params, tables, starts)


def flatten(model: ResolvedModel) -> FlatSystem:
    """All residuals of the model; raises ModelStructureError for an ill-formed connection."""
    eqs: list[ex.Expr] = []
    origins: list[str] = []
    variables: dict[str, str] = {}
    given: set[str] = set()
    fixed: set[str] = set()
    component_vars: list[str] = []
    reinits: list[tuple[ex.Expr, str]] = []

    values = runtime_values(model)
    instances = Instantiator()
    local: dict[int, tuple] = {}  # per type: its variables' names, which are given, its ports' variables
    for c in model.components.values():
        t = c.type
        names = local.get(id(t))
        if names is None:
            names = local[id(t)] = ([v.name for v in t.variables], [v.given for v in t.variables],
                                    [pv for port in t.ports for pv in port.variables()])
        head = c.name + "."
        for name, is_given in zip(names[0], names[1]):
            full = head + name
            variables[full] = c.name
            component_vars.append(full)
            if is_given:
                given.add(full)
        for pv in names[2]:
            variables[head + pv] = c.name
        given.update(f"{c.name}.{k}" for k in c.init)
        fixed.update(f"{c.name}.{k}" for k in c.init_fixed)
        for k in c.init:
            inner = derivative_of(k)
            if inner is not None:  # init der(x): a variable for the derivative, given like any init
                variables[f"{c.name}.{k}"] = c.name
                eqs.append(ex.sym(f"{c.name}.{k}") - ex.der(ex.sym(f"{c.name}.{inner}")))
                origins.append(f"component '{c.name}' ({t.name}): init {k}")
        for k, e in enumerate(instances.equations(t, c.name, c.structural)):
            where = f"component '{c.name}' ({t.name}) equation {k + 1}"
            if ex.is_event_action(e):
                reinits.append((e, where))
                continue
            eqs.append(e)
            origins.append(where)

    connected: set[tuple[str, str]] = set()
    across_node: dict[str, str] = {}
    for node in model.nodes:
        _node_equations(model, node, eqs, origins, across_node)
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
                    e = ex.sym(f"{c.name}.{port.name}") - port.default
                    eqs.append(e)
                    origins.append(f"{where}: takes its default {port.default:g}")
            else:
                if port.required:
                    raise ModelStructureError(f"port {c.name}.{port.name} must be connected")
                eqs.append(ex.sym(f"{c.name}.{port.name}.{d.through}"))
                origins.append(f"{where}: {d.through} = 0")

    params, tables = values.params, values.tables
    known = set(variables) | set(params) | set(tables) | {"time"}
    actions = [(x, o) for r, o in reinits for x in (r.args[1][:2] if ex.is_halt(r) else [r])]  # not a halt's message
    named = eqs + [x for x, _ in actions]
    symbols = frozenset().union(*[ex.free_symbols(e) for e in named])
    if not {s.args[0] for s in symbols} <= known:  # the first unknown name, in the order of the equations
        for e, o in zip(named, origins + [o for _, o in actions]):
            for s in ex.free_symbols(e):
                if s.args[0] not in known:
                    raise ModelStructureError(f"{o}: unknown symbol '{s.args[0]}'")
    return FlatSystem(eqs, origins, variables, params, tables, values.starts, given, fixed, across_node, component_vars,
                      reinits)


def _node_equations(model: ResolvedModel, node, eqs, origins, across_node) -> None:
    ports = []
    for comp, pname in node:
        c = model.components.get(comp)
        if c is None:
            raise ModelStructureError(f"connection names unknown component '{comp}'")
        try:
            ports.append((comp, c.type.port(pname)))
        except KeyError:
            raise ModelStructureError(f"component '{comp}' has no port '{pname}'") from None
    domains = {p.domain for _, p in ports}
    label = node_label(node)
    if len(domains) != 1:
        raise ModelStructureError(f"node {label} joins ports of different domains: {', '.join(sorted(domains))}")
    d = DOMAINS[domains.pop()]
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
    across = [ex.sym(f"{c}.{p.name}.{d.across}") for c, p in ports]
    for c, p in ports:
        across_node[f"{c}.{p.name}.{d.across}"] = label
    for a in across[1:]:
        eqs.append(ex.combine(0.0, ((1.0, a), (-1.0, across[0]))))  # a - across[0], without the node -across[0]
        origins.append(f"node {label}: equal {d.across}")
    eqs.append(ex.add(*(ex.sym(f"{c}.{p.name}.{d.through}") for c, p in ports)))
    origins.append(f"node {label}: sum of {d.through} = 0")
