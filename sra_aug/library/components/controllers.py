"""Controllers, motion profiles and math blocks (Modelica.Blocks.Continuous/Sources/Math names).

``signal.LimPID`` is MSL's LimPID: P, PI, PD or PID with set-point weights wp, wd, output limits,
anti-windup tracking (time constant Ni*Ti) and feed-forward. Its initType acts as follows:
as ``signal.controller_init`` says (InitialState: I.y = xi_start, D.x = xd_start; InitialOutput:
the output at y_start; SteadyState: the derivatives of the states 0, as MSL's; NoInit: the
states free, settled by the experiment's ``init: steady`` with every given init kept, else
starting at 0).
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.components.signal import CONTROLLER_INIT, CONTROLLER_INIT_VARIABLES, SI2SO, SISO, SO, controller_init
from sra_aug.library.types import Parameter, Port, Variable, define, register

Sig = "signal"

CONTROLLER_TYPES = ("P", "PI", "PD", "PID")


def _lim_pid(s) -> list:
    kind, init = s.param("controllerType"), s.param("initType")
    with_i, with_d = kind in ("PI", "PID"), kind in ("PD", "PID")
    eqs = [s.controlError - (s.u_s - s.u_m)]
    if with_d:
        t_f = ex.smax(s.Td / s.Nd, 1e-14)
        e_d = s.wd * s.u_s - s.u_m
        eqs += [t_f * ex.der(s["D.x"]) - (e_d - s["D.x"]), s["D.y"] - s.Td / t_f * (e_d - s["D.x"])]
    else:
        eqs += [s["D.x"], s["D.y"]]
    p = s.wp * s.u_s - s.u_m
    eqs += [s["gainPID.y"] - s.k * (p + s["I.y"] + s["D.y"]),
            s["limiter.u"] - (s["gainPID.y"] + s.kFF * s.u_ff),
            s.y - ex.ifelse(ex.rel(">", s["limiter.u"], s.yMax), s.yMax,
                            ex.ifelse(ex.rel(">", s.yMin, s["limiter.u"]), s.yMin, s["limiter.u"]))]
    if with_i:
        track = (s.y - s["limiter.u"]) / (s.k * s.Ni)
        eqs.append(s.Ti * ex.der(s["I.y"]) - (s.u_s - s.u_m + track))
    else:
        eqs.append(s["I.y"])
    return eqs + controller_init(s, s["I.y"], s["D.x"], s["D.y"], s["gainPID.y"], with_i, with_d)


LimPID = register(define(
    "signal.LimPID",
    "MSL Continuous.LimPID: y = lim(k*(wp*u_s - u_m + I.y + D.y) + kFF*u_ff) between yMin and yMax; "
    "Ti*der(I.y) = u_s - u_m + (y - limiter.u)/(k*Ni) (anti-windup); D.y = Td/Tf*(wd*u_s - u_m - D.x), "
    "Tf*der(D.x) = wd*u_s - u_m - D.x with Tf = max(Td/Nd, 1e-14). MSL's default yMin = -yMax must be given "
    "explicitly here.",
    ports=(
        Port("u_s", Sig, "set point", causality="input"),
        Port("u_m", Sig, "measurement", causality="input"),
        Port("u_ff", Sig, "feed-forward input (unconnected: 0)", causality="input", default=0.0),
        Port("y", Sig, "limited control output", causality="output"),
    ),
    parameters=(
        Parameter("controllerType", "", "PID", "P, PI, PD or PID", faultable=False, kind="choice",
                  choices=CONTROLLER_TYPES),
        Parameter("k", "", 1.0, "gain of the controller", min=0.0, min_inclusive=False),
        Parameter("Ti", "s", 0.5, "time constant of the integrator", min=0.0, min_inclusive=False),
        Parameter("Td", "s", 0.1, "time constant of the derivative block", min=0.0),
        Parameter("yMax", "", 1.0, "upper limit of the output"),
        Parameter("yMin", "", -1.0, "lower limit of the output (MSL default -yMax)"),
        Parameter("wp", "", 1.0, "set-point weight of the proportional part", min=0.0),
        Parameter("wd", "", 0.0, "set-point weight of the derivative part", min=0.0),
        Parameter("Ni", "", 0.9, "Ni*Ti is the time constant of the anti-windup compensation", min=0.0,
                  min_inclusive=False),
        Parameter("Nd", "", 10.0, "the higher Nd, the more ideal the derivative block", min=0.0,
                  min_inclusive=False),
        Parameter("kFF", "", 1.0, "gain of the feed-forward input"),
        *CONTROLLER_INIT,
    ),
    variables=(
        Variable("controlError", "", "u_s - u_m"),
        Variable("I.y", "", "integrator output (state with I)"),
        Variable("D.x", "", "derivative block state (state with D)"),
        Variable("D.y", "", "derivative part"),
        Variable("gainPID.y", "", "unlimited controller output without feed-forward"),
        Variable("limiter.u", "", "unlimited output with feed-forward"),
        *CONTROLLER_INIT_VARIABLES,
    ),
    equations=_lim_pid,
))


def _kinematic_ptp(s) -> list:
    # MSL KinematicPTP for one axis: accelerate with qdd_max, cruise at qd_max where the distance
    # allows it, decelerate; the phases end at Ta = min(Ta1, Ta2), Tv = max(Ta1, 1/sd_max) and
    # Te = Tv + Ta (MSL's noWphase cases in one form: without a cruise phase Ta = Tv = Ta1)
    sd_max = 1.0 / ex.absolute(s.deltaq / s.qd_max)
    sdd_max = 1.0 / ex.absolute(s.deltaq / s.qdd_max)
    ta1 = ex.sqrt(1.0 / sdd_max)
    ta2 = sd_max / sdd_max
    ta, tv = ex.smin(ta1, ta2), ex.smax(ta1, 1.0 / sd_max)
    te = tv + ta
    t = s.time - s.startTime
    sdd = ex.ifelse(ex.rel(">", 0.0, t), 0.0,
                    ex.ifelse(ex.rel(">", ta, t), sdd_max,
                              ex.ifelse(ex.rel(">", tv, t), 0.0, ex.ifelse(ex.rel(">", te, t), -sdd_max, 0.0))))
    return [s.y - s.deltaq * sdd]


KinematicPTP = register(define(
    "signal.KinematicPTP",
    "MSL Sources.KinematicPTP for one axis: the acceleration y of the fastest point-to-point move over the "
    "distance deltaq from startTime on within |velocity| <= qd_max and |acceleration| <= qdd_max.",
    extends=(SO,),
    parameters=(
        Parameter("deltaq", "", 1.0, "distance to move"),
        Parameter("qd_max", "1/s", 1.0, "maximum velocity (distance units per second)", min=0.0, min_inclusive=False),
        Parameter("qdd_max", "1/s2", 1.0, "maximum acceleration (distance units per second squared)", min=0.0,
                  min_inclusive=False),
        Parameter("startTime", "s", 0.0, "time the movement starts", faultable=False),
    ),
    equations=_kinematic_ptp,
    tags=("source",),
))

Division = register(define(
    "signal.Division",
    "y = u1/u2.",
    extends=(SI2SO,),
    equations=lambda s: [s.y - s.u1 / s.u2],
))

Abs = register(define(
    "signal.Abs",
    "y = |u| (the sign change is an event).",
    extends=(SISO,),
    equations=lambda s: [s.y - ex.ifelse(ex.rel(">=", s.u, 0.0), s.u, -s.u)],
))
