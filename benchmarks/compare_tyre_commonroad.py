"""The MF 5.2 tyre (``tyre.forces`` on ``commonroad_vehicle2.tir``) against CommonRoad's own
``vehiclemodels/utils/tire_model.py``, called as CommonRoad's multi-body model calls it.

Prints, over slips kappa in [-0.3, 0.3], slip angles in [-0.2, 0.2] rad and loads 1.5 to 6 kN,
the largest difference of Fx and Fy as a share of the load, twice: with CommonRoad's three
departures from MF 5.2 taken out (S_vx added inside the sine, the slip angle used where MF uses
its tangent, K_y = PKY1*Fz) and the slip passed to ``formula_lateral_comb`` with MF's sign — which
should agree to rounding — and as the multi-body model really computes it (what a vehicle-level
comparison sees). Also the expression count of one symbolic tyre.

Needs ``pip install commonroad-vehicle-models`` (not a dependency of sra).
Run: ``python benchmarks/compare_tyre_commonroad.py``.
"""

from __future__ import annotations

import math

from sra_aug import expr as ex
from sra_aug.library.driving import tir, tyre


def _reference(tm, p, fz, kappa, alpha_t, mb_convention: bool):
    s = -kappa  # CommonRoad's longitudinal slip has the opposite sign
    fx0 = tm.formula_longitudinal(s, 0.0, fz, p)
    fy0, mu_y = tm.formula_lateral(alpha_t, 0.0, fz, p)
    fx = tm.formula_longitudinal_comb(s, alpha_t, fx0, p)
    fy = tm.formula_lateral_comb(s if mb_convention else kappa, alpha_t, 0.0, mu_y, fz, fy0, p)
    return fx, fy


def main() -> None:
    from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
    from vehiclemodels.utils import tire_model as tm

    model = tir.bundled("commonroad_vehicle2")
    kappas = [-0.3 + 0.6 * i / 24 for i in range(25)]
    alphas = [-0.2 + 0.4 * i / 20 for i in range(21)]
    loads = [1500.0, 3000.0, 4500.0, 6000.0]
    for label, exact in (("departures taken out", True), ("as CommonRoad's multi-body model computes", False)):
        p = parameters_vehicle2().tire
        if exact:
            p.p_vx1 = 0.0
        worst_x = worst_y = 0.0
        for fz in loads:
            u = fz / (model.PKY2 * model.fz0)
            s = model.scaling.replace(LVX=0.0, LKY=1.0 + u * u) if exact else None
            for kappa in kappas:
                for alpha in alphas:
                    a_t = -math.tan(alpha) if exact else -alpha
                    fx_ref, fy_ref = _reference(tm, p, fz, kappa, a_t, mb_convention=not exact)
                    fx, fy = tyre.forces(model, s, fz, kappa, alpha)
                    worst_x = max(worst_x, abs(fx - fx_ref) / fz)
                    worst_y = max(worst_y, abs(fy - fy_ref) / fz)
        print(f"{label}: max |dFx|/Fz = {worst_x:.2e}, max |dFy|/Fz = {worst_y:.2e}")
    fz, kappa, alpha = ex.sym("fz"), ex.sym("kappa"), ex.sym("alpha")
    print("expression nodes of one symbolic tyre (Fx and Fy):", len(ex.topological(list(tyre.forces(model, None, fz, kappa, alpha)))))


if __name__ == "__main__":
    main()
