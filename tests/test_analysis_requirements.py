"""Three-valued requirements: Table 1 of the paper, the ALL/ANY/NONE truth tables, nesting, failures."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from sra_aug.analysis import compile_requirements, evaluate_requirements
from sra_aug.errors import InputError
from sra_aug.netlist.model import Requirement, SourceMap
from sra_aug.sim.result import Result

T = np.linspace(0.0, 10.0, 1001)
RESULT = Result(T, {"x": T.copy(), "brake": np.clip(T - 1.5, 0.0, 1.0), "v": np.maximum(20 - 4 * (T - 2), 0)})


def req(name, *asserts, **kw) -> Requirement:
    return Requirement(name=name, **{"assert": list(asserts)}, **kw)


def one(r: Requirement, result=RESULT):
    return evaluate_requirements([r], result)[0]


@pytest.mark.parametrize(
    "validity, assertion, expected, margin",
    [
        ("1", "at(x, 3) > 2", 1, 1.0),  # validity > 0, assertion > 0: fulfilled
        ("1", "at(x, 3) > 4", 0, -1.0),  # validity > 0, assertion < 0: violated
        ("-1", "at(x, 3) > 2", -1, 1.0),  # validity < 0: undecided, whatever the assertion
        ("-1", "at(x, 3) > 4", -1, -1.0),
        ("0", "at(x, 3) > 2", -1, 1.0),  # validity = 0 is not applicable either
        ("1", "at(x, 3) > 3", 0, 0.0),  # the boundary: margin exactly 0 counts as violated
        (None, "at(x, 3) > 2", 1, 1.0),  # no validity: always applicable
    ],
)
def test_table_1_of_the_paper(validity, assertion, expected, margin):
    out = one(req("r", assertion, validity=validity))
    assert out.value == expected
    assert out.assertions[0].margin == pytest.approx(margin, abs=1e-12)  # kept even when undecided


def test_margins_are_continuous_and_every_assertion_is_kept():
    out = one(req("r", "at(x, 3) > 2", "max(x) < 12", "at(x, 1) > 4"))
    assert [a.margin for a in out.assertions] == pytest.approx([1.0, 2.0, -3.0])
    assert [a.value for a in out.assertions] == [1, 1, 0]
    assert out.value == 0 and out.margin == pytest.approx(-3.0) and out.decided_by == "at(x, 1) > 4"
    out_any = one(req("r", "at(x, 3) > 2", "max(x) < 12", "at(x, 1) > 4", combine="any"))
    assert out_any.value == 1 and out_any.margin == pytest.approx(2.0) and out_any.decided_by == "max(x) < 12"
    out_none = one(req("r", "at(x, 3) > 4", "at(x, 1) > 4", combine="none"))
    assert out_none.value == 1 and out_none.margin == pytest.approx(1.0)  # -max(-1, -3)


# Strong Kleene, written out by hand (1 fulfilled, 0 violated, -1 undecided).
ALL = {(1, 1): 1, (1, 0): 0, (1, -1): -1, (0, 1): 0, (0, 0): 0, (0, -1): 0, (-1, 1): -1, (-1, 0): 0, (-1, -1): -1}
ANY = {(1, 1): 1, (1, 0): 1, (1, -1): 1, (0, 1): 1, (0, 0): 0, (0, -1): -1, (-1, 1): 1, (-1, 0): -1, (-1, -1): -1}
NONE = {(1, 1): 0, (1, 0): 0, (1, -1): 0, (0, 1): 0, (0, 0): 1, (0, -1): -1, (-1, 1): 0, (-1, 0): -1, (-1, -1): -1}
LEAF = {1: req("f", "2"), 0: req("v", "-3"), -1: req("u", "2", validity="-1")}


@pytest.mark.parametrize("combine, table", [("all", ALL), ("any", ANY), ("none", NONE)])
@pytest.mark.parametrize("a, b", list(itertools.product((1, 0, -1), repeat=2)))
def test_truth_tables_of_combinations(combine, table, a, b):
    leaves = [LEAF[a].model_copy(update={"name": "a"}), LEAF[b].model_copy(update={"name": "b"})]
    parent = Requirement(name="p", of=["a", "b"], combine=combine)
    out = {o.name: o for o in evaluate_requirements([parent, *leaves], RESULT)}
    assert (out["a"].value, out["b"].value) == (a, b)
    assert out["p"].value == table[(a, b)]
    assert (out["p"].margin is None) == (table[(a, b)] == -1)


def test_combining_assertions_in_one_requirement_follows_the_same_tables():
    # an undefined feature (a time past the end of the run) is an undecided assertion
    undecided, fulfilled, violated = "at(x, 20) > 0", "at(x, 3) > 2", "at(x, 3) > 4"
    assert one(req("r", fulfilled, undecided)).value == -1
    assert one(req("r", violated, undecided)).value == 0
    assert one(req("r", fulfilled, undecided, combine="any")).value == 1
    assert one(req("r", violated, undecided, combine="none")).value == -1
    out = one(req("r", fulfilled, undecided))
    assert "outside the run" in out.reason and out.decided_by == undecided


def test_nested_requirements_three_levels():
    reqs = [
        Requirement(name="top", of=["mid", "c"], combine="any"),
        Requirement(name="mid", of=["a", "b"]),
        req("a", "at(x, 3) > 2"),
        req("b", "at(x, 3) > 4"),
        req("c", "max(x) > 11"),
    ]
    out = {o.name: o for o in evaluate_requirements(reqs, RESULT)}
    assert [o.name for o in evaluate_requirements(reqs, RESULT)] == ["top", "mid", "a", "b", "c"]
    assert (out["mid"].value, out["c"].value, out["top"].value) == (0, 0, 0)
    assert out["top"].margin == pytest.approx(-1.0)  # max(mid = -1, c = -1)
    assert out["mid"].decided_by == "b"


def test_brake_to_a_stop_within_seven_seconds_and_no_braking_is_undecided():
    r = req("stop", 'at(v, cross(brake, 0.5) + 7) < q(1, "km/h")')
    out = one(r)  # braking from 2 s, at 4 m/s^2 from 20 m/s: stopped at 7 s, so v(9 s) = 0
    assert out.value == 1 and out.margin == pytest.approx(1 / 3.6)
    slow = Result(T, {"v": np.maximum(20 - 2 * (T - 2), 0), "brake": RESULT["brake"]})
    assert one(r, slow).value == 0 and one(r, slow).margin == pytest.approx(1 / 3.6 - 6.0)
    no_brake = Result(T, {"v": np.full_like(T, 20.0), "brake": np.zeros_like(T)})
    out = one(r, no_brake)
    assert out.value == -1 and "no rising crossing" in out.reason
    # with a validity indicator, the same run is undecided as 'not applicable'
    gated = req("stop", 'at(v, cross(brake, 0.5) + 7) < q(1, "km/h")', validity="max(brake) > 0.5")
    assert one(gated, no_brake).reason.startswith("not applicable")


def test_a_failed_simulation_is_undecided_never_fulfilled():
    failed = Result(T[:300], {"x": T[:300]}, status="failed", message="step size too small at t = 2.99 s")
    outs = evaluate_requirements([req("r", "at(x, 1) > 0"), Requirement(name="p", of=["r"], combine="none")], failed)
    assert [o.value for o in outs] == [-1, -1]
    assert all("step size too small" in o.reason for o in outs)
    assert outs[0].assertions[0].margin is None


def test_errors_point_at_the_model_file():
    smap = SourceMap("m.yaml", {("requirements", 1, "assert", 0): (7, 9), ("requirements", 0, "of", 0): (3, 9)})
    with pytest.raises(InputError) as info:
        compile_requirements([Requirement(name="a", of=["b"]), req("b", "max(x) <")], smap)
    assert str(info.value).startswith("m.yaml:7:9: requirement 'b', assertion 1: syntax error")
    with pytest.raises(InputError) as info:
        compile_requirements([Requirement(name="a", of=["bb"]), req("b", "max(x) < 1")], smap)
    assert str(info.value) == "m.yaml:3:9: requirement 'a' refers to unknown requirement 'bb' (did you mean 'b'?)"
    with pytest.raises(InputError) as info:
        evaluate_requirements([Requirement(name="a", of=["b"]), req("b", "max(xx) < 1")], RESULT, smap)
    assert str(info.value).startswith("m.yaml:7:9: requirement 'b': unknown signal 'xx' (did you mean 'x'?)")


@pytest.mark.parametrize(
    "reqs, message",
    [
        ([Requirement(name="a", of=["b"]), Requirement(name="b", of=["c"]), Requirement(name="c", of=["a"])],
         "cycle: a -> b -> c -> a"),
        ([Requirement(name="a", of=["a"])], "cycle: a -> a"),
        ([req("a", "1"), req("a", "2")], "defined twice"),
        ([Requirement(name="a")], "neither assertions"),
        ([req("a", "x + 1")], "is a signal, not a number"),
        ([req("a", "1", validity="x")], "is a signal, not a number"),
    ],
)
def test_structural_errors(reqs, message):
    with pytest.raises(InputError, match=message.replace("(", r"\(")):
        evaluate_requirements(reqs, RESULT)


def test_bad_feature_option_is_an_input_error_not_undecided():
    with pytest.raises(InputError, match="tolerance must be positive"):
        evaluate_requirements([req("a", "settling_time(x, -1) < 2")], RESULT)


def test_non_finite_margin_is_undecided():
    out = one(req("a", "1 / (at(x, 3) - 3) > 0"))
    assert out.value == -1 and "evaluated to inf" in out.reason


def test_outcome_json_shape():
    d = one(req("r", "at(x, 3) > 2")).to_dict()
    assert d["result"] == "fulfilled" and d["value"] == 1 and d["assertions"][0]["margin"] == pytest.approx(1.0)


def test_signals_read_by_the_requirements():
    rs = compile_requirements([req("a", "at(x, cross(brake, 0.5)) > 0", validity="max(v) > 1"), req("b", "1")])
    assert rs.signals == {"x", "brake", "v"}
