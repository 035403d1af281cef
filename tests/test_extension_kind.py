"""Adding a fault kind is one record: a toy kind registered by one ``fault_element`` call is
placed by the rules, simulated, and scaled by the estimator family it names, then removed.

The toy is a one-pin electrical drain ``i = a*scale*v`` (a short to ground by another name); its
record names the existing "grounding" estimator, so on the divider's middle node its scale is
SHORT_FACTOR over the parallel resistance of R1 and R2, computed by hand."""

from __future__ import annotations

import numpy as np
import pytest

from library_models import simulate
from scale_models import DIVIDER, R1, R2, V0, augmented
from sra_aug.library import registry
from sra_aug.library.faults import catalogue
from sra_aug.library.faults.base import across, fault_element, through
from sra_aug.library.types import Port
from sra_aug.netlist.resolve import resolve
from sra_aug.scale import scale_model
from sra_aug.scale.estimate import ESTIMATORS, SHORT_FACTOR

TOY = "faults.electrical.ToyDrain"


@pytest.fixture
def toy_kind():
    registry()
    fault_element(
        kind="toy_drain", fault_class="connector", domain="electrical", type_name="ToyDrain",
        doc="Toy drain: a conductance a*scale from the node to ground.", discrete=False,
        ports=(Port("p", "electrical", "the node the fault is attached to"),),
        law=lambda s, a: [through(s, "p", "electrical") - a * s.scale * across(s, "p", "electrical")],
        scale=("S", 1.0, "conductance to ground at intensity 1"), prefix="toyDrain", pins=1, estimator="grounding",
    )
    kind = catalogue.kind("electrical", "toy_drain")
    yield kind
    catalogue.remove(kind)
    registry().unregister(TOY)


def test_a_toy_kind_in_one_record_is_placed_simulated_and_scaled(toy_kind):
    assert toy_kind.element == TOY and toy_kind.estimator in ESTIMATORS
    netlist = augmented(DIVIDER, ("toy_drain",))
    placed = {f.name: f.target for f in netlist.faults}
    assert placed == {"toyDrain1": "V1.p", "toyDrain2": "R1.n"}  # none at the ground node
    est = {e.fault: e for e in scale_model(netlist, check=False).estimates}
    r_parallel = R1 * R2 / (R1 + R2)
    assert est["toyDrain2"].scale == pytest.approx(SHORT_FACTOR / r_parallel, rel=1e-3)
    # simulated at intensity 1 with that scale, the drain pulls the middle node to the divider of
    # R1 against R2 || 1/scale: hand-computed node voltage
    g = 1.0 / R2 + SHORT_FACTOR / r_parallel
    expected = V0 * (1.0 / R1) / (1.0 / R1 + g)
    model = resolve(netlist)
    result = simulate(model, params={"toyDrain2.intensity": 1.0, "toyDrain2.scale": SHORT_FACTOR / r_parallel})
    assert float(np.asarray(result["R1.n.v"])[-1]) == pytest.approx(expected, rel=1e-3)


def test_the_toy_kind_is_gone_afterwards():
    assert not any(k.kind == "toy_drain" for k in catalogue.kinds())
    assert TOY not in registry()


def test_a_toy_rule_owns_its_class_and_its_target_check():
    """A rule is one registered class: it names its fault class and checks its own targets; the
    pipeline runs it with the rules of that class and calls its check, then it is removed."""
    from dataclasses import dataclass

    from sra_aug.netlist.io import loads
    from sra_aug.rules.base import RULES, class_rules, register_rule
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection

    @register_rule
    @dataclass(frozen=True)
    class ToyRule:
        name = "signal.toy"
        fault_class = "signal"
        selection: Selection

        @staticmethod
        def check_targets(graph, selection):
            return [f"toy check saw {len(graph.components())} components"]

        def candidates(self, graph):
            return []

        def rewrite(self, candidate, editor):
            raise AssertionError("no candidate, no rewrite")

    try:
        assert class_rules()["signal"] == ("signal.accuracy-loss", "signal.toy")
        out = augment(loads(DIVIDER, "yaml", "<test>"), Selection(classes=("signal",)))
        assert "toy check saw 5 components" in out.warnings
    finally:
        del RULES["signal.toy"]
    assert class_rules()["signal"] == ("signal.accuracy-loss",)
