"""`sra scale`: estimate fault scales from a nominal run, write them, print the verification table."""

from __future__ import annotations

import math
from pathlib import Path

import typer

from sra_aug.cli.common import app, eprint, guarded, in_place_target, located, model_output, print_json
from sra_aug.errors import InputError, file_pos, item_col, option_pos


def _fmt(x) -> str:
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    return f"{x:.4g}" if isinstance(x, float) else str(x)


def _finite(figures: dict) -> dict:
    """Figures for JSON: an unmeasurable (infinite) resistance becomes null."""
    return {k: (v if math.isfinite(v) else None) for k, v in figures.items()}


def _print_table(header: tuple[str, ...], rows: list[tuple]) -> None:
    table = [header, *[tuple(_fmt(v) for v in r) for r in rows]]
    widths = [max(len(r[i]) for r in table) for i in range(len(header))]
    for r in table:
        print("  ".join(v.ljust(w) for v, w in zip(r, widths)).rstrip())


@app.command("scale")
@guarded
def scale_cmd(
    model: Path = typer.Argument(..., help="augmented model (.yaml or .xml)"),
    out: Path = typer.Option(None, "-o", "--output", help="write the model with the estimated scales here"),
    in_place: bool = typer.Option(False, "--in-place", help="write the estimated scales into MODEL itself"),
    method: str = typer.Option("force", "--method", help="force, power, energy or base-unit (see docs/scale.md)"),
    faults: str = typer.Option(None, "--faults", help="comma-separated fault names (default: all)"),
    check: bool = typer.Option(True, "--verify/--no-verify", help="run the verification table (2 runs per fault)"),
    as_json: bool = typer.Option(False, "--json", help="print estimates and verification as JSON"),
) -> None:
    """Estimate each fault's scale from one nominal simulation (peak force through a sticking
    node, the resistance a short or leak sees, the loop resistance at a contact, a signal's range)
    and verify it by simulation at intensity 1 and 0.1.

    Example: sra scale augmented.yaml --method force --faults sticking1,shortToGround2 -o scaled.yaml
    """
    from sra_aug.netlist.io import load, save
    from sra_aug.scale import METHODS, missing_fault, scale_model

    out = in_place_target(model, out, in_place, required=False)
    if out is not None:
        model_output(out)  # a bad suffix fails before the simulations
    if method not in METHODS:
        raise InputError(f"unknown scale method {method!r} (known: {', '.join(METHODS)})", option_pos("--method"))
    netlist = load(model)
    names = [n.strip() for n in faults.split(",") if n.strip()] if faults else None
    missing = missing_fault(netlist, names or [])
    if missing:
        raise InputError(missing[1], option_pos("--faults", item_col(faults, missing[0])))
    with located(file_pos(model)):  # what is left to refuse is the model itself (it has no faults)
        outcome = scale_model(netlist, method, names, check, progress=eprint)
    if out is not None:
        save(outcome.netlist, out)
        eprint(f"{out}: {sum(e.estimated for e in outcome.estimates)} scales written")
    if as_json:
        estimates = [{"fault": e.fault, "kind": e.kind, "unit": e.unit, "old_scale": e.old_scale, "scale": e.scale,
                      "rule": e.rule, "nominal": _finite(e.figures)} for e in outcome.estimates]
        print_json({"method": method, "nominal_evaluations": outcome.nominal.evaluations, "estimates": estimates,
                    "verification": [c.row() for c in outcome.checks]})
        return
    _print_table(("fault", "kind", "old", "scale", "unit", "rule"),
                 [(e.fault, e.kind, e.old_scale, e.scale, e.unit or "-", e.rule) for e in outcome.estimates])
    if outcome.checks:
        print()
        _print_table(("fault", "feature", "nominal", "at 1", "at 0.1", "maximal", "sensitive", "effort x", "passed"),
                     [(c.fault, c.feature, c.nominal, c.at_1, c.at_01, c.maximal, c.sensitive, c.effort_ratio, c.passed)
                      for c in outcome.checks])
        failed = [c for c in outcome.checks if not c.passed]
        for c in failed:
            if c.message:
                eprint(f"{c.fault}: {c.message}")
        eprint(f"verification: {len(outcome.checks) - len(failed)} of {len(outcome.checks)} passed")
