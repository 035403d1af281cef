"""Maneuver geometry: ISO test tracks, user tracks from points, cone corridors and speed profiles.

Coordinates: ``x`` along the track from its entry, ``y`` to the left, both in metres. A lane-change
track is a sequence of coned lanes (*gates*, each with a right and a left bound) and a desired path
that joins the lane centres by sine-ramp S-curves::

    y(x) = y_0 + sum_i dy_i * h(t_i),  t_i = clip((x - x0_i) / L_i, 0, 1),  h(t) = t - sin(2*pi*t)/(2*pi)

``h`` has zero slope and zero curvature at both ends, so the path, its heading and its curvature
are continuous and the driver's anticipatory steering never jumps. All lengths, widths and the
functions below accept numbers or symbolic expressions (a vehicle width given as a parameter).

ISO 3888-1 (severe double lane change): sections of 15 / 30 / 25 / 25 / 15 / 15 m; lanes 1, 3 and
5-6 are 1.1*w + 0.25, 1.2*w + 0.25 and 1.3*w + 0.25 m wide for vehicle width ``w``. The 3.5 m
lateral offset is taken between the right-hand cone rows of lane 1 and lane 3; lane 5-6 shares
its right-hand cone row with lane 1 (the car returns to its original lane).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from sra_aug.library.driving import ops


@dataclass(frozen=True)
class Gate:
    """A coned lane: the corridor ``right <= y <= left`` for ``x_start <= x <= x_end``."""

    x_start: float
    x_end: float
    right: object
    left: object

    @property
    def width(self):
        return self.left - self.right

    @property
    def centre(self):
        return 0.5 * (self.left + self.right)


RAMPS = ("sine", "cosine")


@dataclass(frozen=True)
class Transition:
    """An S-curve of the desired path from ``y`` to ``y + dy`` over ``x_start .. x_start + length``.

    ``ramp``: ``sine`` is ``h(t) = t - sin(2*pi*t)/(2*pi)`` (zero slope and curvature at both ends);
    ``cosine`` the half-cosine ``h(t) = (1 - cos(pi*t))/2`` (zero slope at the ends, but the
    curvature jumps there: the ramp of the CommonRoad reference case).
    """

    x_start: float
    length: float
    dy: object
    ramp: str = "sine"

    def shape(self, t):
        """(h, dh/dt, d2h/dt2) at the phase ``t`` in [0, 1]."""
        if self.ramp == "cosine":
            inside = ops.clip(1e3 * t, 0.0, 1.0) * ops.clip(1e3 * (1.0 - t), 0.0, 1.0)
            return (0.5 * (1.0 - ops.cos(math.pi * t)), 0.5 * math.pi * ops.sin(math.pi * t),
                    0.5 * math.pi**2 * ops.cos(math.pi * t) * inside)
        w = 2.0 * math.pi * t
        return t - ops.sin(w) / (2.0 * math.pi), 1.0 - ops.cos(w), 2.0 * math.pi * ops.sin(w)


@dataclass(frozen=True)
class LaneTrack:
    """A track whose desired path is ``y(x)``: lane changes, straights and user tracks."""

    name: str
    length: float
    y_start: object
    transitions: tuple[Transition, ...]
    gates: tuple[Gate, ...] = ()

    def _phases(self, x):
        return [(tr, ops.clip((x - tr.x_start) / tr.length, 0.0, 1.0)) for tr in self.transitions]

    def y(self, x):
        """Lateral position of the desired path [m]."""
        out = self.y_start
        for tr, t in self._phases(x):
            out = out + tr.dy * tr.shape(t)[0]
        return out

    def slope(self, x):
        """dy/dx of the desired path."""
        out = 0.0 * x
        for tr, t in self._phases(x):
            out = out + tr.dy / tr.length * tr.shape(t)[1]
        return out

    def second(self, x):
        """d2y/dx2 of the desired path [1/m]."""
        out = 0.0 * x
        for tr, t in self._phases(x):
            out = out + tr.dy / tr.length**2 * tr.shape(t)[2]
        return out

    def heading(self, x):
        """Heading angle of the desired path [rad] (0 along +x)."""
        return ops.atan(self.slope(x))

    def curvature(self, x):
        """Signed curvature of the desired path [1/m] (positive turning left)."""
        s = self.slope(x)
        return self.second(x) / (1.0 + s * s) ** 1.5


def _lane_change(name: str, sections: tuple[float, ...], lanes: tuple[tuple[object, object], ...], blend,
                 ramp: str = "sine") -> LaneTrack:
    """Lanes (right, left) at sections 0, 2, 4, ... with S-curves across the odd sections.

    Each S-curve starts ``blend`` metres before its section and ends ``blend`` metres after it:
    a driver cuts into the lanes rather than changing lane only between the cones.
    """
    starts = [0.0]
    for length in sections:
        starts.append(starts[-1] + length)
    gates = []
    transitions = []
    for k, (right, left) in enumerate(lanes):
        i = 2 * k
        end = starts[-1] if k == len(lanes) - 1 else starts[i + 1]
        gates.append(Gate(starts[i], end, right, left))
    for k in range(len(gates) - 1):
        x0 = starts[2 * k + 1] - blend
        length = sections[2 * k + 1] + 2.0 * blend
        transitions.append(Transition(x0, length, gates[k + 1].centre - gates[k].centre, ramp))
    return LaneTrack(name, starts[-1], gates[0].centre, tuple(transitions), tuple(gates))


def iso3888_1(width, offset=3.5, blend=8.0, ramp="sine") -> LaneTrack:
    """ISO 3888-1 severe double lane change for a vehicle of width ``width`` [m].

    With ``blend = 5`` and ``ramp = "cosine"`` the lane centres are joined by half-cosine ramps over
    x = 10 ... 50 m and 65 ... 100 m (the CommonRoad reference case).
    """
    w1, w3, w5 = 1.1 * width + 0.25, 1.2 * width + 0.25, 1.3 * width + 0.25
    r1 = -0.5 * w1  # lane 1 is centred on y = 0
    lanes = ((r1, r1 + w1), (r1 + offset, r1 + offset + w3), (r1, r1 + w5))
    return _lane_change("iso3888-1", (15.0, 30.0, 25.0, 25.0, 30.0), lanes, blend, ramp)


def iso3888_2(width, blend=3.0, ramp="sine") -> LaneTrack:
    """ISO 3888-2 obstacle avoidance for a vehicle of width ``width`` [m].

    Sections 12 / 13.5 / 11 / 12.5 / 12 m (61 m in all); lane 1 is 1.1*w + 0.25 wide, lane 3
    w + 1 and lane 5 1.3*w + 0.25 but at least 3 m. Lane 3's right-hand row lies 1 m to the left
    of lane 1's left-hand row; lane 5 shares its right-hand row with lane 1.
    """
    w1, w3 = 1.1 * width + 0.25, width + 1.0
    w5 = ops.maximum(1.3 * width + 0.25, 3.0)
    r1 = -0.5 * w1
    r3 = r1 + w1 + 1.0
    lanes = ((r1, r1 + w1), (r3, r3 + w3), (r1, r1 + w5))
    return _lane_change("iso3888-2", (12.0, 13.5, 11.0, 12.5, 12.0), lanes, blend, ramp)


def straight(length=200.0) -> LaneTrack:
    """A straight track along y = 0 (for stopping and straight-line tests)."""
    return LaneTrack("straight", length, 0.0, ())


def from_points(points, name: str = "points") -> LaneTrack:
    """A user track through ``(x, y)`` points with increasing x, joined by S-curves.

    Each pair of neighbouring points becomes one S-curve (zero slope at every point), so the
    points are the places where the path is parallel to the x axis, e.g. lane centres.
    """
    pts = [(float(x), float(y)) for x, y in points]
    if len(pts) < 2:
        raise ValueError("a track needs at least two points")
    for (x0, _), (x1, _) in zip(pts, pts[1:]):
        if not x1 > x0:
            raise ValueError(f"track points must have increasing x (got {x0:g} then {x1:g})")
    transitions = tuple(
        Transition(x0, x1 - x0, y1 - y0) for (x0, y0), (x1, y1) in zip(pts, pts[1:]) if y1 != y0
    )
    return LaneTrack(name, pts[-1][0] - pts[0][0], pts[0][1], transitions)


@dataclass(frozen=True)
class CircleTrack:
    """ISO 4138 steady-state circular driving: a circle of ``radius``, driven counter-clockwise,
    entered at the origin heading along +x (centre at (0, radius))."""

    radius: object
    name: str = "iso4138"

    def errors(self, x, y, yaw):
        """(lateral offset [m], positive left of the path; heading error sin and cos)."""
        dx, dy = x, y - self.radius
        d = ops.sqrt(dx * dx + dy * dy)
        tx, ty = -dy / d, dx / d  # unit tangent, counter-clockwise
        hx, hy = ops.cos(yaw), ops.sin(yaw)
        return self.radius - d, tx * hy - ty * hx, tx * hx + ty * hy

    def point_ahead(self, x, y, distance):
        """The point of the circle ``distance`` metres (of arc) ahead of the vehicle's projection."""
        dx, dy = x, y - self.radius
        d = ops.sqrt(dx * dx + dy * dy)
        c, s = dx / d, dy / d
        a = distance / self.radius
        ca, sa = ops.cos(a), ops.sin(a)
        return self.radius * (c * ca - s * sa), self.radius + self.radius * (s * ca + c * sa)


@dataclass(frozen=True)
class TableTrack:
    """A user track given as a table of (x, y) rows, joined by straight lines.

    ``lookup(x)`` and ``slope(x)`` interpolate the table: numerically with :func:`table_track`,
    symbolically (``expr.table``) inside a driver's equations. A polyline has no curvature, so a
    driver follows it on feedback and preview alone; give dense rows for a smooth path.
    """

    lookup: Callable
    slope: Callable
    name: str = "table"

    def y(self, x):
        return self.lookup(x)

    def heading(self, x):
        return ops.atan(self.slope(x))

    def curvature(self, x):
        return 0.0 * x


def table_track(rows) -> TableTrack:
    """A :class:`TableTrack` of numeric rows (x increasing), for analysis and plots."""
    import numpy as np  # here, not at import: registering the library must not pay for numpy

    xs, ys = (np.asarray(c, dtype=float) for c in zip(*rows))
    if len(xs) < 2 or np.any(np.diff(xs) <= 0):
        raise ValueError("a track table needs at least two rows with increasing x")
    k = np.diff(ys) / np.diff(xs)

    def slope(x):
        return k[np.clip(np.searchsorted(xs, x, side="right") - 1, 0, len(k) - 1)] * ((x >= xs[0]) & (x <= xs[-1]))

    return TableTrack(lambda x: np.interp(x, xs, ys), slope)


LANE_TRACKS = ("iso3888-1", "iso3888-2", "straight")


def lane_track(kind: str, width=1.61, offset=3.5, blend=8.0, ramp="sine") -> LaneTrack:
    """The lane track named ``kind`` (one of :data:`LANE_TRACKS`) for a vehicle of ``width``.

    This is how components and plots pick a track by name: ``lane_track("iso3888-1", 1.61).gates``
    are the cone rows a trajectory plot draws.
    """
    if ramp not in RAMPS:
        raise ValueError(f"unknown ramp {ramp!r} (known: {', '.join(RAMPS)})")
    if kind == "iso3888-1":
        return iso3888_1(width, offset, blend, ramp)
    if kind == "iso3888-2":
        return iso3888_2(width, blend, ramp)
    if kind == "straight":
        return straight()
    raise ValueError(f"unknown lane track {kind!r} (known: {', '.join(LANE_TRACKS)})")


def iso4138(radius=40.0) -> CircleTrack:
    """ISO 4138 constant-radius circle (the standard's 40 m radius by default)."""
    return CircleTrack(radius)


def corridor_margin(track: LaneTrack, x, y, sharpness=1000.0, cap=1.0):
    """Distance [m] of the point (x, y) inside the cone corridor (negative: outside).

    Inside a gate's x range it is the distance to the nearer bound; away from the gates the
    corridor does not apply and the margin grows with ``sharpness`` times the distance to the
    nearest gate, capped at ``cap``. Built from min/max only, so it needs no solver events; within
    ``|margin| / sharpness`` of a gate's ends the gate's constraint fades in.
    """
    out = cap + 0.0 * x
    for g in track.gates:
        lateral = ops.minimum(y - g.right, g.left - y)
        away = sharpness * ops.maximum(g.x_start - x, x - g.x_end)
        out = ops.minimum(out, ops.maximum(lateral, away))
    return out


@dataclass(frozen=True)
class SpeedProfile:
    """Desired speed over x: ``v_entry`` until ``x_brake``, then braking at ``decel`` to ``v_end``.

    ``v(x) = sqrt(max(v_entry^2 - 2*decel*max(x - x_brake, 0), v_end^2))``; the matching desired
    acceleration is ``-decel`` in the braking stretch, blended in and out over ``ramp`` metres so
    that it stays continuous.
    """

    v_entry: object
    x_brake: object = 1.0e9
    decel: object = 0.0
    v_end: object = 0.0
    ramp: float = 0.5

    def speed(self, x):
        q = self.v_entry * self.v_entry - 2.0 * self.decel * ops.maximum(x - self.x_brake, 0.0)
        return ops.sqrt(ops.maximum(q, self.v_end * self.v_end))

    def acceleration(self, x):
        x_stop = self.x_brake + (self.v_entry**2 - self.v_end**2) / (2.0 * self.decel + 1e-12)
        on = ops.clip((x - self.x_brake) / self.ramp, 0.0, 1.0) * ops.clip((x_stop - x) / self.ramp, 0.0, 1.0)
        return -self.decel * on
