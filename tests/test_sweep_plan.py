"""Sweep plans: option parsing, the modes, deterministic ids, sampling and plan files."""


import numpy as np
import pytest

from sra_aug.errors import InputError
from sra_aug.sweep.plan import (
    Axis,
    check_axes,
    load_plan_file,
    make_plan,
    parse_fault_option,
    pruned_pairs_stage,
)


def test_range_list_and_active_options():
    a = parse_fault_option("sticking1=0:1:0.1")
    assert a.column == "sticking1.intensity"
    assert a.values == (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
    b = parse_fault_option("R1.open.intensity=0,0.2,0.5")
    assert (b.fault, b.values) == ("R1.open", (0.0, 0.2, 0.5))
    c = parse_fault_option("R1.short.active")
    assert (c.fault, c.quantity, c.values) == ("R1.short", "active", (False, True))
    assert parse_fault_option("x=0.25:0.75:0.25").values == (0.25, 0.5, 0.75)


@pytest.mark.parametrize("text", ["x", "x=", "x=0:1", "x=1:0:0.1", "x=0:1:-1", "x=a,b", "x=0,1.5", "x.active=1"])
def test_bad_options_are_input_errors(text):
    with pytest.raises(InputError):
        parse_fault_option(text)


def test_check_axes_names_and_kinds():
    faults = {"leak": "intensity", "stuck": "active"}
    check_axes([parse_fault_option("leak=0,1")], faults)
    with pytest.raises(InputError, match="did you mean 'leak'"):
        check_axes([parse_fault_option("leek=0,1")], faults)
    with pytest.raises(InputError, match="discrete"):
        check_axes([parse_fault_option("stuck=0,1")], faults)


AXES = [Axis("a", "intensity", (0.0, 0.5, 1.0)), Axis("b", "intensity", (0.0, 0.2)), Axis("c", "active", (False, True))]


def test_one_at_a_time_is_nominal_plus_each_fault_alone():
    plan = make_plan(AXES, "one-at-a-time")
    vals = [dict(s.values) for s in plan.scenarios]
    assert vals[0] == {"a.intensity": 0.0, "b.intensity": 0.0, "c.active": False}
    # nominal once, then the non-nominal values of each axis: 2 + 1 + 1
    assert len(plan.scenarios) == 1 + 2 + 1 + 1
    for v in vals[1:]:
        changed = [k for k, x in v.items() if x not in (0.0, False)]
        assert len(changed) == 1
    assert [s.id for s in plan.scenarios] == sorted(s.id for s in plan.scenarios)
    assert plan.scenarios[3].id == "s000003"


def test_grid_and_pairs_sizes():
    assert len(make_plan(AXES, "grid").scenarios) == 3 * 2 * 2
    pairs = make_plan(AXES, "pairs").scenarios
    # singles (5) + two-fault combinations of non-nominal values: a*b 2, a*c 2, b*c 1
    assert len(pairs) == 5 + 2 + 2 + 1
    assert len({s.key() for s in pairs}) == len(pairs)


def test_plans_are_deterministic():
    p1 = make_plan(AXES, "sample", samples=7, seed=3)
    p2 = make_plan(AXES, "sample", samples=7, seed=3)
    assert p1.scenarios == p2.scenarios and p1.digest() == p2.digest()
    assert make_plan(AXES, "sample", samples=7, seed=4).scenarios != p1.scenarios


def test_latin_hypercube_has_one_point_per_stratum():
    axes = [Axis("a", "intensity", (0.0, 1.0)), Axis("b", "intensity", (0.2, 0.6))]
    n = 16
    plan = make_plan(axes, "sample", samples=n, seed=11, method="lhs")
    for col, (lo, hi) in (("a.intensity", (0.0, 1.0)), ("b.intensity", (0.2, 0.6))):
        u = np.array([(dict(s.values)[col] - lo) / (hi - lo) for s in plan.scenarios])
        assert sorted(np.floor(u * n).astype(int)) == list(range(n))


def test_pruned_pairs_drop_values_that_violate_alone():
    plan = make_plan(AXES, "pruned-pairs")
    # pretend a=1.0 violates alone and everything else fulfils
    ok = {s.key(): dict(s.values)["a.intensity"] != 1.0 for s in plan.scenarios}
    stage = pruned_pairs_stage(plan, ok)
    combos = {tuple(v for _, v in s.values) for s in stage}
    assert combos == {(0.5, 0.2, False), (0.5, 0.0, True), (0.0, 0.2, True)}
    assert stage[0].id == f"s{len(plan.scenarios):06d}"


def test_plan_file(tmp_path):
    f = tmp_path / "plan.yaml"
    f.write_text("mode: grid\nfaults:\n  a: 0:1:0.5\n  b: [0, 0.2]\n  c: active\n")
    args = load_plan_file(f)
    plan = make_plan(**args)
    assert plan.mode == "grid" and len(plan.scenarios) == 12
    f.write_text("faults:\n  a: [0, 1]\nscenarios:\n  - {a.intensity: 0.3}\n  - {a.intensity: 0.7}\n")
    plan = make_plan(**load_plan_file(f))
    assert plan.mode == "explicit" and [dict(s.values)["a.intensity"] for s in plan.scenarios] == [0.3, 0.7]


def test_plan_file_errors_carry_positions(tmp_path):
    f = tmp_path / "plan.yaml"
    f.write_text("mode: grid\nfaults:\n  a: 0:2:0.5\n")
    with pytest.raises(InputError) as err:
        load_plan_file(f)
    assert err.value.pos.line == 3
    f.write_text("mode: grid\nfautls: {}\n")
    with pytest.raises(InputError, match="unknown plan key") as err:
        load_plan_file(f)
    assert err.value.pos.line == 2
    with pytest.raises(InputError, match="unknown sweep mode"):
        make_plan(AXES, "gird")
