"""compile_model: resolved model -> CompiledModel (flatten, aliases, index reduction, BLT, code).

The compiled structure depends only on the model's structure (types, structural parameters,
connections), so it is cached by :func:`~sra_aug.sim.flatten.structure_hash`; parameter and
start values are runtime inputs (the ``p`` vector) of the generated functions.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from types import CodeType

import numpy as np

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError, SourcePos
from sra_aug.gcpause import paused_gc
from sra_aug.netlist.resolved import ResolvedModel
from sra_aug.sim import cache as disk
from sra_aug.sim import codegen, runtime, shapes, stages
from sra_aug.sim.alias import AliasTable, eliminate_aliases
from sra_aug.sim.blt import Explicit, Linear, Newton, sort_blocks
from sra_aug.sim.flatten import FlatSystem, flatten, runtime_values, structure_hash
from sra_aug.sim.solve import OverSpecified
from sra_aug.sim.structure import analyse

#: states, unknowns and time; a state derivative depending on more stays in straight-line block
#: code (no analytic Jacobian). Runtime values (parameters) do not count: their subexpressions are
#: computed once per parameter set (codegen.Hoist), and they add no Jacobian entries
_COMPOSE_LIMIT = 64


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
    code: CodeType  # the source but its _LAZY functions, compiled once: the disk cache keeps it
    fns: dict  # the generated functions by name (a _Functions: those of _LAZY compiled on first use)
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
    reinit_messages: list[str] = field(default_factory=list)  # a halt's (state -1: stop where its value > 0)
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
    try:
        with paused_gc():
            return build_structure(model, outputs, h)
    except ModelStructureError as err:
        raise located(err, model) from None


def _from_disk(k: str, model, outputs, h: str) -> Structure | None:
    """The structure stored under key k, its functions rebuilt from the stored source; its
    compiler stages (for --emit) are rebuilt from the model when first asked for."""
    fields = disk.load(k, Structure)
    if fields is None:
        return None
    try:
        fns = _functions(fields["code"], fields["source"])
    except (KeyError, ValueError, TypeError):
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


_FUNCTIONS = ("outputs", "crossings", "init_residuals", "reinits", "time_events", "initial", "guesses",
              "linear_matrices", "affine", "rest", "jac_rest", "hoisted")
#: generated functions compiled where first asked for: only the batched path calls the full
#: right-hand side (the solvers call the affine split's functions), and its code is about a
#: third of the source (compiling it, 0.2 s of every 2,000 masses of a chain)
_LAZY = ("derivatives",)


def _eager_source(source: str) -> str:
    """``source`` with the definitions of _LAZY blanked to as many empty lines, so that the
    other functions keep their line numbers in ``source`` (tracebacks, ``--emit code``)."""
    for name in _LAZY:
        start, end = codegen.definition_span(source, name)
        source = source[:start] + "\n" * source.count("\n", start, end) + source[end:]
    return source


class _Functions(dict):
    """The generated functions by name; a function of _LAZY is compiled from the source where it
    is first asked for, into the namespace of the others (each function stands alone)."""

    def __init__(self, fns: dict, ns: dict, source: str, filename: str) -> None:
        super().__init__(fns)
        self._ns, self._source, self._filename = ns, source, filename

    def __missing__(self, name: str):
        if name not in _LAZY:
            raise KeyError(name)
        start, end = codegen.definition_span(self._source, name)
        # the definition at its own line of the source: the code object the whole source gives
        text = "\n" * self._source.count("\n", 0, start) + self._source[start:end]
        exec(compile(text, self._filename, "exec"), self._ns)
        self[name] = self._ns[name]
        return self[name]


def _functions(code: CodeType, source: str) -> dict:
    """The generated functions of ``code`` and, on first use, of ``source``'s _LAZY ones (our
    own generated source compiled, never model text)."""
    ns = runtime.namespace()
    exec(code, ns)
    return _Functions({k: ns[k] for k in _FUNCTIONS}, ns, source, code.co_filename)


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
    """Runtime values by name: parameters, tables and '<var>.start' start values (those flatten collects)."""
    v = runtime_values(model, strict=False)
    return {**v.params, **v.tables, **{f"{name}.start": x for name, x in v.starts.items()}}


def build_structure(model: ResolvedModel, outputs: list[str] | None, h: str) -> Structure:
    """The compiled structure of ``model``: the stages of :mod:`sra_aug.sim.stages` in order, the
    functions generated from their records."""
    import time as _time

    a = analyse_model(model, outputs)
    t3 = _time.perf_counter()
    nm = stages.naming(a)
    md = stages.relation_modes(a, nm)
    hoisted = stages.hoist_constant_linear(md.blocks, a.flat.is_parameter, nm.names, len(nm.param_names))
    starts = stages.start_values(a, nm, hoisted.blocks)
    code = generate(a, nm, md, hoisted, starts)
    t4 = _time.perf_counter()
    compiled = compile(_eager_source(code.source), f"<sra:{model.name}>", "exec")
    fns = _functions(compiled, code.source)
    t5 = _time.perf_counter()
    flat, fast = a.flat, code.affine
    return Structure(
        hash=h, states=[ex.to_str(s) for s in nm.states], param_names=nm.param_names, start_params=nm.start_params,
        table_names=list(flat.tables), output_names=a.output_names,
        relations=[ex.to_str(r) for r in md.relations], rel_ops=[r.args[0] for r in md.relations],
        time_relations=md.time_relations, state_relations=md.state_relations,
        stages=stages.stage_texts(a, md, hoisted),
        source=code.source, code=compiled, fns=fns, n_newton=len(starts.newton_blocks),
        newton_info=[_loop_info(b, flat) for b in starts.newton_blocks],
        newton_start_params=starts.guess_texts,
        affine_rows=fast["rows"], affine_cols=fast["cols"], rest_rows=fast["rest_rows"],
        jac_rows=fast["jrows"], jac_cols=fast["jcols"], analytic_jac=fast["analytic"],
        sparsity=fast["sparsity"], state_owner=[flat.variables.get(s.args[0], "") for s in nm.states],
        init_names=nm.init_names, init_free=nm.init_free,
        reinit_relations=md.reinit_relations, reinit_states=md.reinit_states, reinit_messages=md.reinit_messages,
        source_params=_source_magnitudes(model, nm.param_index),
        linear_sizes=hoisted.sizes, linear_info=hoisted.info,
        stats={"equations": len(flat.equations), "after_alias": len(a.aliases.equations),
               "differentiated": a.system.differentiated, "states": len(nm.states), "blocks": len(hoisted.blocks),
               **a.timings, "t_codegen": t4 - t3, "t_exec": t5 - t4},
    )


def analyse_model(model: ResolvedModel, outputs: list[str] | None) -> stages.Analysis:
    """Flatten, eliminate aliases, reduce the index and sort into blocks; every variable and
    output must be computable (a located ModelStructureError otherwise)."""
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
    sys = analyse(ar.equations, ar.origins, flat.is_parameter, describe)
    t2 = _time.perf_counter()
    state_set = set(sys.states)
    in_system = {u.args[0] for u in sys.unknowns} | {s.args[0] for s in sys.states}

    # every variable must be computable: its root solved by the system or bound
    out_names = list(outputs) if outputs else (list(model.outputs) or _default_outputs(model))
    out_exprs = []
    for name in out_names:
        if name in model.computed:  # a signal computed from others (an imported model's output uDC = ...)
            out_exprs.append(_computed(model.computed[name], table))
            continue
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
    return stages.Analysis(flat, ar, sys, blocks, out_names, out_exprs,
                           {"t_flatten_alias": t1 - t0, "t_structure": t2 - t1, "t_blt": t3 - t2})


@dataclass
class Code:
    """The generated source of every function, and the affine split's layout of the derivatives."""

    source: str
    affine: dict


def generate(a: stages.Analysis, nm: stages.Naming, md: stages.Modes, hoisted: stages.Hoisted,
             starts: stages.Starts) -> Code:
    """The source of the generated functions (_FUNCTIONS) from the stages' records."""
    blocks, names, rel_index = hoisted.blocks, nm.names, md.index
    state_args = "t, x, p, tb, m, g"
    # the parameter-only subexpressions of the functions of the states: slots after the
    # parameters and the constant blocks' inverses (solve.bind_parameters fills them)
    pre = codegen.Hoist(names, rel_index, len(nm.param_names) + sum(n * n for n in hoisted.sizes))
    src = [_function("derivatives", state_args, blocks, nm.derivatives, names, rel_index, hoist=pre),
           _function("outputs", state_args, blocks, md.output_exprs, names, rel_index, hoist=pre),
           _function("crossings", state_args, blocks, md.crossing_exprs, names, rel_index, hoist=pre),
           _function("init_residuals", state_args, blocks, md.init_exprs, names, rel_index, hoist=pre),
           _function("reinits", state_args, blocks, md.reinit_values, names, rel_index, hoist=pre),
           _function("time_events", "p, tb", [], [c for lc in md.time_coefs for c in lc], names, rel_index),
           _parameter_function("initial", starts.states, names, rel_index),
           _function("guesses", "p, tb", [], [e for row in starts.guesses for e in row], names, rel_index),
           _function("linear_matrices", "p, tb", [], [e for b in hoisted.matrices for row in b.matrix for e in row],
                     names, rel_index)]
    # affine split of the right-hand side: rhs = A(p) @ x + b0(p) + rest(t, x, p)
    fast = _affine_split(blocks, nm.states, nm.state_index, nm.derivatives, a.flat, names, rel_index, pre)
    src.extend(fast["source"])
    src.append(_parameter_function("hoisted", pre.nodes, names, rel_index))
    return Code("\n".join(src), fast)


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


def _default_outputs(model: ResolvedModel) -> list[str]:
    out = []
    for c in model.components.values():
        out += [f"{c.name}.{v.name}" for v in c.type.variables]
        for port in c.type.ports:
            out += [f"{c.name}.{pv}" for pv in port.variables()]
    return out + list(model.aliases) + list(model.computed)


def _computed(text: str, table: AliasTable) -> ex.Expr:
    """The expression of a computed signal over the system (its names are flat signal names,
    checked when the model was resolved)."""
    from sra_aug.library import equation_text as et

    return et.build(et.parse_expression(text), lambda n: table.value(ex.sym(n)))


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


def _function(name, args, blocks, results, names, rel_index, hoist=None) -> str:
    """A function computing the blocks needed by ``results`` and returning them as a list
    (``hoist``: its parameter-only subexpressions are read from their slots)."""
    needed = _needed_blocks(blocks, results)
    roots = [r for b in needed for r in codegen.block_roots(b)] + list(results)
    em = codegen.Emitter(names, rel_index, roots, hoist=hoist)
    slots = stages.loop_slots(blocks)
    for b in needed:
        codegen.emit_block(em, b, *slots.get(id(b), (-1, -1)))
    outs = [em.expr(r) for r in results]
    return codegen.function_source(name, args, em.lines, "[" + ", ".join(outs) + "]")


def _parameter_function(name, results, names, rel_index) -> str:
    """A function ``name(p, tb)`` of the parameters alone: entries of one shape computed
    together on arrays where there are many (:mod:`sra_aug.sim.shapes`), else one by one."""
    return shapes.source(name, results, names, rel_index) or _function(name, "p, tb", [], results, names, rel_index)


def _needed_blocks(blocks, results) -> list:
    """Blocks in BLT order that the results depend on (transitively). A constant linear block
    solved through its inverse yields only the unknowns needed, each as an explicit assignment:
    its rows are independent, so the others would be computed for nothing."""
    var_block = {}
    for k, b in enumerate(blocks):
        for v in ([b.var] if isinstance(b, Explicit) else b.vars):
            var_block[v] = k
    live: set[ex.Expr] = set()
    todo = [s for r in results for s in ex.free_symbols(r) if s in var_block]
    while todo:
        s = todo.pop()
        if s in live:
            continue
        b = blocks[var_block[s]]
        if isinstance(b, Linear) and b.solution is not None:
            live.add(s)
            roots = [b.solution[b.vars.index(s)]]
        else:
            live.update([b.var] if isinstance(b, Explicit) else b.vars)
            roots = codegen.block_roots(b)
        for r in roots:
            for s2 in ex.free_symbols(r):
                if s2 in var_block and s2 not in live:
                    todo.append(s2)
    out = []
    for b in blocks:
        if isinstance(b, Linear) and b.solution is not None:
            out += [Explicit(v, e, "; ".join(b.origins)) for v, e in zip(b.vars, b.solution) if v in live]
        elif (b.var if isinstance(b, Explicit) else b.vars[0]) in live:
            out.append(b)
    return out


def _affine_split(blocks, states, sidx, der_expr, flat, names, rel_index, hoist) -> dict:
    """Compose explicit blocks into each state derivative; rows affine in x with parameter-only
    coefficients go into a sparse A(p) (evaluated once per parameter set), the rest stays code."""
    composed, opaque = _compose(blocks, names)
    state_set = set(states)
    params = frozenset(ex.sym(n) for n in (*flat.params, *flat.tables))  # flat.is_parameter's symbols
    lin_memo: dict = {}
    a_rows, a_cols, a_vals, b0 = [], [], [], []
    rest_rows, rest_exprs, rest_opaque = [], [], []
    j_rows, j_cols, j_vals = [], [], []
    analytic = True
    sparsity_rows: list[set[int]] = []
    rows = []  # (row, its composed value, the states in it, their coefficients or None)
    for i, d in enumerate(der_expr):
        if d in sidx or d in opaque or d not in composed:
            rows.append((i, None, None, None))
            continue
        r = composed[d]
        xs = sorted(ex.free_symbols(r) & state_set, key=sidx.__getitem__)
        lin = _linear_in(r, state_set, lin_memo)
        is_affine = lin is not None and all(ex.free_symbols(dv) <= params for dv in lin.values())
        rows.append((i, r, xs, lin if is_affine else None))
    # the parts free of the states, of every affine row in one pass (rows share subexpressions)
    zero = {q: ex.ZERO for q in states}
    bparts = iter(ex.substitute([r for _, r, _, lin in rows if lin is not None], zero))
    for i, r, xs, lin in rows:
        d = der_expr[i]
        if d in sidx:
            a_rows.append(i), a_cols.append(sidx[d]), a_vals.append(ex.ONE)
            b0.append(ex.ZERO)
            sparsity_rows.append({sidx[d]})
            continue
        if r is None:
            analytic = False
            b0.append(ex.ZERO)
            rest_rows.append(i)
            rest_opaque.append(d)
            rest_exprs.append(d)
            sparsity_rows.append(None)
            continue
        sparsity_rows.append({sidx[q] for q in xs})
        if lin is not None:
            for q in xs:
                a_rows.append(i), a_cols.append(sidx[q]), a_vals.append(lin.get(q, ex.ZERO))
            bpart = next(bparts)
            if not ex.free_symbols(bpart) <= params:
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
    src = [_parameter_function("affine", list(a_vals) + list(b0), names, rel_index)]
    src.append(_function("rest", "t, x, p, tb, m, g", blocks, rest_exprs, names, rel_index, hoist))
    src.append(_function("jac_rest", "t, x, p, tb, m, g", [], j_vals if analytic else [], names, rel_index, hoist))
    sparsity = None
    if not analytic:
        sparsity = _structural_sparsity(blocks, states, sidx, der_expr, sparsity_rows)
    return {"source": src, "rows": np.array(a_rows, dtype=int), "cols": np.array(a_cols, dtype=int),
            "rest_rows": np.array(rest_rows, dtype=int), "jrows": np.array(j_rows, dtype=int),
            "jcols": np.array(j_cols, dtype=int), "analytic": analytic, "sparsity": sparsity}


def _compose(blocks, names) -> tuple[dict, set]:
    """The value of every explicit block with the composed values of the blocks before it
    substituted, and the variables left opaque: those of implicit blocks, of blocks reading one,
    and of blocks whose composed value depends on more than _COMPOSE_LIMIT unknowns.

    One memo serves every block: a node's composed value is the same in every block that reads
    it, since the BLT order composes (or leaves opaque) each variable before the blocks reading it."""
    composed: dict[ex.Expr, ex.Expr] = {}
    keys: set[ex.Expr] = set()  # composed's keys, a set beside
    opaque: set[ex.Expr] = set()
    memo: dict = {}
    for b in blocks:
        if not isinstance(b, Explicit):
            opaque.update(b.vars)
            continue
        fs = ex.free_symbols(b.value)
        if not fs.isdisjoint(opaque):
            opaque.add(b.var)
            continue
        val = ex.substituted(b.value, composed, keys, memo)
        free = ex.free_symbols(val)
        if len(free) > _COMPOSE_LIMIT and sum(1 for q in free if not names.get(q, "").startswith("p[")) > _COMPOSE_LIMIT:
            opaque.add(b.var)
        else:
            composed[b.var] = val
            keys.add(b.var)
    return composed, opaque


def _linear_in(e: ex.Expr, xs: set, memo: dict) -> dict | None:
    """Coefficients {x: d e/d x} when e is linear in the states xs with coefficients free of
    them, else None. One pass over the DAG, memoised across rows (they share subexpressions)."""
    out = memo.get(e, False)
    if out is not False:
        return out
    if ex.free_symbols(e).isdisjoint(xs):  # every node below e has its set now (``_free``)
        memo[e] = {}
        return memo[e]
    stack = [(e, False)]
    while stack:
        node, ready = stack.pop()
        if ready:  # its operands in the states have their coefficients
            memo[node] = _linear_sum(node, xs, memo) if node.kind == "add" else _linear_product(node, xs, memo)
        elif node in memo:
            continue
        elif node.kind == "add" or node.kind == "mul":
            stack.append((node, True))
            stack.extend([(c, False) for c in node._kids if c not in memo and not c._free.isdisjoint(xs)])
        else:  # a state, or a node of another kind over them (nodes free of them are not entered)
            memo[node] = {node: ex.ONE} if node.kind == "sym" else None
    return memo[e]


def _linear_sum(node: ex.Expr, xs: set, memo: dict) -> dict | None:
    """The coefficients of a sum ``c0 + sum(c * t)`` from its terms': per state, ``c * a`` of
    each term's coefficient a added up, one ``combine`` for the ``add(add(c1*a1, c2*a2), ...)``
    of the general construction: the same additions in the same order (a product by a number
    is a pair of the combination where it is ``ex.mul``'s ``_scale``, else made first)."""
    acc: dict = {}
    for c, t in node.args[1]:
        if t._free.isdisjoint(xs):
            continue
        sub = memo[t]
        if sub is None:
            return None
        for q, a in sub.items():
            pair = (c, a) if ex.scalable(a) else (1.0, ex.mul(c, a))
            old = acc.get(q)
            if old is None:
                acc[q] = [pair]
            else:
                old.append(pair)
    return {q: ex.combine(0.0, pairs) if len(pairs) > 1 else
            (pairs[0][1] if pairs[0][0] == 1.0 else ex.mul(*pairs[0])) for q, pairs in acc.items()}


def _linear_product(node: ex.Expr, xs: set, memo: dict) -> dict | None:
    """The coefficients of a product with one factor in the states: the others times that
    factor's coefficients (``ex.mul`` of the other factors first, as the general construction)."""
    dep = [f for f in node.args if not f._free.isdisjoint(xs)]
    if len(dep) != 1 or memo[dep[0]] is None:
        return None
    others = [f for f in node.args if f is not dep[0]]
    # one other factor, a symbol or a power: the product of it alone is itself
    scale = others[0] if len(others) == 1 and others[0].kind in ("sym", "pow") else ex.mul(*others)
    return {q: _times(scale, a) for q, a in memo[dep[0]].items()}


def _times(scale: ex.Expr, a: ex.Expr) -> ex.Expr:
    """``ex.mul(scale, a)``: for a number a the same product by ``ex.mul``'s shortcut for a
    number times an expression (a sum's coefficient times the other factors: 40 % of the
    chain's products; the factors and the product of the coefficients are the same)."""
    return ex.mul(a.args[0], scale) if a.kind == "const" else ex.mul(scale, a)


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
