"""Sweep plans: which fault values each scenario of a sweep sets.

A plan is built from *axes* (one per fault: the intensities or activity states to visit) and a
*mode* that combines them: ``one-at-a-time`` (each fault alone, the others nominal: the paper's
Figure 17), ``grid`` (full factorial), ``pairs`` (the singles plus every two-fault combination),
``pruned-pairs`` (pairs only of values that do not violate anything alone; built in a second stage
from the singles' outcomes), ``sample`` (random or Latin hypercube, seeded) and ``explicit``
(scenarios listed in a plan file). Scenario ids are deterministic: ``s`` and the position in the
plan, zero-padded so that sorting by id keeps plan order.
"""

from __future__ import annotations

import difflib
import hashlib
import itertools
import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

from sra_aug.errors import InputError
from sra_aug.netlist.model import SourcePos

Quantity = Literal["intensity", "active"]
Value = float | bool
MODES = ("one-at-a-time", "grid", "pairs", "pruned-pairs", "sample", "explicit")
ID_WIDTH = 6
#: Most values one axis takes: a range is counted before its values are made (1e-9 steps are refused).
MAX_AXIS_VALUES = 100_000
#: Most scenarios a plan may have even with --yes (a million runs is days of computing); the
#: ids stay ID_WIDTH digits wide below it.
MAX_SCENARIOS = 1_000_000


def canonical(value: float) -> float:
    """Round a computed grid value to 12 significant digits, so 0.1*3 is written 0.3."""
    return float(f"{value:.12g}")


@dataclass(frozen=True)
class Axis:
    """The values one fault takes in a sweep; its column is ``<fault>.<quantity>``."""

    fault: str
    quantity: Quantity
    values: tuple[Value, ...]

    @property
    def column(self) -> str:
        return f"{self.fault}.{self.quantity}"

    @property
    def nominal(self) -> Value:
        return False if self.quantity == "active" else 0.0

    @property
    def bounds(self) -> tuple[float, float]:
        """Smallest and largest intensity of the axis (for sampling and threshold search)."""
        nums = [float(v) for v in self.values]
        return min(nums), max(nums)

    def to_dict(self) -> dict:
        return {"fault": self.fault, "quantity": self.quantity, "values": list(self.values)}


@dataclass(frozen=True)
class Scenario:
    """One run of a sweep: an id and the value of every axis column (in axis order)."""

    id: str
    values: tuple[tuple[str, Value], ...]

    def overrides(self) -> dict[str, Value]:
        return dict(self.values)

    def key(self) -> tuple:
        return value_key(self.values)


def value_key(values: Iterable[tuple[str, Value]]) -> tuple:
    """A hashable identity of a scenario's values, independent of how they were typed."""
    return tuple((c, bool(v) if c.endswith(".active") else float(v)) for c, v in values)


@dataclass
class Plan:
    """Axes, mode and the scenarios they produce (for pruned-pairs, the first stage only)."""

    mode: str
    axes: tuple[Axis, ...]
    scenarios: list[Scenario]
    seed: int | None = None
    samples: int | None = None
    method: str | None = None
    explicit: list[dict] = field(default_factory=list)

    @property
    def columns(self) -> list[str]:
        return [a.column for a in self.axes]

    def to_dict(self) -> dict:
        return {
            "mode": self.mode,
            "axes": [a.to_dict() for a in self.axes],
            "seed": self.seed,
            "samples": self.samples,
            "method": self.method,
            "explicit": self.explicit,
        }

    def digest(self) -> str:
        """A hash of what defines the plan (not of outcomes), to check that a resume matches."""
        text = json.dumps(self.to_dict(), sort_keys=True)
        return hashlib.blake2b(text.encode(), digest_size=12).hexdigest()


def scenario_id(index: int) -> str:
    return f"s{index:0{ID_WIDTH}d}"


# ---------------------------------------------------------------- parsing --fault options


def parse_values(spec: str, where: str, pos: SourcePos | None = None) -> tuple[float, ...]:
    """``0:1:0.1`` (start:stop:step, stop included) or ``0,0.2,0.5`` into intensities."""
    try:
        if ":" in spec:
            parts = [float(p) for p in spec.split(":")]
            if len(parts) != 3:
                raise ValueError
            lo, hi, step = parts
            if step <= 0 or hi < lo:
                raise InputError(f"{where}: range {spec!r} needs start <= stop and a positive step", pos)
            if not all(math.isfinite(x) for x in parts):
                raise InputError(f"{where}: range {spec!r} needs finite numbers", pos)
            q = (hi - lo) / step
            n = math.floor(q + 1e-9 * max(1.0, q))  # a relative tolerance: 0:1:1e-9 reaches 1
            if n + 1 > MAX_AXIS_VALUES:
                raise InputError(f"{where}: range {spec!r} gives {n + 1} values, more than the {MAX_AXIS_VALUES} one fault may take", pos)
            values = [canonical(lo + k * step) for k in range(n + 1)]
        else:
            if spec.count(",") >= MAX_AXIS_VALUES:
                raise InputError(f"{where}: the list gives more than the {MAX_AXIS_VALUES} values one fault may take", pos)
            values = [float(p) for p in spec.split(",") if p.strip()]
    except ValueError:
        raise InputError(f"{where}: cannot read {spec!r} as start:stop:step or a list a,b,c", pos) from None
    if not values:
        raise InputError(f"{where}: no values in {spec!r}", pos)
    bad = [v for v in values if not (0.0 <= v <= 1.0)]
    if bad:
        raise InputError(f"{where}: intensity {bad[0]:g} outside [0, 1]", pos)
    return tuple(dict.fromkeys(values))


def parse_fault_option(text: str, pos: SourcePos | None = None) -> Axis:
    """One ``--fault`` option: ``NAME=0:1:0.1``, ``NAME=0,0.2,0.5``, ``NAME.intensity=...`` or ``NAME.active``."""
    text = text.strip()
    if "=" not in text:
        if not text.endswith(".active") or len(text) <= len(".active"):
            raise InputError(
                f"--fault {text!r}: give values (NAME=0:1:0.1 or NAME=0,0.5,1) or NAME.active for both states", pos
            )
        return Axis(text[: -len(".active")], "active", (False, True))
    name, spec = (s.strip() for s in text.split("=", 1))
    if name.endswith(".active"):
        raise InputError(f"--fault {text!r}: an active fault takes no values; write {name} alone", pos)
    if name.endswith(".intensity"):
        name = name[: -len(".intensity")]
    if not name:
        raise InputError(f"--fault {text!r}: missing fault name", pos)
    return Axis(name, "intensity", parse_values(spec, f"--fault {name}", pos))


def check_axes(axes: Sequence[Axis], faults: Mapping[str, str]) -> None:
    """Check axis faults against the model's faults (name -> 'intensity' or 'active')."""
    seen: set[str] = set()
    for axis in axes:
        if axis.fault not in faults:
            hint = difflib.get_close_matches(axis.fault, list(faults), n=1)
            extra = f" (did you mean {hint[0]!r}?)" if hint else ""
            known = ", ".join(sorted(faults)) or "none"
            raise InputError(f"--fault: the model has no fault {axis.fault!r}{extra}; its faults: {known}")
        if faults[axis.fault] != axis.quantity:
            raise InputError(
                f"--fault {axis.fault}: it is a {'discrete' if faults[axis.fault] == 'active' else 'continuous'} "
                f"fault; sweep its {faults[axis.fault]} instead"
            )
        if axis.fault in seen:
            raise InputError(f"--fault {axis.fault} given twice")
        seen.add(axis.fault)


# ---------------------------------------------------------------- modes


def _build(axes: Sequence[Axis], combos: Iterable[Sequence[Value]], start: int = 0, skip: set | None = None) -> list[Scenario]:
    """Scenarios from value combinations in axis order, dropping repeats, ids from ``start``."""
    columns = [a.column for a in axes]
    seen = set() if skip is None else skip
    out: list[Scenario] = []
    for combo in combos:
        values = value_key(zip(columns, combo))
        if values in seen:
            continue
        seen.add(values)
        out.append(Scenario(scenario_id(start + len(out)), values))
    return out


def _singles(axes: Sequence[Axis]) -> list[list[Value]]:
    nominal = [a.nominal for a in axes]
    combos = [list(nominal)]
    for i, axis in enumerate(axes):
        for v in axis.values:
            combo = list(nominal)
            combo[i] = v
            combos.append(combo)
    return combos


def _pairs(axes: Sequence[Axis], allowed: Mapping[int, Sequence[Value]]) -> list[list[Value]]:
    nominal = [a.nominal for a in axes]
    combos = []
    for i, j in itertools.combinations(range(len(axes)), 2):
        for vi in allowed[i]:
            for vj in allowed[j]:
                if vi == axes[i].nominal or vj == axes[j].nominal:
                    continue
                combo = list(nominal)
                combo[i], combo[j] = vi, vj
                combos.append(combo)
    return combos


def _sample(axes: Sequence[Axis], n: int, seed: int, method: str) -> list[list[Value]]:
    rng = np.random.Generator(np.random.PCG64(seed))
    if method == "lhs":
        # one point in each of n equal strata per axis, strata paired by independent permutations
        u = np.column_stack([(rng.permutation(n) + rng.random(n)) / n for _ in axes])
    else:
        u = rng.random((n, len(axes)))
    combos = []
    for row in u:
        combo: list[Value] = []
        for axis, x in zip(axes, row):
            if axis.quantity == "active":
                combo.append(bool(x >= 0.5))
            else:
                lo, hi = axis.bounds
                combo.append(float(lo + (hi - lo) * x))
        combos.append(combo)
    return combos


def plan_size(
    axes: Sequence[Axis],
    mode: str = "one-at-a-time",
    *,
    samples: int | None = None,
    explicit: Sequence[Mapping[str, Value]] = (),
    **_ignored,
) -> int:
    """The number of scenarios :func:`make_plan` builds, counted without building them.

    Exact for one-at-a-time, pruned-pairs (its first stage), grid and pairs; for sample and
    explicit an upper bound (repeated combinations are dropped when the plan is built). Used to
    check a plan against --limit before any scenario exists: a grid of three 1000-value axes is
    a billion scenarios, refused in microseconds instead of after gigabytes.
    """
    off = [len(a.values) - (a.nominal in a.values) for a in axes]  # values other than nominal
    if mode in ("one-at-a-time", "pruned-pairs"):
        return 1 + sum(off)
    if mode == "grid":
        return math.prod(len(a.values) for a in axes)
    if mode == "pairs":
        return 1 + sum(off) + sum(a * b for a, b in itertools.combinations(off, 2))
    if mode == "sample":
        return max(0, samples or 0)
    return len(explicit)


def check_plan_size(size: int, limit: int, yes: bool) -> None:
    """Refuse a plan over ``limit`` without ``yes`` and any plan over :data:`MAX_SCENARIOS`."""
    if size > MAX_SCENARIOS:
        raise InputError(f"the plan has {size} scenarios, more than the {MAX_SCENARIOS} any sweep may have: use coarser steps or --mode sample")
    if size > limit and not yes:
        raise InputError(f"the plan has {size} scenarios, over --limit {limit}: add --yes to run it")


def make_plan(
    axes: Sequence[Axis],
    mode: str = "one-at-a-time",
    *,
    samples: int | None = None,
    seed: int | None = None,
    method: str | None = None,
    explicit: Sequence[Mapping[str, Value]] = (),
) -> Plan:
    """Build the plan's scenarios (for ``pruned-pairs``: the first stage, the singles)."""
    axes = tuple(axes)
    if mode not in MODES:
        hint = difflib.get_close_matches(mode, MODES, n=1)
        raise InputError(f"unknown sweep mode {mode!r}" + (f" (did you mean {hint[0]!r}?)" if hint else "") + f"; modes: {', '.join(MODES)}")
    if not axes:
        raise InputError("the sweep has no faults: give --fault NAME=... or a plan file")
    if mode in ("one-at-a-time", "pruned-pairs"):
        scenarios = _build(axes, _singles(axes))
    elif mode == "grid":
        scenarios = _build(axes, itertools.product(*(a.values for a in axes)))
    elif mode == "pairs":
        combos = _singles(axes) + _pairs(axes, {i: a.values for i, a in enumerate(axes)})
        scenarios = _build(axes, combos)
    elif mode == "sample":
        if not samples or samples < 1:
            raise InputError("sample mode needs --samples N (N >= 1)")
        seed = 0 if seed is None else seed
        method = method or "lhs"
        if method not in ("lhs", "random"):
            raise InputError(f"unknown sampling method {method!r}; use 'lhs' or 'random'")
        scenarios = _build(axes, _sample(axes, samples, seed, method))
    else:
        columns = [a.column for a in axes]
        combos = []
        for k, entry in enumerate(explicit):
            unknown = set(entry) - set(columns)
            if unknown:
                raise InputError(f"plan scenario {k + 1}: {sorted(unknown)[0]!r} is not a swept fault column ({', '.join(columns)})")
            combo = [entry.get(a.column, a.nominal) for a in axes]
            for axis, v in zip(axes, combo):
                ok = isinstance(v, bool) if axis.quantity == "active" else isinstance(v, (int, float)) and 0 <= v <= 1
                if not ok:
                    raise InputError(f"plan scenario {k + 1}: {axis.column} = {v!r} is not a valid {axis.quantity}")
            combos.append(combo)
        if not combos:
            raise InputError("explicit mode needs a 'scenarios:' list in the plan file")
        scenarios = _build(axes, combos)
    return Plan(mode, axes, scenarios, seed=seed, samples=samples, method=method, explicit=[dict(e) for e in explicit])


def pruned_pairs_stage(plan: Plan, outcome_ok: Mapping[tuple, bool]) -> list[Scenario]:
    """Second stage of ``pruned-pairs``: pairs of values that fulfil every requirement alone.

    ``outcome_ok`` maps a single scenario's value key to whether it ran and fulfilled all
    requirements. Pairing a value that already violates alone tells nothing new, so it is left
    out; values below each fault's threshold (the close ones included) are kept.
    """
    nominal = [a.nominal for a in plan.axes]
    allowed: dict[int, list[Value]] = {}
    for i, axis in enumerate(plan.axes):
        keep = []
        for v in axis.values:
            combo = list(nominal)
            combo[i] = v
            if outcome_ok.get(value_key(zip(plan.columns, combo)), False):
                keep.append(v)
        allowed[i] = keep
    seen = {s.key() for s in plan.scenarios}
    return _build(plan.axes, _pairs(plan.axes, allowed), start=len(plan.scenarios), skip=seen)


# ---------------------------------------------------------------- plan files


#: the values of every fault when a sweep names none: intensities 0..1 in steps of 0.1
DEFAULT_INTENSITIES = "0:1:0.1"


def default_axes(faults: Mapping[str, str]) -> list[Axis]:
    """The plan's axes when a sweep names no fault: every fault of the model (``faults``: name ->
    'intensity' or 'active'), both states of a discrete one, :data:`DEFAULT_INTENSITIES` else."""
    return [Axis(name, q, (False, True) if q == "active" else parse_values(DEFAULT_INTENSITIES, name))
            for name, q in faults.items()]


def load_plan_file(path: str | Path) -> dict:
    """Read a YAML plan file into make_plan's arguments (``axes`` parsed, positions in errors).

    Keys: ``mode``, ``faults`` (fault name -> "0:1:0.1", a list of intensities, or "active"),
    ``samples``, ``seed``, ``method``, ``scenarios`` (a list of {column: value}).
    """
    from ruamel.yaml import YAML
    from ruamel.yaml.error import YAMLError

    path = Path(path)
    try:
        text = path.read_text()
    except OSError as err:
        raise InputError(f"cannot read plan file {path}: {err.strerror}") from None
    yaml = YAML(typ="rt")
    yaml.allow_duplicate_keys = False
    try:
        doc = yaml.load(text)
    except YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        pos = SourcePos(file=str(path), line=mark.line + 1, col=mark.column + 1) if mark else None
        raise InputError(f"plan file is not valid YAML: {getattr(err, 'problem', err)}", pos) from None

    def pos_of(node, key) -> SourcePos:
        try:
            line, col = node.lc.key(key) if isinstance(key, str) else node.lc.item(key)
            return SourcePos(file=str(path), line=line + 1, col=col + 1)
        except (AttributeError, KeyError, TypeError):
            return SourcePos(file=str(path), line=1, col=1)

    if not isinstance(doc, Mapping):
        raise InputError("a plan file is a mapping with 'mode' and 'faults'", SourcePos(file=str(path), line=1, col=1))
    known = {"mode", "faults", "samples", "seed", "method", "scenarios"}
    for key in doc:
        if key not in known:
            raise InputError(f"unknown plan key {key!r}; known: {', '.join(sorted(known))}", pos_of(doc, key))
    faults = doc.get("faults") or {}
    if not isinstance(faults, Mapping):
        raise InputError("'faults' maps fault names to values", pos_of(doc, "faults"))
    axes = []
    for name, spec in faults.items():
        pos = pos_of(faults, name)
        if spec == "active":
            axes.append(Axis(str(name), "active", (False, True)))
        elif isinstance(spec, list):
            axes.append(parse_fault_option(f"{name}=" + ",".join(str(v) for v in spec), pos))
        else:
            axes.append(parse_fault_option(f"{name}={spec}", pos))
    args = {"axes": axes, "mode": str(doc.get("mode", "explicit" if "scenarios" in doc else "one-at-a-time"))}
    for key, kind in (("samples", int), ("seed", int), ("method", str)):
        if key in doc:
            try:
                args[key] = kind(doc[key])
            except (TypeError, ValueError):
                raise InputError(f"{key!r} must be {kind.__name__}", pos_of(doc, key)) from None
    if "scenarios" in doc:
        scen = doc["scenarios"]
        if not isinstance(scen, list) or not all(isinstance(s, Mapping) for s in scen):
            raise InputError("'scenarios' is a list of {column: value} mappings", pos_of(doc, "scenarios"))
        args["explicit"] = [{str(k): v for k, v in s.items()} for s in scen]
    return args
