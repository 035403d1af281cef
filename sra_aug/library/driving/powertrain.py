"""Powertrain: engine torque curve, gearbox and final-drive ratio, open differential.

``driving.Powertrain`` turns the accelerator ``throttle`` (in [0, 1]) into torques at its output
flanges, which connect to the vehicle's hubs (directly, or through a drive shaft such as
``rotational.SpringDamper``): the connections between the powertrain and the hubs are where a
connector fault of the drive line (a loose coupling, a backlash) sits, as in a car.

Open differential (front, rear or all-wheel drive, ``drive``; all-wheel drive through an open
centre differential): every driven flange gets the same torque, and the engine turns at the
overall ratio times the mean speed of the driven flanges::

    w_engine = i_gear*i_final * mean(w_driven)
    T_engine = throttle * T_full(w_engine)                 (T_full: the table torque_curve)
    tau_driven = i_gear*i_final*eta * T_engine / n_driven   (each driven flange)

The engine's and gearbox's inertia is left out (the wheels' inertia is the vehicle's): the engine
speed follows the wheels without a state of its own, so there is no stiff coupling between them.
The unit's housing reacts on ``support`` with the gearbox output torque ``i_gear*T_engine``, to be
connected to the vehicle's ``mount`` (about the crank axis: roll for a longitudinal engine, pitch
for a transverse one). Flanges that the choice of ``drive`` leaves undriven stay at rest and must
be left unconnected.
"""

from __future__ import annotations

from sra_aug.library.driving import ops
from sra_aug.library.types import Parameter, Port, define, register

DRIVES = {"front": ("fl", "fr"), "rear": ("rl", "rr"), "all": ("fl", "fr", "rl", "rr")}
FLANGES = ("fl", "fr", "rl", "rr")

#: Full-load torque of a 2.0 l four-cylinder petrol engine (BMW N46B20 of the 320i: 110 kW at
#: 6200 rpm, 200 N.m at 3600 rpm, BMW's data sheet figures), rows (speed [rad/s], torque [N.m]).
TORQUE_CURVE = ((0.0, 130.0), (104.7, 150.0), (209.4, 180.0), (377.0, 200.0), (523.6, 190.0), (649.3, 169.0),
                (733.0, 0.0))


def _equations(s) -> list:
    driven = DRIVES[s.param("drive")]
    ratio = s.i_gear * s.i_final
    mean = 0.0
    for w in driven:
        mean = mean + s.der(s[f"flange_{w}.phi"])
    w_engine = ratio * mean / len(driven)
    t_engine = ops.clip(s.throttle, 0.0, 1.0) * s.table("torque_curve", w_engine)
    eqs = [s.w_engine - w_engine, s.T_engine - t_engine, s["support.tau"] - s.i_gear * s.T_engine]
    for w in FLANGES:
        if w in driven:
            eqs.append(s[f"flange_{w}.tau"] + ratio * s.eta * s.T_engine / len(driven))
        else:
            eqs.append(s[f"flange_{w}.phi"])
    return eqs


Powertrain = register(define(
    "driving.Powertrain",
    "Engine torque curve, gearbox and final-drive ratio and an open differential driving the front, rear or "
    "all four hub flanges; the housing reacts on support.",
    ports=(
        Port("throttle", "signal", "accelerator demand in [0, 1]", causality="input"),
        *(Port(f"flange_{w}", "rotational", f"output to the hub of wheel {w} (leave it unconnected if undriven)")
          for w in FLANGES),
        Port("support", "rotational", "housing: connect to the vehicle's mount (or a rotational.Fixed)"),
        Port("w_engine", "signal", "engine speed [rad/s]", causality="output"),
        Port("T_engine", "signal", "engine torque [N.m]", causality="output"),
    ),
    parameters=(
        Parameter("drive", "", "front", "driven wheels: front, rear or all (open centre differential)",
                  kind="choice", choices=tuple(DRIVES), faultable=False),
        Parameter("torque_curve", "", TORQUE_CURVE, "full-load engine torque: rows (speed [rad/s], torque [N.m])",
                  kind="table", faultable=False),
        Parameter("i_gear", "", 1.0, "gearbox ratio of the engaged gear (engine / gearbox output speed)",
                  min=0.0, min_inclusive=False, faultable=False),
        Parameter("i_final", "", 3.38, "final-drive ratio", min=0.0, min_inclusive=False, faultable=False),
        Parameter("eta", "", 0.95, "efficiency from the engine to the wheels", min=0.0, max=1.0),
    ),
    equations=_equations,
))
