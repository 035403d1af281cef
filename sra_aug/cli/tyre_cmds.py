"""``sra tyre``: read a Magic Formula 5.2 tyre property file and print its characteristic values."""

from __future__ import annotations

from pathlib import Path

import typer

from sra_aug.cli.common import app, guarded, print_json
from sra_aug.errors import InputError, option_pos


@app.command("tyre")
@guarded
def tyre_cmd(
    source: str = typer.Argument(..., help="a .tir file, or the name of a bundled tyre (e.g. commonroad_vehicle2)"),
    loads: str = typer.Option(None, "--loads", help="comma-separated wheel loads [N] (default: 0.5, 1, 1.5 x FNOMIN "
                              "or, for FNOMIN above 10 kN, 2, 4, 6 kN)"),
    as_json: bool = typer.Option(False, "--json", help="print the values as JSON"),
) -> None:
    """Check a tyre property file (.tir) and print, per load, its slip and cornering stiffness, its
    peak friction coefficients and the slips at the peaks (pure slip, zero camber).

    Example: sra tyre commonroad_vehicle2 --loads 2000,4000
    """
    from sra_aug.library.driving import tir, tyre

    model = tir.load(source) if source.endswith(".tir") or Path(source).is_file() else tir.bundled(source)
    fz_list = _loads(loads, model.fz0)
    rows = [_characteristics(tyre, model, fz) for fz in fz_list]
    if as_json:
        print_json({"name": model.name, "FNOMIN": model.fz0, "UNLOADED_RADIUS": model.radius, "loads": rows})
        return
    print(f"{model.name}: FNOMIN {model.fz0:g} N, unloaded radius {model.radius:g} m, side {model.side}")
    print(f"{'Fz [N]':>8} {'Kx [N]':>10} {'Ky [N/rad]':>11} {'mu_x':>6} {'kappa_pk':>8} {'mu_y':>6} {'alpha_pk':>8}")
    for r in rows:
        print(f"{r['Fz']:8.0f} {r['Kx']:10.0f} {r['Ky']:11.0f} {r['mu_x']:6.3f} {r['kappa_peak']:8.3f} "
              f"{r['mu_y']:6.3f} {r['alpha_peak']:8.3f}")


def _loads(text: str | None, fz0: float) -> list[float]:
    if text is None:
        return [2000.0, 4000.0, 6000.0] if fz0 > 10000.0 else [0.5 * fz0, fz0, 1.5 * fz0]
    out, col = [], 1
    for part in text.split(","):
        try:
            value = float(part)
        except ValueError:
            value = float("nan")
        if not 0.0 < value < 1e6:
            raise InputError(f"a wheel load must be a number of newtons in (0, 1e6), not {part.strip()!r}",
                             option_pos("--loads", col))
        out.append(value)
        col += len(part) + 1
    if len(out) > 20:
        raise InputError("at most 20 loads", option_pos("--loads"))
    return out


def _characteristics(tyre, model, fz: float) -> dict:
    import numpy as np

    kx, ky = tyre.stiffness(model, None, fz)
    kappa = np.linspace(0.0, 1.0, 20001)
    alpha = np.linspace(0.0, 0.6, 12001)
    fx = tyre.forces(model, None, fz, kappa, 0.0)[0]
    fy = np.abs(tyre.forces(model, None, fz, 0.0, alpha)[1])
    return {"Fz": fz, "Kx": float(kx), "Ky": float(ky), "mu_x": float(fx.max() / fz),
            "kappa_peak": float(kappa[fx.argmax()]), "mu_y": float(fy.max() / fz), "alpha_peak": float(alpha[fy.argmax()])}
