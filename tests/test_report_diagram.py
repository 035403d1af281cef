"""The layered model diagram: every component once, faults marked, BFS layers, no overlaps at 100+."""

from __future__ import annotations

import itertools
import random
from pathlib import Path

from lxml import etree

from sra_aug.netlist.io import load, loads
from sra_aug.report.diagram import FAULT_FILL, HUB, MAX_COLS, BOX_H, BOX_W, diagram_svg, layers_of
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import load_selection

ROOT = Path(__file__).resolve().parents[1]
SVG = "{http://www.w3.org/2000/svg}"


def _boxes(svg: str) -> dict[str, etree._Element]:
    doc = etree.fromstring(svg.encode())
    return {g.get("data-component"): g for g in doc.iter(f"{SVG}g") if g.get("data-component")}


def test_figure2_augmented_diagram_marks_fault_elements_and_carriers():
    nominal = load(ROOT / "examples/models/circuit_fig2.yaml")
    aug = augment(nominal, load_selection(ROOT / "examples/selections/circuit_fig2.yaml")).netlist
    boxes = _boxes(diagram_svg(aug))
    assert set(boxes) == {c.name for c in aug.components}
    faults = {n for n, g in boxes.items() if "fault" in g.get("class").split()}
    assert faults == {f.element for f in aug.faults if f.fault_class != "component"} == {"looseContact1", "shortToGround1", "short1"}
    assert {n for n, g in boxes.items() if "carrier" in g.get("class").split()} == {"R1"}
    assert all(boxes[n].find(f"{SVG}rect").get("fill") == FAULT_FILL for n in faults)
    assert boxes["R1"].find(f"{SVG}rect").get("fill") != FAULT_FILL


def _chain_layers(adj):
    (layers,) = layers_of(adj)
    return {n: i for i, layer in enumerate(layers) for n in layer}


def test_layers_are_breadth_first_from_an_end():
    chain = {f"c{i}": {f"c{j}" for j in (i - 1, i + 1) if 0 <= j < 7} for i in range(7)}
    depth = _chain_layers(chain)
    assert sorted(depth.values()) == list(range(7))  # one component per layer, end to end
    assert abs(depth["c0"] - depth["c6"]) == 6
    cycle = {f"c{i}": {f"c{(i - 1) % 6}", f"c{(i + 1) % 6}"} for i in range(6)}
    assert sorted(_chain_layers(cycle).values()) == [0, 1, 1, 2, 2, 3]


def test_neighbours_are_at_most_one_layer_apart_on_random_graphs():
    rng = random.Random(4)
    for _ in range(30):
        n = rng.randint(2, 40)
        adj = {f"c{i}": set() for i in range(n)}
        for a, b in itertools.combinations(adj, 2):
            if rng.random() < 0.12:
                adj[a].add(b)
                adj[b].add(a)
        parts = layers_of(adj)
        placed = [x for layers in parts for layer in layers for x in layer]
        assert sorted(placed) == sorted(adj)  # each exactly once
        depth = {x: i for layers in parts for i, layer in enumerate(layers) for x in layer}
        assert all(abs(depth[a] - depth[b]) <= 1 for a in adj for b in adj[a])


def _ladder(n: int) -> str:
    comps = ["  - {name: V1, type: electrical.ConstantVoltage, params: {V: 1}}", "  - {name: G, type: electrical.Ground}"]
    conns, ground = ["  - [V1.p, R1.p]"], ["V1.n", "G.p"]
    for i in range(1, n + 1):
        comps += [f"  - {{name: R{i}, type: electrical.Resistor, params: {{R: 1}}}}",
                  f"  - {{name: C{i}, type: electrical.Capacitor, params: {{C: 1e-3}}}}"]
        conns.append(f"  - [R{i}.n, C{i}.p" + (f", R{i + 1}.p]" if i < n else "]"))
        ground.append(f"C{i}.n")
    conns.append("  - [" + ", ".join(ground) + "]")
    return "sra: 1\nmodel: ladder\ncomponents:\n" + "\n".join(comps) + "\nconnections:\n" + "\n".join(conns) + "\n"


def test_a_122_component_ladder_stays_readable():
    svg = diagram_svg(loads(_ladder(60), "yaml", "ladder.yaml"))
    doc = etree.fromstring(svg.encode())
    boxes = _boxes(svg)
    assert len(boxes) == 122
    rects = [(float(g.find(f"{SVG}rect").get("x")), float(g.find(f"{SVG}rect").get("y"))) for g in boxes.values()]
    for (x1, y1), (x2, y2) in itertools.combinations(rects, 2):  # no two boxes overlap
        assert abs(x1 - x2) >= BOX_W or abs(y1 - y2) >= BOX_H
    width, height = float(doc.get("width")), float(doc.get("height"))
    assert len({x for x, _ in rects}) <= MAX_COLS  # a 60-layer chain folded into bands
    assert width < 2200 and height < 1400
    # the ground node joins 62 components: a labelled stub under each, not 62 lines to one dot
    ground = next(g for g in doc.iter(f"{SVG}g") if g.get("data-node") and len(g.findall(f"{SVG}text")) > HUB)
    assert len(ground.findall(f"{SVG}text")) == 62 and ground.find(f"{SVG}circle") is None
