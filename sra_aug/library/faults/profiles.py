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
"""

from __future__ import annotations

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

#: The smallest switching table: two switches that never come.
EMPTY_SCHEDULE = ((0.0, NEVER), (1.0, NEVER))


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
    """The profile's value in [0, 1] as an expression of time.

    ``get(name)`` gives the symbol of a profile parameter (without prefix); ``table(name, x)``
    interpolates the table parameter ``name``; ``signal`` is the ``u_fault`` input; ``switches``
    is the number of rows of the schedule.
    """
    t = time
    if kind == "constant":
        return ex.ONE
    if kind in ("step", "failure_rate"):
        return ex.ifelse(ex.rel(">=", t, get("t_on")), 1.0, 0.0)
    if kind == "ramp":
        t0, t1 = get("t_start"), get("t_end")
        return ex.ifelse(ex.rel(">=", t, t1), 1.0, ex.ifelse(ex.rel(">=", t, t0), (t - t0) / (t1 - t0), 0.0))
    if kind == "pulse":
        on = ex.rel(">=", t, get("t_on"))
        return ex.ifelse(on, ex.ifelse(ex.rel(">=", t, get("t_on") + get("duration")), 0.0, 1.0), 0.0)
    if kind in ("intermittent", "random"):
        if table is None:
            raise ValueError(f"an {kind} profile needs the table of its carrying component")
        # +1 at every even switch, -1 at every odd one: on between switch 2j and 2j+1
        return ex.add(*(ex.ifelse(ex.rel(">=", t, table("schedule", float(k))), 1.0 if k % 2 == 0 else -1.0, 0.0)
                        for k in range(switches)))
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
