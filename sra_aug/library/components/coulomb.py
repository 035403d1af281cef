"""Exact Coulomb friction with a stuck mode (MSL PartialFriction), written once for 1-D mechanics.

MSL models a friction element by a finite state machine (``mode``: -1 backward, 0 stuck, 1
forward, 2 free) and a path parameter ``sa`` such that one equation pair holds in every mode,
so the structure of the equations (the BLT) never changes:

    0 = if locked then a_rel else sa
    f = if locked then sa else if free then 0 else (forward ? +f_pos(v_rel) : -f_pos(-v_rel))

Stuck (``locked``): the relative acceleration is exactly zero and ``sa`` is the force that
keeps it so. Sliding or free: ``sa`` is zero (MSL's ``sa`` there is a shifted acceleration; any
value is equally valid, and zero keeps the break-away tests below free of the sliding
acceleration) and the force is the sliding characteristic. The linear block that contains
these rows has a mode-dependent matrix, solved by LU at every evaluation (docs/compiler.md).

The memory of the state machine (MSL's ``pre(mode)``, ``startForward``, ``startBackward``) is
two latches (:func:`sra_aug.expr.latch`), ``fwd`` and ``bwd``:

- ``fwd`` is set where the stuck force exceeds the break-away force (``sa > f0_max``), or where
  the element moves forward faster than ``v_small`` (at the start, after a free phase or a
  jump: MSL's ``initial() and v_rel > 0`` and ``pre(mode) == Free``); it is reset where the
  element moves and accelerates backward (``v_rel < 0 and a_rel < 0``: the forward slip has
  ended; while it starts, ``a_rel > 0`` keeps it), or moves backward faster than ``v_small``;
- ``bwd`` mirrors it.

Stuck is neither. A stuck element's relative speed is frozen at the value it had when it
locked, a rounding error of either sign: the latches keep that sign from counting as sliding,
which is why the mode is memory and not a function of the current speed. ``mode``,
``startForward``, ``startBackward`` and ``locked`` are outputs as in MSL (``startForward``: the
forward branch is taken from a speed of exactly zero).
"""

from __future__ import annotations

from collections.abc import Callable

from sra_aug import expr as ex
from sra_aug.library.types import ComponentType, Parameter, Port, Variable, define, register

#: the MSL mode numbers
FREE, FORWARD, STUCK, BACKWARD = 2.0, 1.0, 0.0, -1.0


def variables(force_word: str, force_unit: str) -> tuple[Variable, ...]:
    """The variables every exact friction element adds."""
    return (
        Variable("sa", force_unit, f"path parameter: the sticking {force_word} while locked, 0 otherwise"),
        Variable("mode", "", "mode of friction: -1 backward sliding, 0 stuck, 1 forward sliding, 2 free"),
        Variable("locked", "", "1 while stuck, else 0"),
        Variable("startForward", "", "1 while forward sliding starts from a speed of exactly 0, else 0"),
        Variable("startBackward", "", "1 while backward sliding starts from a speed of exactly 0, else 0"),
    )


def small_speed(name: str, unit: str) -> Parameter:
    """The speed above which a contact that is not stuck by a break-away counts as sliding."""
    return Parameter(name, unit, 1e-8, "speed above which the element slides without a break-away (at the "
                     "start, after a free phase or a velocity jump); a frozen stuck speed (a rounding error) "
                     "stays below it", min=0.0, min_inclusive=False, faultable=False)


def equations(s, *, v: ex.Expr, a: ex.Expr, f: ex.Expr, f0_max: ex.Expr,
              sliding: Callable[[ex.Expr], ex.Expr], v_small: ex.Expr,
              free: ex.Expr | None = None, stops: tuple[ex.Expr, ex.Expr] | None = None) -> list[ex.Expr]:
    """The stuck/sliding equations of one element.

    ``v``, ``a``: relative speed and acceleration of the friction surfaces; ``f``: the friction
    force (torque) acting against ``v``; ``f0_max``: break-away force; ``sliding(x)``: the
    sliding force for speed x >= 0 (so ``-sliding(-v)`` backward); ``free``: condition of an
    inactive element (no normal force), or None; ``stops``: relations "at the upper stop" and
    "at the lower stop" (MassWithStopAndFriction): no sliding into a stop that is reached."""
    sa = s.sa
    stuck_force = sa - f0_max if free is None else ex.ifelse(free, -1.0, sa - f0_max)
    stuck_back = -sa - f0_max if free is None else ex.ifelse(free, -1.0, -sa - f0_max)
    set_f, reset_f = [stuck_force, v - v_small], [[-v, -a], -v - v_small]
    set_b, reset_b = [stuck_back, -v - v_small], [[v, a], v - v_small]
    if stops is not None:
        at_max, at_min = (ex.ifelse(r, 1.0, -1.0) for r in stops)
        set_f, reset_f = [[c, -at_max] for c in set_f], reset_f + [at_max]
        set_b, reset_b = [[c, -at_min] for c in set_b], reset_b + [at_min]
    fwd = ex.latch(set_f, reset_f)
    bwd = ex.latch(set_b, reset_b)
    moving = ex.logical_or(fwd, bwd) if free is None else ex.logical_or(free, ex.logical_or(fwd, bwd))
    locked = ex.logical_not(moving)
    slide = ex.ifelse(fwd, sliding(v), ex.mul(-1.0, sliding(ex.mul(-1.0, v))))
    force = ex.ifelse(locked, sa, slide if free is None else ex.ifelse(free, 0.0, slide))
    ahead, behind = ex.rel(">", v, 0.0), ex.rel(">", 0.0, v)
    sliding_mode = ex.ifelse(ex.logical_and(fwd, ahead), FORWARD,
                             ex.ifelse(ex.logical_and(bwd, behind), BACKWARD, STUCK))
    mode = sliding_mode if free is None else ex.ifelse(free, FREE, sliding_mode)
    # a start is the forward (backward) branch taken from rest: a speed of exactly zero (from the
    # start values or a reinit), tested without a relation (no event of its own). A lock by an
    # event leaves a frozen rounding error instead, so that a reversal through rest, which MSL
    # takes within one event, shows no start either; MSL's starts last until the speed has left
    # zero, a few nanoseconds, and so do these
    at_rest = 1.0 - ex.absolute(ex.fn("sign", v))
    active = ex.TRUE if free is None else ex.logical_not(free)
    return [
        ex.ifelse(locked, a, sa),
        f - force,
        s.mode - mode,
        s.locked - ex.ifelse(locked, 1.0, 0.0),
        s.startForward - ex.ifelse(ex.logical_and(active, fwd), at_rest, 0.0),
        s.startBackward - ex.ifelse(ex.logical_and(active, bwd), at_rest, 0.0),
    ]


# ----------------------------------------------------------------------------------------
# the element types, for either domain (names and units from the domain record)

def _table(n, kind: str) -> str:
    """The characteristic's table: mu_pos for brakes and clutches, else f_pos or tau_pos."""
    return "mu_pos" if kind == "mu" else n.through + "_pos"


def _characteristic(n, kind: str, speed: str) -> tuple[Parameter, ...]:
    """The friction characteristic's parameters: a force table or friction coefficients over
    the sliding speed (named ``speed``)."""
    table = _table(n, kind)
    if kind == "mu":
        chars = (Parameter("mu_pos", "", ((0.0, 0.5),), f"rows ({speed} [{n.rate_unit}] >= 0, sliding friction "
                           "coefficient mu)", faultable=False, kind="table"),
                 Parameter("peak", "", 1.0, "break-away peak: mu0_max = peak*mu_pos(0)", min=1.0),
                 Parameter("cgeo", "", 1.0, "geometry constant: friction force (torque) = cgeo*mu*fn", min=0.0),
                 Parameter("fn_max", "N", 1.0, "maximum normal force (fn = fn_max*f_normalized)", min=0.0))
    else:
        chars = (Parameter(table, "", ((0.0, 1.0),), f"rows ({speed} [{n.rate_unit}] >= 0, sliding {n.mechanics.flow_word} "
                           f"[{n.through_unit}])", faultable=False, kind="table"),
                 Parameter("peak", "", 1.0, f"break-away peak: {n.through}0_max = peak*{table}(0)", min=1.0))
    return chars + (small_speed(n.mechanics.speed + "_small", n.rate_unit),)


def _law(s, n, kind: str, v: ex.Expr, a: ex.Expr, f: ex.Expr) -> list[ex.Expr]:
    """Normal force and characteristic of a friction element, then the stuck/sliding equations."""
    table = _table(n, kind)
    if kind == "mu":
        fn = s.fn
        out = [fn - s.fn_max * s.f_normalized]
        f0 = s.cgeo * fn * s.table(table, 0.0)
        return out + equations(s, v=v, a=a, f=f, f0_max=s.peak * f0, v_small=s[n.mechanics.speed + "_small"],
                               sliding=lambda x: s.cgeo * fn * s.table(table, x),
                               free=ex.rel(">=", 0.0, fn))
    return equations(s, v=v, a=a, f=f, f0_max=s.peak * s.table(table, 0.0), v_small=s[n.mechanics.speed + "_small"],
                     sliding=lambda x: s.table(table, x))


def _normal_force(kind: str):
    if kind != "mu":
        return (), ()
    return ((Port("f_normalized", "signal", "normalised normal force 0..1 (fn = fn_max*f_normalized; active "
                  "where > 0)", causality="input"),),
            (Variable("fn", "N", "normal force fn_max*f_normalized"),))


def rigid_friction(n, two, name: str, doc: str, kind: str) -> ComponentType:
    """Friction between two rigidly joined flanges and their housing (MSL Brake, SupportFriction,
    BearingFriction); ``two`` has the support, and the position, speed and acceleration are
    relative to it (MSL's s = flange_a.s - s_support)."""
    p, f, v = n.across, n.through, n.mechanics.speed
    acc_unit = n.across_unit + "/s2"
    ports, extra = _normal_force(kind)

    def eqs(s):
        return [
            s[f"flange_a.{p}"] - s[p + "_support"] - s[p],
            s[f"flange_b.{p}"] - s[f"flange_a.{p}"],
            s[v] - ex.der(s[p]),
            s.a - ex.der(s[v]),
            s[f"flange_a.{f}"] + s[f"flange_b.{f}"] - s[f],
        ] + _law(s, n, kind, s[v], s.a, s[f])

    return register(define(
        n.qualified(name), doc, extends=(two,), ports=ports, parameters=_characteristic(n, kind, v),
        variables=(Variable(p, n.across_unit, f"{n.mechanics.pos_word} of both flanges relative to the support"),
                   Variable(v, n.rate_unit, f"{n.mechanics.speed_word} of both flanges relative to the support"),
                   Variable("a", acc_unit, "acceleration of both flanges relative to the support"),
                   Variable(f, n.through_unit, f"friction {n.mechanics.flow_word}, against {v}")) + extra
        + variables(n.mechanics.flow_word, n.through_unit),
        equations=eqs,
    ))


def compliant_friction(n, relative, name: str, doc: str) -> ComponentType:
    """Friction between two flanges pressed together (MSL Clutch): the compliant partial's
    through variable is the friction torque, acting against the relative speed."""
    vrel, acc_unit = n.speed_rel, n.across_unit + "/s2"
    ports, extra = _normal_force("mu")
    return register(define(
        n.qualified(name), doc, extends=(relative,), ports=ports, parameters=_characteristic(n, "mu", n.speed_rel),
        variables=(Variable("a_rel", acc_unit, f"relative acceleration der({vrel})"),) + extra
        + variables(n.mechanics.flow_word, n.through_unit),
        equations=lambda s: [s.a_rel - ex.der(s[vrel])] + _law(s, n, "mu", s[vrel], s.a_rel, s[n.through]),
    ))


def one_way_clutch(n, relative, name: str, doc: str) -> ComponentType:
    """A freewheel in parallel with a clutch (MSL OneWayClutch): stuck wherever w_rel would turn
    negative (the freewheel holds any backward torque), sliding forward against the clutch's
    torque, which breaks away at peak*tau0 (at least (1 + 1e-4)*tau0, and 1e-4*mu0*cgeo*fn_max
    with the clutch open). One latch, "sliding": set on a break-away or a speed above w_small,
    reset where the element moves and accelerates backward (the freewheel catches it)."""
    vrel, acc_unit, table = n.speed_rel, n.across_unit + "/s2", "mu_pos"
    ports, extra = _normal_force("mu")
    eps0 = 1e-4  # MSL's relative hysteresis epsilon

    def eqs(s):
        v, a, sa, tau = s[vrel], s.a_rel, s.sa, s[n.through]
        free = ex.rel(">=", 0.0, s.f_normalized)
        mu0 = s.table(table, 0.0)
        tau0 = mu0 * s.cgeo * s.fn
        tau0_max = ex.ifelse(free, eps0 * mu0 * s.cgeo * s.fn_max, ex.smax(s.peak, 1.0 + eps0) * tau0)
        sliding = ex.latch([sa - tau0_max, v - s[n.mechanics.speed + "_small"]], [[-v, -a]])
        locked = ex.logical_not(sliding)
        ahead = ex.rel(">", v, 0.0)
        return [
            s.a_rel - ex.der(v),
            s.fn - ex.ifelse(free, 0.0, s.fn_max * s.f_normalized),
            ex.ifelse(locked, a, sa),
            tau - ex.ifelse(locked, sa, s.cgeo * s.fn * s.table(table, v)),
            s.locked - ex.ifelse(locked, 1.0, 0.0),
            s.stuck - ex.ifelse(ex.logical_or(locked, ex.logical_not(ahead)), 1.0, 0.0),
            s.startForward - ex.ifelse(sliding, 1.0 - ex.absolute(ex.fn("sign", v)), 0.0),
        ]

    return register(define(
        n.qualified(name), doc, extends=(relative,), ports=ports, parameters=_characteristic(n, "mu", n.speed_rel),
        variables=(Variable("a_rel", acc_unit, f"relative acceleration der({vrel})"),) + extra + (
            Variable("sa", n.through_unit, f"path parameter: the sticking {n.mechanics.flow_word} while locked, 0 otherwise"),
            Variable("locked", "", "1 while stuck and not starting to slide, else 0"),
            Variable("stuck", "", "1 while w_rel = 0 (locked or starting to slide forward), else 0"),
            Variable("startForward", "", "1 while forward sliding starts from rest, else 0"),
        ),
        equations=eqs,
    ))
