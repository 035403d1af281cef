"""`sra sweep`, `sra plot`, `sra report`, `sra fmea`: fault sweeps and what is made of them."""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from sra_aug.cli.common import MODEL_CLASS, app, eprint, guarded, located, print_json, readable_file, refuse_overwrite
from sra_aug.errors import InputError, file_pos, item_col, option_pos


def _axes_for(model, faults: list[str], plan_file: Path | None) -> tuple[list, dict]:
    from sra_aug.sweep.plan import default_axes, load_plan_file, parse_fault_option

    args: dict = {}
    if plan_file is not None:
        args = load_plan_file(readable_file(plan_file))
    axes = list(args.pop("axes", [])) + [parse_fault_option(f, option_pos("--fault")) for f in faults]
    return axes or default_axes(model.faults()), args


class _Bar:
    """A rich progress bar on stderr: done and failed counts, rate and ETA."""

    def __init__(self, quiet: bool) -> None:
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

        self.failed = 0
        self.progress = Progress(
            TextColumn("sweep"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("[red]{task.fields[failed]} failed"),
            TimeElapsedColumn(),
            TextColumn("eta"),
            TimeRemainingColumn(),
            console=Console(file=sys.stderr),
            disable=quiet,
            transient=False,
            auto_refresh=False,  # no refresh thread: the local pool forks its workers from this process
        )
        self.task = self.progress.add_task("sweep", total=0, failed=0)
        self.shown = 0.0

    def __call__(self, what: str, n: int) -> None:
        import time

        if what == "total":
            self.progress.update(self.task, total=(self.progress.tasks[0].total or 0) + n)
        else:
            if what == "failed":
                self.failed += n
            self.progress.update(self.task, advance=n, failed=self.failed)
        now = time.monotonic()
        if now - self.shown > 0.1:
            self.shown = now
            self.progress.refresh()


@app.command()
@guarded
def sweep(
    model: Path = typer.Argument(..., help="Fault-augmented model (YAML or XML)."),
    fault: list[str] = typer.Option([], "--fault", "-f", help="NAME=0:1:0.1 (range), NAME=0,0.2,0.5 (list) or NAME.active (both states); repeatable. Default: every fault of the model."),
    mode: str = typer.Option(None, "--mode", "-m", help="one-at-a-time (default), grid, pairs, pruned-pairs, sample or explicit."),
    plan_file: Path = typer.Option(None, "--plan", help="YAML plan file (mode, faults, samples, seed, method, scenarios)."),
    samples: int = typer.Option(None, "--samples", help="Number of scenarios for --mode sample."),
    seed: int = typer.Option(None, "--seed", help="Seed for --mode sample (default 0)."),
    method: str = typer.Option(None, "--method", help="Sampling method: lhs (Latin hypercube, default) or random."),
    out: Path = typer.Option(Path("sweep.csv"), "--out", "-o", help="Table to write (.csv or .parquet); manifest and thresholds beside it."),
    workers: int = typer.Option(None, "--workers", "-j", help="Local worker processes (default: the number of cores; 1 = in this process)."),
    scheduler: str = typer.Option(None, "--scheduler", help="Run on an existing Dask cluster, e.g. tcp://10.0.0.5:8786."),
    batch: int = typer.Option(0, "--batch", help="Simulate chunks of up to this many scenarios together (docs/performance.md): 20x faster for small models with many scenarios per structure. 0 = one at a time."),
    chunk: int = typer.Option(20, "--chunk", help="Most scenarios per Dask task (10-50 amortises the task overhead; small plans get smaller tasks, never under 10)."),
    threshold: bool = typer.Option(False, "--threshold", help="Also bisect each fault's critical intensity per requirement."),
    tol: float = typer.Option(0.01, "--tol", help="Intensity tolerance of the threshold search."),
    resume: bool = typer.Option(False, "--resume", help="Continue an interrupted sweep: compute only the missing scenarios."),
    limit: int = typer.Option(2000, "--limit", help="Plans larger than this need --yes."),
    time_limit: float = typer.Option(None, "--time-limit", help="Wall-time limit of one scenario in seconds (default 600); a scenario over it is a failed row. Not applied on a Dask cluster."),
    yes: bool = typer.Option(False, "--yes", "-y", help="Run a plan larger than --limit."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar or messages."),
    json_out: bool = typer.Option(False, "--json", help="Print a JSON summary on stdout."),
    model_class: str = MODEL_CLASS,
) -> None:
    """Run a fault sweep and write a Figure-17-like table: one row per scenario.

    Example: sra sweep aug.yaml --fault sticking1=0:1:0.1 --fault R1.open.active --threshold -o sweep.csv

    Batched: sra sweep aug.yaml --fault sticking1=0:1:0.001 --batch 250 -o sweep.csv

    Exit status: 0 every scenario ran; 3 some scenarios failed (rows with status `failed`, the
    count on stderr); 2 bad input (nothing written). A violated requirement is a result, not an
    error: it is in the table and does not change the exit status (use `sra check` for that).
    """
    from sra_aug.sweep.evaluate import load_model
    from sra_aug.sweep.execute import model_record, run_sweep
    from sra_aug.sweep.plan import MODES, check_axes, check_plan_size, make_plan, plan_size

    if tol <= 0:
        raise InputError(f"the tolerance must be positive, got {tol}", option_pos("--tol"))
    if workers is not None and workers < 1:
        raise InputError(f"at least 1 worker, got {workers}", option_pos("--workers"))
    if batch < 0:
        raise InputError(f"the batch is 0 (off) or a chunk size, got {batch}", option_pos("--batch"))
    if out.suffix not in (".csv", ".parquet"):
        raise InputError(f"{out}: the table is .csv or .parquet", option_pos("--out"))
    if mode is not None and mode not in MODES:
        raise InputError(f"unknown sweep mode {mode!r} (known: {', '.join(MODES)})", option_pos("--mode"))
    if time_limit is not None and not time_limit > 0:
        raise InputError(f"a positive number of seconds, got {time_limit}", option_pos("--time-limit"))
    smodel = load_model(model, model_class, batch=bool(batch), time_limit=time_limit)
    axes, args = _axes_for(smodel, fault, plan_file)
    # what is left unlocated below is about the plan file, or else the options that make the plan
    given = file_pos(plan_file) if plan_file is not None else None
    with located(given or option_pos("--fault")):
        check_axes(axes, smodel.faults())
    # options given on the command line win over the plan file's
    options = {"mode": mode, "samples": samples, "seed": seed, "method": method}
    args.update({k: v for k, v in options.items() if v is not None})
    # counted before it is built: a plan too large is refused at once, not after gigabytes
    with located(given or option_pos("--mode")):
        size, plan_mode = plan_size(axes, **args), args.get("mode", "one-at-a-time")
    extra = " (first stage; pairs follow)" if plan_mode == "pruned-pairs" else ""
    extra += " plus the threshold search" if threshold else ""
    if not quiet:
        eprint(f"plan: {plan_mode}, {len(axes)} faults, {size} scenarios{extra}")
    with located(option_pos("--limit")):
        check_plan_size(size, limit, yes)
    smodel.check_setup({a.column: True if a.quantity == "active" else max(a.values) for a in axes})
    with located(given or option_pos("--mode")):
        plan = make_plan(axes, **args)
    if scheduler:
        from sra_aug.sweep.runner_dask import DaskRunner

        runner = DaskRunner(scheduler, chunk_size=batch or chunk)
        runner.client()  # a bad address is refused here, before any file is written
    else:
        from sra_aug.sweep.runner_local import LocalRunner

        runner = LocalRunner(workers, chunk_size=batch) if batch else LocalRunner(workers)
    info = model_record(smodel.netlist, model, axes)
    bar = _Bar(quiet)
    try:
        with runner, bar.progress:
            result = run_sweep(
                smodel, plan, out, runner, resume=resume, threshold_tol=tol if threshold else None, model_info=info, progress=bar
            )
    except KeyboardInterrupt:
        eprint(f"interrupted: finished rows are kept; continue with: sra sweep ... -o {out} --resume")
        raise typer.Exit(130) from None
    if not quiet:
        eprint(
            f"{len(result.rows)} rows ({result.computed} computed, {result.resumed} resumed, {result.failed} failed) -> {out}"
            f" [{runner.describe()}]"
        )
    if json_out:
        print_json(
            {
                "table": str(out),
                "rows": len(result.rows),
                "computed": result.computed,
                "resumed": result.resumed,
                "failed": result.failed,
                "thresholds": [t.__dict__ for t in result.thresholds],
            }
        )
    if result.failed:
        eprint(f"{result.failed} of {len(result.rows)} scenarios failed (status 'failed' in {out}; the reason column says why)")
        raise typer.Exit(3)


def _read_sweep(path: Path, output: Path | None = None, option: str = "--out"):
    """The sweep table and its manifest; ``output`` (the command's) may be none of the files the
    command reads: the table, its sidecars, the sweep's model."""
    from sra_aug.sweep.table import read_sweep, sweep_inputs

    table, manifest = read_sweep(readable_file(path))
    refuse_overwrite(output, sweep_inputs(path, manifest), option)
    return table, manifest


@app.command()
@guarded
def plot(
    sweep_table: Path = typer.Argument(..., metavar="SWEEP", help="Sweep table written by `sra sweep`."),
    out_dir: Path = typer.Option(None, "--out-dir", "-o", help="Folder for the plots (default: <table>_plots beside the table)."),
    formats: str = typer.Option("png,svg", "--format", help="Comma-separated: png, svg."),
    signals: str = typer.Option(None, "--signals", help="Overlay these signals (comma-separated) of --scenarios against the nominal run."),
    scenarios: str = typer.Option(None, "--scenarios", help="Scenario ids for the overlay or the trajectory (comma-separated)."),
    trajectory: str = typer.Option(
        None, "--trajectory", help="X,Y[,YAW] signals: draw the path of the nominal run and of --scenarios through the cones of the model's cone check (with YAW: body outlines)."
    ),
) -> None:
    """Plot requirement results and margins over each fault, heat maps, signal overlays, trajectories.

    Example: sra plot sweep.csv --signals v.v,wheel.w --scenarios s000004,s000011

    Example (the paper's Figure 15): sra plot dlc_sweep.csv --trajectory car.x,car.y,car.yaw --scenarios s000020
    """
    from sra_aug.report.plots import (
        cones_of,
        nominal_row_of,
        overlay_figure,
        save_figure,
        scenario_label,
        signal_units,
        sweep_figures,
        trajectory_data,
        trajectory_figure,
    )
    from sra_aug.sweep.rerun import resimulate, signal_names

    fmts = [f.strip() for f in formats.split(",") if f.strip()]
    bad = [f for f in fmts if f not in ("png", "svg")]
    if bad or not fmts:
        raise InputError(f"use png and/or svg, not {bad[0] if bad else formats!r}",
                         option_pos("--format", item_col(formats, bad[0]) if bad else 1))
    if trajectory and not 2 <= len(trajectory.split(",")) <= 3:
        raise InputError(f"give X,Y or X,Y,YAW signals, not {trajectory!r}", option_pos("--trajectory"))
    if (signals or trajectory) and not scenarios:
        raise InputError("--signals and --trajectory need --scenarios (comma-separated scenario ids of the sweep)",
                         option_pos("--signals" if signals else "--trajectory"))
    if scenarios and not (signals or trajectory):
        raise InputError("--scenarios needs --signals (an overlay) or --trajectory", option_pos("--scenarios"))
    out_dir = out_dir or sweep_table.with_name(f"{sweep_table.stem}_plots")
    table, manifest = _read_sweep(sweep_table, out_dir, "--out-dir")
    figures = sweep_figures(table)
    if scenarios:
        smodel, nominal, runs, by_id = resimulate(sweep_table, table, manifest, scenarios)
        if signals:
            names = signal_names(signals, "--signals", nominal)
            units = signal_units(smodel.netlist, names)
            figures.append(("overlay", "signals against nominal", overlay_figure(nominal, runs, names, units)))
        if trajectory:
            names = signal_names(trajectory, "--trajectory", nominal)
            cones = cones_of(smodel.netlist)
            if cones is None:
                eprint("the model has no driving.ConeCheck: the trajectory is drawn without cones")
            nominal_row = nominal_row_of(table)
            labelled = {scenario_label(nominal_row, "nominal") if nominal_row else "nominal": nominal}
            labelled.update({scenario_label(by_id[i]): res for i, res in runs.items() if by_id[i] is not nominal_row})
            data = trajectory_data(labelled, names[0], names[1], names[2] if len(names) == 3 else None, cones)
            figures.append(("trajectory", "trajectory through the cones", trajectory_figure(data)))
    written = []
    for stem, _title, fig in figures:
        written += save_figure(fig, out_dir / stem, fmts)
    for p in written:
        print(p)


@app.command()
@guarded
def report(
    sweep_table: Path = typer.Argument(..., metavar="SWEEP", help="Sweep table written by `sra sweep`."),
    out: Path = typer.Option(Path("report.html"), "--out", "-o", help="HTML file to write."),
    nominal: Path = typer.Option(None, "--nominal", help="The nominal model, to include the model diff."),
) -> None:
    """Write one self-contained HTML page: plots, thresholds, FMEA draft, table and model diff.

    Example: sra report sweep.csv --nominal examples/models/drivetrain_brake.yaml -o report.html
    """
    from sra_aug.atomic import atomic_write_text
    from sra_aug.report.html import sweep_report

    table, manifest = _read_sweep(sweep_table, out)
    atomic_write_text(out, sweep_report(sweep_table, table, manifest, nominal))
    eprint(f"report -> {out}")


@app.command()
@guarded
def fmea(
    sweep_table: Path = typer.Argument(..., metavar="SWEEP", help="Sweep table written by `sra sweep`."),
    out: Path = typer.Option(Path("fmea.csv"), "--out", "-o", help="FMEA draft to write (CSV)."),
    json_out: bool = typer.Option(False, "--json", help="Print the lines as JSON on stdout."),
) -> None:
    """Draft an FMEA: per fault, the requirements it violates, from which value, largest margin loss.

    Example: sra fmea sweep.csv -o fmea.csv
    """
    from sra_aug.report.fmea import fmea_lines, write_fmea

    table, manifest = _read_sweep(sweep_table, out)
    lines = fmea_lines(table, manifest.get("model", {}).get("faults"))
    write_fmea(out, lines)
    if json_out:
        print_json([ln.__dict__ for ln in lines])
    else:
        eprint(f"{len(lines)} FMEA lines -> {out}")

