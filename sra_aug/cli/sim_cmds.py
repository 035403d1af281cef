"""Simulation commands: simulate, compile (print a compiler stage), compare (tolerance tube)."""

from __future__ import annotations

from pathlib import Path

import typer

from sra_aug.cli.common import MODEL_CLASS, app, eprint, guarded, located, print_json, readable_file
from sra_aug.errors import InputError, SimulationError, file_pos, item_col, option_pos

#: Image formats `--plot` writes (by suffix).
PLOT_SUFFIXES = (".png", ".svg", ".pdf")


def _names(text: str | None) -> list[str] | None:
    return [n.strip() for n in text.split(",") if n.strip()] if text else None


def _interval_pos(netlist, model: Path):
    """Where the model file sets its output interval (or the nearest enclosing entry)."""
    return netlist.source.lookup(("experiment", "interval")) if netlist.source is not None else file_pos(model)


def _summary(result, names: list[str]) -> dict:
    import numpy as np

    out = {}
    for n in names:
        y = result[n]
        out[n] = {"final": float(y[-1]) if y.size else None, "min": float(np.min(y)) if y.size else None,
                  "max": float(np.max(y)) if y.size else None}
    return out


def _plot(result, names: list[str], path: Path) -> None:
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from sra_aug.atomic import atomic_write_bytes

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for n in names:
        ax.plot(result.time, result[n], label=n)
    ax.set_xlabel("time [s]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    buf = io.BytesIO()
    fig.savefig(buf, format=path.suffix.lstrip(".") or "png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    atomic_write_bytes(path, buf.getvalue())


@app.command("simulate")
@guarded
def simulate_cmd(
    model: Path = typer.Argument(..., help="Model file (.yaml or .xml)."),
    t_end: float = typer.Option(None, "--t-end", help="End time [s] (default: the model's experiment)."),
    settings: list[str] = typer.Option([], "--set", help="NAME=VALUE override, e.g. R1.R=2k or C1.v.start=1 (repeatable)."),
    out: Path = typer.Option(None, "--out", "-o", help="Write the result to a .csv or .parquet file."),
    variables: str = typer.Option(None, "--vars", help="Comma-separated signals to keep (default: the model's outputs or all)."),
    plot: Path = typer.Option(None, "--plot", help="Plot the kept signals to an image file (.png, .svg, .pdf)."),
    solver: str = typer.Option(None, "--solver", help="auto (default: chosen by a stiffness probe), BDF, Radau, LSODA, RK45, DOP853 or CVODE (SUNDIALS)."),
    as_json: bool = typer.Option(False, "--json", help="Print a JSON summary only."),
    model_class: str = MODEL_CLASS,
) -> None:
    """Compile and simulate MODEL; print each kept signal's final, min and max value.

    Exit 0 on success, 2 on bad input, 3 when the solver fails (the partial result is still
    written to --out).

    Example: sra simulate examples/models/rc_lowpass.yaml --set R1.R=2k --out rc.csv --vars C1.v
    """
    import math

    from sra_aug.scenario.prepare import parse_overrides
    from sra_aug.netlist.io import load
    from sra_aug.scenario import run
    from sra_aug.sim.model import SOLVERS, UnknownOutput

    if out is not None and out.suffix not in (".csv", ".parquet"):
        raise InputError(f"{out}: the result file must end in .csv or .parquet", option_pos("--out"))
    if plot is not None and plot.suffix not in PLOT_SUFFIXES:
        raise InputError(f"{plot}: the plot is a {', '.join(PLOT_SUFFIXES)} file", option_pos("--plot"))
    if solver is not None and solver not in SOLVERS:
        raise InputError(f"unknown solver {solver!r} (known: {', '.join(SOLVERS)})", option_pos("--solver"))
    if t_end is not None and not math.isfinite(t_end):
        raise InputError(f"the end time must be a finite number of seconds, got {t_end}", option_pos("--t-end"))
    overrides = parse_overrides(settings)
    netlist = load(model, model_class)
    if t_end is not None and not t_end > netlist.experiment.t_start:
        raise InputError(f"the end time {t_end:g} s is not after the model's start time "
                         f"{netlist.experiment.t_start:g} s", option_pos("--t-end"))
    names = _names(variables)
    options = {"solver": solver} if solver else {}
    # what run leaves unlocated is an unknown --vars signal or an output grid too large to store
    # (fewer --vars or a longer interval shrink it)
    unlocated = option_pos("--vars") if names else _interval_pos(netlist, model)
    try:
        with located(unlocated):
            result = run(netlist, overrides, t_end=t_end, outputs=names, **options)
    except UnknownOutput as err:
        err.pos = option_pos("--vars", item_col(variables, err.name))
        raise
    except SimulationError as err:
        if out is not None and err.partial is not None:
            err.partial.save(out)
            eprint(f"partial result up to the failure written to {out}")
        raise
    kept = result.names
    if out is not None:
        result.save(out)
        eprint(f"wrote {out} ({len(result.time)} points, {len(kept)} signals)")
    if plot is not None:
        _plot(result, kept, plot)
        eprint(f"wrote {plot}")
    summary = _summary(result, kept)
    if as_json:
        print_json({"model": netlist.model, "status": result.status, "points": len(result.time),
                    "t_end": float(result.time[-1]) if len(result.time) else None,
                    "events": [{"time": t, "what": w} for t, w in result.events], "solver": result.solver,
                    "out": str(out) if out else None, "signals": summary})
        return
    width = max((len(n) for n in kept), default=6)
    print(f"{'signal':<{width}}  {'final':>13}  {'min':>13}  {'max':>13}")
    for n, s in summary.items():
        print(f"{n:<{width}}  {s['final']:>13.6g}  {s['min']:>13.6g}  {s['max']:>13.6g}")


@app.command("compile")
@guarded
def compile_cmd(
    model: Path = typer.Argument(..., help="Model file (.yaml or .xml)."),
    emit: str = typer.Option("blt", "--emit", help="Stage to print: flat, alias, blt or code."),
    as_json: bool = typer.Option(False, "--json", help="Print the stage text and compiler statistics as JSON."),
) -> None:
    """Compile MODEL and print its equations after one stage, or the generated code.

    flat: all equations as flattened; alias: the alias table and what remains; blt: states and
    the sorted blocks with how each is solved; code: the generated Python. The solver that
    ``solver: auto`` picks at the start values, and why, goes to stderr (``solver`` in --json).

    Example: sra compile examples/models/rc_lowpass.yaml --emit blt
    """
    from sra_aug.netlist.io import load
    from sra_aug.netlist.resolve import resolve
    from sra_aug.sim.compile import compile_model

    if emit not in ("flat", "alias", "blt", "code"):
        raise InputError(f"unknown stage {emit!r}: choose flat, alias, blt or code", option_pos("--emit"))
    compiled = compile_model(resolve(load(model)))
    text = compiled.emit(emit)
    choice = compiled.solver_choice()
    if as_json:
        print_json({"stage": emit, "text": text, "states": compiled.state_names,
                    "stats": compiled.structure.stats, "solver": choice})
        return
    print(text)
    eprint(f"solver: {choice['requested']} -> {choice['method']} ({choice['reason']})")


@app.command("compare")
@guarded
def compare_cmd(
    reference: Path = typer.Argument(..., help="Reference result (.csv or .parquet)."),
    other: Path = typer.Argument(..., help="Result to check against the reference."),
    tol: float = typer.Option(2e-3, "--tol", help="Tube half-width: fraction of the time span and of each signal's range."),
    variables: str = typer.Option(None, "--vars", help="Comma-separated signals to compare (default: all of the reference)."),
    as_json: bool = typer.Option(False, "--json", help="Print the deviations as JSON only."),
) -> None:
    """Compare two results with a tolerance tube; print the worst deviations.

    Exit 0 when every signal is inside the tube, 1 when any is outside, 2 on bad input.

    Example: sra compare reference.csv rc.csv --tol 2e-3 --vars C1.v
    """
    from sra_aug.sim.compare import compare
    from sra_aug.sim.result import read_result

    if not tol > 0:
        raise InputError(f"the tolerance must be positive, got {tol:g}", option_pos("--tol"))
    results = []
    for path in (reference, other):
        try:
            results.append(read_result(readable_file(path)))
        except UnicodeDecodeError:
            raise InputError("not a result file: not UTF-8 text", file_pos(path)) from None
        except ValueError as err:
            raise InputError(str(err), file_pos(path)) from None
    names = _names(variables)
    for name in names or []:
        if name not in results[0] and name not in results[1]:
            raise InputError(f"no signal {name!r} in either result", option_pos("--vars", item_col(variables, name)))
    devs = compare(results[0], results[1], tol, names)
    ok = all(d.inside for d in devs)
    if as_json:
        print_json({"inside": ok, "tol": tol, "signals": [
            {"name": d.name, "deviation": d.deviation if d.deviation != float("inf") else None,
             "time": d.time if d.time == d.time else None, "inside": d.inside, "note": d.note} for d in devs]})
    else:
        print(f"{'signal':<24}  {'deviation':>10}  {'at time':>12}  result")
        for d in devs[:10]:
            dev = "inf" if d.deviation == float("inf") else f"{d.deviation:.3g}"
            at = "" if d.time != d.time else f"{d.time:.6g}"
            print(f"{d.name:<24}  {dev:>10}  {at:>12}  {'inside' if d.inside else 'OUTSIDE'} {d.note}".rstrip())
        outside = sum(not d.inside for d in devs)
        eprint(f"{len(devs) - outside} of {len(devs)} signals inside the tube (tol {tol:g})")
    if not ok:
        raise typer.Exit(1)
