"""Causal signal blocks (Modelica.Blocks names): inputs u, u1, u2, u3 and the output y.

Sources are functions of time; relations on time become time events in the compiler. Blocks
with memory (Integrator, FirstOrder, PI, PID, Hysteresis) hold it in continuous states.
"""

from __future__ import annotations

import math

from sra_aug import expr as ex
from sra_aug.library.types import Parameter, Port, Variable, define, register

Sig = "signal"

SO = define(
    "signal.SO",
    "Single output y.",
    ports=(Port("y", Sig, "output", causality="output"),),
    abstract=True,
)

SISO = define(
    "signal.SISO",
    "Single input u, single output y.",
    extends=(SO,),
    ports=(Port("u", Sig, "input", causality="input"),),
    abstract=True,
)

SI2SO = define(
    "signal.SI2SO",
    "Two inputs u1, u2, single output y.",
    extends=(SO,),
    ports=(Port("u1", Sig, "first input", causality="input"), Port("u2", Sig, "second input", causality="input")),
    abstract=True,
)

SignalSource = define(
    "signal.SignalSource",
    "Source of a time signal: y = offset + (time >= start_time ? shape : 0).",
    extends=(SO,),
    parameters=(
        Parameter("offset", "", 0.0, "value added to the signal"),
        Parameter("start_time", "s", 0.0, "time the signal starts", faultable=False),
    ),
    abstract=True,
)


def _started(s, shape: ex.Expr) -> ex.Expr:
    return s.offset + ex.ifelse(ex.rel(">=", s.time, s.start_time), shape, 0.0)


Constant = register(define(
    "signal.Constant",
    "Constant output: y = k.",
    extends=(SO,),
    parameters=(Parameter("k", "", 1.0, "output value"),),
    equations=lambda s: [s.y - s.k],
    tags=("source",),
))

Step = register(define(
    "signal.Step",
    "Step: y = offset, plus height from start_time on.",
    extends=(SignalSource,),
    parameters=(Parameter("height", "", 1.0, "height of the step"),),
    equations=lambda s: [s.y - _started(s, s.height)],
    tags=("source",),
))


def _ramp(s) -> list:
    rising = ex.ifelse(ex.rel(">", s.start_time + s.duration, s.time),
                       (s.time - s.start_time) * s.height / s.duration, s.height)
    return [s.y - _started(s, rising)]


Ramp = register(define(
    "signal.Ramp",
    "Ramp: y = offset, rising linearly by height over duration from start_time on, then held.",
    extends=(SignalSource,),
    parameters=(
        Parameter("height", "", 1.0, "height of the ramp"),
        Parameter("duration", "s", 1.0, "duration of the ramp", min=0.0, min_inclusive=False),
    ),
    equations=_ramp,
    tags=("source",),
))

Sine = register(define(
    "signal.Sine",
    "Sine: y = offset + amplitude*sin(2*pi*f*(time - start_time) + phase) from start_time on.",
    extends=(SignalSource,),
    parameters=(
        Parameter("amplitude", "", 1.0, "amplitude"),
        Parameter("f", "Hz", 1.0, "frequency", min=0.0),
        Parameter("phase", "rad", 0.0, "phase at start_time"),
    ),
    equations=lambda s: [s.y - _started(
        s, s.amplitude * ex.sin(2.0 * math.pi * s.f * (s.time - s.start_time) + s.phase))],
    tags=("source",),
))


def _pulse(s) -> list:
    # On for phase angle theta in (0, 2*pi*width) of each period: cos(theta - pi*width) > cos(pi*width)
    # holds exactly there, so no modulo is needed and every edge is a transversal zero crossing.
    theta = 2.0 * math.pi * (s.time - s.start_time) / s.period
    on = ex.rel(">", ex.cos(theta - math.pi * s.width), ex.cos(math.pi * s.width))
    return [s.y - _started(s, ex.ifelse(on, s.amplitude, 0.0))]


Pulse = register(define(
    "signal.Pulse",
    "Periodic pulse: y = offset, plus amplitude during the first width*period of every period from start_time on. "
    "Its edges are zero crossings of a periodic function, not scheduled time events: keep the solver's max_step "
    "below width*period so that no pulse is stepped over.",
    extends=(SignalSource,),
    parameters=(
        Parameter("amplitude", "", 1.0, "pulse height"),
        Parameter("width", "", 0.5, "pulse duration as a fraction of the period", min=0.0, max=1.0,
                  min_inclusive=False, max_inclusive=False),
        Parameter("period", "s", 1.0, "period", min=0.0, min_inclusive=False),
    ),
    equations=_pulse,
    tags=("source",),
))

TunableTimeTable = register(define(
    "signal.TunableTimeTable",
    "Piecewise-linear function of time from rows (time, value), end values held: y = offset + table(time - start_time). "
    "The table is a runtime value (a sweep or --set changes it without a recompile); its breakpoints are no "
    "events. MSL's TimeTable, with exact breakpoints, is signal.TimeTable.",
    extends=(SignalSource,),
    parameters=(Parameter("table", "", ((0.0, 0.0), (1.0, 1.0)), "rows (time [s], value)", faultable=False, kind="table"),),
    equations=lambda s: [s.y - (s.offset + s.table("table", s.time - s.start_time))],
    tags=("source",),
))

Gain = register(define(
    "signal.Gain",
    "y = k*u.",
    extends=(SISO,),
    parameters=(Parameter("k", "", 1.0, "gain"),),
    equations=lambda s: [s.y - s.k * s.u],
))

Add = register(define(
    "signal.Add",
    "y = k1*u1 + k2*u2.",
    extends=(SI2SO,),
    parameters=(Parameter("k1", "", 1.0, "gain of u1"), Parameter("k2", "", 1.0, "gain of u2")),
    equations=lambda s: [s.y - (s.k1 * s.u1 + s.k2 * s.u2)],
))

Feedback = register(define(
    "signal.Feedback",
    "Control error: y = u1 - u2 (u1 reference, u2 feedback).",
    extends=(SI2SO,),
    equations=lambda s: [s.y - (s.u1 - s.u2)],
))

Product = register(define(
    "signal.Product",
    "y = u1*u2.",
    extends=(SI2SO,),
    equations=lambda s: [s.y - s.u1 * s.u2],
))

Integrator = register(define(
    "signal.Integrator",
    "Integrator: der(x) = k*u, y = y_start + x (x starts at 0, so y starts at y_start).",
    extends=(SISO,),
    parameters=(
        Parameter("k", "", 1.0, "integrator gain"),
        Parameter("y_start", "", 0.0, "initial output", faultable=False),
    ),
    variables=(Variable("x", "", "integral of k*u since the start"),),
    equations=lambda s: [ex.der(s.x) - s.k * s.u, s.y - (s.y_start + s.x)],
))

FirstOrder = register(define(
    "signal.FirstOrder",
    "First-order lag: T*der(y) + y = k*u (state y).",
    extends=(SISO,),
    parameters=(
        Parameter("k", "", 1.0, "gain"),
        Parameter("T", "s", 1.0, "time constant", min=0.0, min_inclusive=False),
    ),
    equations=lambda s: [s.T * ex.der(s.y) + s.y - s.k * s.u],
))

PI = register(define(
    "signal.PI",
    "Proportional-integral controller: y = k*(u + x), T*der(x) = u.",
    extends=(SISO,),
    parameters=(
        Parameter("k", "", 1.0, "gain"),
        Parameter("T", "s", 1.0, "integral time constant", min=0.0, min_inclusive=False),
    ),
    variables=(Variable("x", "", "integral part (state)"),),
    equations=lambda s: [s.T * ex.der(s.x) - s.u, s.y - s.k * (s.u + s.x)],
))

INIT_TYPES = ("NoInit", "SteadyState", "InitialState", "InitialOutput")

#: MSL's initType of the controllers and its start values
CONTROLLER_INIT = (
    Parameter("initType", "", "InitialState", "initialisation: NoInit, SteadyState, InitialState, InitialOutput",
              faultable=False, kind="choice", choices=INIT_TYPES),
    Parameter("xi_start", "", 0.0, "initial value of the integrator state (InitialState)", faultable=False),
    Parameter("xd_start", "", 0.0, "initial value of the derivative block's state (InitialState)", faultable=False),
    Parameter("y_start", "", 0.0, "initial value of the output (InitialOutput)", faultable=False),
)
CONTROLLER_INIT_VARIABLES = (
    Variable("I_init", "", "initial equation of the integrator (0 at the start)", given=True),
    Variable("D_init", "", "initial equation of the derivative block (0 at the start)", given=True),
    Variable("y_init", "", "initial equation of the output (0 at the start)", given=True),
)


def controller_init(s, integral, d_state, d_out, output, with_i: bool = True, with_d: bool = True) -> list:
    """MSL's initType as initial equations of the given variables I_init, D_init, y_init (each 0
    at the start, 0 throughout where unused): InitialState sets the integral to xi_start and the
    derivative state to xd_start; InitialOutput sets the output to y_start with the derivative
    block steady; SteadyState sets the derivatives of both states to 0 (MSL's der(I.y) = 0,
    der(D.x) = 0; times Ti > 0, so that the given variables stay dimensionless); NoInit leaves
    the states free (for the experiment's init: steady)."""
    init = s.param("initType")
    steady = init == "SteadyState"
    return [
        s.I_init - (integral - s.xi_start if with_i and init == "InitialState" else
                    s.Ti * ex.der(integral) if with_i and steady else 0.0),
        s.D_init - (d_state - s.xd_start if with_d and init == "InitialState" else
                    d_out if with_d and init == "InitialOutput" else
                    s.Ti * ex.der(d_state) if with_d and steady else 0.0),
        s.y_init - (output - s.y_start if init == "InitialOutput" else 0.0),
    ]


def _pid(s) -> list:
    d_out = s.Nd * (s.u - s.x_D)
    y = s.k * (s.u + s.x_I + d_out)
    return [s.Ti * ex.der(s.x_I) - s.u, s.Td * ex.der(s.x_D) - s.Nd * (s.u - s.x_D), s.y - y] + controller_init(
        s, s.x_I, s.x_D, d_out, y)


PID = register(define(
    "signal.PID",
    "PID controller (MSL Continuous.PID): y = k*(u + x_I + Nd*(u - x_D)), Ti*der(x_I) = u, "
    "(Td/Nd)*der(x_D) = u - x_D (derivative part filtered with time constant Td/Nd); initType as LimPID's.",
    extends=(SISO,),
    parameters=(
        Parameter("k", "", 1.0, "gain"),
        Parameter("Ti", "s", 1.0, "integral time constant", min=0.0, min_inclusive=False),
        Parameter("Td", "s", 0.1, "derivative time constant", min=0.0, min_inclusive=False),
        Parameter("Nd", "", 10.0, "derivative filter: the derivative acts up to Nd/Td", min=0.0, min_inclusive=False,
                  faultable=False),
        *CONTROLLER_INIT,
    ),
    variables=(
        Variable("x_I", "", "integral part (state)"),
        Variable("x_D", "", "state of the derivative filter"),
        *CONTROLLER_INIT_VARIABLES,
    ),
    equations=_pid,
))

Limiter = register(define(
    "signal.Limiter",
    "Saturation: y = min(max(u, uMin), uMax).",
    extends=(SISO,),
    parameters=(Parameter("uMax", "", 1.0, "upper limit"), Parameter("uMin", "", -1.0, "lower limit")),
    equations=lambda s: [s.y - ex.ifelse(ex.rel(">", s.u, s.uMax), s.uMax,
                                         ex.ifelse(ex.rel(">", s.uMin, s.u), s.uMin, s.u))],
))

DeadZone = register(define(
    "signal.DeadZone",
    "Dead zone: y = 0 for uMin <= u <= uMax, else u - uMax above and u - uMin below.",
    extends=(SISO,),
    parameters=(Parameter("uMax", "", 1.0, "upper end of the zone"), Parameter("uMin", "", -1.0, "lower end of the zone")),
    equations=lambda s: [s.y - ex.ifelse(ex.rel(">", s.u, s.uMax), s.u - s.uMax,
                                         ex.ifelse(ex.rel(">", s.uMin, s.u), s.u - s.uMin, 0.0))],
))

Table1D = register(define(
    "signal.Table1D",
    "Characteristic: y = table(u), piecewise linear through rows (u, y), end values held.",
    extends=(SISO,),
    parameters=(Parameter("table", "", ((0.0, 0.0), (1.0, 1.0)), "rows (u, y)", faultable=False, kind="table"),),
    equations=lambda s: [s.y - s.table("table", s.u)],
))


def memory(s, set_on: ex.Expr, set_off: ex.Expr) -> tuple[list, ex.Expr]:
    """A Boolean memory in the state x: (its equations, the relation 'it is true').

    Its level pre_y_start + x relaxes with the time constant T towards 1 while ``set_on`` holds,
    towards 0 while ``set_off`` holds, and keeps its value otherwise; it is true above 0.5, so it
    follows a switching condition within T*ln(2) and an excursion shorter than that is not
    remembered. At the start it is already where the conditions put it (MSL's discrete block
    decides y at once): the initial equation x_init = 0 sets x, pre_y_start being kept in the band."""
    level = s.pre_y_start + s.x
    relax = ex.ifelse(set_on, (1.0 - level) / s.T, ex.ifelse(set_off, -level / s.T, 0.0))
    start = ex.ifelse(set_on, 1.0 - s.pre_y_start, ex.ifelse(set_off, -s.pre_y_start, 0.0))
    return [ex.der(s.x) - relax, s.x_init - (s.x - start)], ex.rel(">", level, 0.5)


MEMORY_PARAMETERS = (
    Parameter("pre_y_start", "", 0.0, "value of pre(y) at the start: 0 (false) or 1 (true)", min=0.0, max=1.0,
              faultable=False),
    Parameter("T", "s", 1e-3, "switching time constant (bound T*ln(2) of the switching delay)",
              min=0.0, min_inclusive=False, faultable=False),
)
MEMORY_STATES = (
    Variable("x", "", "memory state: the change of the memory's level since the start"),
    Variable("x_init", "", "initial equation of the memory (0 at the start)", given=True),
)


def _hysteresis(s) -> list:
    eqs, on = memory(s, ex.rel(">", s.u, s.uHigh), ex.rel(">", s.uLow, s.u))
    return eqs + [s.y - ex.ifelse(on, s.yHigh, s.yLow)]


Hysteresis = register(define(
    "signal.Hysteresis",
    "Relay with hysteresis (MSL Logical.Hysteresis with the output values yLow/yHigh, 0/1 by default): y "
    "switches to yHigh when u rises above uHigh and to yLow when u falls below uLow, and holds in between; "
    "it starts at yHigh above uHigh, yLow below uLow, else as pre_y_start says. The memory is the state x: its "
    "level relaxes to 1 above uHigh and to 0 below uLow with time constant T, so from a settled state y "
    "switches at most T*ln(2) after a threshold is crossed, and an excursion beyond it shorter than that does "
    "not switch it.",
    extends=(SISO,),
    parameters=(
        Parameter("uLow", "", 0.0, "switch-off threshold"),
        Parameter("uHigh", "", 1.0, "switch-on threshold"),
        Parameter("yLow", "", 0.0, "output when off"),
        Parameter("yHigh", "", 1.0, "output when on"),
        *MEMORY_PARAMETERS,
    ),
    variables=MEMORY_STATES,
    equations=_hysteresis,
))

Switch = register(define(
    "signal.Switch",
    "y = u1 while the control u2 > 0.5, else u3.",
    extends=(SO,),
    ports=(
        Port("u1", Sig, "value when on", causality="input"),
        Port("u2", Sig, "control: on when u2 > 0.5", causality="input"),
        Port("u3", Sig, "value when off", causality="input"),
    ),
    equations=lambda s: [s.y - ex.ifelse(ex.rel(">", s.u2, 0.5), s.u1, s.u3)],
))
