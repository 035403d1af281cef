"""The compiler: a resolved model's structure built pass by pass (flatten, aliases, index
reduction, BLT, the stages of :mod:`sra_aug.sim.stages`, generated code).

:func:`build_structure` runs the passes and returns the :class:`~sra_aug.sim.compile.Structure`
that :func:`sra_aug.sim.compile.compile_model` caches; this module is imported where a structure
is built, never where one is read from a cache.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError
from sra_aug.netlist.resolved import ResolvedModel
from sra_aug.sim import codegen, shapes, stages
from sra_aug.sim.alias import AliasTable, eliminate_aliases
from sra_aug.sim.blt import Explicit, Linear, Newton, sort_blocks
from sra_aug.sim.compile import Structure, generated_functions
from sra_aug.sim.flatten import FlatSystem, RuntimeValues, flatten
from sra_aug.sim.structure import analyse

#: states, unknowns and time; a state derivative depending on more stays in straight-line block
#: code (no analytic Jacobian). Runtime values (parameters) do not count: their subexpressions are
#: computed once per parameter set (codegen.Hoist), and they add no Jacobian entries
_COMPOSE_LIMIT = 64


def build_structure(model: ResolvedModel, outputs: list[str] | None, h: str,
                    values: RuntimeValues | None = None) -> Structure:
    """The compiled structure of ``model``: the stages of :mod:`sra_aug.sim.stages` in order, the
    functions generated from their records; ``values`` its runtime values where the caller has them."""
    import time as _time

    a = analyse_model(model, outputs, values)
    t3 = _time.perf_counter()
    nm = stages.naming(a)
    md = stages.relation_modes(a, nm)
    hoisted = stages.hoist_constant_linear(md.blocks, a.flat.is_parameter, nm.names, len(nm.param_names))
    starts = stages.start_values(a, nm, hoisted.blocks)
    code = generate(a, nm, md, hoisted, starts)
    t4 = _time.perf_counter()
    compiled = compile(code.source, f"<sra:{model.name}>", "exec")
    fns = generated_functions(compiled)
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


def analyse_model(model: ResolvedModel, outputs: list[str] | None,
                  values: RuntimeValues | None = None) -> stages.Analysis:
    """Flatten, eliminate aliases, reduce the index and sort into blocks; every variable and
    output must be computable (a located ModelStructureError otherwise)."""
    import time as _time

    t0 = _time.perf_counter()
    flat = flatten(model, values)
    ar = eliminate_aliases(flat.equations, flat.origins, flat.variables, flat.is_parameter)
    table = ar.table
    t1 = _time.perf_counter()

    def describe(name: str) -> str:
        owner = flat.variables.get(name)
        return f"'{name}'" + (f" (node {flat.across_node[name]} has no ground)" if name in flat.across_node else
                              f" (component '{owner}')" if owner else "")

    links = [table.find(name) for name in flat.variables]  # the table is final: found once for every pass
    roots = dict.fromkeys([link.root for link in links])  # the distinct roots, in the variables' order
    _check_orphans(flat, table, ar, describe, roots)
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
    bound, combo = table.bound, table.combo
    if any(r not in in_system and r not in bound and r not in combo for r in roots):
        # the first variable in order whose root is neither solved nor bound
        for name, link in zip(flat.variables, links):
            if link.root not in in_system and link.root not in bound and link.root not in combo:
                raise ModelStructureError("the model is structurally singular; under-determined: "
                                          f"no equation determines {describe(name)}")

    is_known = lambda s: s is ex.TIME or flat.is_parameter(s) or s in state_set  # noqa: E731
    blocks = sort_blocks(sys.equations, sys.origins, sys.unknowns, sys.match, is_known, flat.is_parameter)
    t3 = _time.perf_counter()
    return stages.Analysis(flat, ar, sys, blocks, out_names, out_exprs,
                           {"t_flatten_alias": t1 - t0, "t_structure": t2 - t1, "t_blt": t3 - t2}, links)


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
    index = _BlockIndex(blocks)
    pidx: dict = {}  # the parameters' indices, for the three functions by shape
    src = [_function("outputs", state_args, blocks, md.output_exprs, names, rel_index, pre, index),
           _function("crossings", state_args, blocks, md.crossing_exprs, names, rel_index, pre, index),
           _function("init_residuals", state_args, blocks, md.init_exprs, names, rel_index, pre, index),
           _function("reinits", state_args, blocks, md.reinit_values, names, rel_index, pre, index),
           _function("time_events", "p, tb", [], [c for lc in md.time_coefs for c in lc], names, rel_index),
           _parameter_function("initial", starts.states, names, rel_index, pidx),
           _function("guesses", "p, tb", [], [e for row in starts.guesses for e in row], names, rel_index),
           _function("linear_matrices", "p, tb", [], [e for b in hoisted.matrices for row in b.matrix for e in row],
                     names, rel_index)]
    # affine split of the right-hand side: rhs = A(p) @ x + b0(p) + rest(t, x, p)
    fast = _affine_split(blocks, nm.states, nm.state_index, nm.derivatives, a.flat, names, rel_index, pre,
                         index=index, pidx=pidx)
    src.extend(fast["source"])
    src.append(_parameter_function("hoisted", pre.nodes, names, rel_index, pidx))
    return Code("\n".join(src), fast)


def _check_orphans(flat: FlatSystem, table: AliasTable, ar, describe, roots) -> None:
    """A variable whose root is in no remaining equation (and not bound) is determined by nothing:
    typically a circuit without ground, whose potentials then float. ``roots``: the variables'
    distinct alias roots, in the order of ``flat.variables``."""
    in_eqs = {s.args[0] for e in ar.equations for s in ex.free_symbols(e)}
    bound, combo = table.bound, table.combo
    orphans = [r for r in roots if r not in in_eqs and r not in bound and r not in combo]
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


def _function(name, args, blocks, results, names, rel_index, hoist=None, index=None) -> str:
    """A function computing the blocks needed by ``results`` and returning them as a list
    (``hoist``: its parameter-only subexpressions are read from their slots; ``index``: the
    :class:`_BlockIndex` of ``blocks`` where the caller made it once for several functions)."""
    index = index or _BlockIndex(blocks)
    needed = _needed_blocks(blocks, results, index.var_block)
    roots = []
    for b in needed:  # codegen.block_roots of each, an explicit block's (most blocks) written out
        if isinstance(b, Explicit):
            roots.append(b.value)
        else:
            roots += codegen.block_roots(b)
    roots += results
    em = codegen.Emitter(names, rel_index, roots, hoist=hoist)
    slots = index.slots
    for b in needed:
        codegen.emit_block(em, b, *slots.get(id(b), (-1, -1)))
    outs = [em.expr(r) for r in results]
    return codegen.function_source(name, args, em.lines, "[" + ", ".join(outs) + "]")


def _parameter_function(name, results, names, rel_index, pidx=None) -> str:
    """A function ``name(p, tb)`` of the parameters alone: entries of one shape computed
    together on arrays where there are many (:mod:`sra_aug.sim.shapes`), else one by one
    (``pidx``: the parameters' indices, shared by the functions of one compile)."""
    return shapes.source(name, results, names, rel_index, pidx) or _function(name, "p, tb", [], results, names, rel_index)


class _BlockIndex:
    """What every function generated from one list of blocks looks up: the position of the
    block computing each variable, and the Newton blocks' slots (:func:`stages.loop_slots`)."""

    def __init__(self, blocks) -> None:
        self.var_block = _var_blocks(blocks)
        self.slots = stages.loop_slots(blocks)


def _var_blocks(blocks) -> dict:
    """The position in ``blocks`` of the block computing each variable."""
    var_block = {}
    for k, b in enumerate(blocks):
        for v in ([b.var] if isinstance(b, Explicit) else b.vars):
            var_block[v] = k
    return var_block


def _needed_blocks(blocks, results, var_block=None) -> list:
    """Blocks in BLT order that the results depend on (transitively). A constant linear block
    solved through its inverse yields only the unknowns needed, each as an explicit assignment:
    its rows are independent, so the others would be computed for nothing. ``var_block``:
    :func:`_var_blocks` of ``blocks``, where the caller has it."""
    if var_block is None:
        var_block = _var_blocks(blocks)
    live: set[ex.Expr] = set()
    todo = [s for r in results for s in ex.free_symbols(r) if s in var_block]
    while todo:
        s = todo.pop()
        if s in live:
            continue
        b = blocks[var_block[s]]
        if isinstance(b, Explicit):  # most blocks: its variable, its value (codegen.block_roots)
            live.add(b.var)
            roots = (b.value,)
        elif isinstance(b, Linear) and b.solution is not None:
            live.add(s)
            roots = [b.solution[b.vars.index(s)]]
        else:
            live.update(b.vars)
            roots = codegen.block_roots(b)
        for r in roots:
            for s2 in ex.free_symbols(r):
                if s2 in var_block and s2 not in live:
                    todo.append(s2)
    out = []
    for k in sorted({var_block[s] for s in live}):  # the blocks with a live variable, in BLT order
        b = blocks[k]
        if isinstance(b, Linear) and b.solution is not None:
            out += [Explicit(v, e, "; ".join(b.origins)) for v, e in zip(b.vars, b.solution) if v in live]
        else:
            out.append(b)
    return out


def _affine_split(blocks, states, sidx, der_expr, flat, names, rel_index, hoist, *, index=None, pidx=None) -> dict:
    """Compose explicit blocks into each state derivative; rows affine in x with parameter-only
    coefficients go into a sparse A(p) (evaluated once per parameter set), the rest stays code."""
    composed, opaque = _compose(blocks, names)
    state_set = set(states)
    params = frozenset(ex.sym(n) for n in (*flat.params, *flat.tables))  # flat.is_parameter's symbols
    params_states = params | state_set
    lin_memo: dict = {}
    offsets: dict = {q: ex.ZERO for q in states}  # the rows' parts free of the states (_linear_in)
    a_rows, a_cols, a_vals, b0 = [], [], [], []
    rest_rows, rest_exprs, rest_opaque = [], [], []
    j_rows, j_cols, j_vals = [], [], []
    analytic = True
    sparsity_rows: list[set[int]] = []
    rows = []  # (row, its composed value, the states in it, their coefficients or None)
    for i, d in enumerate(der_expr):
        if d in sidx or d in opaque or d not in composed:
            rows.append((i, None, None, None, False))
            continue
        r = composed[d]
        free = ex.free_symbols(r)
        xs = sorted(free & state_set, key=sidx.__getitem__)
        lin = _linear_in(r, state_set, lin_memo, offsets)
        # a row over states and parameters alone has coefficients and a state-free part over
        # parameters alone (both are made of its nodes, the states set to zero), unasked
        known = free <= params_states
        is_affine = lin is not None and (known or all(ex.free_symbols(dv) <= params for dv in lin.values()))
        rows.append((i, r, xs, lin if is_affine else None, known))
    for i, r, xs, lin, known in rows:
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
            bpart = offsets.get(r, r)
            if not known and not ex.free_symbols(bpart) <= params:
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
    src = [_parameter_function("affine", list(a_vals) + list(b0), names, rel_index, pidx)]
    src.append(_function("rest", "t, x, p, tb, m, g", blocks, rest_exprs, names, rel_index, hoist, index))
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


def _linear_in(e: ex.Expr, xs: set, memo: dict, offsets: dict | None = None) -> dict | None:
    """Coefficients {x: d e/d x} when e is linear in the states xs with coefficients free of
    them, else None. One pass over the DAG, memoised across rows (they share subexpressions).

    ``offsets`` (each state mapped to zero, shared across rows like ``memo``) gains, for every
    linear node over the states, the node with the states set to zero: what
    ``ex.substitute(..., {x: 0})`` makes of it (each node rebuilt from its operands' values, a
    sum by one ``combine``), in the same walk; a node free of the states is its own."""
    out = memo.get(e, False)
    if out is not False:
        return out
    if ex.free_symbols(e).isdisjoint(xs):  # every node below e has its set now (``_free``)
        memo[e] = {}
        return memo[e]
    stack = [(e, False)]
    while stack:
        node, ready = stack.pop()
        if ready:  # its operands in the states have their coefficients (and offsets)
            if node.kind == "add":
                lin = memo[node] = _linear_sum(node, xs, memo)
                if lin is not None and offsets is not None:
                    offsets[node] = ex.combine(node.args[0], [(c, offsets.get(t, t)) for c, t in node.args[1]])
            else:
                lin = memo[node] = _linear_product(node, xs, memo)
                if lin is not None and offsets is not None:
                    offsets[node] = ex.mul(*[offsets.get(f, f) for f in node.args])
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
    scalable, kinds = ex.scalable, ex._SCALABLE
    for c, t in node.args[1]:
        if t._free.isdisjoint(xs):
            continue
        sub = memo[t]
        if sub is None:
            return None
        for q, a in sub.items():
            pair = (c, a) if a.kind in kinds or scalable(a) else (1.0, ex.mul(c, a))
            old = acc.get(q)
            if old is None:
                acc[q] = [pair]
            else:
                old.append(pair)
    out = {}
    for q, pairs in acc.items():
        if len(pairs) > 1:
            out[q] = ex.combine(0.0, pairs)
        else:
            (c, a), = pairs
            # ex.mul(c, a) of a number and a scalable a (the pair's own) is ex._scale(c, a)
            out[q] = a if c == 1.0 else ex._scale(c, a)
    return out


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
    if a.kind == "const":
        c = a.args[0]
        # ex.mul(c, scale) for a scalable scale is ex._scale(c, scale)
        return ex._scale(c, scale) if scale.kind in ex._SCALABLE else ex.mul(c, scale)
    return ex.mul(scale, a)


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
