"""`sra augment` and `sra rules` through the CLI: stdout, stderr and exit codes apart."""

from __future__ import annotations

import json
from collections import Counter

from rules_models import DATA, assert_matches
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.netlist.io import load

runner = CliRunner()  # click >= 8.2 keeps stdout and stderr apart
FIG2 = DATA / "fig2"


def test_augment_writes_the_model_and_prints_a_summary(tmp_path):
    out = tmp_path / "aug.yaml"
    r = runner.invoke(app, ["augment", str(FIG2 / "before.yaml"), "--select", str(FIG2 / "select.yaml"),
                            "-o", str(out)])
    assert r.exit_code == 0, r.stderr
    assert r.stdout == f"{out}: 4 faults added (by class: 1 bridge, 1 component, 2 connector; by domain: 4 electrical)\n"
    assert_matches(load(out), load(FIG2 / "expected.yaml"))


def test_augment_json_summary_and_warnings_on_stderr(tmp_path):
    out = tmp_path / "aug.yaml"
    r = runner.invoke(app, ["augment", str(FIG2 / "before.yaml"), "--domains", "elec,hydr", "--classes", "connector",
                            "--kinds", "short_to_ground", "--include", "L*", "--json", "-o", str(out)])
    assert r.exit_code == 0, r.stderr
    data = json.loads(r.stdout)
    # L1 touches two connections: J1 and the L-C node
    assert data["added"] == 2 and data["class"] == {"connector": 2}
    assert "warning: domain 'hydraulic': the model has no hydraulic ports" in r.stderr
    assert Counter(c.op for c in load(out).changes) == {"attach": 2}


def test_augment_is_idempotent_through_files(tmp_path):
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    assert runner.invoke(app, ["augment", str(FIG2 / "before.yaml"), "-o", str(a)]).exit_code == 0
    r = runner.invoke(app, ["augment", str(a), "-o", str(b)])
    assert r.exit_code == 0 and "0 faults added" in r.stdout
    assert a.read_text() == b.read_text()


def test_missing_component_in_selection_exits_2_and_writes_nothing(tmp_path):
    sel = tmp_path / "sel.yaml"
    sel.write_text("sra-selection: 1\ncomponents: [R1, brake7]\n")
    out = tmp_path / "aug.yaml"
    r = runner.invoke(app, ["augment", str(FIG2 / "before.yaml"), "--select", str(sel), "-o", str(out)])
    assert r.exit_code == 2
    assert r.stderr.startswith(f"{sel}:2:")
    assert "brake7" in r.stderr and "Traceback" not in r.stderr and r.stdout == ""
    assert not out.exists() and list(tmp_path.iterdir()) == [sel]


def test_bridge_between_domains_exits_2_and_writes_nothing(tmp_path):
    model = DATA / "signal" / "before.yaml"
    sel = tmp_path / "sel.yaml"
    sel.write_text("bridges:\n  - [m.flange_a, k.y]\n")
    out = tmp_path / "aug.yaml"
    r = runner.invoke(app, ["augment", str(model), "--select", str(sel), "-o", str(out)])
    assert r.exit_code == 2
    assert r.stderr.startswith(f"{sel}:2:5: bridge between nodes of different domains")
    assert not out.exists()


def test_unknown_rule_and_domain_exit_2(tmp_path):
    out = tmp_path / "aug.yaml"
    r = runner.invoke(app, ["augment", str(FIG2 / "before.yaml"), "--rules", "bridge.all-pairs", "-o", str(out)])
    assert r.exit_code == 2 and "known rules: bridge.node-pair" in r.stderr
    r = runner.invoke(app, ["augment", str(FIG2 / "before.yaml"), "--domains", "pneumatic", "-o", str(out)])
    assert r.exit_code == 2 and "unknown domain 'pneumatic'" in r.stderr
    assert not out.exists()


def test_trace_prints_the_model_between_rules(tmp_path):
    r = runner.invoke(app, ["augment", str(FIG2 / "before.yaml"), "--rules", "connector.one-pin,bridge.node-pair",
                            "--kinds", "short_to_ground,short", "--trace", "-o", str(tmp_path / "a.yaml")])
    assert r.exit_code == 0
    first, second = r.stderr.split("--- after bridge.node-pair")
    assert "--- after connector.one-pin" in first and "shortToGround1" in first and "short1" not in first
    assert "short1" in second


def test_rules_lists_every_rule_and_the_catalogue_kinds():
    r = runner.invoke(app, ["rules", "--json"])
    assert r.exit_code == 0
    data = json.loads(r.stdout)
    assert [x["name"] for x in data["rules"]] == [
        "component.parametric", "component.behavioural", "connector.two-pin", "connector.one-pin",
        "bridge.node-pair", "signal.accuracy-loss"]
    kinds = {(k["kind"], k["domain"]) for k in data["kinds"]}
    assert {("sticking", "translational"), ("short_to_ground", "electrical"), ("gain_error", "signal")} <= kinds
    text = runner.invoke(app, ["rules"]).stdout
    assert "connector.two-pin" in text and "sticking" in text


def test_help_has_examples():
    for cmd in ("augment", "rules", "diff"):
        r = runner.invoke(app, [cmd, "--help"])
        assert r.exit_code == 0 and "Example: sra " + cmd in r.stdout
