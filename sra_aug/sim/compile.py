"""compile_model: resolved model -> CompiledModel (flatten, aliases, index reduction, BLT, code).

The compiled structure depends only on the model's structure (types, structural parameters,
connections), so it is cached by :func:`~sra_aug.sim.flatten.structure_hash`; parameter and
start values are runtime inputs (the ``p`` vector) of the generated functions.
"""

from __future__ import annotations

import gc
import re
from dataclasses import dataclass, field

import numpy as np

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError, SourcePos
from sra_aug.netlist.resolved import ResolvedModel
from sra_aug.sim import cache as disk
from sra_aug.sim import codegen, runtime
from sra_aug.sim.alias import AliasTable, eliminate_aliases
from sra_aug.sim.blt import Explicit, Linear, Newton, sort_blocks
from sra_aug.sim.flatten import FlatSystem, flatten, structure_hash
from sra_aug.sim.solve import OverSpecified

_COMPOSE_LIMIT = 64  # symbols; state derivatives depending on more stay in straight-line block code


@dataclass
class Structure:
    """Everything compile-time about a model: names, stages for --emit, generated functions."""

    hash: str
    states: list[str]
    param_names: list[str]
    start_params: dict[str, str]
    table_names: list[str]
    output_names: list[str]
    relations: list[str]
    rel_ops: list[str]
    time_relations: list[int]
    state_relations: list[int]
    stages: dict  # stage name -> callable returning its text (built on demand: --emit only)
    source: str
    fns: dict
    n_newton: int
    newton_info: list[str]
    newton_start_params: list[list[str]]
    affine_rows: np.ndarray
    affine_cols: np.ndarray
    rest_rows: np.ndarray
    jac_rows: np.ndarray
    jac_cols: np.ndarray
    analytic_jac: bool
    sparsity: object
    state_owner: list[str]
    stats: dict = field(default_factory=dict)
    init_names: list[str] = field(default_factory=list)  # given inits that are initial equations
    init_free: list[int] = field(default_factory=list)  # states without a given init of their own
    reinit_relations: list[int] = field(default_factory=list)  # reinit j acts where relation k turns true
    reinit_states: list[int] = field(default_factory=list)  # ... on state x[i], to the value fns["reinits"][j]
    linear_sizes: list[int] = field(default_factory=list)  # constant linear blocks, inverted per parameter set
    linear_info: list[str] = field(default_factory=list)  # their unknowns | equations (for messages)
    source_params: list[int] = field(default_factory=list)  # magnitudes that homotopy steps from 0 (solve.py)


_CACHE: dict[str, Structure] = {}


def cache_info() -> dict:
    return {"entries": len(_CACHE)}


def clear_cache() -> None:
    _CACHE.clear()


def compile_model(model, outputs: list[str] | None = None):
    """Compile a ResolvedModel (a netlist is resolved first, by its caller: :func:`sra_aug.netlist.resolve.resolve`
    or, for a scenario, :func:`sra_aug.scenario.prepare.prepare`); the structure is cached."""
    from sra_aug.sim.model import CompiledModel

    if not isinstance(model, ResolvedModel):
        raise TypeError(f"compile_model takes a ResolvedModel, not a {type(model).__name__}: resolve it first")
    h = structure_hash(model, outputs)
    st = _CACHE.get(h)
    hit = st is not None
    if st is None:
        k = disk.key(h, model)
        st = _from_disk(k, model, outputs, h)
        hit = st is not None
        if st is None:
            st = _build(model, outputs, h)
            disk.store(k, st)
        _CACHE[h] = st
    flat_values = _values(model)
    return CompiledModel(st, model, flat_values, cache_hit=hit)


def _build(model, outputs, h: str) -> Structure:
    # the compiler allocates many small long-lived nodes: cyclic GC passes over them are pure cost
    enabled = gc.isenabled()
    gc.disable()
    try:
        return build_structure(model, outputs, h)
    except ModelStructureError as err:
        raise located(err, model) from None
    finally:
        if enabled:
            gc.enable()


def _from_disk(k: str, model, outputs, h: str) -> Structure | None:
    """The structure stored under key k, its functions rebuilt from the stored source; its
    compiler stages (for --emit) are rebuilt from the model when first asked for."""
    fields = disk.load(k, Structure)
    if fields is None:
        return None
    try:
        fns = _functions(fields["source"], model.name)
    except (SyntaxError, KeyError, ValueError, TypeError):
        return None
    built: list[Structure] = []

    def stage(name: str):
        def text() -> str:
            if not built:
                built.append(_build(model, outputs, h))
            return built[0].stages[name]()
        return text

    fields["stats"] = {**fields["stats"], "disk_cache": 1}
    return Structure(**fields, fns=fns, stages={n: stage(n) for n in ("flat", "alias", "blt")})


_FUNCTIONS = ("derivatives", "outputs", "crossings", "init_residuals", "reinits", "time_events", "initial", "guesses",
              "linear_matrices", "affine", "rest", "jac_rest")


def _functions(source: str, name: str) -> dict:
    """The generated functions of ``source`` (our own generated code, never model text)."""
    ns = runtime.namespace()
    exec(compile(source, f"<sra:{name}>", "exec"), ns)
    return {k: ns[k] for k in _FUNCTIONS}


_NAMED = re.compile(r"component '([^']+)'")
#: port references in "node A.p, B.n" and "port C1.n": their components are involved too
_REFS = re.compile(r"\b(?:node|port) ((?:[\w.\[\]]+\.\w+)(?:, [\w.\[\]]+\.\w+)*)")


def located(err: ModelStructureError, model: ResolvedModel) -> ModelStructureError:
    """The error with the components it names and their file positions, positioned at the first.

    The compiler's messages name components as ``component 'X'`` (followed here by ``at
    file:line:col``) and nodes and ports by port references (their components are listed with
    their positions at the end). Positions are looked up here, at the error, not for every model."""
    named = _NAMED.findall(err.message)
    refs = [ref.rsplit(".", 1)[0] for m in _REFS.findall(err.message) for ref in m.split(", ")]
    where = {n: model.position(n) for n in dict.fromkeys(named + refs)}
    where = {n: pos for n, pos in where.items() if pos is not None}
    if not where:
        return err
    text = _NAMED.sub(lambda m: f"{m.group(0)} at {where[m.group(1)]}" if m.group(1) in where else m.group(0), err.message)
    return ModelStructureError(_involved(text, {n: pos for n, pos in where.items() if n not in named}),
                               err.pos or next(iter(where.values())))


def located_variables(err: OverSpecified, model: ResolvedModel) -> OverSpecified:
    """``err`` (about model variables such as ``vehicle.v``, not positioned) with their
    components and file positions listed, positioned at the first: what :func:`located` does
    for a structural error, for an error found at run time."""
    where: dict[str, SourcePos] = {}
    for name in err.variables:
        parts = name.split(".")
        # the component is the longest prefix with a position (a variable may be a port's: hub.flange_a.phi)
        found = next(((c, pos) for k in range(len(parts) - 1, 0, -1)
                      if (pos := model.position(c := ".".join(parts[:k]))) is not None), None)
        if found is not None:
            where.setdefault(*found)
    if err.pos is not None or not where:
        return err
    return OverSpecified(_involved(err.message, where), err.variables, next(iter(where.values())))


def _involved(text: str, where: dict[str, SourcePos]) -> str:
    """``text`` followed by the components in ``where`` with their positions."""
    return text + ("; components involved: " + ", ".join(f"'{n}' at {pos}" for n, pos in where.items()) if where else "")


def _values(model: ResolvedModel) -> dict[str, object]:
    """Runtime values by name: parameters, tables and '<var>.start' start values."""
    vals: dict[str, object] = {}
    for c in model.components.values():
        for par in c.type.parameters:
            if par.structural:
                continue
            v = c.params.get(par.name, par.default)
            full = f"{c.name}.{par.name}"
            vals[full] = np.asarray(v, dtype=float).reshape(-1, 2) if par.kind == "table" else (
                float(v) if v is not None else float("nan"))
        for v in c.type.variables:
            vals[f"{c.name}.{v.name}.start"] = float(c.init.get(v.name, c.guess.get(v.name, v.start)))
        for port in c.type.ports:
            for pv in port.variables():
                vals[f"{c.name}.{pv}.start"] = float(c.init.get(pv, c.guess.get(pv, 0.0)))
    return vals


def build_structure(model: ResolvedModel, outputs: list[str] | None, h: str) -> Structure:
    import time as _time

    t0 = _time.perf_counter()
    flat = flatten(model)
    ar = eliminate_aliases(flat.equations, flat.origins, flat.variables, flat.is_parameter)
    table = ar.table
    t1 = _time.perf_counter()

    def describe(name: str) -> str:
        owner = flat.variables.get(name)
        return f"'{name}'" + (f" (node {flat.across_node[name]} has no ground)" if name in flat.across_node else
                              f" (component '{owner}')" if owner else "")

    _check_orphans(flat, table, ar, describe)
    from sra_aug.sim.structure import analyse  # networkx: loaded only where a model is compiled, not read from the cache

    sys = analyse(ar.equations, ar.origins, flat.is_parameter, describe)
    t2 = _time.perf_counter()
    state_set = set(sys.states)
    in_system = {u.args[0] for u in sys.unknowns} | {s.args[0] for s in sys.states}

    # every variable must be computable: its root solved by the system or bound
    out_names = list(outputs) if outputs else (list(model.outputs) or _default_outputs(model))
    out_exprs = []
    for name in out_names:
        signal = model.aliases.get(name, name)  # another name of a signal (an MSL name)
        if signal not in flat.variables:
            raise ModelStructureError(f"unknown output '{name}'")
        out_exprs.append(table.value(ex.sym(signal)))
    for name in flat.variables:
        link = table.find(name)
        if link.root not in in_system and link.root not in table.bound and link.root not in table.combo:
            raise ModelStructureError("the model is structurally singular; under-determined: "
                                      f"no equation determines {describe(name)}")

    is_known = lambda s: s is ex.TIME or flat.is_parameter(s) or s in state_set  # noqa: E731
    blocks = sort_blocks(sys.equations, sys.origins, sys.unknowns, sys.match, is_known, flat.is_parameter)
    t3 = _time.perf_counter()

    # names in generated code
    states = sys.states
    sidx = {s: i for i, s in enumerate(states)}
    names: dict[ex.Expr, str] = {ex.TIME: "t"}
    for i, s in enumerate(states):
        names[s] = f"x[{i}]"
    for k, u in enumerate(sys.unknowns):
        names[u] = f"v{k}"
    start_params = _start_parameters(flat, table, states, blocks)
    # a given init that sets no state's start value is an initial equation: var(t0) = var.start
    state_starts = set(start_params.values())
    init_names = [n for n in flat.variables if n in flat.start_given and f"{n}.start" not in state_starts]
    start_names = sorted(state_starts | {f"{n}.start" for n in init_names})
    param_names = list(flat.params) + start_names
    pidx = {n: i for i, n in enumerate(param_names)}
    for n in flat.params:
        names[ex.sym(n)] = f"p[{pidx[n]}]"
    for n in start_names:
        names[ex.sym(n)] = f"p[{pidx[n]}]"
    init_exprs = [ex.add(table.value(ex.sym(n)), ex.mul(-1.0, ex.sym(f"{n}.start"))) for n in init_names]
    init_free = [i for i, s in enumerate(states)
                 if start_params.get(ex.to_str(s), ".start")[: -len(".start")] not in flat.start_given]
    for n in out_exprs:
        for s in ex.free_symbols(n):
            if s not in names:
                raise ModelStructureError(f"cannot compute output: {ex.to_str(s)} is not part of the solved system")

    # derivative of each state: the next state, or the unknown that is that derivative
    der_expr = []
    for s in states:
        d = ex.sym(s.args[0], s.args[1] + 1)
        der_expr.append(d)

    reinit_rel_exprs, reinit_state, reinit_values = _reinits(flat, table, sidx)

    # relations -> modes
    roots_all = ([r for b in blocks for r in codegen.block_roots(b)] + out_exprs + init_exprs
                 + reinit_rel_exprs + reinit_values)
    rels = [n for n in ex.topological(roots_all) if n.kind == "rel"]
    rel_index = {r: k for k, r in enumerate(rels)}
    time_rel, state_rel, time_coefs = [], [], []
    for k, r in enumerate(rels):
        g = r.args[1]
        fs = ex.free_symbols(g)
        if r.args[0] != "latch" and all(s is ex.TIME or flat.is_parameter(s) for s in fs) \
                and not ex.contains_relation(g):
            lc = ex.linear_coefficient(g, ex.TIME)
            if lc is not None and not (ex.free_symbols(lc[0]) & {ex.TIME}):
                time_rel.append(k)
                time_coefs.append(lc)
                continue
        state_rel.append(k)
    # each relation becomes a mode symbol m[k]: later substitutions then cannot rebuild it
    mode_of = {r: ex.sym(f"__mode.{k}") for k, r in enumerate(rels)}
    for k, r in enumerate(rels):
        names[mode_of[r]] = f"m[{k}]"
    memo: dict = {}
    blocks = [_map_block(b, lambda e: _replace(e, mode_of, memo)) for b in blocks]
    out_exprs = [_replace(e, mode_of, memo) for e in out_exprs]
    init_exprs = [_replace(e, mode_of, memo) for e in init_exprs]
    crossing_exprs = [_crossing(rels[k], mode_of, memo) for k in state_rel]
    reinit_values = [_replace(e, mode_of, memo) for e in reinit_values]
    blocks, matrices = _hoist_constant_linear(blocks, flat.is_parameter, names, len(param_names))

    src = []
    # full derivative vector
    src.append(_function("derivatives", "t, x, p, tb, m, g", blocks, der_expr, names, rel_index))
    src.append(_function("outputs", "t, x, p, tb, m, g", blocks, out_exprs, names, rel_index))
    src.append(_function("crossings", "t, x, p, tb, m, g", blocks, crossing_exprs, names, rel_index))
    src.append(_function("init_residuals", "t, x, p, tb, m, g", blocks, init_exprs, names, rel_index))
    src.append(_function("reinits", "t, x, p, tb, m, g", blocks, reinit_values, names, rel_index))
    src.append(_function("time_events", "p, tb", [], [c for lc in time_coefs for c in lc], names, rel_index))
    start_exprs = [_start_expr(table, s, start_params) for s in states]
    src.append(_function("initial", "p, tb", [], start_exprs, names, rel_index))
    newton_blocks = [b for b in blocks if isinstance(b, Newton)]
    guess_exprs = []
    newton_starts = []
    for b in newton_blocks:
        row = [_start_expr(table, z, start_params) for z in b.torn]
        newton_starts.append([ex.to_str(e) for e in row])
        guess_exprs.append(row)
    src.append(_function("guesses", "p, tb", [], [e for row in guess_exprs for e in row], names, rel_index))
    src.append(_function("linear_matrices", "p, tb", [], [e for b in matrices for row in b.matrix for e in row],
                         names, rel_index))

    # affine split of the right-hand side: rhs = A(p) @ x + b0(p) + rest(t, x, p)
    fast = _affine_split(blocks, states, sidx, der_expr, flat, names, rel_index)
    src.extend(fast["source"])
    source = "\n".join(src)
    t4 = _time.perf_counter()
    fns = _functions(source, model.name)
    t5 = _time.perf_counter()

    state_names = [ex.to_str(s) for s in states]
    owner = [flat.variables.get(s.args[0], "") for s in states]
    return Structure(
        hash=h, states=state_names, param_names=param_names, start_params=start_params,
        table_names=list(flat.tables), output_names=out_names,
        relations=[ex.to_str(r) for r in rels], rel_ops=[r.args[0] for r in rels],
        time_relations=time_rel, state_relations=state_rel,
        stages={
            "flat": lambda: "\n".join(f"0 = {ex.to_str(e)}    # {o}" for e, o in zip(flat.equations, flat.origins)),
            "alias": lambda: _alias_text(flat, table, ar),
            "blt": lambda: _with_relations(_blocks_text(blocks, states), rels),
        },
        source=source, fns=fns, n_newton=len(newton_blocks),
        newton_info=[_loop_info(b, flat) for b in newton_blocks],
        newton_start_params=newton_starts,
        affine_rows=fast["rows"], affine_cols=fast["cols"], rest_rows=fast["rest_rows"],
        jac_rows=fast["jrows"], jac_cols=fast["jcols"], analytic_jac=fast["analytic"],
        sparsity=fast["sparsity"], state_owner=owner, init_names=init_names, init_free=init_free,
        reinit_relations=[rel_index[r] for r in reinit_rel_exprs], reinit_states=reinit_state,
        source_params=_source_magnitudes(model, pidx),
        linear_sizes=[len(b.vars) for b in matrices],
        linear_info=[", ".join(ex.to_str(v) for v in b.vars) + " | " + "; ".join(b.origins) for b in matrices],
        stats={"equations": len(flat.equations), "after_alias": len(ar.equations),
               "differentiated": sys.differentiated, "states": len(states), "blocks": len(blocks),
               "t_flatten_alias": t1 - t0, "t_structure": t2 - t1, "t_blt": t3 - t2,
               "t_codegen": t4 - t3, "t_exec": t5 - t4},
    )


def _replace(e: ex.Expr, mapping: dict, memo: dict) -> ex.Expr:
    """e with the nodes that are keys of mapping replaced (any kind of node, not only symbols)."""
    return ex.replace_nodes(e, mapping, memo)


def _reinits(flat: FlatSystem, table: AliasTable, sidx: dict) -> tuple[list, list[int], list]:
    """The event actions (expr.reinit) over the alias roots: (their relations, the state each sets,
    the state's new value). A target must be a state or aliased to one (x = coef*state + offset)."""
    rels, states, values = [], [], []
    for e, origin in flat.reinits:
        when, target, value = e.args[1]
        when, value = _over_roots(when, table, flat), _over_roots(value, table, flat)
        if when.kind != "rel":
            raise ModelStructureError(f"{origin}: reinit needs a relation as its condition")
        link = table.find(target.args[0]) if target.kind == "sym" and target.args[1] == 0 else None
        state = None if link is None else ex.sym(link.root, link.shift)
        if state not in sidx:
            raise ModelStructureError(f"{origin}: reinit of {ex.to_str(target)}, which is not a state")
        rels.append(when)
        states.append(sidx[state])
        values.append(ex.mul(1.0 / link.coef, ex.add(value, ex.mul(-1.0, link.offset))))
    return rels, states, values


def _over_roots(e: ex.Expr, table: AliasTable, flat: FlatSystem) -> ex.Expr:
    """e with every variable written in terms of the alias roots (as the equations are)."""
    syms = [q for q in ex.free_symbols(e) if q is not ex.TIME and not flat.is_parameter(q)]
    return ex.substitute([e], {q: table.value(q) for q in syms})[0] if syms else e


def _crossing(r: ex.Expr, mode_of: dict, memo: dict) -> ex.Expr:
    """The crossing function of relation r in the held modes. A latch's is its set function
    while it is false and its negated reset function while it is true, so that it depends on
    its own mode: that dependence is its memory (the solver takes g >= 0 as true for a latch
    that is true, g > 0 for one that is false)."""
    if r.args[0] != "latch":
        return _replace(r.args[1], mode_of, memo)
    set_, reset = (_replace(e, mode_of, memo) for e in ex.latch_parts(r))
    return ex.ifelse(mode_of[r], ex.mul(-1.0, reset), set_)


def _check_orphans(flat: FlatSystem, table: AliasTable, ar, describe) -> None:
    """A variable whose root is in no remaining equation (and not bound) is determined by nothing:
    typically a circuit without ground, whose potentials then float."""
    in_eqs = {s.args[0] for e in ar.equations for s in ex.free_symbols(e)}
    orphans = []
    for name in flat.variables:
        root = table.find(name).root
        if root not in in_eqs and root not in table.bound and root not in table.combo and root not in orphans:
            orphans.append(root)
    if not orphans:
        return
    redundant = [f"{o}: 0 = {ex.to_str(e)}" for e, o in zip(ar.equations, ar.origins)
                 if not any(q is not ex.TIME and not flat.is_parameter(q) for q in ex.free_symbols(e))]
    msg = ("the model is structurally singular; under-determined: no equation determines "
           + ", ".join(describe(n) for n in orphans[:12]))
    if redundant:
        msg += "; and these equations are redundant (over-determined):\n  " + "\n  ".join(redundant[:12])
    raise ModelStructureError(msg)


def _map_block(b, sub):
    """The block with sub applied to every expression."""
    if isinstance(b, Explicit):
        return Explicit(b.var, sub(b.value), b.origin)
    if isinstance(b, Linear):
        return Linear(b.vars, tuple(tuple(sub(x) for x in row) for row in b.matrix),
                      tuple(sub(x) for x in b.rhs0), b.origins,
                      None if b.solution is None else tuple(sub(x) for x in b.solution))
    return Newton(b.torn, tuple(Explicit(a.var, sub(a.value), a.origin) for a in b.inner),
                  tuple(sub(r) for r in b.residuals), tuple(tuple(sub(x) for x in row) for row in b.jacobian),
                  b.origins)


def _hoist_constant_linear(blocks, is_parameter, names: dict, offset: int) -> tuple[list, list[Linear]]:
    """(blocks, the hoisted ones): a linear block whose matrix depends on parameters only (not
    on time, states, unknowns or modes) gets its ``solution`` through the matrix's inverse,
    whose row-major entries are runtime values ``p[offset + ...]`` appended to the parameter
    vector when the parameters are bound (solve.bind_parameters). A solve at every evaluation
    of the right-hand side becomes n*n multiplications by numbers known per parameter set."""
    out, hoisted = [], []
    for b in blocks:
        if isinstance(b, Linear) and all(is_parameter(s) for row in b.matrix for e in row
                                         for s in ex.free_symbols(e)):
            n = len(b.vars)
            q = [[ex.sym(f"__inverse.{offset + i * n + j}") for j in range(n)] for i in range(n)]
            for i in range(n):
                for j in range(n):
                    names[q[i][j]] = f"p[{offset + i * n + j}]"
            solution = tuple(ex.mul(-1.0, ex.add(*(ex.mul(q[i][j], b.rhs0[j]) for j in range(n))))
                             for i in range(n))
            b = Linear(b.vars, b.matrix, b.rhs0, b.origins, solution)
            hoisted.append(b)
            offset += n * n
        out.append(b)
    return out, hoisted


def _default_outputs(model: ResolvedModel) -> list[str]:
    out = []
    for c in model.components.values():
        out += [f"{c.name}.{v.name}" for v in c.type.variables]
        for port in c.type.ports:
            out += [f"{c.name}.{pv}" for pv in port.variables()]
    return out + list(model.aliases)


def _loop_info(b: Newton, flat: FlatSystem) -> str:
    """A nonlinear loop for messages: its unknowns | its residual equations | the components of
    its unknowns."""
    owners = dict.fromkeys(flat.variables.get(v.args[0], "") for v in b.vars)
    return (", ".join(ex.to_str(v) for v in b.vars) + " | " + "; ".join(b.origins)
            + " | components " + ", ".join(f"'{c}'" for c in owners if c))


#: units of source parameters that set no magnitude (timing, frequency, phase, an absolute temperature)
_NOT_MAGNITUDE = ("s", "Hz", "rad", "K")


def _source_magnitudes(model: ResolvedModel, pidx: dict[str, int]) -> list[int]:
    """Indices of the source components' magnitude parameters (a voltage, a current, a signal's
    amplitude and offset): the source stepping of the initialisation scales them from 0 to 1."""
    out = []
    for c in model.components.values():
        if "source" not in c.type.tags:
            continue
        for par in c.type.parameters:
            full = f"{c.name}.{par.name}"
            if par.kind == "real" and par.unit not in _NOT_MAGNITUDE and full in pidx:
                out.append(pidx[full])
    return out


def _start_parameters(flat: FlatSystem, table: AliasTable, states, blocks) -> dict[str, str]:
    """For each state and Newton tearing variable, the '<var>.start' parameter that sets it.

    A tearing variable's start is only Newton's first guess: there a component's own variable
    (a diode's T_heatPort, 293.15 K) is preferred to a port variable aliased to it (0 K)."""
    torn = [z for b in blocks if isinstance(b, Newton) for z in b.torn]
    by_root: dict[tuple[str, int], list[str]] = {}
    for name in flat.variables:
        link = table.find(name)
        by_root.setdefault((link.root, link.shift), []).append(name)
    own = set(flat.component_vars)
    out = {}
    for k, s in enumerate(list(states) + torn):
        cands = by_root.get((s.args[0], s.args[1]), [])
        if not cands:
            continue
        guess = k >= len(states)

        def rank(n: str):
            return (n not in flat.start_fixed, n not in flat.start_given, guess and n not in own, n != s.args[0],
                    n.count("."))
        out[ex.to_str(s)] = min(cands, key=rank) + ".start"
    return out


def _start_expr(table: AliasTable, s: ex.Expr, start_params) -> ex.Expr:
    """The start value of s from the start parameter of a variable aliased to it:
    var = coef*s + offset, so s = (var.start - offset)/coef (zero where none is aliased)."""
    pn = start_params.get(ex.to_str(s))
    if pn is None:
        return ex.ZERO
    link = table.find(pn[: -len(".start")])
    return ex.mul(1.0 / link.coef, ex.add(ex.sym(pn), ex.mul(-1.0, link.offset)))


def _function(name, args, blocks, results, names, rel_index, only=None) -> str:
    """A function computing the blocks needed by ``results`` and returning them as a list."""
    needed = _needed_blocks(blocks, results) if only is None else only
    roots = [r for b in needed for r in codegen.block_roots(b)] + list(results)
    em = codegen.Emitter(names, rel_index, roots)
    k_of = {id(b): k for k, b in enumerate(x for x in blocks if isinstance(x, Newton))}
    for b in needed:
        codegen.emit_block(em, b, k_of.get(id(b), -1))
    outs = [em.expr(r) for r in results]
    return codegen.function_source(name, args, em.lines, "[" + ", ".join(outs) + "]")


def _needed_blocks(blocks, results) -> list:
    """Blocks in BLT order that the results depend on (transitively)."""
    var_block = {}
    for k, b in enumerate(blocks):
        for v in ([b.var] if isinstance(b, Explicit) else b.vars):
            var_block[v] = k
    need: set[int] = set()
    todo = [s for r in results for s in ex.free_symbols(r) if s in var_block]
    while todo:
        s = todo.pop()
        k = var_block[s]
        if k in need:
            continue
        need.add(k)
        for r in codegen.block_roots(blocks[k]):
            for s2 in ex.free_symbols(r):
                if s2 in var_block and var_block[s2] not in need:
                    todo.append(s2)
    return [blocks[k] for k in sorted(need)]


def _affine_split(blocks, states, sidx, der_expr, flat, names, rel_index) -> dict:
    """Compose explicit blocks into each state derivative; rows affine in x with parameter-only
    coefficients go into a sparse A(p) (evaluated once per parameter set), the rest stays code."""
    composed: dict[ex.Expr, ex.Expr] = {}
    opaque: set[ex.Expr] = set()
    for b in blocks:
        if isinstance(b, Explicit):
            fs = [s for s in ex.free_symbols(b.value) if s in composed or s in opaque]
            if any(s in opaque for s in fs):
                opaque.add(b.var)
                continue
            val = ex.subs(b.value, {s: composed[s] for s in fs}) if fs else b.value
            if len(ex.free_symbols(val)) > _COMPOSE_LIMIT:
                opaque.add(b.var)
            else:
                composed[b.var] = val
        else:
            opaque.update(b.vars)
    state_set = set(states)
    lin_memo: dict = {}
    a_rows, a_cols, a_vals, b0 = [], [], [], []
    rest_rows, rest_exprs, rest_opaque = [], [], []
    j_rows, j_cols, j_vals = [], [], []
    analytic = True
    sparsity_rows: list[set[int]] = []
    for i, d in enumerate(der_expr):
        if d in sidx:
            a_rows.append(i), a_cols.append(sidx[d]), a_vals.append(ex.ONE)
            b0.append(ex.ZERO)
            sparsity_rows.append({sidx[d]})
            continue
        if d in opaque or d not in composed:
            analytic = False
            b0.append(ex.ZERO)
            rest_rows.append(i)
            rest_opaque.append(d)
            rest_exprs.append(d)
            sparsity_rows.append(None)
            continue
        r = composed[d]
        xs = sorted((q for q in ex.free_symbols(r) if q in state_set), key=lambda q: sidx[q])
        sparsity_rows.append({sidx[q] for q in xs})
        lin = _linear_in(r, state_set, lin_memo)
        is_affine = lin is not None and all(
            all(flat.is_parameter(q) for q in ex.free_symbols(dv)) for dv in lin.values())
        if is_affine:
            for q in xs:
                a_rows.append(i), a_cols.append(sidx[q]), a_vals.append(lin.get(q, ex.ZERO))
            bpart = ex.subs(r, {q: ex.ZERO for q in xs}) if xs else r
            if not all(flat.is_parameter(q) for q in ex.free_symbols(bpart)):
                b0.append(ex.ZERO)
                rest_rows.append(i)
                rest_exprs.append(bpart)
            else:
                b0.append(bpart)
        else:
            b0.append(ex.ZERO)
            rest_rows.append(i)
            rest_exprs.append(r)
            for q in xs:
                j_rows.append(i), j_cols.append(sidx[q]), j_vals.append(ex.diff(r, q))
    src = [_function("affine", "p, tb", [], list(a_vals) + list(b0), names, rel_index)]
    src.append(_function("rest", "t, x, p, tb, m, g", blocks, rest_exprs, names, rel_index))
    src.append(_function("jac_rest", "t, x, p, tb, m, g", [], j_vals if analytic else [], names, rel_index))
    sparsity = None
    if not analytic:
        sparsity = _structural_sparsity(blocks, states, sidx, der_expr, sparsity_rows)
    return {"source": src, "rows": np.array(a_rows, dtype=int), "cols": np.array(a_cols, dtype=int),
            "rest_rows": np.array(rest_rows, dtype=int), "jrows": np.array(j_rows, dtype=int),
            "jcols": np.array(j_cols, dtype=int), "analytic": analytic, "sparsity": sparsity}


def _linear_in(e: ex.Expr, xs: set, memo: dict) -> dict | None:
    """Coefficients {x: d e/d x} when e is linear in the states xs with coefficients free of
    them, else None. One pass over the DAG, memoised across rows (they share subexpressions)."""
    out = memo.get(e, False)
    if out is not False:
        return out
    stack = [e]
    while stack:
        node = stack[-1]
        pending = [c for c in ex.children(node) if c not in memo and ex.free_symbols(c) & xs]
        if pending and node.kind in ("add", "mul"):
            stack.extend(pending)
            continue
        stack.pop()
        if node in memo:
            continue
        memo[node] = _linear_node(node, xs, memo)
    return memo[e]


def _linear_node(node: ex.Expr, xs: set, memo: dict) -> dict | None:
    if not (ex.free_symbols(node) & xs):
        return {}
    if node.kind == "sym":
        return {node: ex.ONE}
    if node.kind == "add":
        acc: dict = {}
        for c, t in node.args[1]:
            sub = memo[t] if ex.free_symbols(t) & xs else {}
            if sub is None:
                return None
            for q, a in sub.items():
                acc[q] = ex.add(acc.get(q, ex.ZERO), ex.mul(c, a))
        return acc
    if node.kind == "mul":
        dep = [f for f in node.args if ex.free_symbols(f) & xs]
        if len(dep) != 1 or memo[dep[0]] is None:
            return None
        scale = ex.mul(*(f for f in node.args if f is not dep[0]))
        return {q: ex.mul(scale, a) for q, a in memo[dep[0]].items()}
    return None


def _structural_sparsity(blocks, states, sidx, der_expr, known_rows):
    """Which states each state derivative depends on (for finite-difference Jacobians)."""
    from scipy.sparse import lil_matrix

    state_set = set(states)
    dep: dict[ex.Expr, frozenset[int]] = {}
    for b in blocks:
        roots = codegen.block_roots(b)
        acc: set[int] = set()
        for r in roots:
            for s in ex.free_symbols(r):
                if s in state_set:
                    acc.add(sidx[s])
                elif s in dep:
                    acc |= dep[s]
        fz = frozenset(acc)
        for v in ([b.var] if isinstance(b, Explicit) else b.vars):
            dep[v] = fz
    n = len(states)
    sp = lil_matrix((n, n), dtype=bool)
    for i, d in enumerate(der_expr):
        cols = known_rows[i] if known_rows[i] is not None else dep.get(d, frozenset())
        for j in cols:
            sp[i, j] = True
    return sp.tocsr()


def _with_relations(text: str, rels) -> str:
    """Mode symbols written as the relations they hold (highest index first: __mode.12 before .1)."""
    for k in range(len(rels) - 1, -1, -1):
        text = text.replace(f"__mode.{k}", f"[{ex.to_str(rels[k])}]")
    return text


def _blocks_text(blocks, states) -> str:
    lines = [f"states: {', '.join(ex.to_str(s) for s in states) or '(none)'}"]
    for k, b in enumerate(blocks):
        if isinstance(b, Explicit):
            lines.append(f"[{k}] {ex.to_str(b.var)} := {ex.to_str(b.value)}")
        elif isinstance(b, Linear):
            lines.append(f"[{k}] linear {len(b.vars)}x{len(b.vars)} in {', '.join(ex.to_str(v) for v in b.vars)}"
                         + ("; constant matrix, inverted once per parameter set" if b.solution is not None else ""))
        else:
            lines.append(f"[{k}] nonlinear {len(b.vars)} unknowns, Newton on torn "
                         f"{', '.join(ex.to_str(v) for v in b.torn)}; inner "
                         f"{', '.join(ex.to_str(a.var) for a in b.inner) or '-'}")
    return "\n".join(lines)


def _alias_text(flat: FlatSystem, table: AliasTable, ar) -> str:
    lines = [f"# {len(ar.equations)} equations remain of {len(flat.equations)}; aliases:"]
    for name in flat.variables:
        v = table.value(ex.sym(name))
        if v is not ex.sym(name):
            lines.append(f"{name} = {ex.to_str(v)}")
    lines.append("# remaining equations")
    lines += [f"0 = {ex.to_str(e)}" for e in ar.equations]
    return "\n".join(lines)
