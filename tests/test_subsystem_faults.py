"""Faults inside subsystems: selections reach in by full name, the subsystem is expanded in
place, and a fault placed inside has the effect a hand calculation gives.

The model (tests/data/subsys): a 12 V supply feeds two dividers included from one file; each
divider is R1 (1 kOhm) over a lower leg that is a subsystem of its own (R to ground). f1 sets its
leg to 1 kOhm (6 V at the middle), f2 keeps the divider's 2 kOhm (8 V).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.errors import InputError
from sra_aug.netlist.expand import expand, rebase_files, split_name
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.report.diff import build_diff, render
from sra_aug.rules.component import ComponentOptions
from sra_aug.rules.connector import ConnectorOptions
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection, Target
from sra_aug.scenario import run

TOP = Path(__file__).parent / "data" / "subsys" / "top.yaml"
V, R1, R_LEG_F1, R_LEG_F2 = 12.0, 1e3, 1e3, 2e3


def _final(result, name: str) -> float:
    return float(result[name][-1])


def _divider(r_top: float, r_low: float) -> float:
    return V * r_low / (r_top + r_low)


def test_expansion_resolves_to_the_same_flat_model():
    nominal = load(TOP)
    flat = expand(nominal, {"f1", "f2"})
    assert not flat.subsystems
    assert {c.name for c in flat.components} == {"V1", "G", "f1.R1", "f1.low.R", "f1.low.G", "f2.R1", "f2.low.R", "f2.low.G"}
    assert flat.component("f1.low.R").params == {"R": "1 kOhm"}  # the outermost override wins
    assert flat.component("f2.low.R").params == {"R": "2 kOhm"}
    a, b = resolve(nominal), resolve(flat)
    assert {n: c.params for n, c in a.components.items()} == {n: c.params for n, c in b.components.items()}
    assert sorted(map(sorted, a.nodes)) == sorted(map(sorted, b.nodes))
    assert set(a.outputs) == set(b.outputs)  # the resolver may list one twice


def test_split_name_takes_the_longest_component():
    assert split_name("f1.low.R.p.v", {"f1.low.R", "f1.R1"}) == ("f1.low.R", "p.v")
    assert split_name("R1.R", {"R1"}) == ("R1", "R")
    assert split_name("brakes.R1.R", set()) == ("brakes", "R1.R")


def test_a_glob_reaches_into_one_subsystem_only():
    out = augment(load(TOP), Selection(classes=("component",), include=("f1*",)))
    assert {f.target for f in out.added} == {"f1.R1", "f1.low.R"}
    assert [s.name for s in out.netlist.subsystems] == ["f2"]  # the subsystem no fault reached stays
    assert not any("matches no component" in w for w in out.warnings)


def test_a_second_augmentation_adds_nothing_and_reaches_the_kept_subsystem():
    sel = Selection(classes=("component",), include=("f1*",))
    once = augment(load(TOP), sel).netlist
    once._source = load(TOP).source  # f2's file, as beside the nominal model
    twice = augment(once, sel)
    assert not twice.added and twice.netlist.components == once.components
    both = augment(once, Selection(classes=("component",), include=("f*",)))
    assert {f.target for f in both.added} == {"f2.R1", "f2.low.R"} and not both.netlist.subsystems


def test_faults_inside_have_their_hand_computed_effect():
    # both subsystems reached, so the model simulates in memory (a kept subsystem's file is found
    # relative to the file the model is saved to)
    sel = Selection(classes=("component", "connector"), kinds=("parametric", "open", "short_to_ground"),
                    include=("f1.*", "f2.R1"))
    aug = augment(load(TOP), sel).netlist
    mid = "f1.low.R.v"
    neutral = run(aug, {})
    assert _final(neutral, mid) == pytest.approx(_divider(R1, R_LEG_F1), abs=1e-9)
    assert _final(neutral, "f2.low.R.v") == pytest.approx(_divider(R1, R_LEG_F2), abs=1e-9)
    # equation (1), c0 = n = scale = 1: the leg doubles
    assert _final(run(aug, {"f1.low.R.R.intensity": 1}), mid) == pytest.approx(_divider(R1, 2 * R_LEG_F1), rel=1e-9)
    # R1 open: only its open conductance G_open = 1e-9 S is left, the middle falls to ~0
    opened = _final(run(aug, {"f1.R1.open.active": True}), mid)
    assert opened == pytest.approx(_divider(1e9, R_LEG_F1), rel=1e-6)
    # a short to ground at the middle: 1000 S in parallel with the leg
    short = next(f.name for f in aug.faults if f.kind == "short_to_ground" and f.target in ("f1.R1.n", "f1.low.R.p"))
    r_par = 1 / (1 / R_LEG_F1 + 1e3)
    assert _final(run(aug, {f"{short}.intensity": 1}), mid) == pytest.approx(_divider(R1, r_par), rel=1e-6)
    # the other divider is untouched by faults in f1
    assert _final(run(aug, {"f1.R1.open.active": True}), "f2.low.R.v") == pytest.approx(_divider(R1, R_LEG_F2), abs=1e-9)


def test_explicit_candidates_name_inner_components_and_ports():
    sel = Selection(classes=("component", "connector"), kinds=("parametric", "loose_contact"),
                    options=(ComponentOptions((Target("f2.low.R"), Target("f1.R1"))),
                             ConnectorOptions(two_pin=(Target("f2.R1.n"),), one_pin=())))
    out = augment(load(TOP), sel)
    assert {f.target for f in out.added} == {"f2.low.R", "f1.R1", "f2.R1.n"}
    assert not out.netlist.subsystems
    loose = next(f.name for f in out.added if f.fault_class == "connector")
    # a loose contact at intensity a: R = (R_closed + scale*a)/(1 - a) in series (G_open negligible)
    a, scale, r_closed = 0.5, 1e3, 1e-6
    r_contact = 1 / ((1 - a) / (r_closed + scale * a) + a * 1e-9)
    got = _final(run(out.netlist, {f"{loose}.intensity": a, f"{loose}.scale": scale}), "f2.low.R.v")
    assert got == pytest.approx(_divider(R1 + r_contact, R_LEG_F2), rel=1e-7)


def test_an_unknown_inner_name_is_a_located_error():
    sel = Selection(options=(ComponentOptions((Target("f1.R9", None),)),))
    with pytest.raises(InputError, match="does not have"):
        augment(load(TOP), sel)


def test_diff_shows_the_path(tmp_path):
    nominal = load(TOP)
    aug = augment(nominal, Selection(classes=("component",), kinds=("parametric",), include=("f1.R1",))).netlist
    report = build_diff(nominal, aug)
    text = render(report, "text")
    assert "f1 (divider.yaml) expanded in place: f1.R1, f1.low.R, f1.low.G" in text
    assert "f1.R1: electrical.Resistor -> faults.electrical.Resistor (parameters kept; faults: f1.R1.R)" in text


def test_cli_augment_set_and_faults_inside_a_subsystem(tmp_path):
    runner = CliRunner()
    out, scen = tmp_path / "aug.yaml", tmp_path / "scen.yaml"
    r = runner.invoke(app, ["augment", str(TOP), "--include", "f1*", "--classes", "component", "--kinds", "parametric,open",
                            "-o", str(out)])
    assert r.exit_code == 0, r.stderr
    kept = load(out).subsystems  # f2 stays a subsystem, its file named from where the model went
    assert [s.name for s in kept] == ["f2"] and (tmp_path / kept[0].file).resolve() == (TOP.parent / "divider.yaml").resolve()
    r = runner.invoke(app, ["faults", str(out)])
    assert r.exit_code == 0 and "f1.low.R.R" in r.stdout
    r = runner.invoke(app, ["set", str(out), "f1.low.R.R.intensity=1", "-o", str(scen)])
    assert r.exit_code == 0, r.stderr
    assert _final(run(load(scen), {}), "f1.low.R.v") == pytest.approx(_divider(R1, 2 * R_LEG_F1), rel=1e-9)
    # the requirement final(f1.low.R.v) > 5 holds at 6 V and 8 V; R1 open (0 V) violates it
    table = tmp_path / "sweep.csv"
    r = runner.invoke(app, ["sweep", str(out), "-j", "1", "--fault", "f1.low.R.R=0,1", "--fault", "f1.R1.open.active",
                            "-o", str(table)])
    assert r.exit_code == 0, r.stderr
    rows = [row.split(",") for row in table.read_text().splitlines()]
    head = rows[0]
    assert head[:3] == ["scenario", "f1.low.R.R.intensity", "f1.R1.open.active"]
    assert [(r[1], r[2], r[head.index("mid_above_5V.check")]) for r in rows[1:]] == \
        [("0.0", "0", "1"), ("1.0", "0", "1"), ("0.0", "1", "0")]


def test_a_fault_inside_an_imported_composed_modelica_model(tmp_path):
    """Drives.mo of the reader's tests: two inertias J on torsion springs c = 100 against a wall,
    phi(0) = 0.1; doubling d2's spring by its parametric fault gives 0.1*cos(sqrt(2c/J) t)."""
    from test_modelica_import_composed import SOURCE

    source = tmp_path / "Drives.mo"
    source.write_text(SOURCE)
    aug = augment(load(source), Selection(classes=("component",), kinds=("parametric",), include=("d2.spring",)))
    assert {f.name for f in aug.added} == {"d2.spring.c", "d2.spring.phi_rel0"} and [s.name for s in aug.netlist.subsystems] == ["d1"]
    model = rebase_files(aug.netlist, source, tmp_path / "aug.yaml")  # d1 stays a subsystem of Drives.mo
    result = run(model, {"d2.spring.c.intensity": 1.0}, outputs=["d1.inertia.phi", "d2.inertia.phi"],
                 interval=1e-3, atol=1e-12)
    for name, c, inertia in (("d1.inertia.phi", 100.0, 1.0), ("d2.inertia.phi", 200.0, 4.0)):
        closed = 0.1 * np.cos(np.sqrt(c / inertia) * result.time)
        assert np.max(np.abs(result[name] - closed)) <= 1e-4 * 0.2


@pytest.mark.parametrize("fmt", ["xml", "ssd"])
def test_an_expanded_model_survives_xml_and_ssd(fmt):
    from sra_aug.netlist.io import dumps, loads

    aug = augment(load(TOP), Selection(classes=("component", "connector"), kinds=("parametric", "open"),
                                       include=("f*",))).netlist
    back = loads(dumps(aug, fmt), fmt, f"aug.{fmt}")
    assert back.model_dump() == aug.model_dump()
