"""Modelica export of the vehicle study (examples/models/vehicle_dlc.yaml): its generated models
are valid Modelica (per-wheel parameters such as ``tyre_fl.LMUY`` written as quoted identifiers,
declared where the equations use them), and the round trip is exact with a fault of every kind
of the component, bridge and signal classes acting, and with all four classes kept in place
(pymoca takes seconds to parse the vehicle's classes)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sra_aug.netlist.fault_values import carry_faults, edit_faults
from sra_aug.netlist.io import load
from sra_aug.netlist.modelica.writer import modelica_source
from sra_aug.netlist.resolve import resolve_experiment
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection
from sra_aug.scenario import run

VEHICLE = Path(__file__).parent.parent / "examples" / "models" / "vehicle_dlc.yaml"


def _largest_difference(a, b) -> float:
    np.testing.assert_array_equal(a.time, b.time)
    assert set(a.names) == set(b.names)
    return max(float(np.max(np.abs(np.asarray(a[s]) - np.asarray(b[s]))) / max(float(np.ptp(a[s])), 1e-12))
               for s in a.names)


def _first_of_each_kind_acting(aug):
    """(the augmented netlist with the first fault of each kind active or at intensity 0.5 and
    every noise seeded, those first faults by kind)."""
    first = {}
    for f in aug.faults:
        first.setdefault(f.kind, f)
    values = {(f"{f.name}.active" if f.active is not None else f"{f.name}.intensity"): True if f.active is not None
              else 0.5 for f in first.values()}
    values.update({f"{f.name}.seed": 7 for f in aug.faults if f.kind == "noise"})
    return edit_faults(aug, values), first


def test_round_trip_of_the_augmented_vehicle_with_faults_acting_is_exact(tmp_path):
    """Exported with the first fault of each kind acting and the front-left tyre's grip set on
    the instance (``car.tyre_fl.LMUY = 0.6``: a modifier of the quoted parameter, which the
    generated class declares), imported back, the vehicle simulates as the model it was written
    from, and differently from the nominal one."""
    aug = augment(load(VEHICLE), Selection(classes=("component", "bridge", "signal"))).netlist
    next(c for c in aug.components if c.name == "car").params["tyre_fl.LMUY"] = 0.6
    model, kinds = _first_of_each_kind_acting(aug)
    assert len(kinds) >= 3
    src = modelica_source(model)
    assert "parameter Real 'tyre_fl.LMUY'" in src and "'tyre_fl.LMUY'=0.6" in src
    assert "Real tyre_fl." not in src  # never a bare dotted declaration
    path = tmp_path / "vehicle_dlc.mo"
    path.write_text(src)
    back = load(path)
    assert next(c for c in back.components if c.name == "car").params["tyre_fl.LMUY"] == 0.6
    carried, runtime = carry_faults(model, resolve_experiment(model))
    as_written = run(carried.model_copy(update={"faults": []}), runtime)
    assert _largest_difference(as_written, run(back, {})) <= 1e-9
    assert _largest_difference(as_written, run(load(VEHICLE), {})) > 1e-3  # the faults act


def test_the_vehicle_with_all_four_fault_classes_kept_in_place_simulates_and_round_trips(tmp_path):
    """All four classes (348 faults, 153 states), every element kept in place, the first fault of
    each kind acting. It used to stop at t = 0.43 s after 200,000 evaluations: the acting backlash
    between the broken hub connection and the massless brake flange holds the break's drag with a
    deflection of 6.4e-9 rad, below the solver's tolerance, and its geometric play relation
    switched every 0.6 ms from t = 0.23 s on (docs/faults.md, Backlash). The play is now a latch
    on the contact force: it closes once (t = 4 ms) and stays closed. The first 0.5 s (past that
    point; the full 10 s was checked by hand: 6,555 evaluations, difference 0) round-trips
    through Modelica to the same grid and values."""
    aug = augment(load(VEHICLE), Selection()).netlist
    assert {f.fault_class for f in aug.faults} == {"component", "connector", "bridge", "signal"}
    model, first = _first_of_each_kind_acting(aug)
    assert first["backlash"].name == "backlash1" and first["breakage"].name == "broken1"
    path = tmp_path / "vehicle_dlc.mo"
    path.write_text(modelica_source(model))
    carried, runtime = carry_faults(model, resolve_experiment(model))
    as_written = run(carried.model_copy(update={"faults": []}), runtime, t_end=0.5)
    assert as_written.ok and as_written.time[-1] == 0.5
    assert as_written.stats["nfev"] < 20_000
    plays = [(t, m) for t, m in as_written.events if "backlash1.phi_rel" in m]
    assert len(plays) == 1 and plays[0][1].endswith("became False") and plays[0][0] < 0.01
    assert _largest_difference(as_written, run(load(path), {}, t_end=0.5)) <= 1e-9
