"""The model diff: read from the change log and fault records, in every format."""

from __future__ import annotations

import json
import re

import pytest
from rules_models import DATA
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.errors import InputError
from sra_aug.netlist.io import load, save
from sra_aug.report.diff import build_diff, render
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection, load_selection

FIG2 = DATA / "fig2"
runner = CliRunner()


@pytest.fixture(scope="module")
def fig2():
    nominal = load(FIG2 / "before.yaml")
    return nominal, augment(nominal, load_selection(FIG2 / "select.yaml")).netlist


def test_sections_come_from_the_change_log(fig2):
    nominal, augmented = fig2
    report = build_diff(nominal, augmented)
    assert report.counts() == {
        "edits": {"replace_component": 1, "insert_between": 1, "attach": 1, "add_bridge": 1},
        "faults_by_class": {"bridge": 1, "component": 1, "connector": 2},
        "faults_by_domain": {"electrical": 4},
    }
    (replaced,) = report.sections["replace_component"]
    assert replaced.text.startswith("R1: electrical.Resistor -> faults.electrical.Resistor (parameters kept")
    (split,) = report.sections["insert_between"]
    assert split.faults == ["looseContact1"] and split.rule == "connector.two-pin"
    assert "[R1.n, R2.p]" in split.text
    (bridge,) = report.sections["add_bridge"]
    assert bridge.faults == ["short1"] and "[R1.n, looseContact1.p]" in bridge.text and "[L1.n, C1.p, shortToGround1.p]" in bridge.text


def test_changed_parameters_are_reported(fig2):
    nominal, augmented = fig2
    edited = augmented.model_copy(deep=True)
    edited.component("R1").params["R"] = "150 Ohm"
    (replaced,) = build_diff(nominal, edited).sections["replace_component"]
    assert "parameters {'R': '100 Ohm'} -> {'R': '150 Ohm'}" in replaced.text


def test_signal_faults_have_their_own_section():
    nominal = load(DATA / "signal" / "before.yaml")
    augmented = augment(nominal, Selection(classes=("signal",), kinds=("offset",), include=("k",))).netlist
    report = build_diff(nominal, augmented)
    assert [e.faults for e in report.sections["signal"]] == [["offset1"]]
    assert report.sections["insert_between"] == []


def test_only_new_edits_of_a_second_augmentation(fig2):
    _, augmented = fig2
    again = augment(augmented, Selection(classes=("connector",), kinds=("open",), include=("C1",))).netlist
    report = build_diff(augmented, again)
    assert report.counts()["edits"] == {"insert_between": 2}
    assert [f.name for f in report.faults] == ["open1", "open2"]


def test_unrelated_models_are_refused(fig2):
    nominal, augmented = fig2
    with pytest.raises(InputError, match="not augmented from"):
        build_diff(augmented, nominal)


def test_json_and_markdown(fig2):
    nominal, augmented = fig2
    report = build_diff(nominal, augmented)
    data = json.loads(render(report, "json"))
    assert [f["name"] for f in data["faults"]] == ["R1.R", "shortToGround1", "looseContact1", "short1"]
    assert data["sections"]["attach"][0]["target"] == "L1.n"
    md = render(report, "md")
    assert "## Bridges added (1)" in md and "| short1 | bridge | short | electrical | R1.n~L1.n | short1 |" in md


def test_html_is_self_contained_and_highlights_faults(fig2):
    nominal, augmented = fig2
    page = render(build_diff(nominal, augmented), "html", nominal, augmented)
    assert page.count("<svg") == 2
    assert re.search(r"(src|href)=[\"']?https?:", page) is None and "<link" not in page and "<script" not in page
    before, after = page.split("<figcaption>before", 1)
    assert "#e34a33" not in before and "#e34a33" in after  # fault elements drawn only after
    assert page == render(build_diff(nominal, augmented), "html", nominal, augmented)  # deterministic


def test_diff_cli(tmp_path, fig2):
    nominal, augmented = fig2
    a = tmp_path / "aug.yaml"
    save(augmented, a)
    r = runner.invoke(app, ["diff", str(FIG2 / "before.yaml"), str(a), "--format", "json"])
    assert r.exit_code == 0 and json.loads(r.stdout)["counts"]["faults_by_class"]["connector"] == 2
    html = tmp_path / "d.html"
    r = runner.invoke(app, ["diff", str(FIG2 / "before.yaml"), str(a), "--format", "html", "-o", str(html)])
    assert r.exit_code == 0 and r.stdout == "" and html.read_text().startswith("<!DOCTYPE html>")
    r = runner.invoke(app, ["diff", str(FIG2 / "before.yaml"), str(a), "--format", "pdf", "-o", str(tmp_path / "x")])
    assert r.exit_code == 2 and "unknown format 'pdf'" in r.stderr and not (tmp_path / "x").exists()
