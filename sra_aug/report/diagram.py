"""A model's structure as a layered SVG diagram: components as boxes coloured by domain, nodes as dots.

The drawing is made for reading a model by eye (the studio's Model and Augmentation tabs), so it
must stay legible at 100+ components, where a force layout turns into a ball. It is a Sugiyama-
style layering of the component graph (two components are adjacent when they share a node):

1. each connected part is layered by breadth-first distance from a pseudo-peripheral component
   (the end of a longest shortest path found by two searches), so a chain reads left to right;
2. the order inside each layer is improved by barycentre sweeps, down and up, which is the
   classic heuristic for few crossings;
3. each node is a dot at the mean of its components' ports, joined to each of them; a node that
   joins many components (ground, a bus) is left out of the layering and drawn as a labelled stub
   under each of them, and a part of more than ``MAX_COLS`` layers folds into bands.

Fault elements (connector, bridge and signal faults) are filled red and components that carry a
component fault get a red outline, as in the paper's Figure 4. Every box carries ``data-component``,
``data-type`` and, for fault elements, ``class="comp fault"``, so a browser test can read them.
"""

from __future__ import annotations

from collections import deque
from html import escape

from sra_aug.netlist.model import Netlist

#: Box fill per domain (colour-blind-safe pastel set); red is kept for faults.
DOMAIN_COLOURS = {
    "electrical": "#9ec5fe",
    "translational": "#a3e4a6",
    "rotational": "#c9b3f5",
    "hydraulic": "#8fdcdc",
    "thermal": "#f7c68a",
    "signal": "#d9d9d9",
}
#: Line colour per domain: a darker shade of the box colour, so connections stand out.
DOMAIN_INK = {
    "electrical": "#2f6fbf",
    "translational": "#2e8b3e",
    "rotational": "#6a4bb8",
    "hydraulic": "#1f8f8f",
    "thermal": "#c27a1a",
    "signal": "#777777",
}
FAULT_FILL = "#e34a33"
CARRIER_STROKE = "#c0392b"
BOX_W, BOX_H, COL_GAP, ROW_GAP, MARGIN = 130, 38, 80, 22, 20
SWEEPS = 4  # barycentre sweeps (down and up); more rarely change the order
MAX_COLS = 10  # layers per band before a long part folds
HUB = 6  # a node joining more components than this is drawn as labelled stubs (ground, a bus)


def _bfs(adj: dict[str, set[str]], start: str) -> dict[str, int]:
    dist = {start: 0}
    todo = deque([start])
    while todo:
        u = todo.popleft()
        for v in sorted(adj[u]):
            if v not in dist:
                dist[v] = dist[u] + 1
                todo.append(v)
    return dist


def layers_of(adj: dict[str, set[str]]) -> list[list[list[str]]]:
    """Per connected part (largest first), its layers of component names in crossing-reduced order."""
    seen: set[str] = set()
    parts = []
    for name in adj:
        if name in seen:
            continue
        first = _bfs(adj, name)
        far = max(first, key=lambda n: (first[n], n))  # pseudo-peripheral: the far end of a long path
        dist = _bfs(adj, far)
        seen |= dist.keys()
        layers: list[list[str]] = [[] for _ in range(max(dist.values()) + 1)]
        for n in adj:  # model order as the first guess
            if n in dist:
                layers[dist[n]].append(n)
        parts.append(_order(layers, adj))
    parts.sort(key=lambda p: -sum(map(len, p)))
    return parts


def _order(layers: list[list[str]], adj: dict[str, set[str]]) -> list[list[str]]:
    """Barycentre sweeps: each layer sorted by the mean position of its neighbours in the fixed one."""
    def sweep(fixed: list[str], free: list[str]) -> list[str]:
        where = {n: i for i, n in enumerate(fixed)}
        keep = {n: i for i, n in enumerate(free)}

        def key(n: str) -> tuple[float, int]:
            near = [where[m] for m in adj[n] if m in where]
            return (sum(near) / len(near) if near else keep[n], keep[n])

        return sorted(free, key=key)

    for _ in range(SWEEPS):
        for i in range(1, len(layers)):
            layers[i] = sweep(layers[i - 1], layers[i])
        for i in range(len(layers) - 2, -1, -1):
            layers[i] = sweep(layers[i + 1], layers[i])
    return layers


def _places(parts: list[list[list[str]]]) -> tuple[dict[str, tuple[float, float]], float, float]:
    """Top-left corner of every box: layers as columns, a long part folded into bands of
    ``MAX_COLS`` columns (so a 60-layer chain reads as six rows, not one 12 000 px line)."""
    place: dict[str, tuple[float, float]] = {}
    y0, width = float(MARGIN), 0.0
    for layers in parts:
        for start in range(0, len(layers), MAX_COLS):
            band = layers[start:start + MAX_COLS]
            for col, layer in enumerate(band):
                for row, n in enumerate(layer):
                    place[n] = (MARGIN + col * (BOX_W + COL_GAP), y0 + row * (BOX_H + ROW_GAP))
            y0 += max(map(len, band)) * (BOX_H + ROW_GAP) + ROW_GAP
            width = max(width, MARGIN * 2 + len(band) * (BOX_W + COL_GAP) - COL_GAP)
    return place, width, y0 + MARGIN - ROW_GAP


def diagram_svg(netlist: Netlist, resolved=None) -> str:
    """The layered diagram of ``netlist`` as one ``<svg>`` element (resolved here unless given)."""
    if resolved is None:
        from sra_aug.netlist.resolve import resolve

        resolved = resolve(netlist)
    elements = {f.element for f in netlist.faults if f.fault_class != "component"}
    carriers = {f.element for f in netlist.faults if f.fault_class == "component"}
    names = list(resolved.components)
    adj: dict[str, set[str]] = {n: set() for n in names}
    for node in resolved.nodes:
        members = {c for c, _ in node}
        if len(members) <= HUB:  # a ground or bus node would put every component next to every other
            for c in members:
                adj[c] |= members - {c}
    place, width, height = _places(layers_of(adj))
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" class="diagram" viewBox="0 0 {width:.0f} {height:.0f}" '
           f'width="{width:.0f}" height="{height:.0f}" font-family="sans-serif" font-size="12">']
    for i, node in enumerate(resolved.nodes):
        comps = [c for c, _ in node]
        domain = resolved.components[comps[0]].type.port(node[0][1]).domain
        colour = DOMAIN_INK.get(domain, "#999")
        ports = " ".join(f"{c}.{p}" for c, p in node)
        out.append(f'<g class="node" data-node="n{i + 1}" data-domain="{domain}"><title>{escape(ports)}</title>')
        if len(set(comps)) > HUB:
            # drawn as a labelled stub under each member, as a ground or rail symbol in a schematic
            for c in dict.fromkeys(comps):
                x, y = place[c][0] + BOX_W / 2, place[c][1] + BOX_H
                out.append(f'<line x1="{x:.1f}" y1="{y:.1f}" x2="{x:.1f}" y2="{y + 8:.1f}" stroke="{colour}" '
                           f'stroke-width="2"/><text x="{x + 4:.1f}" y="{y + 16:.1f}" font-size="9" '
                           f'fill="{colour}">n{i + 1}</text>')
            out.append("</g>")
            continue
        centres = [(place[c][0] + BOX_W / 2, place[c][1] + BOX_H / 2) for c in comps]
        cx = sum(x for x, _ in centres) / len(centres)
        cy = sum(y for _, y in centres) / len(centres)
        out += [f'<line x1="{x:.1f}" y1="{y:.1f}" x2="{cx:.1f}" y2="{cy:.1f}" stroke="{colour}" '
                'stroke-width="2" stroke-opacity="0.9"/>' for x, y in centres]
        out.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="4" fill="#333"/></g>')
    for n in names:
        comp = resolved.components[n]
        x, y = place[n]
        domains = [p.domain for p in comp.type.ports]
        fill = FAULT_FILL if n in elements else DOMAIN_COLOURS.get(domains[0] if domains else "", "#eee")
        stroke, sw = (CARRIER_STROKE, 3) if n in carriers else ("#333", 1)
        cls = "comp fault" if n in elements else "comp carrier" if n in carriers else "comp"
        short = comp.type.name.rsplit(".", 1)[-1]
        ink = ' fill="white"' if n in elements else ""
        out.append(
            f'<g class="{cls}" data-component="{escape(n)}" data-type="{escape(comp.type.name)}">'
            f'<title>{escape(n)}: {escape(comp.type.name)}</title>'
            f'<rect x="{x:.0f}" y="{y:.0f}" width="{BOX_W}" height="{BOX_H}" rx="5" fill="{fill}" '
            f'stroke="{stroke}" stroke-width="{sw}"/>'
            f'<text x="{x + BOX_W / 2:.0f}" y="{y + 15:.0f}" text-anchor="middle" font-weight="bold"'
            f'{ink}>{escape(n[:18])}</text>'
            f'<text x="{x + BOX_W / 2:.0f}" y="{y + 30:.0f}" text-anchor="middle" font-size="10"'
            f'{ink}>{escape(short[:22])}</text></g>'
        )
    out.append("</svg>")
    return "\n".join(out)
