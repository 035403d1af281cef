"""One self-contained HTML page for a sweep: summary, plots, thresholds, FMEA draft, table, diff.

Nothing is fetched from the network: the styles are inline and the plots are embedded as
base64 PNG, so the file can be mailed or archived as it is. All text from the model and the
table is HTML-escaped.
"""

from __future__ import annotations

import base64
from collections.abc import Sequence
from html import escape
from pathlib import Path

from sra_aug.report.fmea import FmeaLine
from sra_aug.sweep.table import SweepTable, format_value
from sra_aug.sweep.threshold import Threshold, thresholds_beside

_STYLE = """
body{font-family:system-ui,sans-serif;margin:2em;max-width:1200px;color:#222}
table{border-collapse:collapse;font-size:13px;margin:1em 0}
th,td{border:1px solid #ccc;padding:2px 6px;text-align:right}
th{background:#f0f0f0} td.t{text-align:left}
.c1{background:#d8f0d8}.c0{background:#f6d0d0}.cu{background:#e4e4e4}
img{max-width:100%;border:1px solid #ddd;margin:.5em 0}
.diff{overflow:auto;border:1px solid #ccc;padding:.5em}
"""


def _cell(value, cls: str = "") -> str:
    text = value if isinstance(value, str) else format_value(value)
    return f'<td class="{cls}">{escape(text)}</td>' if cls else f"<td>{escape(text)}</td>"


def _check_class(v: int, status: str) -> str:
    if status == "failed" or v == -1:
        return "cu"
    return "c1" if v == 1 else "c0"


def _table_html(table: SweepTable) -> str:
    head = "".join(f"<th>{escape(h)}</th>" for h in table.header())
    body = []
    for row, rec in zip(table.rows, table.records()):
        n = len(table.columns) + 1
        k = len(table.requirements)
        cells = [_cell(rec[0], "t"), *(_cell(v) for v in rec[1:n])]
        cells += [_cell(v, _check_class(v, row.status)) for v in rec[n : n + k]]
        cells += [_cell(v) for v in rec[n + k : n + 2 * k]]
        cells += [_cell(row.status, "t"), _cell(row.reason, "t")]
        body.append("<tr>" + "".join(cells) + "</tr>")
    return f"<table><tr>{head}</tr>{''.join(body)}</table>"


def _thresholds_html(thresholds: Sequence[Threshold]) -> str:
    head = "".join(f"<th>{h}</th>" for h in ("fault", "requirement", "becomes", "at intensity", "bracket", "below", "above", "runs", "reused"))
    rows = []
    for t in thresholds:
        crit = "no flip in range" if t.critical is None else f"{t.critical:.6g}"
        rows.append(
            "<tr>" + _cell(t.fault, "t") + _cell(t.requirement, "t") + _cell(t.becomes or "-", "t") + _cell(crit)
            + _cell(f"[{t.lower:.6g}, {t.upper:.6g}]") + _cell(t.below) + _cell(t.above)
            + _cell(str(t.runs)) + _cell(str(t.reused)) + "</tr>"
        )
    return f"<table><tr>{head}</tr>{''.join(rows)}</table>"


def _fmea_html(lines: Sequence[FmeaLine]) -> str:
    head = "".join(f"<th>{h}</th>" for h in ("fault", "kind", "target", "requirement", "violated from", "undecided from", "failed from", "largest margin loss"))
    rows = [
        "<tr>" + _cell(ln.fault, "t") + _cell(ln.kind, "t") + _cell(ln.target, "t")
        + _cell(ln.requirement or "none violated", "t") + _cell(ln.violated_from) + _cell(ln.undecided_from)
        + _cell(ln.failed_from) + _cell(ln.largest_margin_loss) + "</tr>"
        for ln in lines
    ]
    return f"<table><tr>{head}</tr>{''.join(rows)}</table>"


def html_report(
    title: str,
    table: SweepTable,
    manifest: dict,
    *,
    images: Sequence[tuple[str, bytes]] = (),
    thresholds: Sequence[Threshold] = (),
    fmea: Sequence[FmeaLine] = (),
    diff_html: str | None = None,
) -> str:
    """The report page. ``images`` are (caption, PNG bytes); ``diff_html`` is a model diff fragment."""
    failed = sum(r.status == "failed" for r in table.rows)
    violated = {req: sum(r.status == "ok" and r.check(req) == 0 for r in table.rows) for req in table.requirements}
    model = manifest.get("model", {})
    plan = manifest.get("plan", {})
    summary = [
        f"<li>model <b>{escape(str(model.get('name', '')))}</b> (hash {escape(str(model.get('digest', ''))[:16])})</li>",
        f"<li>plan: {escape(str(plan.get('mode', '')))}, {len(table.rows)} scenarios, {failed} failed runs"
        + (f", seed {escape(str(plan.get('seed')))}" if plan.get("seed") is not None else "") + "</li>",
        "<li>violations: " + ", ".join(f"{escape(req)} in {n} scenarios" for req, n in violated.items()) + "</li>",
        f"<li>sra {escape(str(manifest.get('version', '')))}</li>",
    ]
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>",
        f"<title>{escape(title)}</title><style>{_STYLE}</style></head><body>",
        f"<h1>{escape(title)}</h1><ul>{''.join(summary)}</ul>",
    ]
    if images:
        parts.append("<h2>Plots</h2>")
        for caption, png in images:
            data = base64.b64encode(png).decode("ascii")
            parts.append(f"<figure><img alt='{escape(caption)}' src='data:image/png;base64,{data}'><figcaption>{escape(caption)}</figcaption></figure>")
    if thresholds:
        parts.append("<h2>Critical intensities</h2>" + _thresholds_html(thresholds))
    if fmea:
        parts.append("<h2>FMEA draft</h2>" + _fmea_html(fmea))
    parts.append("<h2>Sweep table</h2>" + _table_html(table))
    if diff_html:
        parts.append(f"<h2>Model changes</h2><div class='diff'>{diff_html}</div>")
    parts.append("</body></html>\n")
    return "".join(parts)


def sweep_report(sweep_table: Path, table: SweepTable, manifest: dict, nominal: Path | None = None) -> str:
    """The `sra report` page of a sweep table (read with its manifest): plots, thresholds, FMEA
    draft, table, and with ``nominal`` the model diff (also served by `sra studio`)."""
    from sra_aug.report.fmea import fmea_lines
    from sra_aug.report.plots import figure_bytes, sweep_figures

    diff_html = None
    if nominal is not None:
        from sra_aug.netlist.io import load
        from sra_aug.report.diff import diff_section
        from sra_aug.sweep.rerun import sweep_model

        diff_html = diff_section(load(nominal), load(sweep_model(sweep_table, manifest, "the diff")))
    images = [(title, figure_bytes(fig, "png")) for _stem, title, fig in sweep_figures(table)]
    return html_report(
        f"Fault sweep of {manifest.get('model', {}).get('name', sweep_table.stem)}",
        table,
        manifest,
        images=images,
        thresholds=thresholds_beside(sweep_table),
        fmea=fmea_lines(table, manifest.get("model", {}).get("faults")),
        diff_html=diff_html,
    )
