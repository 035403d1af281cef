"""The model diff: what an augmentation changed, read from the change log and the fault records.

Provenance is kept, not reconstructed: every entry comes from a ``changes:`` record the editor
wrote, joined with the fault record of the element it placed. The nominal model is the baseline:
its own change log must be a prefix of the augmented one (so only the new edits are reported), and
it tells whether a replaced component kept its parameters.

Formats: ``text`` and ``md`` for people, ``json`` for tools, ``html`` for a self-contained page
that draws the structure before and after (matplotlib, inline SVG), fault elements highlighted
as in the paper's Figure 4.
"""

from __future__ import annotations

import io
import json
from collections import Counter
from dataclasses import asdict, dataclass, field
from html import escape
from typing import Any, Literal

from sra_aug.errors import InputError
from sra_aug.netlist.model import Change, Fault, Netlist

Format = Literal["text", "md", "html", "json"]
FORMATS: tuple[str, ...] = ("text", "md", "html", "json")

#: Section titles, in report order, keyed by change op (signal faults are split out of inserts).
_SECTIONS = {
    "expand_subsystem": "Subsystems expanded to place faults inside them",
    "replace_component": "Components replaced by fault-augmented counterparts",
    "insert_between": "Connections split by connector faults",
    "signal": "Signal faults inserted",
    "attach": "Faults attached to nodes",
    "add_bridge": "Bridges added",
    "other": "Other edits",
}

#: Drawings of larger models would be unreadable; the page says so instead.
MAX_DRAWN_NODES = 400


@dataclass
class Entry:
    """One reported change: a one-line description and the faults it carries."""

    op: str
    rule: str | None
    target: str
    text: str
    faults: list[str] = field(default_factory=list)


@dataclass
class DiffReport:
    """The new edits and faults of an augmented model relative to its nominal model."""

    nominal: str
    augmented: str
    sections: dict[str, list[Entry]]
    faults: list[Fault]

    def counts(self) -> dict[str, dict[str, int]]:
        return {
            "edits": {k: len(v) for k, v in self.sections.items() if v},
            "faults_by_class": dict(sorted(Counter(f.fault_class for f in self.faults).items())),
            "faults_by_domain": dict(sorted(Counter(f.domain for f in self.faults).items())),
        }

    def to_json(self) -> dict[str, Any]:
        return {
            "nominal": self.nominal,
            "augmented": self.augmented,
            "counts": self.counts(),
            "sections": {k: [asdict(e) for e in v] for k, v in self.sections.items() if v},
            "faults": [f.model_dump(by_alias=True, exclude_none=True) for f in self.faults],
        }


def build_diff(nominal: Netlist, augmented: Netlist) -> DiffReport:
    """Compare an augmented model with the nominal one it was made from."""
    check_derived(nominal, augmented)
    base = len(nominal.changes)
    known = {f.name for f in nominal.faults}
    new_faults = [f for f in augmented.faults if f.name not in known]
    by_element: dict[str, list[Fault]] = {}
    for f in new_faults:
        by_element.setdefault(f.element, []).append(f)
    nominal_params = {c.name: c.params for c in nominal.components}
    for change in augmented.changes[base:]:  # inner components of expanded subsystems, as nominal
        if change.op == "expand_subsystem":
            nominal_params.update({n: c.get("params", {}) for n, c in (change.after or {}).get("components", {}).items()})
    augmented_params = {c.name: c.params for c in augmented.components}
    sections: dict[str, list[Entry]] = {k: [] for k in _SECTIONS}
    for change in augmented.changes[base:]:
        key, entry = _entry(change, by_element, nominal_params, augmented_params)
        sections[key].append(entry)
    return DiffReport(nominal.model, augmented.model, sections, new_faults)


def check_derived(nominal: Netlist, augmented: Netlist) -> None:
    """InputError, located in the nominal file, unless ``augmented`` was made from ``nominal``:
    its change log continues the nominal's, it keeps the model's name, and every nominal component
    is still there with its type (or with the fault counterpart a logged replacement gave it)."""
    def where(path: tuple):
        return nominal.source.lookup(path) if nominal.source is not None else None

    base = len(nominal.changes)
    if augmented.changes[:base] != nominal.changes:
        first = next(i for i, c in enumerate(nominal.changes) if i >= len(augmented.changes) or augmented.changes[i] != c)
        raise InputError(f"model {augmented.model!r} was not augmented from this one: its change log does not "
                         f"continue this model's (change {first + 1} differs)", where(("changes", first)))
    if augmented.model != nominal.model:
        raise InputError(f"model {augmented.model!r} was not augmented from this one ({nominal.model!r}): "
                         "an augmentation keeps the model's name", where(("model",)))
    replaced = {c.target: (c.before or {}).get("type") for c in augmented.changes[base:] if c.op == "replace_component"}
    types = {c.name: c.type for c in augmented.components}
    for i, comp in enumerate(nominal.components):
        now = types.get(comp.name)
        if now != comp.type and (now is None or replaced.get(comp.name) != comp.type):
            raise InputError(f"model {augmented.model!r} was not augmented from this one: its component "
                                 f"{comp.name!r} is {types.get(comp.name, 'missing')}, not {comp.type}",
                                 where(("components", i)))


def _faults_of(element: str, by_element: dict[str, list[Fault]]) -> list[Fault]:
    return by_element.get(element, [])


def _entry(change: Change, by_element, nominal_params, augmented_params) -> tuple[str, Entry]:
    after = change.after or {}
    before = change.before or {}
    element = after.get("element", "")
    faults = _faults_of(element, by_element)
    names = [f.name for f in faults]
    kinds = ", ".join(sorted({f.kind for f in faults})) or "fault element"
    op = change.op
    if op == "replace_component":
        comp = change.target
        faults = _faults_of(comp, by_element)
        old, new = nominal_params.get(comp), augmented_params.get(comp)
        kept = "parameters kept" if old is not None and old == new else f"parameters {old} -> {new}"
        listed = ", ".join(f.name for f in faults) or "none yet"
        text = f"{comp}: {before.get('type')} -> {after.get('type')} ({kept}; faults: {listed})"
        return op, Entry(op, change.rule, comp, text, [f.name for f in faults])
    if op == "expand_subsystem":
        inner = ", ".join((after.get("components") or {})) or "none"
        text = f"{change.target} ({before.get('file')}) expanded in place: {inner}"
        return op, Entry(op, change.rule, change.target, text, [])
    if op == "insert_between":
        key = "signal" if any(f.fault_class == "signal" for f in faults) else op
        text = (f"{change.target} split off node [{', '.join(before.get('node', []))}] by "
                f"{kinds} {element} ({after.get('type')})")
        return key, Entry(op, change.rule, change.target, text, names)
    if op == "attach":
        text = f"node [{', '.join(before.get('node', []))}]: {kinds} {element} ({after.get('type')}) attached"
        return op, Entry(op, change.rule, change.target, text, names)
    if op == "add_bridge":
        a, b = before.get("nodes", [[], []])
        text = f"{kinds} {element} ({after.get('type')}) between node [{', '.join(a)}] and node [{', '.join(b)}]"
        return op, Entry(op, change.rule, change.target, text, names)
    text = f"{op} {change.target}: {before or '-'} -> {after or '-'}"
    return "other", Entry(op, change.rule, change.target, text, names)


# rendering --------------------------------------------------------------------------------------
def render(report: DiffReport, fmt: Format, nominal: Netlist | None = None, augmented: Netlist | None = None) -> str:
    """The report as text, markdown, JSON or a self-contained HTML page (which draws the models)."""
    if fmt == "json":
        return json.dumps(report.to_json(), indent=2) + "\n"
    if fmt == "text":
        return _text(report)
    if fmt == "md":
        return _markdown(report)
    if fmt == "html":
        return _page(report, nominal, augmented)
    raise InputError(f"unknown diff format {fmt!r} (known: {', '.join(FORMATS)})")


def _summary_line(report: DiffReport) -> str:
    c = report.counts()
    classes = ", ".join(f"{n} {k}" for k, n in c["faults_by_class"].items()) or "none"
    domains = ", ".join(f"{n} {k}" for k, n in c["faults_by_domain"].items()) or "none"
    return f"{len(report.faults)} faults added (by class: {classes}; by domain: {domains})"


def _text(report: DiffReport) -> str:
    lines = [f"{report.nominal} -> {report.augmented}: {_summary_line(report)}"]
    for key, title in _SECTIONS.items():
        entries = report.sections[key]
        if entries:
            lines += ["", f"{title} ({len(entries)}):"]
            lines += [f"  {e.text}" + (f"  [rule {e.rule}]" if e.rule else "") for e in entries]
    return "\n".join(lines) + "\n"


def _markdown(report: DiffReport) -> str:
    lines = [f"# Model diff: {report.nominal} -> {report.augmented}", "", _summary_line(report)]
    for key, title in _SECTIONS.items():
        entries = report.sections[key]
        if entries:
            lines += ["", f"## {title} ({len(entries)})", ""]
            lines += [f"- {_md_escape(e.text)}" + (f" *(rule `{e.rule}`)*" if e.rule else "") for e in entries]
    lines += ["", "## Faults", "", "| name | class | kind | domain | target | element |", "|---|---|---|---|---|---|"]
    lines += [f"| {f.name} | {f.fault_class} | {f.kind} | {f.domain} | {_md_escape(f.target)} | {f.element} |"
              for f in report.faults]
    return "\n".join(lines) + "\n"


def _md_escape(text: str) -> str:
    return text.replace("|", "\\|").replace("*", "\\*").replace("_", "\\_")


def html_fragment(report: DiffReport) -> str:
    """The sections and the fault table as an HTML fragment (for embedding in other reports)."""
    parts = [f"<p>{escape(_summary_line(report))}</p>"]
    for key, title in _SECTIONS.items():
        entries = report.sections[key]
        if entries:
            items = "".join(f"<li>{escape(e.text)}</li>" for e in entries)
            parts.append(f"<h3>{escape(title)} ({len(entries)})</h3><ul>{items}</ul>")
    rows = "".join(
        "<tr>" + "".join(f"<td>{escape(str(v))}</td>" for v in (f.name, f.fault_class, f.kind, f.domain, f.target,
                                                                  f.element)) + "</tr>"
        for f in report.faults
    )
    head = "".join(f"<th>{h}</th>" for h in ("name", "class", "kind", "domain", "target", "element"))
    parts.append(f"<h3>Faults</h3><table><tr>{head}</tr>{rows}</table>")
    return "\n".join(parts)


def diff_section(nominal: Netlist, augmented: Netlist) -> str:
    """The model diff of a sweep report: both structures drawn side by side, then the changes.
    A nominal model the augmented one was not made from is refused (by :func:`build_diff`)."""
    changes = build_diff(nominal, augmented)
    before, after = draw_structures(nominal, augmented)
    return (
        f"<div style='display:flex;flex-wrap:wrap;gap:1em'><figure style='flex:1 1 500px'>{before}"
        f"<figcaption>before</figcaption></figure><figure style='flex:1 1 500px'>{after}"
        f"<figcaption>after (faults in red)</figcaption></figure></div>{html_fragment(changes)}"
    )


_STYLE = """body{font-family:system-ui,sans-serif;margin:2em;max-width:1400px;color:#222}
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}
th{background:#f0f0f0}.drawings{display:flex;flex-wrap:wrap;gap:1em}.drawings figure{margin:0;flex:1 1 600px}
.drawings svg{width:100%;height:auto;border:1px solid #ddd}"""


def _page(report: DiffReport, nominal: Netlist | None, augmented: Netlist | None) -> str:
    drawings = ""
    if nominal is not None and augmented is not None:
        before, after = draw_structures(nominal, augmented)
        drawings = (
            "<div class='drawings'>"
            f"<figure>{before}<figcaption>before: {escape(report.nominal)}</figcaption></figure>"
            f"<figure>{after}<figcaption>after: {escape(report.augmented)} (faults in red, "
            "fault-augmented components in orange)</figcaption></figure></div>"
        )
    title = f"Model diff: {escape(report.nominal)} -> {escape(report.augmented)}"
    return (f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>{title}</title>"
            f"<style>{_STYLE}</style></head><body><h1>{title}</h1>{drawings}{html_fragment(report)}"
            "</body></html>\n")


def draw_structures(nominal: Netlist, augmented: Netlist) -> tuple[str, str]:
    """Inline SVG drawings of both models, the nominal components at the same places in both."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import networkx as nx

    matplotlib.rcParams["svg.hashsalt"] = "sra-diff"  # stable element ids: same models, same bytes
    g_before, g_after = _structure(nominal), _structure(augmented)
    if max(len(g_before), len(g_after)) > MAX_DRAWN_NODES:
        note = f"<p>(structure of {len(g_after)} nodes: too large to draw)</p>"
        return note, note
    # lay out the augmented model; the nominal one reuses its component places, nets at the middle
    pos_after = nx.spring_layout(g_after, seed=7) if len(g_after) else {}
    pos_before = {n: pos_after[n] for n in g_before if n[0] == "c" and n in pos_after}
    for n in g_before:
        if n not in pos_before:
            near = [pos_after[m] for m in g_before[n] if m in pos_after]
            pos_before[n] = sum(near) / len(near) if near else (0.0, 0.0)
    out = []
    for model, graph, pos in ((nominal, g_before, pos_before), (augmented, g_after, pos_after)):
        elements = {f.element for f in model.faults if f.fault_class != "component"}
        carriers = {f.element for f in model.faults if f.fault_class == "component"}
        fig, ax = plt.subplots(figsize=(7, 5.5))
        ax.set_axis_off()
        nx.draw_networkx_edges(graph, pos, ax=ax, edge_color="#888", width=1.0)
        nets = [n for n in graph if n[0] == "n"]
        nx.draw_networkx_nodes(graph, pos, nodelist=nets, node_size=12, node_color="#222", ax=ax)
        for group, color in (
            ([n for n in graph if n[0] == "c" and n[1] not in elements | carriers], "#9ec5fe"),
            ([n for n in graph if n[0] == "c" and n[1] in carriers], "#fdb863"),
            ([n for n in graph if n[0] == "c" and n[1] in elements], "#e34a33"),
        ):
            nx.draw_networkx_nodes(graph, pos, nodelist=group, node_shape="s", node_size=260, node_color=color, ax=ax)
        labels = {n: n[1] for n in graph if n[0] == "c"}
        nx.draw_networkx_labels(graph, pos, labels=labels, font_size=7, ax=ax)
        buf = io.StringIO()
        fig.savefig(buf, format="svg", bbox_inches="tight", metadata={"Date": None})
        plt.close(fig)
        svg = buf.getvalue()
        out.append(svg[svg.index("<svg"):])
    return out[0], out[1]


def _structure(netlist: Netlist):
    """A drawing graph: components ("c", name) joined to connections ("n", i)."""
    import networkx as nx

    g = nx.Graph()
    for c in netlist.components:
        g.add_node(("c", c.name))
    for i, conn in enumerate(netlist.connections):
        for ref in conn:
            comp = ref.rpartition(".")[0]
            if ("c", comp) in g:
                g.add_edge(("c", comp), ("n", i))
    return g
