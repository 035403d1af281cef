"""Activation profiles: the shape in time, in [0, 1], that multiplies a fault's intensity.

A profile is an expression of ``time`` and runtime parameters of the component that carries the
fault, so changing ``t_on`` or a ramp's end never recompiles the model; only the profile's type
(and, for switching profiles, the size of the switching table) is structural. Every switching is
a relation ``time >= <parameter expression>``, which the compiler turns into a time event: the
solver stops exactly there and cannot step over it.

Intermittent and random profiles switch at instants listed in the table parameter ``schedule``
(rows: switch index k, time t_k); the fault is on between an even and the following odd switch.
The table is computed per scenario, here: periodically for ``intermittent``, from the profile's
seed for ``random``; the onset of a ``failure_rate`` profile is drawn the same way and becomes the
runtime parameter ``t_on``. The same seed gives the same scenario everywhere (numpy's PCG64).
Each profile type is one :class:`ProfileKind` record: its shape, its runtime values and its onset.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from sra_aug import expr as ex
from sra_aug.library.types import Parameter


#: A time after any run ("never"): finite, so that it passes the netlist's number checks.
NEVER = 1e30

#: The smallest switching table: two switches that never come.
EMPTY_SCHEDULE = ((0.0, NEVER), (1.0, NEVER))


@dataclass(frozen=True)
class Shaping:
    """What a profile's shape reads: ``get(name)`` gives the symbol of a profile parameter
    (without prefix), ``table(name, x)`` interpolates a table parameter, ``signal`` is the
    ``u_fault`` input, ``switches`` the number of rows of the schedule."""

    get: Callable[[str], ex.Expr]
    time: ex.Expr
    signal: ex.Expr | None
    table: Callable[[str, ex.Expr], ex.Expr] | None
    switches: int


@dataclass(frozen=True)
class Lowering:
    """What a profile's runtime values are computed from: ``sec(field, default)`` reads a field
    of the profile record in seconds (1/s for a rate), ``t_on`` is its onset (default: the start
    of the run), [t_start, t_end] the run, ``seed`` and ``duty`` the record's own, and
    ``element`` whether an element with a drive input carries the fault."""

    sec: Callable[[str, float | None], float | None]
    t_on: float
    t_start: float
    t_end: float
    seed: int | None
    duty: float | None
    element: bool


Values = tuple[dict[str, Any], dict[str, Any]]  # (structural, runtime) parameters by local name


@dataclass(frozen=True)
class ProfileKind:
    """One profile type: what it does, which fields of the record it reads, its shape in time,
    its runtime values and its onset.

    ``shape(x)`` is the profile's value in [0, 1] as an expression of time; ``values(x)`` the
    (structural, runtime) parameters of the carrier it sets per scenario (a ValueError names
    what is wrong with the record); ``onset`` the field whose time starts the fault, so that a
    fault starting after the run is neutral (``onset_inclusive``: also one starting at its end,
    as a ramp that has not grown yet). Adding a profile type is one record here.
    """

    name: str
    doc: str
    fields: tuple[str, ...]
    shape: Callable[[Shaping], ex.Expr]
    values: Callable[[Lowering], Values] = lambda x: ({}, {})
    onset: str = ""
    onset_inclusive: bool = False

    def neutral_from(self, at: float, t_end: float) -> bool:
        """Whether an onset at ``at`` leaves the run up to ``t_end`` untouched."""
        return at >= t_end if self.onset_inclusive else at > t_end


def _step(x: Shaping) -> ex.Expr:
    return ex.ifelse(ex.rel(">=", x.time, x.get("t_on")), 1.0, 0.0)


def _ramp(x: Shaping) -> ex.Expr:
    t, t0, t1 = x.time, x.get("t_start"), x.get("t_end")
    return ex.ifelse(ex.rel(">=", t, t1), 1.0, ex.ifelse(ex.rel(">=", t, t0), (t - t0) / (t1 - t0), 0.0))


def _pulse(x: Shaping) -> ex.Expr:
    on = ex.rel(">=", x.time, x.get("t_on"))
    return ex.ifelse(on, ex.ifelse(ex.rel(">=", x.time, x.get("t_on") + x.get("duration")), 0.0, 1.0), 0.0)


def _switching(kind: str) -> Callable[[Shaping], ex.Expr]:
    def shape_of(x: Shaping) -> ex.Expr:
        if x.table is None:
            raise ValueError(f"an {kind} profile needs the table of its carrying component")
        # +1 at every even switch, -1 at every odd one: on between switch 2j and 2j+1
        return ex.add(*(ex.ifelse(ex.rel(">=", x.time, x.table("schedule", float(k))), 1.0 if k % 2 == 0 else -1.0,
                                  0.0) for k in range(x.switches)))
    return shape_of


def _signal(x: Shaping) -> ex.Expr:
    if x.signal is None:
        raise ValueError("a signal profile needs the u_fault input of a fault element")
    return ex.smin(ex.smax(x.signal, 0.0), 1.0)


def _ramp_values(x: Lowering) -> Values:
    a, b = x.sec("t_start", x.t_start), x.sec("t_end", x.t_end)
    if not b > a:
        raise ValueError("a ramp needs t_end > t_start")
    return {}, {"t_start": a, "t_end": b}


def _pulse_values(x: Lowering) -> Values:
    duration, t_off = x.sec("duration", None), x.sec("t_off", None)
    if duration is None and t_off is not None:
        duration = t_off - x.t_on
    if duration is None or not duration > 0:
        raise ValueError("a pulse needs a positive duration (or t_off after t_on)")
    return {}, {"t_on": x.t_on, "duration": duration}


def _switching_values(kind: str) -> Callable[[Lowering], Values]:
    def values_of(x: Lowering) -> Values:
        period = x.sec("period", None)
        duty = 0.5 if x.duty is None else float(x.duty)
        if period is None or not period > 0 or not 0.0 < duty < 1.0:
            raise ValueError(f"an {kind} profile needs period > 0 and 0 < duty < 1")
        if kind == "random":
            switches = random_switches(x.seed, x.t_on, period, duty, x.t_end)
        else:
            switches = periodic_switches(x.t_on, period, duty, x.t_end)
        size, rows = schedule_rows(switches)
        return {"switches": size}, {"schedule": rows}
    return values_of


def _failure_rate_values(x: Lowering) -> Values:
    return {}, {"t_on": onset_time(x.seed, x.sec("t_start", x.t_start), x.sec("rate", None), x.sec("mttf", None))}


def _signal_values(x: Lowering) -> Values:
    if not x.element:
        raise ValueError("a signal profile needs a fault element (component faults have no drive input)")
    return {}, {}


PROFILES: dict[str, ProfileKind] = {
    k.name: k
    for k in (
        ProfileKind("constant", "the intensity holds for the whole run", (), lambda x: ex.ONE),
        ProfileKind("step", "off before t_on, on from t_on", ("t_on",), _step,
                    lambda x: ({}, {"t_on": x.t_on}), onset="t_on"),
        ProfileKind("ramp", "grows linearly from 0 at t_start to 1 at t_end (wear, ageing)", ("t_start", "t_end"),
                    _ramp, _ramp_values, onset="t_start", onset_inclusive=True),
        ProfileKind("pulse", "on from t_on, clears after duration (or at t_off)", ("t_on", "duration", "t_off"),
                    _pulse, _pulse_values, onset="t_on"),
        ProfileKind("intermittent", "from t_on, periodically on for duty*period of every period",
                    ("t_on", "period", "duty"), _switching("intermittent"), _switching_values("intermittent"),
                    onset="t_on"),
        ProfileKind("random", "from t_on, random on/off periods of mean duty*period and (1-duty)*period (seed)",
                    ("t_on", "period", "duty", "seed"), _switching("random"), _switching_values("random"),
                    onset="t_on"),
        ProfileKind("failure_rate", "onset at a random time drawn from a constant failure rate or MTTF (seed)",
                    ("rate", "mttf", "seed", "t_start"), _step, _failure_rate_values),
        ProfileKind("signal", "the input signal u_fault, clamped to [0, 1] (fault elements only)", ("signal",),
                    _signal, _signal_values),
    )
}


def profile_parameters(prefix: str = "") -> tuple[Parameter, ...]:
    """The runtime parameters a profile reads, named ``<prefix><name>``, plus its structural ones."""
    p = prefix
    return (
        Parameter(f"{p}profile", "", "constant", "activation profile type", kind="choice",
                  choices=tuple(k for k in PROFILES), faultable=False),
        Parameter(f"{p}switches", "", len(EMPTY_SCHEDULE), "rows of the switching schedule (set per scenario)",
                  min=2, kind="integer", faultable=False),
        Parameter(f"{p}t_on", "s", 0.0, "onset time (step, pulse, failure_rate)", faultable=False),
        Parameter(f"{p}t_start", "s", 0.0, "start of the ramp", faultable=False),
        Parameter(f"{p}t_end", "s", 1.0, "end of the ramp (full intensity from here)", faultable=False),
        Parameter(f"{p}duration", "s", NEVER, "time after t_on at which a pulse clears (default: never)",
                  min=0.0, faultable=False),
        Parameter(f"{p}schedule", "", EMPTY_SCHEDULE,
                  "rows (switch index, time) of intermittent and random profiles, computed per scenario",
                  kind="table", faultable=False),
    )


def shape(kind: str, get: Callable[[str], ex.Expr], time: ex.Expr = ex.TIME,
          signal: ex.Expr | None = None, table: Callable[[str, ex.Expr], ex.Expr] | None = None,
          switches: int = 0) -> ex.Expr:
    """The profile's value in [0, 1] as an expression of time (see :class:`Shaping`)."""
    if kind not in PROFILES:
        raise ValueError(f"unknown profile {kind!r} (known: {', '.join(PROFILES)})")
    return PROFILES[kind].shape(Shaping(get, time, signal, table, switches))


def effective_level(level: ex.Expr, discrete: bool, profile: ex.Expr) -> ex.Expr:
    """The level the equations see: intensity*profile, or the activity switched as 0 or 1."""
    if discrete:
        return ex.ifelse(ex.rel(">", level * profile, 0.5), 1.0, 0.0)
    return level * profile


def onset_time(seed: int | None, t_start: float, rate: float | None = None, mttf: float | None = None) -> float:
    """Onset time t_start + Exp(rate), drawn once from the seed (rate = 1/MTTF)."""
    if rate is None:
        if mttf is None or mttf <= 0:
            raise ValueError("a failure_rate profile needs a positive rate or mttf")
        rate = 1.0 / mttf
    if rate <= 0:
        raise ValueError("a failure_rate profile needs a positive rate or mttf")
    import numpy as np  # here, not at import: the CLI's start-up must not pay for numpy

    rng = np.random.default_rng(seed)
    return float(t_start + rng.exponential(1.0 / rate))


def _check(period: float, duty: float) -> None:
    if period <= 0 or not 0.0 < duty < 1.0:
        raise ValueError("an intermittent or random profile needs period > 0 and 0 < duty < 1")


def periodic_switches(t_on: float, period: float, duty: float, t_end: float) -> list[float]:
    """Switching instants on at t_on + j*period, off duty*period later, up to t_end."""
    _check(period, duty)
    out: list[float] = []
    j = 0
    while t_on + j * period <= t_end:
        out += [t_on + j * period, t_on + (j + duty) * period]
        j += 1
    return out


def random_switches(seed: int | None, t_on: float, period: float, duty: float, t_end: float) -> list[float]:
    """Switching instants from t_on up to t_end, on and off durations exponential with means
    duty*period and (1-duty)*period, drawn from the seed."""
    _check(period, duty)
    import numpy as np  # here, not at import: the CLI's start-up must not pay for numpy

    rng = np.random.default_rng(seed)
    out = [float(t_on)]
    while out[-1] <= t_end:
        mean = duty * period if len(out) % 2 == 1 else (1.0 - duty) * period
        out.append(out[-1] + float(rng.exponential(mean)))
    return out[:-1]


def schedule_rows(switches: list[float]) -> tuple[int, list[list[float]]]:
    """(number of rows, rows (k, t_k)) of a schedule; the size is rounded up to a power of two,
    padded with switches that never come, so that most scenarios of a sweep share one structure."""
    size = 2
    while size < len(switches):
        size *= 2
    times = list(switches) + [NEVER] * (size - len(switches))
    return size, [[float(k), float(t)] for k, t in enumerate(times)]
