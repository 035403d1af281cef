"""Activation profiles: the shape in time, in [0, 1], that multiplies a fault's intensity.

A profile is an expression of ``time`` and runtime parameters of the component that carries the
fault, so changing ``t_on`` or a ramp's end never recompiles the model; only the profile's type is
structural (it selects the expression). Every switching is a relation of time (or of a
continuous function of time that crosses zero at the switching instant), which the compiler turns
into located solver events.

Randomness is drawn once per scenario, here, from the profile's seed: the onset time of a
``failure_rate`` profile becomes the runtime parameter ``t_on``, and the on/off instants of a
``random`` profile are written into the table parameter ``schedule``. The same seed gives the same
scenario on every machine (numpy's PCG64 stream).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from sra_aug import expr as ex
from sra_aug.library.types import Parameter


@dataclass(frozen=True)
class ProfileKind:
    """One profile type: what it does and which fields of the record it reads."""

    name: str
    doc: str
    fields: tuple[str, ...]


PROFILES: dict[str, ProfileKind] = {
    k.name: k
    for k in (
        ProfileKind("constant", "the intensity holds for the whole run", ()),
        ProfileKind("step", "off before t_on, on from t_on", ("t_on",)),
        ProfileKind("ramp", "grows linearly from 0 at t_start to 1 at t_end (wear, ageing)", ("t_start", "t_end")),
        ProfileKind("pulse", "on from t_on, clears after duration (or at t_off)", ("t_on", "duration", "t_off")),
        ProfileKind("intermittent", "from t_on, periodically on for duty*period of every period", ("t_on", "period", "duty")),
        ProfileKind("random", "from t_on, random on/off periods of mean duty*period and (1-duty)*period (seed)",
                    ("t_on", "period", "duty", "seed")),
        ProfileKind("failure_rate", "onset at a random time drawn from a constant failure rate or MTTF (seed)",
                    ("rate", "mttf", "seed", "t_start")),
        ProfileKind("signal", "the input signal u_fault, clamped to [0, 1] (fault elements only)", ("signal",)),
    )
}

#: A time after any run ("never"): finite, so that it passes the netlist's number checks.
NEVER = 1e30

#: Rows of an empty schedule: the switch index stays 0, so a `random` profile is off.
EMPTY_SCHEDULE = ((0.0, 0.0), (1.0, 0.0))


def profile_parameters(prefix: str = "") -> tuple[Parameter, ...]:
    """The runtime parameters a profile reads, named ``<prefix><name>``, plus the structural choice."""
    p = prefix
    return (
        Parameter(f"{p}profile", "", "constant", "activation profile type", kind="choice",
                  choices=tuple(k for k in PROFILES), faultable=False),
        Parameter(f"{p}t_on", "s", 0.0, "onset time (step, pulse, intermittent, random, failure_rate)", faultable=False),
        Parameter(f"{p}t_start", "s", 0.0, "start of the ramp", faultable=False),
        Parameter(f"{p}t_end", "s", 1.0, "end of the ramp (full intensity from here)", faultable=False),
        Parameter(f"{p}duration", "s", NEVER, "time after t_on at which a pulse clears (default: never)", min=0.0, faultable=False),
        Parameter(f"{p}period", "s", 1.0, "period of intermittent switching", min=0.0, min_inclusive=False,
                  faultable=False),
        Parameter(f"{p}duty", "", 0.5, "fraction of each period that the fault is on", min=0.0, max=1.0,
                  faultable=False),
        Parameter(f"{p}schedule", "s", EMPTY_SCHEDULE,
                  "rows (switching time, switch index) of a random profile, drawn per scenario",
                  kind="table", faultable=False),
    )


def shape(kind: str, get: Callable[[str], ex.Expr], time: ex.Expr = ex.TIME,
          signal: ex.Expr | None = None, table: Callable[[str, ex.Expr], ex.Expr] | None = None) -> ex.Expr:
    """The profile's value in [0, 1] as an expression of time.

    ``get(name)`` gives the symbol of a profile parameter (without prefix); ``table(name, x)``
    interpolates the table parameter ``name``; ``signal`` is the ``u_fault`` input.
    """
    t = time
    if kind == "constant":
        return ex.ONE
    on = ex.rel(">=", t, get("t_on"))
    if kind in ("step", "failure_rate"):
        return ex.ifelse(on, 1.0, 0.0)
    if kind == "ramp":
        t0, t1 = get("t_start"), get("t_end")
        return ex.ifelse(ex.rel(">=", t, t1), 1.0, ex.ifelse(ex.rel(">=", t, t0), (t - t0) / (t1 - t0), 0.0))
    if kind == "pulse":
        return ex.ifelse(on, ex.ifelse(ex.rel(">=", t, get("t_on") + get("duration")), 0.0, 1.0), 0.0)
    if kind == "intermittent":
        # on while the phase 2*pi*(t - t_on)/period lies in [0, 2*pi*duty): cos(phase - pi*duty)
        # exceeds cos(pi*duty) exactly there, and the difference crosses zero at each switching.
        half = math.pi * get("duty")
        phase = 2.0 * math.pi * (t - get("t_on")) / get("period")
        return ex.ifelse(on, ex.ifelse(ex.rel(">", ex.cos(phase - half), ex.cos(half)), 1.0, 0.0), 0.0)
    if kind == "random":
        if table is None:
            raise ValueError("a random profile needs the table of its carrying component")
        # the schedule interpolates the switch index k between switching times; sin(pi*k) is
        # positive exactly between an even and the following odd switch (the on intervals)
        return ex.ifelse(ex.rel(">", ex.sin(math.pi * table("schedule", t)), 0.0), 1.0, 0.0)
    if kind == "signal":
        if signal is None:
            raise ValueError("a signal profile needs the u_fault input of a fault element")
        return ex.smin(ex.smax(signal, 0.0), 1.0)
    raise ValueError(f"unknown profile {kind!r} (known: {', '.join(PROFILES)})")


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
    rng = np.random.default_rng(seed)
    return float(t_start + rng.exponential(1.0 / rate))


def random_schedule(seed: int | None, t_on: float, period: float, duty: float, t_end: float) -> tuple[tuple[float, float], ...]:
    """Rows (switching time, switch index) of random on/off intervals from t_on up past t_end.

    On and off durations are exponential with means duty*period and (1-duty)*period; the rows
    run one switch beyond t_end, so the end value of the table is never reached in the run.
    """
    if period <= 0 or not 0.0 < duty < 1.0:
        raise ValueError("a random profile needs period > 0 and 0 < duty < 1")
    rng = np.random.default_rng(seed)
    rows = [(float(t_on), 0.0)]
    t, k = float(t_on), 0
    while t <= t_end:
        mean = duty * period if k % 2 == 0 else (1.0 - duty) * period
        t += float(rng.exponential(mean)) + 1e-12 * max(1.0, abs(t))  # strictly increasing
        k += 1
        rows.append((t, float(k)))
    if len(rows) == 1:
        rows.append((t_on + period, 1.0))
    return tuple(rows)
