"""The regularised Coulomb characteristic shared by translational Friction and rotational RegularisedBrake.

Sticking is not a separate mode: the Coulomb force is ``F*sat(v/v_eps)`` with the unit
saturation ``sat(x) = max(-1, min(1, x))``. Below the break-away force F the element behaves as a
very stiff damper (F/v_eps), so a stuck contact creeps with a speed below v_eps, and its position
drifts by less than v_eps*T over a stuck interval T. The two kinks are relations, so the solver
locates them as events. Rejected: mode switching with events (changes the number of states at
run time) and tanh (creep speed v_eps*atanh(f/F) is unbounded as f approaches F).
"""

from __future__ import annotations

from sra_aug import expr as ex


def saturated(v: ex.Expr, v_eps: ex.Expr) -> ex.Expr:
    """sat(v/v_eps): -1 below -v_eps, v/v_eps between, +1 above v_eps."""
    return ex.ifelse(ex.rel(">", v, v_eps), 1.0, ex.ifelse(ex.rel(">", -v_eps, v), -1.0, v / v_eps))
