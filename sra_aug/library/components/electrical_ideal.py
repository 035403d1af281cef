"""Ideal switching elements (Modelica.Electrical.Analog.Ideal names) on the parametrised curve of
MSL's IdealSemiconductor/IdealSwitch: v = s*(off ? 1 : Ron) + Vknee, i = s*(off ? Goff : 1) +
Goff*Vknee. The curve parameter s is the unknown, so Ron = 0 and Goff = 0 are allowed (no division
by them anywhere). Boolean inputs are signals read as true above 0.5 (a Boolean source gives 0/1).
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.components.electrical import ConditionalHeatPort, OnePort
from sra_aug.library.types import Parameter, Port, Variable, define, register

#: a Boolean carried by a signal: true where the signal exceeds this
TRUE_ABOVE = 0.5


def is_true(u: ex.Expr) -> ex.Expr:
    """The relation 'the Boolean signal u is true'."""
    return ex.rel(">", u, TRUE_ABOVE)


def _curve(s, off: ex.Expr, vknee) -> list:
    v_slope = ex.ifelse(off, 1.0, s.Ron)
    i_slope = ex.ifelse(off, s.Goff, 1.0)
    return [s.v - (s.s * s.unitCurrent * v_slope + vknee), s.i - (s.s * s.unitVoltage * i_slope + s.Goff * vknee)]


#: MSL's constants unitCurrent = 1 A and unitVoltage = 1 V that give the curve parameter s its unit
_UNITS = (
    Parameter("unitCurrent", "A", 1.0, "1 A: the unit of s on the conducting branch (MSL constant)", faultable=False),
    Parameter("unitVoltage", "V", 1.0, "1 V: the unit of s on the blocking branch (MSL constant)", faultable=False),
)


IdealSemiconductor = define(
    "electrical.IdealSemiconductor",
    "Ideal semiconductor on its characteristic curve s: blocking (off) v = s + Vknee, i = Goff*(s + Vknee); "
    "conducting v = Ron*s + Vknee, i = s + Goff*Vknee.",
    extends=(OnePort, ConditionalHeatPort),
    parameters=(
        Parameter("Ron", "Ohm", 1e-5, "forward state-on differential resistance (0 allowed)", min=0.0),
        Parameter("Goff", "S", 1e-5, "backward state-off conductance (0 allowed)", min=0.0),
        Parameter("Vknee", "V", 0.0, "forward threshold voltage", min=0.0),
        *_UNITS,
    ),
    variables=(Variable("s", "", "position on the characteristic: < 0 blocking, > 0 conducting"),),
    abstract=True,
)

IdealDiode = register(define(
    "electrical.IdealDiode",
    "Ideal diode (MSL Ideal.IdealDiode): off = s < 0 on the curve of IdealSemiconductor; conducting above "
    "v = Vknee, blocking below i = Goff*Vknee. Ron = 0 and Goff = 0 give the totally ideal diode.",
    extends=(IdealSemiconductor,),
    equations=lambda s: _curve(s, ex.rel(">", 0.0, s.s), s.Vknee),
))

IdealSwitchBase = define(
    "electrical.IdealSwitchBase",
    "Ideal switch on the curve s: open (off) v = s, i = Goff*s; closed v = Ron*s, i = s.",
    extends=(OnePort, ConditionalHeatPort),
    parameters=(
        Parameter("Ron", "Ohm", 1e-5, "closed switch resistance (0 allowed)", min=0.0),
        Parameter("Goff", "S", 1e-5, "opened switch conductance (0 allowed)", min=0.0),
        *_UNITS,
    ),
    variables=(Variable("s", "", "auxiliary curve variable"),),
    abstract=True,
)


def _switch(off_of) -> object:
    return lambda s: _curve(s, off_of(s), 0.0)


IdealSwitch = register(define(
    "electrical.IdealSwitch",
    "Ideal switch (MSL Interfaces.IdealSwitch) opened by its Boolean input off (true above 0.5): open "
    "i = Goff*v, closed v = Ron*i.",
    extends=(IdealSwitchBase,),
    ports=(Port("off", "signal", "Boolean: the switch is open while off is true (> 0.5)", causality="input"),),
    equations=_switch(lambda s: is_true(s.off)),
))

IdealOpeningSwitch = register(define(
    "electrical.IdealOpeningSwitch",
    "Ideal opener (MSL Ideal.IdealOpeningSwitch): open while the Boolean input control is true (> 0.5), "
    "off = control.",
    extends=(IdealSwitchBase,),
    ports=(Port("control", "signal", "Boolean: true opens the switch", causality="input"),),
    equations=_switch(lambda s: is_true(s.control)),
))

IdealClosingSwitch = register(define(
    "electrical.IdealClosingSwitch",
    "Ideal closer (MSL Ideal.IdealClosingSwitch): closed while the Boolean input control is true (> 0.5), "
    "off = not control.",
    extends=(IdealSwitchBase,),
    ports=(Port("control", "signal", "Boolean: true closes the switch", causality="input"),),
    equations=_switch(lambda s: ex.logical_not(is_true(s.control))),
))
