"""Adding a profile type is one record in library/faults/profiles.py: every list of profile types
is derived from PROFILES, and a toy record's shape, runtime values and onset are what the
shaping, the lowering of fault values and the neutrality check use (the toy is put into PROFILES
for the test and taken out again)."""

from __future__ import annotations

import pytest

from faults_evaluate import evaluate
from sra_aug import expr as ex
from sra_aug.library import registry
from sra_aug.library.faults.profiles import PROFILES, ProfileKind, shape
from sra_aug.netlist.fault_values import _fault_params
from sra_aug.netlist.model import Fault, Profile
from sra_aug.scenario.neutral import is_neutral


def test_every_list_of_profile_types_is_the_records():
    assert Profile.model_fields["type"].annotation.__args__ == tuple(PROFILES)
    for element in ("faults.electrical.ShortToGround", "faults.signal.Offset"):
        assert registry()[element].parameter("profile").choices == tuple(PROFILES)


@pytest.fixture
def toy_profile():
    # on from t_on until 2*t_on: a toy pulse whose length is its onset
    toy = ProfileKind(
        "toy_double", "on from t_on until 2*t_on", ("t_on",),
        lambda x: ex.ifelse(ex.rel(">=", x.time, 2.0 * x.get("t_on")), 0.0,
                            ex.ifelse(ex.rel(">=", x.time, x.get("t_on")), 1.0, 0.0)),
        lambda x: ({}, {"t_on": x.t_on}), onset="t_on")
    PROFILES[toy.name] = toy
    yield toy
    del PROFILES[toy.name]


def _fault(**profile) -> Fault:
    return Fault.model_construct(name="f1", fault_class="connector", kind="short_to_ground", domain="electrical",
                                 target="R1.p", element="f1", intensity=0.5, active=None, scale=None,
                                 parameter=None, function=None, coefficients={},
                                 profile=Profile.model_construct(**{**Profile().__dict__, **profile}))


def test_a_toy_profile_record_is_shaped_lowered_and_judged_neutral(toy_profile):
    e = shape("toy_double", lambda n: ex.sym(n))
    for t, on in ((0.5, 0.0), (1.0, 1.0), (1.9, 1.0), (2.0, 0.0)):
        assert evaluate(e, {"t_on": 1.0, "time": t}) == on
    structural, params = _fault_params(_fault(type="toy_double", t_on="300 ms"), "", 0.0, 1.0, None)
    assert structural == {"profile": "toy_double"} and params["t_on"] == pytest.approx(0.3)
    assert is_neutral(_fault(type="toy_double", t_on=1.5), 0.0, 1.0)
    assert not is_neutral(_fault(type="toy_double", t_on=1.0), 0.0, 1.0)


def test_the_toy_profile_is_gone_afterwards():
    assert "toy_double" not in PROFILES
