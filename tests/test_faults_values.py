"""Fault values: editing records, mapping them onto carriers, neutral elision."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sra_aug.errors import InputError
from sra_aug.netlist.fault_values import carry_faults, edit_faults
from sra_aug.netlist.model import Netlist
from sra_aug.netlist.resolve import resolve_experiment
from sra_aug.scenario.neutral import neutralize
from sra_aug.scenario.prepare import lower


def faulty_rc() -> Netlist:
    """The RC circuit with a loose contact at R1.n, a short to ground at the capacitor and two
    component faults on R1 (as the rule passes write them)."""
    return Netlist.model_validate({
        "sra": 1, "model": "rc_faulty",
        "components": [
            {"name": "V1", "type": "electrical.StepVoltage", "params": {"V": 10, "t_start": 0.1}},
            {"name": "R1", "type": "faults.electrical.Resistor", "params": {"R": "1 kOhm"}},
            {"name": "C1", "type": "electrical.Capacitor", "params": {"C": "100 uF"}},
            {"name": "G", "type": "electrical.Ground"},
            {"name": "looseContact1", "type": "faults.electrical.LooseContact"},
            {"name": "shortToGround1", "type": "faults.electrical.ShortToGround"},
        ],
        "connections": [["V1.p", "R1.p"], ["R1.n", "looseContact1.p"], ["looseContact1.n", "C1.p", "shortToGround1.p"],
                        ["C1.n", "V1.n", "G.p"]],
        "outputs": ["C1.v", "R1.i", "shortToGround1.p.i"],
        "experiment": {"t_end": 1.0},
        "faults": [
            {"name": "looseContact1", "class": "connector", "kind": "loose_contact", "domain": "electrical",
             "target": "R1.n", "element": "looseContact1", "scale": 1.0, "intensity": 0.0},
            {"name": "shortToGround1", "class": "connector", "kind": "short_to_ground", "domain": "electrical",
             "target": "C1.p", "element": "shortToGround1", "scale": 1000.0, "intensity": 0.0},
            {"name": "R1.R", "class": "component", "kind": "parametric", "domain": "electrical", "target": "R1",
             "element": "R1", "parameter": "R", "function": "multiplicative", "intensity": 0.0},
            {"name": "R1.open", "class": "component", "kind": "open", "domain": "electrical", "target": "R1",
             "element": "R1", "active": False},
        ],
    })


def elided(netlist: Netlist, values: dict | None = None) -> Netlist:
    """The netlist of one run with fault ``values``: edited, then neutral faults elided."""
    model = edit_faults(netlist, values) if values else netlist
    return neutralize(model, resolve_experiment(model))


def carried(netlist: Netlist):
    return carry_faults(netlist, resolve_experiment(netlist))


def runtime_of(netlist: Netlist, values: dict) -> dict:
    """The runtime overrides (as written) of one scenario."""
    return lower(netlist, values).runtime


NOMINAL_CONNECTIONS = [["V1.p", "R1.p"], ["R1.n", "C1.p"], ["C1.n", "V1.n", "G.p"]]


def test_all_neutral_gives_back_the_nominal_structure():
    out = elided(faulty_rc())
    assert out.connections == NOMINAL_CONNECTIONS
    assert [(c.name, c.type, c.params) for c in out.components] == [
        ("V1", "electrical.StepVoltage", {"V": 10, "t_start": 0.1}), ("R1", "electrical.Resistor", {"R": "1 kOhm"}),
        ("C1", "electrical.Capacitor", {"C": "100 uF"}), ("G", "electrical.Ground", {})]
    assert out.faults == [] and out.outputs == ["C1.v", "R1.i"]


def test_live_faults_stay_and_neutral_ones_go():
    out = elided(faulty_rc(), {"shortToGround1.intensity": 0.3, "R1.open.active": "true"})
    assert [f.name for f in out.faults] == ["shortToGround1", "R1.open"]
    assert out.connections == [["V1.p", "R1.p"], ["R1.n", "C1.p", "shortToGround1.p"], ["C1.n", "V1.n", "G.p"]]
    assert out.component("R1").type == "faults.electrical.Resistor"


def test_a_fault_starting_after_the_run_is_neutral():
    out = elided(faulty_rc(), {"looseContact1.intensity": 1, "looseContact1.profile": "step", "looseContact1.t_on": 2.0})
    assert "looseContact1" not in [c.name for c in out.components]


def test_carry_faults_maps_records_to_carrier_parameters():
    model = edit_faults(faulty_rc(), {"R1.R.intensity": 0.4, "R1.R.c0": 2.0, "looseContact1.intensity": 0.5,
                                      "looseContact1.profile": "ramp", "looseContact1.t_start": 0.2,
                                      "looseContact1.t_end": 0.6, "shortToGround1.scale": "2 kS"})
    out, runtime = carried(model)
    assert out.component("R1").params["R_function"] == "multiplicative"
    assert out.component("looseContact1").params["profile"] == "ramp"
    assert runtime["R1.R_intensity"] == 0.4 and runtime["R1.R_c0"] == 2.0 and runtime["R1.R_n"] == 1.0
    assert runtime["looseContact1.t_start"] == 0.2 and runtime["looseContact1.t_end"] == 0.6
    assert runtime["shortToGround1.scale"] == 2000.0


def test_failure_rate_and_random_profiles_are_drawn_per_seed():
    values = {"shortToGround1.intensity": 1, "shortToGround1.profile": "failure_rate",
              "shortToGround1.mttf": 0.5, "shortToGround1.seed": 11}
    a = runtime_of(faulty_rc(), values)
    b = runtime_of(faulty_rc(), values)
    c = runtime_of(faulty_rc(), {**values, "shortToGround1.seed": 12})
    assert a["shortToGround1.t_on"] == b["shortToGround1.t_on"] != c["shortToGround1.t_on"]
    r = runtime_of(faulty_rc(), {"shortToGround1.intensity": 1, "shortToGround1.profile": "random",
                                 "shortToGround1.period": 0.1, "shortToGround1.duty": 0.5, "shortToGround1.seed": 1})
    rows = r["shortToGround1.schedule"]
    times = [t for _, t in rows if t < 1e30]
    assert [k for k, _ in rows] == list(range(len(rows))) and len(rows) & (len(rows) - 1) == 0
    assert times[0] == 0.0 and times[-1] <= 1.0 and len(times) > 4 and all(b > a for a, b in zip(times, times[1:]))


def test_prepare_keeps_component_overrides():
    runtime = runtime_of(faulty_rc(), {"R1.R": "2k", "shortToGround1.intensity": 0.1})
    assert runtime["R1.R"] == "2k" and runtime["shortToGround1.intensity"] == 0.1


@pytest.mark.parametrize("values,message", [
    ({"shortToGround.intensity": 1}, "unknown fault 'shortToGround' in 'shortToGround.intensity' (did you mean 'shortToGround1'?)"),
    ({"shortToGround1.intensity": 1.5}, "intensity must lie in [0, 1], got 1.5"),
    ({"shortToGround1.intensty": 1}, "has no field 'intensty' (did you mean 'intensity'?)"),
    ({"shortToGround1.active": True}, "is continuous: set 'shortToGround1.intensity' instead"),
    ({"R1.open.intensity": 0.5}, "is discrete: set 'R1.open.active' instead"),
    ({"R1.open.active": "maybe"}, "takes true or false"),
    ({"shortToGround1.scale": -2}, "must be positive"),
    ({"shortToGround1.profile": "stepp"}, "(did you mean 'step'?)"),
    ({"looseContact1.function": "exponential"}, "has no parameter function"),
    ({"shortToGround1.duty": 1.5}, "must lie in (0, 1)"),
])
def test_bad_values_are_input_errors(values, message):
    with pytest.raises(InputError) as err:
        edit_faults(faulty_rc(), values)
    assert message in err.value.message


def test_a_carrier_that_cannot_carry_the_fault_is_an_error():
    model = faulty_rc()
    model.components[1] = model.components[1].model_copy(update={"type": "electrical.Resistor"})
    with pytest.raises(InputError, match="cannot carry it .*faults.electrical.Resistor"):
        carried(edit_faults(model, {"R1.R.intensity": 0.5}))


def test_a_scale_with_the_wrong_dimension_is_an_error():
    with pytest.raises(InputError, match="scale"):
        carried(edit_faults(faulty_rc(), {"shortToGround1.scale": "3 kg"}))


def _augmented_fig2():
    from pathlib import Path

    from sra_aug.netlist.io import load
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection

    nominal = load(Path(__file__).parent.parent / "examples" / "models" / "circuit_fig2.yaml")
    return nominal, augment(nominal, Selection()).netlist


_FIG2 = _augmented_fig2()


def _structure(netlist):
    return ({(c.name, c.type, tuple(sorted(c.params.items()))) for c in netlist.components},
            {frozenset(c) for c in netlist.connections})


@settings(max_examples=30, deadline=None)
@given(st.data())
def test_any_mix_of_neutral_faults_elides_to_the_nominal_structure(data):
    """Property: faults at zero, not active, or switched on only after the run leave the nominal
    structure, whatever the mix."""
    nominal, augmented = _FIG2
    t_end = resolve_experiment(augmented).t_end
    values = {}
    for f in augmented.faults:
        how = data.draw(st.sampled_from(["zero", "late"]), label=f.name)
        if how == "late":
            values[f"{f.name}.{'active' if f.intensity is None else 'intensity'}"] = (
                True if f.intensity is None else data.draw(st.floats(0.01, 1.0), label=f"{f.name}.i"))
            values[f"{f.name}.profile"] = "step"
            values[f"{f.name}.t_on"] = data.draw(st.floats(t_end * 1.001, t_end + 100.0), label=f"{f.name}.t_on")
    assert _structure(elided(augmented, values)) == _structure(nominal)


def test_one_live_fault_keeps_exactly_its_element():
    nominal, augmented = _FIG2
    live = next(f for f in augmented.faults if f.fault_class == "connector" and f.kind == "loose_contact")
    out = elided(augmented, {f"{live.name}.intensity": 0.5})
    extra = {c.name for c in out.components} - {c.name for c in nominal.components}
    assert extra == {live.element} and [f.name for f in out.faults] == [live.name]
    assert len(out.connections) == len(nominal.connections) + 1


def test_a_signal_profile_needs_its_drive_connected():
    with pytest.raises(InputError, match=r"needs a signal connected to shortToGround1.u_fault \(e.g. \[ctl.y"):
        carried(edit_faults(faulty_rc(), {"shortToGround1.intensity": 1, "shortToGround1.profile": "signal",
                                               "shortToGround1.signal": "ctl.y"}))


def test_fault_values_and_profile_times_do_not_change_the_structure():
    from sra_aug.netlist.resolve import resolve
    from sra_aug.sim.flatten import structure_hash

    def digest(values):
        return structure_hash(resolve(lower(faulty_rc(), values).netlist))

    base = {"looseContact1.profile": "step", "R1.R.function": "exponential"}
    a = digest({**base, "looseContact1.intensity": 0.3, "looseContact1.t_on": 0.2, "R1.R.intensity": 0.1})
    b = digest({**base, "looseContact1.intensity": 0.9, "looseContact1.t_on": 0.7, "R1.R.intensity": 0.6,
                "R1.R.c0": -2.0, "looseContact1.scale": 50.0})
    assert a == b
    assert a != digest({**base, "looseContact1.intensity": 0.3, "looseContact1.t_on": 0.2, "R1.R.intensity": 0.1,
                        "looseContact1.profile": "ramp"})


def test_fault_names_take_the_smallest_free_number():
    from sra_aug.library.faults.catalogue import component_fault_name, next_name

    assert next_name("sticking", []) == "sticking1"
    assert next_name("sticking", ["sticking1", "sticking3", "leakage2"]) == "sticking2"
    assert next_name("open", ["open1", "open2", "openness"]) == "open3"
    assert component_fault_name("R1", "R") == "R1.R"


def test_a_plain_number_scale_is_stored_as_a_number_and_a_quantity_as_written():
    model = edit_faults(faulty_rc(), {"shortToGround1.scale": "250", "looseContact1.scale": "2 kOhm"})
    assert model.faults[1].scale == 250.0 and model.faults[0].scale == "2 kOhm"
    assert carried(model)[1]["looseContact1.scale"] == 2000.0


def test_a_profile_time_that_is_no_quantity_is_a_located_error_not_a_live_fault(tmp_path):
    from sra_aug.netlist.io import load, save

    path = tmp_path / "m.yaml"
    save(edit_faults(faulty_rc(), {"looseContact1.profile": "step"}), path)
    text = path.read_text().replace("profile: {type: step}", "profile: {type: step, t_on: 2 kg}")
    path.write_text(text)
    with pytest.raises(InputError, match=r"fault 'looseContact1': profile t_on: .*kg") as err:
        lower(load(path), {"looseContact1.intensity": 0.5})
    assert err.value.pos is not None and err.value.pos.file == str(path)
    assert text.splitlines()[err.value.pos.line - 1].lstrip().startswith(("profile", "- {name: looseContact1"))


def test_elision_is_recorded_as_changes_of_the_neutral_rule():
    out = elided(faulty_rc(), {"shortToGround1.intensity": 0.3})
    ops = {(c.op, c.target) for c in out.changes if c.rule == "neutral"}
    assert ops == {("join_through", "looseContact1"), ("restore_nominal", "R1"), ("drop_fault", "R1.R"),
                   ("drop_fault", "R1.open")}
    joined = next(c for c in out.changes if c.op == "join_through")
    assert joined.after == {"node": ["R1.n", "C1.p", "shortToGround1.p"]}
    assert joined.before["faults"] == ["looseContact1"]


def test_the_memo_of_a_sweep_gives_the_same_elided_model():
    from sra_aug.scenario.prepare import ScenarioCache

    cache = ScenarioCache()
    for value in (0.2, 0.7, 0.2):
        values = {"shortToGround1.intensity": value}
        assert lower(faulty_rc(), values, cache) == lower(faulty_rc(), values)
    assert len(cache.elided) == 1


def test_the_compiler_takes_resolved_models_only():
    from sra_aug.sim.compile import compile_model

    with pytest.raises(TypeError, match="resolve it first"):
        compile_model(faulty_rc())
