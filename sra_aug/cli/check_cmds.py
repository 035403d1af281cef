"""`sra check`: simulate a model and judge its requirements (fulfilled / violated / undecided)."""

from __future__ import annotations

from pathlib import Path

import typer

from sra_aug.cli.common import MODEL_CLASS, app, eprint, guarded, print_json
from sra_aug.errors import InputError, file_pos, option_pos


def _table(outcomes) -> str:
    rows = [("requirement", "result", "margin", "decided by")]
    for o in outcomes:
        margin = "-" if o.margin is None else f"{o.margin:.6g}"
        how = o.decided_by or ""
        if o.value == -1:
            how = o.reason
        rows.append((o.name, o.label, margin, how))
    widths = [max(len(r[i]) for r in rows) for i in range(3)]
    return "\n".join(
        f"{r[0]:<{widths[0]}}  {r[1]:<{widths[1]}}  {r[2]:>{widths[2]}}  {r[3]}".rstrip() for r in rows
    )


@app.command("check")
@guarded
def check(
    model: Path = typer.Argument(..., help="Model file (.yaml or .xml) with a requirements: section."),
    settings: list[str] = typer.Option(
        [], "--set", help="NAME=VALUE for this run: a fault value (sticking1.intensity=0.4) or a parameter."
    ),
    requirements: Path | None = typer.Option(
        None, "--requirements", "-r", help="A YAML file whose requirements: list replaces the model's."
    ),
    as_json: bool = typer.Option(False, "--json", help="Print the outcomes as JSON only."),
    model_class: str = MODEL_CLASS,
) -> None:
    """Simulate MODEL and check its requirements: fulfilled, violated, undecided.

    Prints each requirement's result (1 / 0 / -1), its margin (positive when
    fulfilled: how far from the limit) and the assertion that decided it.
    A failed simulation leaves undecided what its (partial) result cannot decide.
    Exit 0 when all are fulfilled or undecided, 1 when any is violated (even when
    the simulation then failed: a violation seen is a finding), 3 when the
    simulation failed and nothing is violated, 2 on bad input.
    Expressions and features: docs/requirements.md.

    Example: sra check examples/models/drivetrain_brake.yaml --set brake.mu=0.16
    """
    import numpy as np

    from sra_aug.analysis import compile_requirements
    from sra_aug.analysis.requirements_file import load_requirements
    from sra_aug.errors import SimulationError
    from sra_aug.netlist.io import load
    from sra_aug.scenario import run
    from sra_aug.scenario.prepare import parse_overrides
    from sra_aug.sim.result import Result

    netlist = load(model, model_class)
    if requirements is not None:
        reqs, source = load_requirements(requirements)
    else:
        reqs, source = netlist.requirements, netlist.source
    if not reqs:
        raise InputError("the model has no requirements (add a requirements: section or use -r FILE)", file_pos(model))
    compiled = compile_requirements(reqs, source)  # bad expressions fail before simulating
    overrides = parse_overrides(settings)
    try:
        result = run(netlist, overrides)
    except SimulationError as err:
        result = Result(time=np.empty(0), values={}, status="failed", message=err.message)
    if not result.ok:
        eprint(f"simulation failed: {result.message}")
    outcomes = compiled.evaluate(result)
    if as_json:
        print_json({
            "model": netlist.model,
            "settings": overrides,
            "simulation": {"status": result.status, "message": result.message},
            "requirements": [o.to_dict() for o in outcomes],
        })
    else:
        print(_table(outcomes))
    if any(o.value == 0 for o in outcomes):
        raise typer.Exit(1)
    if not result.ok:
        raise typer.Exit(3)
