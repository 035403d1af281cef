"""Evaluating one scenario: fault values in, one result row out — the only thing workers run.

A *scenario model* is a small picklable object with a ``digest`` (its identity), the names of
its ``requirements`` and ``prepare()``, which does the expensive set-up (loading, resolving,
compiling) and returns a function from fault values to requirement outcomes. Each worker process
prepares a model once and keeps it in a per-process cache keyed by the digest, so a sweep of a
thousand scenarios compiles its structures once per worker, not once per scenario.

:class:`NetlistModel` wraps a fault-augmented netlist (simulate, then evaluate the requirements);
:class:`FunctionModel` wraps a plain Python function (a surrogate or analytic model).
"""

from __future__ import annotations

import hashlib
import math
import signal
import threading
from collections.abc import Callable, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from sra_aug.errors import InputError, SimulationError, SraError
from sra_aug.sweep.plan import Scenario, Value

#: Default wall-time limit of one scenario (seconds): generous, only a run that hangs reaches it.
DEFAULT_TIME_LIMIT = 600.0

#: Errors that are a scenario's own outcome: the model as faulted cannot be initialised, compiled
#: or integrated (SraError), or the numerics of a function model broke down (arithmetic, a
#: singular matrix). Anything else (TypeError, KeyError, ...) is a programming error and stops
#: the sweep (exit 4).
SCENARIO_FAILURES: tuple[type[BaseException], ...] = (SraError, ArithmeticError, np.linalg.LinAlgError)

#: Row status: the scenario ran (its checks may still be 0 or -1), or it could not be evaluated.
STATUSES = ("ok", "failed")


@dataclass(frozen=True)
class ScenarioCheck:
    """One requirement's result in a scenario: 1 fulfilled, 0 violated, -1 undecided."""

    requirement: str
    value: int
    margin: float | None = None
    reason: str = ""


@dataclass(frozen=True)
class Row:
    """One scenario's line of the sweep table."""

    scenario: str
    values: tuple[tuple[str, Value], ...]
    checks: tuple[tuple[str, int], ...]
    margins: tuple[tuple[str, float | None], ...]
    status: str = "ok"
    reason: str = ""

    def check(self, requirement: str) -> int:
        return dict(self.checks)[requirement]

    def margin(self, requirement: str) -> float | None:
        return dict(self.margins)[requirement]

    def to_json(self) -> dict:
        return {
            "scenario": self.scenario,
            "values": dict(self.values),
            "checks": dict(self.checks),
            "margins": dict(self.margins),
            "status": self.status,
            "reason": self.reason,
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> "Row":
        return cls(
            scenario=data["scenario"],
            values=tuple(data["values"].items()),
            checks=tuple((k, int(v)) for k, v in data["checks"].items()),
            margins=tuple((k, None if v is None else float(v)) for k, v in data["margins"].items()),
            status=data["status"],
            reason=data["reason"],
        )


class ScenarioModel(Protocol):
    """What a runner needs of a model: an identity, requirement names and a prepare step."""

    digest: str
    requirements: tuple[str, ...]

    def prepare(self) -> Callable[[dict[str, Value]], Sequence[ScenarioCheck]]: ...


_PREPARED: dict[str, Callable[[dict[str, Value]], Sequence[ScenarioCheck]]] = {}
_LOCK = threading.Lock()


def prepared(model: ScenarioModel) -> Callable[[dict[str, Value]], Sequence[ScenarioCheck]]:
    """The model's scenario function, prepared once per process (threads share it)."""
    fn = _PREPARED.get(model.digest)
    if fn is None:
        with _LOCK:
            fn = _PREPARED.get(model.digest)
            if fn is None:
                fn = model.prepare()
                _PREPARED[model.digest] = fn
    return fn


def _one_line(err: BaseException) -> str:
    text = " ".join(str(err).split())
    return f"{type(err).__name__}: {text}" if text else type(err).__name__


def _failed(scenario: Scenario, reqs: Sequence[str], err: BaseException) -> Row:
    return Row(scenario.id, scenario.values, tuple((r, -1) for r in reqs), tuple((r, None) for r in reqs), "failed", _one_line(err))


class ScenarioTimeout(SimulationError):
    """A scenario ran past its wall-time limit (a ``failed`` row, not a stopped sweep)."""


@contextmanager
def time_limit(seconds: float | None):
    """Raise :class:`ScenarioTimeout` in this thread after ``seconds`` of wall time.

    A real-time interval timer (SIGALRM) interrupts the solver between two Python-level steps;
    it needs the main thread of its process, which pool workers and the in-process loop are.
    Elsewhere (Dask runs tasks in threads) no limit applies: the cluster's own limits do.
    """
    usable = seconds is not None and math.isfinite(seconds) and hasattr(signal, "setitimer")
    if not usable or threading.current_thread() is not threading.main_thread():
        yield
        return

    def expire(_signum, _frame):
        raise ScenarioTimeout(f"the scenario ran longer than its time limit of {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _is_nominal(scenario: Scenario) -> bool:
    return all(v is False or (not isinstance(v, bool) and v == 0) for _, v in scenario.values)


def evaluate_scenario(model: ScenarioModel, scenario: Scenario, fn=None) -> Row:
    """Run one scenario. A failing run becomes a ``failed`` row with checks -1, not an exception.

    Failures of the scenario itself (:data:`SCENARIO_FAILURES`: inconsistent initial values, a
    structure the fault makes singular, a solver failure, the time limit) are rows. Raised are
    bad input in the nominal scenario (the model or its fault set-up is wrong: every scenario
    would fail the same way) and programming errors (exit 4, not a row that hides the bug).
    ``fn`` replaces the model's prepared scenario function (the batched path hands in the error
    of a scenario of its chunk, which ran under the chunk's time limit: none applies here then).
    """
    reqs = model.requirements
    try:
        with time_limit(None if fn else getattr(model, "time_limit", None)):
            checks = (fn or prepared(model))(scenario.overrides())
    except InputError as err:
        if _is_nominal(scenario):
            raise  # the unfaulted model is wrong: stop the sweep, it would be all failures
        return _failed(scenario, reqs, err)
    except SCENARIO_FAILURES as err:  # a failing scenario is a result of the sweep, not a crash of it
        return _failed(scenario, reqs, err)
    return _row(scenario, reqs, checks)


def _row(scenario: Scenario, reqs: Sequence[str], checks: Sequence[ScenarioCheck]) -> Row:
    """The row of a scenario that ran, from its requirements' results."""
    outcomes = {o.requirement: o for o in checks}
    missing = [r for r in reqs if r not in outcomes]
    if missing:
        raise RuntimeError(f"the scenario function gave no outcome for requirement {missing[0]!r}")
    reasons = [f"{r}: {outcomes[r].reason}" for r in reqs if outcomes[r].value == -1 and outcomes[r].reason]
    return Row(
        scenario.id,
        scenario.values,
        tuple((r, int(outcomes[r].value)) for r in reqs),
        tuple((r, None if outcomes[r].margin is None else float(outcomes[r].margin)) for r in reqs),
        "ok",
        "; ".join(reasons),
    )


def evaluate_chunk(model: ScenarioModel, scenarios: Sequence[Scenario]) -> list[Row]:
    """Run a chunk of scenarios in one task (amortises per-task overhead of pools and Dask).

    A model with ``batch`` set simulates the chunk as one batch (:mod:`sra_aug.sim.batch`); if
    the batch as a whole raises, the chunk runs scenario by scenario, which reports the error
    (or the failed rows) exactly as unbatched runs do."""
    if getattr(model, "batch", False) and len(scenarios) > 1:
        limit = getattr(model, "time_limit", None)
        try:
            with time_limit(None if limit is None else limit * len(scenarios)):
                outs = prepared_batch(model)([s.overrides() for s in scenarios])
        except Exception:  # noqa: BLE001 - the single runs below report it precisely
            outs = None
        if outs is not None:
            return [evaluate_scenario(model, s, _raising(out)) if isinstance(out, BaseException)
                    else _row(s, model.requirements, out) for s, out in zip(scenarios, outs)]
    return [evaluate_scenario(model, s) for s in scenarios]


def _raising(err: BaseException):
    """A scenario function that raises a batched scenario's error (reported as its single run's)."""

    def fn(values):
        raise err

    return fn


_PREPARED_BATCH: dict[str, Callable] = {}


def prepared_batch(model) -> Callable[[list[dict[str, Value]]], list]:
    """The model's batched scenario function, prepared once per process."""
    fn = _PREPARED_BATCH.get(model.digest)
    if fn is None:
        with _LOCK:
            fn = _PREPARED_BATCH.setdefault(model.digest, model.prepare_batch())
    return fn


def _digest(*parts: str) -> str:
    h = hashlib.blake2b(digest_size=16)
    for p in parts:
        h.update(p.encode())
        h.update(b"\0")
    return h.hexdigest()


@dataclass(frozen=True)
class FunctionModel:
    """A model given as a picklable (module-level) function ``fn(values, **params) -> outcomes``.

    ``fn`` returns :class:`ScenarioCheck` objects or ``(requirement, value, margin)`` tuples;
    ``time_limit`` is each scenario's wall-time limit in seconds (None: none).
    """

    fn: Callable[..., Sequence[Any]]
    requirements: tuple[str, ...]
    params: tuple[tuple[str, Any], ...] = ()
    time_limit: float | None = None

    @property
    def digest(self) -> str:
        return _digest(self.fn.__module__, self.fn.__qualname__, repr(self.params), repr(self.requirements))

    def prepare(self) -> Callable[[dict[str, Value]], Sequence[ScenarioCheck]]:
        fn, params = self.fn, dict(self.params)

        def run(values: dict[str, Value]) -> list[ScenarioCheck]:
            return [o if isinstance(o, ScenarioCheck) else ScenarioCheck(*o) for o in fn(values, **params)]

        return run


class NetlistModel:
    """A fault-augmented netlist: simulate a scenario, then evaluate the model's requirements.

    Pickles as the netlist's JSON, so it travels to pool and Dask workers without its file.
    ``time_limit`` is each scenario's wall-time limit in seconds (None: no limit).
    """

    def __init__(self, netlist, batch: bool = False, time_limit: float | None = DEFAULT_TIME_LIMIT) -> None:
        self.netlist = netlist
        self.batch = batch  # chunks are simulated as batches (sra_aug/sim/batch.py)
        self.time_limit = time_limit
        self.text = netlist.model_dump_json(by_alias=True, exclude_none=False)
        self.digest = _digest("netlist", self.text)
        self.requirements = tuple(r.name for r in netlist.requirements)

    def __getstate__(self) -> dict:
        return {"text": self.text, "batch": self.batch, "time_limit": self.time_limit}

    def __setstate__(self, state: dict) -> None:
        from sra_aug.netlist.model import Netlist, SourceMap

        netlist = Netlist.model_validate_json(state["text"])
        if netlist.types:  # a fresh worker process registers the model's own types
            from sra_aug.netlist.user_types import install

            install(netlist.types, SourceMap("<sweep>").lookup)
        self.__init__(netlist, state["batch"], state["time_limit"])

    def faults(self) -> dict[str, str]:
        """Fault name -> the quantity a sweep varies ('intensity' or 'active')."""
        return {f.name: "active" if f.active is not None and f.intensity is None else "intensity" for f in self.netlist.faults}

    def check_setup(self, values: Mapping[str, Value]) -> None:
        """Raise the located InputError of a fault that cannot be set up (a parametric fault on a
        type that cannot carry it, ...) at each of ``values`` alone, before any scenario runs: at
        its neutral value a fault is elided, so the nominal scenario would not show it, and every
        faulted scenario would fail the same way."""
        from sra_aug.scenario.prepare import lower

        for column, value in values.items():
            lower(self.netlist, {column: value})

    def simulate(self, values: Mapping[str, Value]):
        """The scenario's simulation result (for signal overlays)."""
        from sra_aug.scenario import run

        return run(self.netlist, dict(values))

    def prepare(self) -> Callable[[dict[str, Value]], Sequence[ScenarioCheck]]:
        # the simulation stack is imported here, once, not on the first scenario: a pool forked
        # after prepare() inherits it
        import scipy.integrate  # noqa: F401

        from sra_aug.analysis.requirements import compile_requirements
        from sra_aug.scenario import run  # with it the compiler
        from sra_aug.scenario.prepare import ScenarioCache

        netlist = self.netlist
        checks = compile_requirements(netlist.requirements, netlist.source)
        cache = ScenarioCache()  # the scenarios share elided, resolved and compiled models

        def scenario(values: dict[str, Value]) -> list[ScenarioCheck]:
            result = run(netlist, dict(values), cache=cache)
            if not result.ok:
                raise SimulationError(f"simulation failed: {result.message}")
            return _outcomes(checks, result)

        return scenario

    def prepare_batch(self) -> Callable[[list[dict[str, Value]]], list]:
        """A function from a chunk's fault values to, per scenario, its outcomes or its error."""
        from sra_aug.analysis.requirements import compile_requirements
        from sra_aug.scenario import simulate_scenarios
        from sra_aug.scenario.prepare import ScenarioCache

        netlist = self.netlist
        checks = compile_requirements(netlist.requirements, netlist.source)
        # the chunks share the models and the batch-or-loop verdict per structure
        cache, decisions = ScenarioCache(), {}
        # only the signals the requirements read are evaluated (a chunk's Results serve them alone);
        # one the model lacks fails the chunk, whose single runs then report it as theirs do
        read = sorted(checks.signals - {"time"}) or None

        def scenarios(values_list: list[dict[str, Value]]) -> list:
            results = simulate_scenarios(netlist, [dict(v) for v in values_list], outputs=read, cache=cache,
                                         decisions=decisions)
            ok = [r for r in results if r.ok]
            outcomes = iter(checks.evaluate_many(ok))  # the whole chunk's requirements at once
            return [_checks(next(outcomes)) if r.ok else SimulationError(f"simulation failed: {r.message}")
                    for r in results]

        return scenarios


def _outcomes(checks, result) -> list[ScenarioCheck]:
    return _checks(checks.evaluate(result))


def _checks(outcomes) -> list[ScenarioCheck]:
    return [
        ScenarioCheck(o.name, int(o.value), o.margin if o.margin is not None and math.isfinite(o.margin) else None,
                o.reason if o.value == -1 else "")
        for o in outcomes
    ]


def load_model(path: Path, model_class: str | None = None, batch: bool = False,
               time_limit: float | None = None) -> NetlistModel:
    """The sweep model of a model file (``time_limit`` None: :data:`DEFAULT_TIME_LIMIT`)."""
    from sra_aug.netlist.io import load

    return NetlistModel(load(path, model_class), batch=batch,
                        time_limit=DEFAULT_TIME_LIMIT if time_limit is None else time_limit)
