"""Small component types and model builders for the compiler's tests.

The types are written here (not taken from the catalogue) so that the compiler's tests pin the
compiler's algorithms, not the catalogue's details; they are not registered globally.
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.components import electrical as el
from sra_aug.library.types import Parameter, Port, Variable, define
from sra_aug.netlist.resolved import ResolvedComponent, ResolvedExperiment, ResolvedModel

Flange = "rotational"

Inertia = define(
    "test.Inertia", "J*der(w) = tau_a + tau_b, w = der(phi)",
    ports=(Port("flange_a", Flange), Port("flange_b", Flange)),
    parameters=(Parameter("J", "kg.m2", 1.0, "inertia"),),
    variables=(Variable("phi", "rad", "angle"), Variable("w", "rad/s", "speed"), Variable("a", "rad/s2", "acc")),
    equations=lambda s: [s["flange_a.phi"] - s.phi, s["flange_b.phi"] - s.phi, s.w - ex.der(s.phi),
                         s.a - ex.der(s.w), s.J * s.a - (s["flange_a.tau"] + s["flange_b.tau"])],
)

IdealGear = define(
    "test.IdealGear", "phi_a = ratio*phi_b, tau_b = -ratio*tau_a",
    ports=(Port("flange_a", Flange), Port("flange_b", Flange)),
    parameters=(Parameter("ratio", "", 1.0, "gear ratio"),),
    equations=lambda s: [s["flange_a.phi"] - s.ratio * s["flange_b.phi"],
                         s["flange_b.tau"] + s.ratio * s["flange_a.tau"]],
)

ConstantTorque = define(
    "test.ConstantTorque", "drives its flange with tau",
    ports=(Port("flange", Flange),),
    parameters=(Parameter("tau", "N.m", 1.0, "torque"),),
    equations=lambda s: [s["flange.tau"] + s.tau],
)

SineVoltage = define(
    "test.SineVoltage", "v = V*sin(2*pi*f*time)", extends=(el.OnePort,),
    parameters=(Parameter("V", "V", 1.0, "amplitude"), Parameter("f", "Hz", 1.0, "frequency")),
    equations=lambda s: [s.v - s.V * ex.sin(2 * 3.141592653589793 * s.f * s.time)],
)

ConstantVoltage = define(
    "test.ConstantVoltage", "v = V", extends=(el.OnePort,),
    parameters=(Parameter("V", "V", 1.0, "voltage"),),
    equations=lambda s: [s.v - s.V],
)

Orifice = define(
    "test.Orifice", "regularised turbulent flow q = k*dp/(dp^2 + dp_tr^2)^(1/4)",
    ports=(Port("port_a", "hydraulic"), Port("port_b", "hydraulic")),
    parameters=(Parameter("k", "", 1e-6, "flow coefficient"), Parameter("dp_tr", "Pa", 1.0, "transition")),
    variables=(Variable("q", "m3/s", "flow a->b", start=1e-5), Variable("dp", "Pa", "p_a - p_b", start=1e5)),
    equations=lambda s: [s.dp - (s["port_a.p"] - s["port_b.p"]), s["port_a.q"] - s.q, s["port_b.q"] + s.q,
                         s.q - s.k * s.dp * ex.power(s.dp * s.dp + s.dp_tr * s.dp_tr, -0.25)],
)

PressureSource = define(
    "test.PressureSource", "holds its port at p",
    ports=(Port("port", "hydraulic"),), parameters=(Parameter("p", "Pa", 1e5, "pressure"),),
    equations=lambda s: [s["port.p"] - s.p],
)

Timer = define(
    "test.Timer", "a current source of I until its own clock z = time passes t_off (a state event)",
    extends=(el.OnePort,),
    parameters=(Parameter("I", "A", 1.0, "current"), Parameter("t_off", "s", 0.5, "switch-off time")),
    variables=(Variable("z", "s", "clock"),),
    equations=lambda s: [ex.der(s.z) - 1.0, s.i - ex.ifelse(ex.rel(">", s.z, s.t_off), 0.0, -s.I)],
)

BlowUp = define(
    "test.BlowUp", "der(x) = x^2: from x(0) = 1 it reaches infinity at t = 1",
    variables=(Variable("x", "", "state", start=1.0),),
    equations=lambda s: [ex.der(s.x) - s.x * s.x],
)

NoRoot = define(
    "test.NoRoot", "y^2 + c = 0 has no real solution for c > 0",
    parameters=(Parameter("c", "", 1.0, "offset"),),
    variables=(Variable("y", "", "unknown", start=1.0),),
    equations=lambda s: [s.y * s.y + s.c + 0.0 * s.time],
)

LoopWithoutRoot = define(
    "test.LoopWithoutRoot", "k*z = y and z^2 + c + y - k*z = 0: no real solution for c > 0, a loop of two",
    parameters=(Parameter("c", "", 1.0, "offset"), Parameter("k", "", 1.0, "pivot of the first tearing")),
    variables=(Variable("y", "", "unknown", start=1.0), Variable("z", "", "unknown", start=1.0)),
    equations=lambda s: [s.k * s.z - s.y, s.z * s.z + s.c + s.y - s.k * s.z + 0.0 * s.time],
)


def comp(name, t, params=None, init=None, structural=None):
    """A resolved component of type t (a ComponentType or a registered name)."""
    if isinstance(t, str):
        from sra_aug.library import registry

        t = registry()[t]
    params = dict(params or {})
    for p in t.parameters:
        if not p.structural:
            params.setdefault(p.name, p.default)
    return ResolvedComponent(name, t, params, dict(structural or {}), dict(init or {}))


def model(components, nodes, t_end=1.0, name="m", **experiment):
    return ResolvedModel(name, {c.name: c for c in components}, [list(n) for n in nodes], [],
                         ResolvedExperiment(t_end=t_end, **experiment))


def rc_step(R=1000.0, C=1e-4, V=1.0, t_start=0.1, t_end=1.0, **experiment):
    """Step source, resistor and capacitor: v_C = V*(1 - exp(-(t - t_start)/(R*C))) after t_start."""
    return model([
        comp("src", el.StepVoltage, {"V": V, "t_start": t_start}),
        comp("R1", el.Resistor, {"R": R}),
        comp("C1", el.Capacitor, {"C": C}),
        comp("G", el.Ground),
    ], [[("src", "p"), ("R1", "p")], [("R1", "n"), ("C1", "p")], [("C1", "n"), ("src", "n"), ("G", "p")]],
        t_end=t_end, **experiment)
