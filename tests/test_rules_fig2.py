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


def test_figure2_bridge_joins_two_junctions_of_consumers_and_acts():
    """The paper's bridge: "a short circuit between two junctions in circuits of consuming
    components". Shorted (1000 S), it joins the R1-R2 junction to the L1-C1 junction, which the
    inductor holds at 12 V in steady state: R2 then carries 12/220 A (12/320 nominally) and the
    short carries about that, 55 mA -- not the 12 kA of a short across the ideal source."""
    from sra_aug.scenario import run

    augmented = augment(load(FIG2 / "before.yaml"), load_selection(FIG2 / "select.yaml")).netlist
    (bridge,) = [f for f in augmented.faults if f.fault_class == "bridge"]
    assert bridge.target == "R1.n~L1.n"
    augmented = augmented.model_copy(update={"outputs": ["R2.i", "short1.p.i"]})
    shorted = run(augmented, {"short1.intensity": 1.0}, interval=1e-3)
    g, r1, r2 = 1000.0, 100.0, 220.0
    vb = 12.0 * (1 / r1 + g) / (1 / r1 + g + 1 / r2)  # node R1-R2 from KCL with L1 a DC short
    assert abs(shorted["R2.i"][-1] - vb / r2) <= 1e-5 * vb / r2  # the solver tolerance
    # into the short at p (the R1-R2 side): negative, it flows from the L1-C1 side into R2
    assert abs(-shorted["short1.p.i"][-1] - g * (12.0 - vb)) <= 1e-4 * g * (12.0 - vb)
    assert abs(shorted["short1.p.i"][-1]) < 0.06


def test_figure2_proposals_never_bridge_the_source_terminals():
    from sra_aug.rules.selection import Selection

    out = augment(load(FIG2 / "before.yaml"), Selection(classes=("bridge",), kinds=("short",))).netlist
    ends = [{p for conn in out.connections if f.element + ".p" in conn or f.element + ".n" in conn for p in conn}
            for f in out.faults]
    assert ends and all(not {"V1.p", "V1.n"} <= e for e in ends)


def test_the_example_and_its_selection_place_the_papers_four_faults():
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    result = augment(load(root / "examples/models/circuit_fig2.yaml"), load_selection(root / "examples/selections/circuit_fig2.yaml"))
    assert [(f.kind, f.target) for f in result.netlist.faults] == [
        ("parametric", "R1"), ("short_to_ground", "L1.n"), ("loose_contact", "R2.p"), ("short", "R2.n~L1.n")]
    assert result.warnings == []
