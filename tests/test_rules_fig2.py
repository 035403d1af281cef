"""The paper's Figure 2: the augmented circuit against a hand-written expected model."""

from __future__ import annotations

from collections import Counter

from rules_models import DATA

from sra_aug.netlist.io import load
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import load_selection

FIG2 = DATA / "fig2"


def assert_matches(got, expected):
    """Structure equal; each fault record agrees on every field the expected file writes."""
    assert [(c.name, c.type, c.params) for c in got.components] == \
           [(c.name, c.type, c.params) for c in expected.components]
    assert got.connections == expected.connections
    assert got.outputs == expected.outputs and got.experiment == expected.experiment
    assert [f.name for f in got.faults] == [f.name for f in expected.faults]
    for g, e in zip(got.faults, expected.faults):
        written = e.model_dump(by_alias=True, exclude_unset=True)
        assert {k: v for k, v in g.model_dump(by_alias=True).items() if k in written} == written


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
