"""Plots of a sweep (matplotlib, no display): effects per fault, two-fault heat maps, overlays.

* :func:`fault_effect_figure` — each requirement's result (1/0/-1) and margin over one fault's
  intensity, the other faults nominal: where the result flips and how fast the margin goes.
* :func:`heatmap_figure` — a requirement's result over a two-fault grid.
* :func:`overlay_figure` — chosen signals of several scenarios against the nominal run (the
  paper's Figure 16).
* :func:`trajectory_figure` — the vehicle's path through the cones of its maneuver for several
  runs, with body outlines (the paper's Figure 15); :func:`trajectory_data` prepares what it draws.

Figures are built with ``matplotlib.figure.Figure`` (no pyplot state, safe in any process) and
written atomically as PNG or SVG by :func:`save_figure`.
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from sra_aug.atomic import atomic_write_bytes
from sra_aug.sweep.evaluate import Row
from sra_aug.sweep.table import SweepTable

CHECK_LABELS = {1: "fulfilled", 0: "violated", -1: "undecided"}


def nominal_of(column: str):
    return False if column.endswith(".active") else 0.0


def _is_nominal(row: Row, columns: Sequence[str]) -> bool:
    values = dict(row.values)
    return all(values[c] == nominal_of(c) for c in columns)


def nominal_row_of(table: SweepTable) -> Row | None:
    """The table's nominal scenario (every fault at intensity 0 or inactive), if it has one."""
    return next((r for r in table.rows if _is_nominal(r, table.columns)), None)


def scenario_label(row: Row, name: str | None = None) -> str:
    """``s000020 leakage1.intensity=1: violates displ, general`` — which run, and how it did."""
    faults = [f"{c}={float(v):g}" for c, v in row.values if v != nominal_of(c)]
    head = " ".join([name or row.scenario, *faults])
    if row.status != "ok":
        return f"{head}: failed"
    violated = [req for req, check in row.checks if check == 0]
    undecided = [req for req, check in row.checks if check == -1]
    verdict = f"violates {', '.join(violated)}" if violated else "fulfils all"
    return f"{head}: {verdict}" + (f" ({', '.join(undecided)} undecided)" if undecided else "")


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


#: Marker and dash of the k-th requirement's lines, so that lines with equal values stay apart.
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")
DASHES = ("-", "--", "-.", ":")
#: Vertical spacing of the requirements' result lines (fraction of a result step): two
#: requirements with the same results (``slip`` and ``general``) draw side by side, not one on
#: the other; the tick labels stay at the exact levels 1, 0, -1.
CHECK_SPREAD = 0.08


def line_style(k: int, n: int) -> dict:
    """Marker, dash and result-panel offset of requirement ``k`` of ``n``."""
    return {"marker": MARKERS[k % len(MARKERS)], "linestyle": DASHES[k % len(DASHES)],
            "offset": CHECK_SPREAD * (k - (n - 1) / 2)}


def fault_effect_figure(table: SweepTable, column: str):
    """Result and margin of every requirement over one fault's value.

    Each requirement has its own marker and dash, and its result line is shifted by
    :data:`CHECK_SPREAD` steps from its neighbour's, so that requirements with identical results
    remain visible (before, ``slip`` lay exactly under ``general``)."""
    from matplotlib.figure import Figure

    s = single_fault_series(table, column)
    fig = Figure(figsize=(7, 5.5), layout="constrained")
    ax_check, ax_margin = fig.subplots(2, 1, sharex=True)
    n = len(table.requirements)
    for k, req in enumerate(table.requirements):
        style = line_style(k, n)
        checks = [(r.check(req) if r.status == "ok" else -1) + style["offset"] for r in s.rows]
        ax_check.step(s.x, checks, where="post", marker=style["marker"], linestyle=style["linestyle"],
                      markersize=5, label=req)
        pts = [(x, r.margin(req)) for x, r in zip(s.x, s.rows) if r.margin(req) is not None]
        if pts:
            ax_margin.plot([p[0] for p in pts], [p[1] for p in pts], marker=style["marker"],
                           linestyle=style["linestyle"], markersize=4, label=req)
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


def signal_units(netlist, names: Sequence[str]) -> dict[str, str]:
    """The SI unit of each result signal (``C1.v``, ``mass.s``, ``short1.p.i``) from its
    component's declaration: a variable's unit, or the across/through unit of a port's domain;
    '' where none is declared (signal ports carry no unit)."""
    from sra_aug.library.domains import DOMAINS
    from sra_aug.netlist.resolve import resolve

    comps = resolve(netlist).components
    out = {}
    for name in names:
        head, _, local = name.rpartition(".")
        unit = ""
        if head in comps:  # a variable of a component
            unit = next((v.unit for v in comps[head].type.variables if v.name == local), "")
        else:  # a port variable: <component>.<port>.<var>
            comp, _, port = head.rpartition(".")
            if comp in comps:
                p = next((q for q in comps[comp].type.ports if q.name == port), None)
                d = DOMAINS[p.domain] if p is not None else None
                if d is not None and not d.is_signal:
                    unit = d.across_unit if local == d.across else d.through_unit if local == d.through else ""
        out[name] = unit
    return out


def overlay_figure(nominal, runs: Mapping[str, object], signals: Sequence[str], units: Mapping[str, str] | None = None):
    """Each signal of each run in ``runs`` (label -> Result) against the nominal Result; the axes
    are labelled ``name [unit]`` with ``units`` (see :func:`signal_units`)."""
    from matplotlib.figure import Figure

    units = units or {}
    fig = Figure(figsize=(7, 2.6 * len(signals) + 0.6), layout="constrained")
    axes = fig.subplots(len(signals), 1, sharex=True, squeeze=False)[:, 0]
    for ax, name in zip(axes, signals):
        ax.plot(nominal.time, nominal[name], color="k", linewidth=2, label="nominal")
        for label, res in runs.items():
            ax.plot(res.time, res[name], linewidth=1.2, label=label)
        ax.set_ylabel(f"{name} [{units[name]}]" if units.get(name) else name)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize="small")
    axes[-1].set_xlabel("time [s]")
    return fig


@dataclass(frozen=True)
class Cones:
    """The cone corridor and body of a model's ``driving.ConeCheck``: what a trajectory is judged by."""

    component: str
    track: str
    width: float
    offset: float
    front: float
    rear: float

    def lane_track(self):
        from sra_aug.library.driving.maneuvers import lane_track

        return lane_track(self.track, self.width, self.offset)


def cones_of(netlist) -> Cones | None:
    """The first ``driving.ConeCheck`` of the model with its SI values, or None when it has none."""
    from sra_aug.netlist.resolve import resolve

    for c in resolve(netlist).components.values():
        if c.type.name == "driving.ConeCheck":
            p = c.params
            return Cones(c.name, c.structural["track"], p["width"], p["offset"], p["front"], p["rear"])
    return None


@dataclass(frozen=True)
class Pose:
    """The body at one instant: its four corners (front-left, front-right, rear-left, rear-right)."""

    time: float
    corners: tuple[tuple[float, float], ...]
    margin: float


@dataclass(frozen=True)
class TrajectoryRun:
    """One run's path, a few body outlines along it and the pose closest to (or over) a cone row."""

    label: str
    x: object
    y: object
    poses: tuple[Pose, ...]
    worst: Pose | None


@dataclass(frozen=True)
class TrajectoryData:
    """Everything a trajectory figure draws, in metres: gates as (x_start, x_end, right, left)."""

    x_name: str
    y_name: str
    gates: tuple[tuple[float, float, float, float], ...]
    runs: tuple[TrajectoryRun, ...]


def trajectory_data(
    runs: Mapping[str, object],
    x_name: str,
    y_name: str,
    yaw_name: str | None = None,
    cones: Cones | None = None,
    pose_every: float = 10.0,
) -> TrajectoryData:
    """The paths of ``runs`` (label -> Result) and the corridor of ``cones``.

    With a yaw signal and cones, each run also gets body outlines every ``pose_every`` metres of x
    while the car is on the track, and its worst pose: the instant of the smallest corner margin
    inside the corridor (negative: a cone is hit), the same quantity the cone check computes.
    """
    import numpy as np

    from sra_aug.library.driving.checks import body_corners, corners_margin

    track = cones.lane_track() if cones is not None else None
    gates = tuple((float(g.x_start), float(g.x_end), float(g.right), float(g.left)) for g in track.gates) if track else ()
    out = []
    for label, res in runs.items():
        x, y = np.asarray(res[x_name], dtype=float), np.asarray(res[y_name], dtype=float)
        poses, worst = (), None
        if yaw_name is not None and track is not None:
            corners = body_corners(x, y, np.asarray(res[yaw_name], dtype=float), cones.front, cones.rear, cones.width)
            margin = corners_margin(track, corners)

            def pose(i: int) -> Pose:
                return Pose(float(res.time[i]), tuple((float(cx[i]), float(cy[i])) for cx, cy in corners), float(margin[i]))

            on_track = np.flatnonzero((x >= 0.0) & (x <= track.length))
            if on_track.size:
                worst = pose(int(on_track[np.argmin(margin[on_track])]))
                marks = np.arange(0.0, track.length + 1e-9, pose_every)
                picked = sorted({int(on_track[np.argmin(np.abs(x[on_track] - m))]) for m in marks})
                poses = tuple(pose(i) for i in picked)
        out.append(TrajectoryRun(label, x, y, poses, worst))
    return TrajectoryData(x_name, y_name, gates, tuple(out))


def trajectory_figure(data: TrajectoryData):
    """Paths through the cones, body outlines, and each run's worst pose drawn bold."""
    import numpy as np
    from matplotlib.figure import Figure
    from matplotlib.patches import Polygon

    fig = Figure(figsize=(12, 4.2), layout="constrained")
    ax = fig.subplots()
    for i, (x0, x1, right, left) in enumerate(data.gates):
        # cones about every 3 m along each row, as the standard lays them out
        xs = np.linspace(x0, x1, max(2, int(np.ceil((x1 - x0) / 3.0)) + 1))
        for y in (right, left):
            ax.plot([x0, x1], [y, y], color="#ff7f0e", linewidth=0.6, alpha=0.6)
            ax.plot(xs, np.full_like(xs, y), linestyle="none", marker="^", markersize=5, color="#ff7f0e",
                    label="cones" if i == 0 and y == right else None)
    colours = ["k", "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#8c564b"]
    for i, run in enumerate(data.runs):
        colour = colours[i % len(colours)]
        ax.plot(run.x, run.y, color=colour, linewidth=1.6, label=run.label)
        order = (0, 1, 3, 2)  # corners in order around the body
        for pose in run.poses:
            ax.add_patch(Polygon([pose.corners[k] for k in order], closed=True, fill=False, edgecolor=colour,
                                 linewidth=0.5, alpha=0.5))
        if run.worst is not None:
            ax.add_patch(Polygon([run.worst.corners[k] for k in order], closed=True, fill=False, edgecolor=colour,
                                 linewidth=2.0))
    if data.gates:
        ax.set_xlim(min(g[0] for g in data.gates) - 10.0, max(g[1] for g in data.gates) + 10.0)
    ax.set_xlabel(f"{data.x_name} [m]")
    ax.set_ylabel(f"{data.y_name} [m]")
    ax.set_title("trajectory through the cones (bold outline: each run's closest approach to a cone row)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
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
