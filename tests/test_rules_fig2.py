"""The paper's Figure 2: the augmented circuit against a hand-written expected model."""

from __future__ import annotations

from collections import Counter

from rules_models import DATA, assert_matches, open_conductance

from sra_aug.netlist.io import load
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import load_selection

FIG2 = DATA / "fig2"


def test_figure2_structure_and_edit_counts():
    result = augment(load(FIG2 / "before.yaml"), load_selection(FIG2 / "select.yaml"))
    assert_matches(result.netlist, load(FIG2 / "expected.yaml"))
    # one edit of each kind: the counterpart, the short to ground, the loose contact, the bridge
    assert Counter(c.op for c in result.netlist.changes) == {
        "replace_component": 1, "attach": 1, "insert_between": 1, "add_bridge": 1}
    assert result.summary() == {"class": {"bridge": 1, "component": 1, "connector": 2}, "domain": {"electrical": 4}}
    assert all(f.intensity == 0.0 for f in result.netlist.faults)  # placed neutral


def test_figure2_is_idempotent():
    sel = load_selection(FIG2 / "select.yaml")
    once = augment(load(FIG2 / "before.yaml"), sel)
    twice = augment(once.netlist, sel)
    assert twice.added == []
    assert twice.netlist == once.netlist


def test_figure2_augmented_simulates_like_the_nominal_and_the_open_contact_opens():
    import numpy as np

    from sra_aug.scenario import run

    nominal = load(FIG2 / "before.yaml")
    augmented = augment(nominal, load_selection(FIG2 / "select.yaml")).netlist
    ref = run(nominal, interval=1e-3)
    neutral = run(augmented, interval=1e-3)
    for name in ("C1.v", "R2.i"):
        scale = np.ptp(ref[name])
        assert np.max(np.abs(np.asarray(neutral[name]) - ref[name])) <= 1e-9 * scale
    # R2 carries V/(R1 + R2) = 12/320 A nominally; the fully loose contact in series cuts it off
    assert abs(ref["R2.i"][-1] - 12 / 320) < 1e-9
    opened = run(augmented, {"looseContact1.intensity": 1.0}, interval=1e-3)
    # all that is left is the open contact's insulation conductance (if it has one) across 12 V
    assert np.max(np.abs(opened["R2.i"])) <= 12.0 * open_conductance("faults.electrical.LooseContact") + 1e-12
