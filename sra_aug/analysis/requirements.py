"""Requirements in three-valued logic: 1 fulfilled, 0 violated, -1 undecided (the paper's Table 1).

A requirement has *items* — its assertions, then the requirements it names in ``of`` — combined
by ``combine`` (``all`` = AND, ``any`` = OR, ``none`` = all must be violated), and an optional
validity indicator. The rules, in order:

1. A failed simulation makes every requirement undecided, with the solver's message as reason:
   a crashed run never counts as fulfilled.
2. An assertion is a scalar expression (see :mod:`sra_aug.analysis.expressions`): margin > 0 is
   fulfilled (1); margin <= 0 is violated (0) — the boundary margin 0 counts as violated, so a
   requirement holds only with a positive margin; a feature that is undefined on the run (no
   crossing, a time past the end) or a non-finite margin makes the assertion undecided (-1).
3. Items are combined in strong Kleene logic: ``all`` is 0 if any item is 0, else -1 if any is
   -1, else 1; ``any`` is 1 if any item is 1, else -1 if any is -1, else 0; ``none`` is the
   negation of ``any`` (1 <-> 0, -1 stays -1).
4. A validity indicator whose value is <= 0 (or undefined) makes the requirement undecided
   whatever its items: the requirement does not apply to this run.

Every assertion's margin is kept (the paper's ``assertionsOut``). A requirement's margin is
continuous too: the minimum of its items' margins for ``all``, the maximum for ``any`` and minus
the maximum for ``none``, over the decided items; it is None when the requirement is undecided.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sra_aug.analysis.expressions import SCALAR, Context, Expression, Runs, compile_expression
from sra_aug.analysis.features import FeatureUndefined
from sra_aug.errors import InputError
from sra_aug.netlist.model import Requirement, SourceMap, SourcePos

FULFILLED, VIOLATED, UNDECIDED = 1, 0, -1
LABELS = {FULFILLED: "fulfilled", VIOLATED: "violated", UNDECIDED: "undecided"}


def kleene(combine: str, values: Sequence[int]) -> int:
    """Strong Kleene combination of three-valued results (``all``, ``any`` or ``none``)."""
    if combine == "all":
        return VIOLATED if VIOLATED in values else UNDECIDED if UNDECIDED in values else FULFILLED
    if combine == "any":
        return FULFILLED if FULFILLED in values else UNDECIDED if UNDECIDED in values else VIOLATED
    if combine == "none":
        return {FULFILLED: VIOLATED, VIOLATED: FULFILLED, UNDECIDED: UNDECIDED}[kleene("any", values)]
    raise ValueError(f"unknown combination {combine!r}")


@dataclass(frozen=True)
class AssertionOutcome:
    """One assertion on one run: its text, three-valued result, margin (None if undecided), reason."""

    text: str
    value: int
    margin: float | None
    reason: str = ""

    def to_dict(self) -> dict:
        return {"assert": self.text, "value": self.value, "margin": self.margin, "reason": self.reason}


@dataclass(frozen=True)
class Outcome:
    """A requirement on one run: result (1/0/-1), margin, every assertion's margin, what decided."""

    name: str
    value: int
    margin: float | None
    assertions: tuple[AssertionOutcome, ...]
    decided_by: str | None
    reason: str

    @property
    def label(self) -> str:
        return LABELS[self.value]

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "result": self.label,
            "value": self.value,
            "margin": self.margin,
            "decided_by": self.decided_by,
            "reason": self.reason,
            "assertions": [a.to_dict() for a in self.assertions],
        }


@dataclass(frozen=True)
class _Compiled:
    name: str
    assertions: tuple[Expression, ...]
    assertion_pos: tuple[SourcePos | None, ...]
    of: tuple[str, ...]
    combine: str
    validity: Expression | None
    validity_pos: SourcePos | None
    pos: SourcePos | None


class RequirementSet:
    """Requirements compiled once (expressions checked, references and cycles resolved).

    Build it once per model and call :meth:`evaluate` per run; a sweep evaluates thousands of runs.
    """

    def __init__(self, requirements: Sequence[Requirement], source: SourceMap | None = None) -> None:
        def pos(*path) -> SourcePos | None:
            return source.lookup(path) if source is not None else None

        compiled: dict[str, _Compiled] = {}
        for i, req in enumerate(requirements):
            where = f"requirement {req.name!r}"
            if req.name in compiled:
                raise InputError(f"{where} is defined twice", pos("requirements", i, "name"))
            if not req.assertions and not req.of:
                raise InputError(f"{where} has neither assertions ('assert') nor requirements ('of')",
                                 pos("requirements", i))
            exprs, places = [], []
            for j, text in enumerate(req.assertions):
                p = pos("requirements", i, "assert", j)
                exprs.append(_scalar(compile_expression(text, f"{where}, assertion {j + 1}", p), p))
                places.append(p)
            validity, vpos = None, pos("requirements", i, "validity")
            if req.validity is not None:
                validity = _scalar(compile_expression(req.validity, f"{where}, validity", vpos), vpos)
            compiled[req.name] = _Compiled(req.name, tuple(exprs), tuple(places), tuple(req.of), req.combine,
                                           validity, vpos, pos("requirements", i))
        for i, req in enumerate(requirements):
            for k, ref in enumerate(req.of):
                if ref not in compiled:
                    hint = difflib.get_close_matches(ref, compiled, n=1)
                    extra = f" (did you mean {hint[0]!r}?)" if hint else ""
                    raise InputError(f"requirement {req.name!r} refers to unknown requirement {ref!r}{extra}",
                                     pos("requirements", i, "of", k))
        self._reqs = compiled
        self._order = _dependency_order(compiled)
        self.names = [r.name for r in requirements]
        #: every expression evaluates on many runs at once (:meth:`evaluate_many`)
        self._batched = all(e.batched for r in compiled.values() for e in (*r.assertions, *([r.validity] if r.validity else [])))

    @property
    def signals(self) -> set[str]:
        """Every signal name the requirements read."""
        out: set[str] = set()
        for r in self._reqs.values():
            for e in (*r.assertions, *([r.validity] if r.validity else [])):
                out |= e.signals
        return out

    def check_signals(self, available: Sequence[str]) -> None:
        """Raise an InputError (with position and a suggestion) for a signal the run does not have."""
        have = set(available) | {"time"}
        for r in self._reqs.values():
            for e, p in [*zip(r.assertions, r.assertion_pos), (r.validity, r.validity_pos)]:
                if e is None:
                    continue
                for name in sorted(e.signals - have):
                    hint = difflib.get_close_matches(name, have, n=1)
                    extra = f" (did you mean {hint[0]!r}?)" if hint else ""
                    raise InputError(f"requirement {r.name!r}: unknown signal {name!r}{extra} in {e.text!r}", p)

    def evaluate(self, result) -> list[Outcome]:
        """Outcomes for one run (a :class:`sra_aug.sim.result.Result`), in declaration order."""
        if result.status == "failed":
            reason = f"simulation failed: {result.message}" if result.message else "simulation failed"
            return [self._undecided_run(self._reqs[n], reason) for n in self.names]
        self.check_signals(result.names)
        ctx = Context(result.time, result)
        done: dict[str, Outcome] = {}
        for name in self._order:
            done[name] = self._evaluate_one(self._reqs[name], ctx, done)
        return [done[n] for n in self.names]

    def evaluate_many(self, results: Sequence) -> list[list[Outcome]]:
        """:meth:`evaluate` of each result, the same outcomes to the last bit, computed together
        where they can be: the runs with as many samples (a batched sweep's chunk) are evaluated
        as (runs, samples) arrays (:class:`~sra_aug.analysis.expressions.Runs`); a requirement
        of a run that a feature leaves to the single run (undefined there, ...) or whose margin
        is not finite is evaluated on that run alone (the reason is the single run's)."""
        out: list[list[Outcome] | None] = [None] * len(results)
        groups: dict[int, list[int]] = {}
        needed = self.signals - {"time"}
        for i, r in enumerate(results):
            if self._batched and r.ok and r.time.size and all(n in r.values for n in needed):
                groups.setdefault(r.time.size, []).append(i)
        for idx in groups.values():
            if len(idx) > 1:
                for i, outcomes in zip(idx, self._evaluate_runs([results[i] for i in idx], needed)):
                    out[i] = outcomes
        return [o if o is not None else self.evaluate(r) for o, r in zip(out, results)]

    def _evaluate_runs(self, results: Sequence, needed: set[str]) -> list[list[Outcome]]:
        """Outcomes of runs with as many samples, each requirement on all of them at once."""
        runs = len(results)
        ctx = Runs(np.stack([r.time for r in results]), {n: np.stack([r[n] for r in results]) for n in needed})
        margins: dict[str, tuple[list[np.ndarray], np.ndarray | None, np.ndarray]] = {}
        with np.errstate(all="ignore"):
            for name in self._order:
                r = self._reqs[name]
                ctx.bad = np.zeros(runs, dtype=bool)
                values = [_per_run(e(ctx), runs) for e in r.assertions]
                validity = _per_run(r.validity(ctx), runs) if r.validity is not None else None
                for v in values + ([validity] if validity is not None else []):
                    ctx.bad |= ~np.isfinite(v)
                margins[name] = (values, validity, ctx.bad)
        out = []
        for b, result in enumerate(results):
            done: dict[str, Outcome] = {}
            alone = None  # the run's own context, where a requirement needs it
            for name in self._order:
                r, (values, validity, bad) = self._reqs[name], margins[name]
                if bad[b]:
                    alone = alone or Context(result.time, result)
                    done[name] = self._evaluate_one(r, alone, done)
                    continue
                asserts = tuple(_decided(e, float(v[b])) for e, v in zip(r.assertions, values))
                done[name] = _outcome(r, asserts, None if validity is None else float(validity[b]), done)
            out.append([done[n] for n in self.names])
        return out

    def _undecided_run(self, r: _Compiled, reason: str) -> Outcome:
        asserts = tuple(AssertionOutcome(e.text, UNDECIDED, None, reason) for e in r.assertions)
        return Outcome(r.name, UNDECIDED, None, asserts, None, reason)

    def _evaluate_one(self, r: _Compiled, ctx: Context, done: dict[str, Outcome]) -> Outcome:
        asserts = tuple(_assertion(e, p, r.name, ctx) for e, p in zip(r.assertions, r.assertion_pos))
        validity = None if r.validity is None else _margin(r.validity, r.validity_pos, r.name, ctx)
        return _outcome(r, asserts, validity, done)


def _outcome(r: _Compiled, asserts: tuple[AssertionOutcome, ...], validity: float | str | None,
             done: dict[str, Outcome]) -> Outcome:
    """A requirement's outcome from its assertions', those of the requirements it names
    (``done``) and its validity's value (None: it has none; a str: why it is undefined)."""
    items = [(a.text, a.value, a.margin, a.reason) for a in asserts]
    items += [(ref, done[ref].value, done[ref].margin, done[ref].reason) for ref in r.of]
    value = kleene(r.combine, [v for _, v, _, _ in items])
    decided = [(label, m) for label, v, m, _ in items if v != UNDECIDED]
    if value == UNDECIDED:
        label, _, _, why = next(item for item in items if item[1] == UNDECIDED)
        margin, decided_by, reason = None, label, f"{label!r} is undecided: {why}"
    else:
        margins = [float(m) for _, m in decided]  # finite: a non-finite margin is undecided
        # the first of the smallest (all) or largest (any, none)
        k = (min if r.combine == "all" else max)(range(len(margins)), key=margins.__getitem__)
        margin = margins[k] if r.combine != "none" else -margins[k]
        decided_by = decided[k][0]
        reason = f"{decided_by!r} has margin {margins[k]:.6g}"
    if validity is not None and (isinstance(validity, str) or validity <= 0):
        why = validity if isinstance(validity, str) else f"validity = {validity:.6g} <= 0"
        return Outcome(r.name, UNDECIDED, None, asserts, "validity", f"not applicable: {why}")
    return Outcome(r.name, value, margin, asserts, decided_by, reason)


def _scalar(e: Expression, pos: SourcePos | None) -> Expression:
    if e.kind != SCALAR:
        raise InputError(
            f"{e.text!r} is a signal, not a number: reduce it with a feature, e.g. max(...) < limit or at(x, t)", pos
        )
    return e


def _margin(e: Expression, pos: SourcePos | None, name: str, ctx: Context) -> float | str:
    """The expression's value, or the reason (a str) why it is undefined on this run."""
    try:
        value = float(e(ctx))
    except FeatureUndefined as why:
        return str(why)
    except ValueError as err:
        raise InputError(f"requirement {name!r}: {err} in {e.text!r}", pos) from None
    if not math.isfinite(value):
        return f"{e.text!r} evaluated to {value}"
    return value


def _assertion(e: Expression, pos: SourcePos | None, name: str, ctx: Context) -> AssertionOutcome:
    m = _margin(e, pos, name, ctx)
    if isinstance(m, str):
        return AssertionOutcome(e.text, UNDECIDED, None, m)
    return _decided(e, m)


def _decided(e: Expression, m: float) -> AssertionOutcome:
    return AssertionOutcome(e.text, FULFILLED if m > 0 else VIOLATED, m)


def _per_run(value, runs: int) -> np.ndarray:
    """A scalar expression's value on :class:`Runs`, one per run."""
    return np.broadcast_to(np.asarray(value, dtype=float), (runs, 1))[:, 0]


def _dependency_order(reqs: dict[str, _Compiled]) -> list[str]:
    """Requirements ordered so that every one comes after those it refers to; cycles are errors."""
    order: list[str] = []
    state: dict[str, int] = {}  # 1 = on the current path, 2 = done
    for root in reqs:
        if state.get(root) == 2:
            continue
        path, stack = [root], [iter(reqs[root].of)]
        state[root] = 1
        while stack:
            nxt = next(stack[-1], None)
            if nxt is None:
                stack.pop()
                done = path.pop()
                state[done] = 2
                order.append(done)
            elif state.get(nxt) == 1:
                cycle = path[path.index(nxt):] + [nxt]
                raise InputError(f"requirements refer to each other in a cycle: {' -> '.join(cycle)}", reqs[nxt].pos)
            elif state.get(nxt) is None:
                state[nxt] = 1
                path.append(nxt)
                stack.append(iter(reqs[nxt].of))
    return order


def compile_requirements(requirements: Sequence[Requirement], source: SourceMap | None = None) -> RequirementSet:
    """Compile requirements once (positions from ``source`` go into every error)."""
    return RequirementSet(requirements, source)


def evaluate_requirements(
    requirements: Sequence[Requirement], result, source: SourceMap | None = None
) -> list[Outcome]:
    """Outcomes of ``requirements`` on one ``result`` (compile once with compile_requirements for sweeps)."""
    return RequirementSet(requirements, source).evaluate(result)
