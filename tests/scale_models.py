"""Small nominal models with hand-calculable fault scales, augmented for the scale tests."""

from __future__ import annotations

from sra_aug.netlist.io import loads
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection

F_PUSH, MASS = 50.0, 10.0  # N, kg: a mass at rest pushed by a constant force for 1 s
V0, R1, R2 = 10.0, 100.0, 300.0  # V, Ohm: a voltage divider
Q0, R_LINE = 1e-4, 1e9  # m3/s, Pa.s/m3: a flow source feeding a volume drained by a line

PUSHED_MASS = f"""
sra: 1
model: pushed_mass
components:
  - {{name: push, type: translational.ConstantForce, params: {{F: {F_PUSH}}}}}
  - {{name: mass, type: translational.Mass, params: {{m: {MASS}}}}}
connections:
  - [push.flange, mass.flange_a]
experiment: {{t_end: 1.0}}
"""

DIVIDER = f"""
sra: 1
model: divider
components:
  - {{name: V1, type: electrical.ConstantVoltage, params: {{V: {V0}}}}}
  - {{name: R1, type: electrical.Resistor, params: {{R: {R1}}}}}
  - {{name: R2, type: electrical.Resistor, params: {{R: {R2}}}}}
  - {{name: C1, type: electrical.Capacitor, params: {{C: 1 uF}}, init: {{v: {V0 * R2 / (R1 + R2)}}}}}
  - {{name: G, type: electrical.Ground}}
connections:
  - [V1.p, R1.p]
  - [R1.n, R2.p, C1.p]
  - [R2.n, C1.n, V1.n, G.p]
experiment: {{t_end: 0.01}}
"""

LEAKY_VOLUME = f"""
sra: 1
model: leaky_volume
components:
  - {{name: pump, type: hydraulic.FlowSource, params: {{q: {Q0}}}}}
  - {{name: vol, type: hydraulic.Volume, params: {{V: 1e-3}}, init: {{p: {Q0 * R_LINE}}}}}
  - {{name: line, type: hydraulic.LaminarResistance, params: {{R: {R_LINE}}}}}
  - {{name: tank, type: hydraulic.Tank, params: {{p: 0, A: 1e6}}}}
connections:
  - [pump.port, vol.port, line.port_a]
  - [line.port_b, tank.port]
experiment: {{t_end: 1.0}}
"""


def augmented(text: str, kinds: tuple[str, ...], classes: tuple[str, ...] = ("connector",)):
    """The model of ``text`` augmented with the given fault kinds only."""
    nominal = loads(text, "yaml", "<test>")
    return augment(nominal, Selection(classes=classes, kinds=kinds)).netlist

AMPLITUDE = 2.0  # a sine of this amplitude feeding a first-order lag
SINE_LAG = f"""
sra: 1
model: sine_lag
components:
  - {{name: src, type: signal.Sine, params: {{amplitude: {AMPLITUDE}, f: 2}}}}
  - {{name: lag, type: signal.FirstOrder, params: {{T: 0.05}}}}
connections:
  - [src.y, lag.u]
experiment: {{t_end: 1.0}}
"""

R_LC, L_LC, C_LC = 10.0, 0.1, 1e-4  # Ohm, H, F: sqrt(L/C) = 31.6 Ohm >> R, an underdamped LC stage
LC_STAGE = f"""
sra: 1
model: lc_stage
components:
  - {{name: V1, type: electrical.ConstantVoltage, params: {{V: {V0}}}}}
  - {{name: R1, type: electrical.Resistor, params: {{R: {R_LC}}}}}
  - {{name: L1, type: electrical.Inductor, params: {{L: {L_LC}}}, init: {{i: 0}}}}
  - {{name: C1, type: electrical.Capacitor, params: {{C: {C_LC}}}, init: {{v: 0}}}}
  - {{name: G, type: electrical.Ground}}
connections:
  - [V1.p, R1.p]
  - [R1.n, L1.p]
  - [L1.n, C1.p]
  - [C1.n, V1.n, G.p]
experiment: {{t_end: 0.5}}
"""

H_STEP = 3.0  # a step of this height at half the run
STEP_SIGNAL = f"""
sra: 1
model: step_signal
components:
  - {{name: src, type: signal.Step, params: {{height: {H_STEP}, start_time: 0.5}}}}
  - {{name: lag, type: signal.FirstOrder, params: {{T: 0.05}}}}
connections:
  - [src.y, lag.u]
experiment: {{t_end: 1.0}}
"""

T_HOT, T_COLD, G_WALL, G_FILM = 400.0, 300.0, 2.0, 20.0  # K, W/K: a wall and a film in series
_WALL = f"""
sra: 1
model: heated_wall
components:
  - {{name: hot, type: thermal.FixedTemperature, params: {{T: {T_HOT}}}}}
  - {{name: wall, type: thermal.ThermalConductor, params: {{G: {G_WALL}}}}}
  - {{name: sink, type: thermal.HeatCapacitor, params: {{C: 1e9}}, init: {{T: {T_COLD}}}}}
FILM
connections:
  - [hot.port, wall.port_a]
FILM_CONNECTIONS
experiment: {{t_end: 1.0}}
"""
#: the film as MSL's Convection, its conductance a constant signal on the input Gc
HEATED_WALL = _WALL.replace("FILM\n", f"""\
  - {{name: film, type: thermal.Convection}}
  - {{name: film_gc, type: signal.Constant, params: {{k: {G_FILM}}}}}
""").replace("FILM_CONNECTIONS\n", """\
  - [wall.port_b, film.solid]
  - [film.fluid, sink.port]
  - [film_gc.y, film.Gc]
""")
#: the film as a convective conductor with the parameter Gc
HEATED_WALL_PARAMETER = _WALL.replace("FILM\n", f"""\
  - {{name: film, type: thermal.ConvectiveConductor, params: {{Gc: {G_FILM}}}}}
""").replace("FILM_CONNECTIONS\n", """\
  - [wall.port_b, film.port_a]
  - [film.port_b, sink.port]
""")

W0, U_PRESS, MU, R_EFF = 10.0, 10.0, 0.4, 0.1  # rad/s, N, -, m: a flywheel braked by two pads
BRAKED_FLYWHEEL = f"""
sra: 1
model: braked_flywheel
components:
  - {{name: fly, type: rotational.Inertia, params: {{J: 1}}, init: {{w: {W0}}}}}
  - {{name: brake, type: rotational.RegularisedBrake, params: {{mu: {MU}, r_eff: {R_EFF}, nSurfaces: 2}}}}
  - {{name: housing, type: rotational.Fixed}}
  - {{name: press, type: signal.Constant, params: {{k: {U_PRESS}}}}}
connections:
  - [fly.flange_b, brake.flange_a]
  - [brake.flange_b, housing.flange]
  - [press.y, brake.u]
experiment: {{t_end: 1.0}}
"""
