"""Selection files written by `save_selection` read back as the same Selection (the studio saves them)."""

from __future__ import annotations

from pathlib import Path

import pytest

from sra_aug.rules.bridge import BridgeOptions
from sra_aug.rules.component import ComponentOptions
from sra_aug.rules.connector import ConnectorOptions
from sra_aug.rules.selection import Selection, Target, load_selection, save_selection, selection_document
from sra_aug.rules.signal import SignalOptions

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("name", ["examples/selections/circuit_fig2.yaml", "examples/selections/vehicle_dlc.yaml",
                                  "tests/data/rules/fig2/select.yaml"])
def test_bundled_selection_files_round_trip(tmp_path, name):
    original = load_selection(ROOT / name)
    save_selection(original, tmp_path / "s.yaml")
    assert load_selection(tmp_path / "s.yaml") == original


def test_every_field_round_trips(tmp_path):
    sel = Selection(domains=("electrical", "rotational"), classes=("component", "bridge", "signal"),
                    kinds=("parametric", "short"), include=("R*", "electrical.*"), exclude=("G",),
                    options=(ComponentOptions((Target("R1"), Target("R?"))), SignalOptions((Target("driver.y"),)),
                             BridgeOptions((Target(("R1.p", "C1.n")),), hops=3)))
    save_selection(sel, tmp_path / "all.yaml")
    text = (tmp_path / "all.yaml").read_text()
    assert "- [R1.p, C1.n]" in text and "bridge-hops: 3" in text
    assert load_selection(tmp_path / "all.yaml") == sel


def test_defaults_are_left_out_and_empty_lists_kept():
    assert selection_document(Selection()) == {"sra-selection": 1}
    doc = selection_document(Selection(options=(ConnectorOptions(one_pin=(Target("L1.n"),)),)))
    assert doc["connectors"] == {"two-pin": [], "one-pin": ["L1.n"]}  # an empty list selects nothing
