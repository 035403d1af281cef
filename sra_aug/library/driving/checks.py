"""Cone check: how far the car's body stays inside the cone corridor of a lane-change track.

The body is a rectangle of ``width`` by ``front + rear`` around the centre of gravity (``front`` and
``rear`` measured from it along the body axis). ``margin`` is the smallest distance of its four
corners inside the corridor, in metres; a negative value means a corner is outside (a cone hit),
so the requirement ``min(check.margin) > 0`` is the paper's ``displ``.
"""

from __future__ import annotations

from sra_aug.library.driving import maneuvers, ops
from sra_aug.library.types import Parameter, Port, define, register


def body_corners(x, y, yaw, front, rear, width):
    """Ground-frame (x, y) of the body's four corners: front-left, front-right, rear-left, rear-right."""
    c, s = ops.cos(yaw), ops.sin(yaw)
    half = 0.5 * width
    out = []
    for along, across in ((front, half), (front, -half), (-rear, half), (-rear, -half)):
        out.append((x + along * c - across * s, y + along * s + across * c))
    return out


def corners_margin(track, corners):
    margin = None
    for cx, cy in corners:
        m = maneuvers.corridor_margin(track, cx, cy)
        margin = m if margin is None else ops.minimum(margin, m)
    return margin


def _equations(s) -> list:
    track = maneuvers.lane_track(s.param("track"), s.width, s.offset)
    corners = body_corners(s.x, s.y, s.yaw, s.front, s.rear, s.width)
    return [s.margin - corners_margin(track, corners)]


P = Parameter
ConeCheck = register(define(
    "driving.ConeCheck",
    "Smallest distance of the body's corners inside the cone corridor (negative: a cone is hit).",
    ports=(
        Port("x", "signal", "vehicle x position [m]", causality="input"),
        Port("y", "signal", "vehicle y position [m]", causality="input"),
        Port("yaw", "signal", "vehicle yaw angle [rad]", causality="input"),
        Port("margin", "signal", "smallest corner distance inside the corridor [m]", causality="output"),
    ),
    parameters=(
        P("track", "", "iso3888-1", "lane-change track", kind="choice", choices=("iso3888-1", "iso3888-2"),
          faultable=False),
        P("width", "m", 1.61, "body width (also sizes the ISO lanes)", min=0.0, min_inclusive=False, faultable=False),
        P("front", "m", 2.0, "distance from the centre of gravity to the front of the body", min=0.0,
          faultable=False),
        P("rear", "m", 2.5, "distance from the centre of gravity to the rear of the body", min=0.0, faultable=False),
        P("offset", "m", 3.5, "ISO 3888-1 lateral offset (as for the driver)", faultable=False),
    ),
    equations=_equations,
))
