"""The compiler's stages after structural analysis, each a function returning a small record.

:func:`sra_aug.sim.build.build_structure` runs them in order: the sorted system
(:class:`Analysis`) gets the names the generated code uses (:func:`naming`), its relations become
modes (:func:`relation_modes`), the start values and Newton guesses are written over the
parameters (:func:`start_values`), the linear blocks with constant matrices are hoisted
(:func:`hoist_constant_linear`), and the ``--emit`` texts are made from these records
(:func:`stage_texts`). The affine split of the right-hand side stays in ``compile``.
"""

from __future__ import annotations

from dataclasses import dataclass

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError
from sra_aug.sim import codegen
from sra_aug.sim.alias import AliasResult, AliasTable
from sra_aug.sim.blt import Explicit, Linear, Newton
from sra_aug.sim.flatten import FlatSystem
from sra_aug.sim.structure import IndexOneSystem


@dataclass
class Analysis:
    """The model flattened, its aliases eliminated, index-reduced and sorted into blocks."""

    flat: FlatSystem
    aliases: AliasResult
    system: IndexOneSystem
    blocks: list
    output_names: list[str]
    output_exprs: list[ex.Expr]
    timings: dict[str, float]
    links: list  # each variable's alias.Link to its root, in the order of flat.variables

    @property
    def table(self) -> AliasTable:
        return self.aliases.table


@dataclass
class Naming:
    """Names in generated code (``x[i]``, ``v<k>``, ``p[j]``) and the runtime parameter vector's layout."""

    names: dict[ex.Expr, str]
    states: list[ex.Expr]
    state_index: dict[ex.Expr, int]
    start_params: dict[str, str]  # state or tearing variable -> the '<var>.start' parameter that sets it
    param_names: list[str]
    param_index: dict[str, int]
    init_names: list[str]  # given inits that are initial equations var(t0) = var.start
    init_exprs: list[ex.Expr]  # their residuals
    init_free: list[int]  # states without a given init of their own
    derivatives: list[ex.Expr]  # each state's derivative: the next state, or the unknown that is it


def naming(a: Analysis) -> Naming:
    """The code names of time, states, unknowns, parameters and start values, and the inits."""
    flat, table, sys = a.flat, a.table, a.system
    states = sys.states
    sidx = {s: i for i, s in enumerate(states)}
    names: dict[ex.Expr, str] = {ex.TIME: "t"}
    for i, s in enumerate(states):
        names[s] = f"x[{i}]"
    for k, u in enumerate(sys.unknowns):
        names[u] = f"v{k}"
    start_params = start_parameters(flat, a.links, states, a.blocks)
    # a given init that sets no state's start value is an initial equation: var(t0) = var.start
    state_starts = set(start_params.values())
    given = flat.start_given
    init_names = [n for n in flat.variables if n in given and f"{n}.start" not in state_starts]
    start_names = sorted(state_starts | {f"{n}.start" for n in init_names})
    param_names = list(flat.params) + start_names
    pidx = {n: i for i, n in enumerate(param_names)}
    for n in flat.params:
        names[ex.sym(n)] = f"p[{pidx[n]}]"
    for n in start_names:
        names[ex.sym(n)] = f"p[{pidx[n]}]"
    init_exprs = [ex.add(table.value(ex.sym(n)), ex.mul(-1.0, ex.sym(f"{n}.start"))) for n in init_names]
    init_free = [i for i, s in enumerate(states)
                 if start_params.get(ex.to_str(s), ".start")[: -len(".start")] not in given]
    known = names.keys()
    for n in a.output_exprs:
        fs = ex.free_symbols(n)
        if not fs <= known:  # the first symbol in the set's order without a name
            s = next(s for s in fs if s not in known)
            raise ModelStructureError(f"cannot compute output: {ex.to_str(s)} is not part of the solved system")
    derivatives = [ex.sym(s.args[0], s.args[1] + 1) for s in states]
    return Naming(names, states, sidx, start_params, param_names, pidx, init_names, init_exprs, init_free, derivatives)


@dataclass
class Modes:
    """The relations, each held as a mode symbol ``m[k]``, and the expressions written over them."""

    relations: list[ex.Expr]
    index: dict[ex.Expr, int]
    time_relations: list[int]  # relations of time and parameters only: events at known times
    time_coefs: list[tuple[ex.Expr, ex.Expr]]  # their g = a*t + b
    state_relations: list[int]  # zero-crossing functions
    blocks: list
    output_exprs: list[ex.Expr]
    init_exprs: list[ex.Expr]
    crossing_exprs: list[ex.Expr]
    reinit_relations: list[int]
    reinit_states: list[int]  # -1 for a halt (expr.halt), whose value is its guard
    reinit_values: list[ex.Expr]
    reinit_messages: list[str]  # a halt's message ("" for a reinit)


def relation_modes(a: Analysis, nm: Naming) -> Modes:
    """Every relation of the blocks, outputs, inits and event actions becomes a mode symbol (so
    later substitutions cannot rebuild it), classified as a time event or a crossing function;
    the mode symbols' code names are added to ``nm.names``."""
    flat = a.flat
    reinit_rel_exprs, reinit_state, reinit_values, messages = reinits(flat, a.table, nm.state_index)
    roots_all = ([r for b in a.blocks for r in codegen.block_roots(b)] + a.output_exprs + nm.init_exprs
                 + reinit_rel_exprs + reinit_values)
    rels = _relations(roots_all)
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
    mode_of = {r: ex.sym(f"__mode.{k}") for k, r in enumerate(rels)}
    for k, r in enumerate(rels):
        nm.names[mode_of[r]] = f"m[{k}]"
    memo: dict = {}

    def sub(e):
        return ex.replace_nodes(e, mode_of, memo) if mode_of else e  # no relation: nothing to replace

    blocks = [map_block(b, sub) for b in a.blocks] if mode_of else list(a.blocks)  # no relation: the same blocks
    out_exprs = [sub(e) for e in a.output_exprs]
    init_exprs = [sub(e) for e in nm.init_exprs]
    crossing_exprs = [_crossing(rels[k], mode_of, sub) for k in state_rel]
    reinit_values = [sub(e) for e in reinit_values]
    return Modes(rels, rel_index, time_rel, time_coefs, state_rel, blocks, out_exprs, init_exprs, crossing_exprs,
                 [rel_index[r] for r in reinit_rel_exprs], reinit_state, reinit_values, messages)


def _relations(roots: list[ex.Expr]) -> list[ex.Expr]:
    """The relations among the nodes of ``roots``, in the order of ``ex.topological(roots)``
    (children first): the same depth-first walk, without entering leaves (no relation is one,
    and they have no children) and without listing the other nodes (only a relation is marked
    to be listed once its children are done)."""
    out: list[ex.Expr] = []
    seen: set[int] = set()
    stack: list = list(reversed(roots))
    while stack:
        node = stack.pop()
        if type(node) is tuple:  # a relation whose children are done
            out.append(node[0])
            continue
        if id(node) in seen:
            continue
        seen.add(id(node))
        if node.kind == "rel":
            stack.append((node,))
        for c in reversed(node._kids):
            if c._kids and id(c) not in seen:
                stack.append(c)
    return out


def _crossing(r: ex.Expr, mode_of: dict, sub) -> ex.Expr:
    """The crossing function of relation r in the held modes. A latch's is its set function
    while it is false and its negated reset function while it is true, so that it depends on
    its own mode: that dependence is its memory (the solver takes g >= 0 as true for a latch
    that is true, g > 0 for one that is false)."""
    if r.args[0] != "latch":
        return sub(r.args[1])
    set_, reset = (sub(e) for e in ex.latch_parts(r))
    return ex.ifelse(mode_of[r], ex.mul(-1.0, reset), set_)


def reinits(flat: FlatSystem, table: AliasTable, sidx: dict) -> tuple[list, list[int], list, list[str]]:
    """The event actions (expr.reinit, expr.halt) over the alias roots: (their relations, the
    state each sets, the state's new value, the message; a halt sets state -1 and its value is its
    guard). A target must be a state or aliased to one (x = coef*state + offset)."""
    rels, states, values, messages = [], [], [], []
    for e, origin in flat.reinits:
        when, target, value = e.args[1]
        when = _over_roots(when, table, flat)
        if when.kind != "rel":
            raise ModelStructureError(f"{origin}: an event action needs a relation as its condition")
        if ex.is_halt(e):  # its target slot holds the guard, its value slot the message
            rels.append(when)
            states.append(-1)
            values.append(_over_roots(target, table, flat))
            messages.append(f"{origin.partition(' equation ')[0]}: {value.args[0]}")
            continue
        value = _over_roots(value, table, flat)
        link = table.find(target.args[0]) if target.kind == "sym" and target.args[1] == 0 else None
        state = None if link is None else ex.sym(link.root, link.shift)
        if state not in sidx:
            raise ModelStructureError(f"{origin}: reinit of {ex.to_str(target)}, which is not a state")
        rels.append(when)
        states.append(sidx[state])
        values.append(ex.mul(1.0 / link.coef, ex.add(value, ex.mul(-1.0, link.offset))))
        messages.append("")
    return rels, states, values, messages


def _over_roots(e: ex.Expr, table: AliasTable, flat: FlatSystem) -> ex.Expr:
    """e with every variable written in terms of the alias roots (as the equations are)."""
    syms = [q for q in ex.free_symbols(e) if q is not ex.TIME and not flat.is_parameter(q)]
    return ex.substitute([e], {q: table.value(q) for q in syms})[0] if syms else e


def map_block(b, sub):
    """The block with sub applied to every expression."""
    if isinstance(b, Explicit):
        return Explicit(b.var, sub(b.value), b.origin)
    if isinstance(b, Linear):
        return Linear(b.vars, tuple(tuple(sub(x) for x in row) for row in b.matrix),
                      tuple(sub(x) for x in b.rhs0), b.origins,
                      None if b.solution is None else tuple(sub(x) for x in b.solution))
    return Newton(b.torn, tuple(Explicit(a.var, sub(a.value), a.origin) for a in b.inner),
                  tuple(sub(r) for r in b.residuals), tuple(tuple(sub(x) for x in row) for row in b.jacobian),
                  b.origins, None if b.fallback is None else map_block(b.fallback, sub))


@dataclass
class Starts:
    """Start values over the parameters: of each state, and of each Newton block's torn unknowns
    (the blocks in order, then the strict tearings of those that have one: :func:`loop_slots`)."""

    states: list[ex.Expr]
    newton_blocks: list[Newton]
    guesses: list[list[ex.Expr]]  # per Newton tearing, its torn unknowns' first guesses

    @property
    def guess_texts(self) -> list[list[str]]:
        return [[ex.to_str(e) for e in row] for row in self.guesses]


def start_values(a: Analysis, nm: Naming, blocks) -> Starts:
    """The start expressions of the states and of the Newton blocks' tearing variables."""
    newton_blocks = [b for b in blocks if isinstance(b, Newton)]
    tearings = newton_blocks + [b.fallback for b in newton_blocks if b.fallback is not None]
    return Starts([start_expr(a.table, s, nm.start_params) for s in nm.states], newton_blocks,
                  [[start_expr(a.table, z, nm.start_params) for z in b.torn] for b in tearings])


def loop_slots(blocks) -> dict[int, tuple[int, int]]:
    """id of each Newton block -> (its index among the Newton blocks, the index of its strict
    tearing's start values in ``g`` after those of every block, -1 where it has none)."""
    newton_blocks = [b for b in blocks if isinstance(b, Newton)]
    slots, strict = {}, len(newton_blocks)
    for k, b in enumerate(newton_blocks):
        slots[id(b)] = (k, -1 if b.fallback is None else strict)
        strict += b.fallback is not None
    return slots


def start_parameters(flat: FlatSystem, links, states, blocks) -> dict[str, str]:
    """For each state and Newton tearing variable, the '<var>.start' parameter that sets it
    (``links``: each variable's link to its alias root, in the order of ``flat.variables``).

    A tearing variable's start is only Newton's first guess: there a component's own variable
    (a diode's T_heatPort, 293.15 K) is preferred to a port variable aliased to it (0 K)."""
    torn = [z for b in blocks if isinstance(b, Newton)
            for z in b.torn + (b.fallback.torn if b.fallback is not None else ())]
    wanted = {s.args for s in states} | {z.args for z in torn}
    by_root: dict[tuple[str, int], list[str]] = {}  # the variables of each wanted (root, shift)
    for name, link in zip(flat.variables, links):
        key = (link.root, link.shift)
        if key in wanted:
            by_root.setdefault(key, []).append(name)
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


def start_expr(table: AliasTable, s: ex.Expr, start_params) -> ex.Expr:
    """The start value of s from the start parameter of a variable aliased to it:
    var = coef*s + offset, so s = (var.start - offset)/coef (zero where none is aliased)."""
    pn = start_params.get(ex.to_str(s))
    if pn is None:
        return ex.ZERO
    link = table.find(pn[: -len(".start")])
    if link.coef == 1.0 and link.offset is ex.ZERO:  # what the general form gives: -1*0 is 0, p + 0 is p, 1*p is p
        return ex.sym(pn)
    return ex.mul(1.0 / link.coef, ex.add(ex.sym(pn), ex.mul(-1.0, link.offset)))


@dataclass
class Hoisted:
    """The blocks with the constant linear ones solved through inverses known per parameter set."""

    blocks: list
    matrices: list[Linear]  # the hoisted blocks, in order: their inverses follow the parameters in p

    @property
    def sizes(self) -> list[int]:
        return [len(b.vars) for b in self.matrices]

    @property
    def info(self) -> list[str]:
        return [", ".join(ex.to_str(v) for v in b.vars) + " | " + "; ".join(b.origins) for b in self.matrices]


def hoist_constant_linear(blocks, is_parameter, names: dict, offset: int) -> Hoisted:
    """A linear block whose matrix depends on parameters only (not on time, states, unknowns or
    modes) gets its ``solution`` through the matrix's inverse, whose row-major entries are runtime
    values ``p[offset + ...]`` appended to the parameter vector when the parameters are bound
    (solve.bind_parameters). A solve at every evaluation of the right-hand side becomes n*n
    multiplications by numbers known per parameter set."""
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
    return Hoisted(out, hoisted)


def stage_texts(a: Analysis, md: Modes, hoisted: Hoisted) -> dict:
    """The ``--emit`` texts (stage name -> callable returning it, built on demand) of the records."""
    flat, aliases = a.flat, a.aliases
    return {
        "flat": lambda: "\n".join(f"0 = {ex.to_str(e)}    # {o}" for e, o in zip(flat.equations, flat.origins)),
        "alias": lambda: _alias_text(flat, aliases),
        "blt": lambda: _with_relations(_blocks_text(hoisted.blocks, a.system.states), md.relations),
    }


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
                         f"{', '.join(ex.to_str(a.var) for a in b.inner) or '-'}"
                         + ("" if b.fallback is None else "; where that fails, strictly torn on "
                            + ", ".join(ex.to_str(v) for v in b.fallback.torn)))
    return "\n".join(lines)


def _alias_text(flat: FlatSystem, ar: AliasResult) -> str:
    table = ar.table
    lines = [f"# {len(ar.equations)} equations remain of {len(flat.equations)}; aliases:"]
    for name in flat.variables:
        v = table.value(ex.sym(name))
        if v is not ex.sym(name):
            lines.append(f"{name} = {ex.to_str(v)}")
    lines.append("# remaining equations")
    lines += [f"0 = {ex.to_str(e)}" for e in ar.equations]
    return "\n".join(lines)
