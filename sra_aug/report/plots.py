"""Plots of a sweep (matplotlib, no display): effects per fault, two-fault heat maps, overlays.

* :func:`fault_effect_figure` — each requirement's result (1/0/-1) and margin over one fault's
  intensity, the other faults nominal: where the result flips and how fast the margin goes.
* :func:`heatmap_figure` — a requirement's result over a two-fault grid.
* :func:`overlay_figure` — chosen signals of several scenarios against the nominal run (the
  paper's Figure 16).

Figures are built with ``matplotlib.figure.Figure`` (no pyplot state, safe in any process) and
written atomically as PNG or SVG by :func:`save_figure`.
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from sra_aug.netlist.atomic import atomic_write_bytes
from sra_aug.sweep.evaluate import Row
from sra_aug.sweep.table import SweepTable

CHECK_LABELS = {1: "fulfilled", 0: "violated", -1: "undecided"}


def nominal_of(column: str):
    return False if column.endswith(".active") else 0.0


def _is_nominal(row: Row, columns: Sequence[str]) -> bool:
    values = dict(row.values)
    return all(values[c] == nominal_of(c) for c in columns)


@dataclass(frozen=True)
class Series:
    """One fault's single-fault rows (all other fault columns nominal), by increasing value."""

    column: str
    x: list[float]
    rows: list[Row]


def single_fault_series(table: SweepTable, column: str) -> Series:
    others = [c for c in table.columns if c != column]
    picked = sorted(
        (r for r in table.rows if _is_nominal(r, others)),
        key=lambda r: (float(dict(r.values)[column]), r.scenario),
    )
    seen, rows = set(), []
    for r in picked:
        x = float(dict(r.values)[column])
        if x not in seen:
            seen.add(x)
            rows.append(r)
    return Series(column, [float(dict(r.values)[column]) for r in rows], rows)


def fault_effect_figure(table: SweepTable, column: str):
    """Result and margin of every requirement over one fault's value."""
    from matplotlib.figure import Figure

    s = single_fault_series(table, column)
    fig = Figure(figsize=(7, 5.5), layout="constrained")
    ax_check, ax_margin = fig.subplots(2, 1, sharex=True)
    for req in table.requirements:
        checks = [r.check(req) if r.status == "ok" else -1 for r in s.rows]
        ax_check.step(s.x, checks, where="post", marker="o", label=req)
        pts = [(x, r.margin(req)) for x, r in zip(s.x, s.rows) if r.margin(req) is not None]
        if pts:
            ax_margin.plot([p[0] for p in pts], [p[1] for p in pts], marker=".", label=req)
    failed = [x for x, r in zip(s.x, s.rows) if r.status == "failed"]
    for x in failed:
        ax_check.axvline(x, color="0.6", linestyle=":", linewidth=1)
    ax_check.set_yticks([-1, 0, 1], [CHECK_LABELS[-1], CHECK_LABELS[0], CHECK_LABELS[1]])
    ax_check.set_ylim(-1.3, 1.3)
    ax_check.set_title(f"requirements over {column}" + (" (dotted: failed runs)" if failed else ""))
    ax_check.legend(loc="best", fontsize="small")
    ax_margin.axhline(0.0, color="k", linewidth=0.8)
    ax_margin.set_ylabel("margin")
    ax_margin.set_xlabel(column)
    ax_check.grid(True, alpha=0.3)
    ax_margin.grid(True, alpha=0.3)
    return fig


def grid_pairs(table: SweepTable) -> list[tuple[str, str]]:
    """Pairs of fault columns that the table covers as a full grid (the others nominal)."""
    out = []
    for i, a in enumerate(table.columns):
        for b in table.columns[i + 1 :]:
            others = [c for c in table.columns if c not in (a, b)]
            cells = {(dict(r.values)[a], dict(r.values)[b]) for r in table.rows if _is_nominal(r, others)}
            xs = {x for x, _ in cells}
            ys = {y for _, y in cells}
            if len(xs) > 1 and len(ys) > 1 and len(cells) == len(xs) * len(ys):
                out.append((a, b))
    return out


def heatmap_figure(table: SweepTable, col_x: str, col_y: str, requirement: str):
    """A requirement's result over the grid of two faults (failed runs shown as undecided)."""
    import numpy as np
    from matplotlib.colors import ListedColormap
    from matplotlib.figure import Figure

    others = [c for c in table.columns if c not in (col_x, col_y)]
    cells = {}
    for r in table.rows:
        if _is_nominal(r, others):
            v = dict(r.values)
            cells[(float(v[col_x]), float(v[col_y]))] = r.check(requirement) if r.status == "ok" else -1
    xs = sorted({x for x, _ in cells})
    ys = sorted({y for _, y in cells})
    grid = np.array([[cells[(x, y)] for x in xs] for y in ys], dtype=float)
    fig = Figure(figsize=(6, 5), layout="constrained")
    ax = fig.subplots()
    cmap = ListedColormap(["#bbbbbb", "#d62728", "#2ca02c"])
    mesh = ax.imshow(grid, origin="lower", cmap=cmap, vmin=-1.5, vmax=1.5, aspect="auto")
    ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs], rotation=90 if len(xs) > 12 else 0)
    ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
    ax.set_xlabel(col_x)
    ax.set_ylabel(col_y)
    ax.set_title(f"{requirement} over {col_x} x {col_y}")
    bar = fig.colorbar(mesh, ax=ax, ticks=[-1, 0, 1])
    bar.ax.set_yticklabels([CHECK_LABELS[-1], CHECK_LABELS[0], CHECK_LABELS[1]])
    return fig


def overlay_figure(nominal, runs: Mapping[str, object], signals: Sequence[str]):
    """Each signal of each run in ``runs`` (label -> Result) against the nominal Result."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(7, 2.6 * len(signals) + 0.6), layout="constrained")
    axes = fig.subplots(len(signals), 1, sharex=True, squeeze=False)[:, 0]
    for ax, name in zip(axes, signals):
        ax.plot(nominal.time, nominal[name], color="k", linewidth=2, label="nominal")
        for label, res in runs.items():
            ax.plot(res.time, res[name], linewidth=1.2, label=label)
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("time [s]")
    return fig


def figure_bytes(fig, fmt: str) -> bytes:
    buf = io.BytesIO()
    # fixed metadata keeps the files the same from run to run
    meta = {"Date": None} if fmt == "svg" else {"Software": None}
    fig.savefig(buf, format=fmt, dpi=110, metadata=meta)
    return buf.getvalue()


def save_figure(fig, stem: str | Path, formats: Sequence[str] = ("png", "svg")) -> list[Path]:
    """Write the figure as ``stem.<fmt>`` for each format; returns the paths written."""
    paths = []
    for fmt in formats:
        path = Path(f"{stem}.{fmt}")
        atomic_write_bytes(path, figure_bytes(fig, fmt))
        paths.append(path)
    return paths


def safe_name(text: str) -> str:
    return "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in text)


def sweep_figures(table: SweepTable) -> list[tuple[str, str, object]]:
    """Every standard figure of a sweep: (file stem, title, figure)."""
    out = []
    for column in table.columns:
        if len(single_fault_series(table, column).rows) > 1:
            out.append((f"effect_{safe_name(column)}", f"Requirements over {column}", fault_effect_figure(table, column)))
    for a, b in grid_pairs(table):
        for req in table.requirements:
            stem = f"heatmap_{safe_name(req)}_{safe_name(a)}_{safe_name(b)}"
            out.append((stem, f"{req} over {a} x {b}", heatmap_figure(table, a, b, req)))
    return out
