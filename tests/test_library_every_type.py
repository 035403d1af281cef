"""Every nominal type compiles and simulates in a small fixture: each physical port tied to its
domain's reference through a compliant element, each signal input fed by a constant."""

from __future__ import annotations

import numpy as np
import pytest

from library_models import build, simulate
from sra_aug.library import registry
from sra_aug.library.domains import DOMAINS

#: domain -> (tie element, its port to the device, its port to the reference, reference, ref port)
TIES = {
    "electrical": ("electrical.Resistor", {"R": 10.0}, "p", "n", "electrical.Ground", "p"),
    "translational": ("translational.SpringDamper", {"c": 100.0, "d": 10.0}, "flange_b", "flange_a",
                      "translational.Fixed", "flange"),
    "rotational": ("rotational.SpringDamper", {"c": 100.0, "d": 10.0}, "flange_b", "flange_a",
                   "rotational.Fixed", "flange"),
    "hydraulic": ("hydraulic.LaminarResistance", {"R": 1e9}, "port_b", "port_a", "hydraulic.PressureSource", "port"),
    "thermal": ("thermal.ThermalConductor", {"G": 1.0}, "port_b", "port_a", "thermal.FixedTemperature", "port"),
}

NOMINAL = [n for n in registry().names() if n.split(".", 1)[0] in DOMAINS]


#: parameters that make the fixture exercise a type's active branch
PARAMS = {"translational.ElastoGap": {"s_rel0": 0.01}}  # starts in contact, pushing the ties apart
#: types that measure a second derivative: a mass on their flange makes it a state's derivative
MASSIVE = {"translational.AccSensor": ("translational.Mass", "flange_a")}


def fixture(type_name: str):
    t = registry()[type_name]
    comps = {"dut": (type_name, PARAMS.get(type_name, {}))}
    conns = []
    for port in t.ports:
        d = DOMAINS[port.domain]
        if d.is_signal:
            if port.causality == "input":
                comps[f"in_{port.name}"] = ("signal.Constant", {"k": 0.7})
                conns.append([f"in_{port.name}.y", f"dut.{port.name}"])
            continue
        tie, params, near, far, ref, ref_port = TIES[port.domain]
        comps[f"tie_{port.name}"] = (tie, params)
        comps[f"ref_{port.name}"] = (ref,)
        node = [f"dut.{port.name}", f"tie_{port.name}.{near}"]
        if type_name in MASSIVE:
            comps[f"load_{port.name}"] = (MASSIVE[type_name][0], {})
            node.append(f"load_{port.name}.{MASSIVE[type_name][1]}")
        conns += [node, [f"tie_{port.name}.{far}", f"ref_{port.name}.{ref_port}"]]
    return build(comps, conns, t_end=0.2, interval=0.01)


@pytest.mark.parametrize("type_name", NOMINAL)
def test_type_simulates(type_name):
    res = simulate(fixture(type_name))
    t = registry()[type_name]
    own = [f"dut.{v.name}" for v in t.variables]
    for name in own:
        assert np.all(np.isfinite(res[name])), name
