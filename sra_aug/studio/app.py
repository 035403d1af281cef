"""The studio's routes: five tabs rendered on the server, htmx swapping the fragments.

One user, one model at a time: :class:`Session` holds what the tabs show (the model, the candidate
ticks, the augmented model, the sweep table), and every file it names lies in the work folder.
Each action is a thin call into the library, the same call the matching CLI command makes; long
runs go to :mod:`.jobs` and the page polls their progress.
"""

from __future__ import annotations

import base64
import os
import threading
from dataclasses import dataclass, field
from pathlib import Path

from fastapi import FastAPI, Form, Request, UploadFile
from fastapi.responses import FileResponse, HTMLResponse, PlainTextResponse, Response
from fastapi.staticfiles import StaticFiles
from fastapi.templating import Jinja2Templates
from starlette.concurrency import run_in_threadpool

from sra_aug.errors import InputError, SraError
from sra_aug.studio import candidates as cand
from sra_aug.studio.jobs import Jobs
from sra_aug.studio.security import (COOKIE, MAX_UPLOAD, MODEL_SUFFIXES, body_refusal, check_upload, existing, inside,
                                     token_ok)

HERE = Path(__file__).parent
TABS = (("model", "Model"), ("candidates", "Candidates"), ("augment", "Augmentation"),
        ("simulate", "Simulation and sweep"), ("post", "Post-processing"))
SWEEP_MODES = ("one-at-a-time", "grid", "pairs", "pruned-pairs", "sample")
MAX_LISTED = 300  # files offered in the pickers ...
LIST_DEPTH = 3  # ... from this many folder levels


@dataclass
class Session:
    """What the tabs show; paths are relative to the work folder."""

    workdir: Path
    model: str | None = None
    nominal: object = None
    resolved: object = None
    requirements: str | None = None
    candidates: list = field(default_factory=list)
    ticked: set = field(default_factory=set)
    include: str = ""
    exclude: str = ""
    hops: int = 1
    bridges: str = ""
    selection: str | None = None
    selection_note: str = ""
    extra: list = field(default_factory=list)
    augmented: str | None = None
    diff: str | None = None
    table: str | None = None
    figures: tuple = (None, [])
    forms: dict = field(default_factory=dict)  # the last values of the simulate and sweep forms
    lock: threading.RLock = field(default_factory=threading.RLock)

    def rel(self, path: Path) -> str:
        return str(path.relative_to(self.workdir.resolve()))

    def files(self, suffixes: tuple[str, ...]) -> list[str]:
        """Files to offer in a picker: the work folder and ``LIST_DEPTH`` levels below, hidden
        folders skipped, links out of the folder left out, at most ``MAX_LISTED``."""
        root = self.workdir.resolve()
        out: list[str] = []
        for folder, dirs, names in os.walk(root):
            here = Path(folder)
            dirs[:] = sorted(d for d in dirs if not d.startswith(".") and len(here.relative_to(root).parts) < LIST_DEPTH)
            for name in sorted(names):
                p = here / name
                if p.suffix.lower() in suffixes and p.resolve().is_relative_to(root):
                    out.append(self.rel(p))
                    if len(out) >= MAX_LISTED:
                        return out
        return out

    def aug_netlist(self):
        from sra_aug.netlist.io import load

        if self.augmented is None:
            raise InputError("no augmented model yet: press 'Start augmentation' on the Augmentation tab")
        return load(existing(self.workdir, self.augmented))


def _png(fig) -> str:
    from sra_aug.report.plots import figure_bytes

    return base64.b64encode(figure_bytes(fig, "png")).decode()


def _number(text: str, what: str) -> float:
    """A positive number from a form field, or an InputError naming the field."""
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"{what}: expected a number, got {text!r}") from None
    if not value > 0:
        raise InputError(f"{what}: must be positive, got {text!r}")
    return value


def _split(text: str) -> list[str]:
    return [s.strip() for s in text.replace("\n", ",").split(",") if s.strip()]


def _source_lines(path: Path, error: SraError, around: int = 3) -> list[tuple[int, str, bool]]:
    """The lines around a located error of a text model file, the error's line marked."""
    pos = error.pos
    if pos is None or not pos.line or Path(pos.file).name != path.name or path.suffix == ".ssp":
        return []
    try:
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError:
        return []
    lo, hi = max(1, pos.line - around), min(len(lines), pos.line + around)
    return [(n, lines[n - 1], n == pos.line) for n in range(lo, hi + 1)]


def create_app(workdir: Path, token: str, model: str | None = None) -> FastAPI:
    """The studio app for ``workdir``, guarded by ``token``; ``model`` is opened at the start."""
    app = FastAPI(title="sra studio", docs_url=None, redoc_url=None, openapi_url=None)
    templates = Jinja2Templates(directory=str(HERE / "templates"))
    templates.env.filters["num"] = _num
    state = Session(Path(workdir))
    jobs = Jobs()
    app.state.session, app.state.jobs = state, jobs

    @app.middleware("http")
    async def guard(request: Request, call_next):
        given = request.query_params.get("token")
        if token_ok(given, token) and request.method == "GET":
            response = await call_next(request)
            response.set_cookie(COOKIE, token, httponly=True, samesite="strict")
            return response
        if token_ok(request.cookies.get(COOKIE), token) or token_ok(request.headers.get("x-studio-token"), token):
            refused = body_refusal(request.method, request.headers)
            if refused:
                return PlainTextResponse(f"413: {refused}", status_code=413)
            return await call_next(request)
        return PlainTextResponse("403: this studio needs its access token: open the URL that `sra studio` printed",
                                 status_code=403)

    app.mount("/static", StaticFiles(directory=str(HERE / "static")), name="static")

    def page(request: Request, tab: str, status: int = 200, **extra) -> HTMLResponse:
        """A tab's fragment (or the whole page for a plain visit), with what the session holds."""
        ctx = {"s": state, "jobs": jobs, "tab": tab, "tabs": TABS, "error": None, "source": [], **extra}
        ctx.update(_tab_context(tab))
        name = f"{tab}.html" if request.headers.get("hx-request") else "page.html"
        return templates.TemplateResponse(request, name, ctx, status_code=status)

    def act(request: Request, tab: str, work) -> HTMLResponse:
        """Run ``work()``; a bad input is shown on the tab (400), located where the library located it."""
        try:
            with state.lock:
                extra = work() or {}
            return page(request, tab, **extra)
        except SraError as err:
            return page(request, tab, status=400, error=str(err) if err.pos else f"error: {err}",
                        source=getattr(err, "studio_source", []))

    def _tab_context(tab: str) -> dict:
        if tab == "model":
            return _model_context()
        if tab == "candidates":
            return {"tree": cand.tree(state.candidates), "selections": state.files((".yaml", ".yml"))}
        if tab == "augment":
            return _augment_context()
        if tab == "simulate":
            return _simulate_context()
        return _post_context()

    # --- Model tab -------------------------------------------------------------------------------
    def _model_context() -> dict:
        from sra_aug.netlist.summary import model_summary
        from sra_aug.report.diagram import DOMAIN_COLOURS, diagram_svg

        ctx: dict = {"models": state.files(MODEL_SUFFIXES), "diagram": None, "summary": None,
                     "colours": DOMAIN_COLOURS}
        if state.resolved is not None:
            ctx["diagram"] = diagram_svg(state.nominal, state.resolved)
            ctx["summary"] = model_summary(state.resolved)
            ctx["requirements"] = state.nominal.requirements
        return ctx

    def open_model(path: Path, requirements: str = "", model_class: str = "") -> dict:
        from sra_aug.analysis import compile_requirements
        from sra_aug.analysis.requirements_file import load_requirements
        from sra_aug.netlist.io import load
        from sra_aug.netlist.resolve import resolve

        try:
            netlist = load(path, model_class.strip() or None)  # a Modelica source: the class to import
            resolved = resolve(netlist)
            if netlist.faults:
                from sra_aug.netlist.fault_values import carry_faults

                carry_faults(netlist, resolved.experiment)
        except SraError as err:
            err.studio_source = _source_lines(path, err)
            raise
        if requirements.strip():
            req_path = existing(state.workdir, requirements)
            try:
                reqs, source = load_requirements(req_path)
                compile_requirements(reqs, source)
            except SraError as err:
                err.studio_source = _source_lines(req_path, err)
                raise
            netlist = netlist.model_copy(update={"requirements": reqs})
        state.requirements = state.rel(req_path) if requirements.strip() else None
        state.model, state.nominal, state.resolved = state.rel(path), netlist, resolved
        state.candidates, state.ticked, state.selection, state.extra = [], set(), None, []
        state.augmented = state.diff = None
        state.forms = {}
        list_candidates()
        return {}

    def list_candidates() -> None:
        keep = {c.key for c in state.candidates if c.id in state.ticked}
        state.candidates = cand.list_candidates(state.nominal, _split(state.include), _split(state.exclude), state.hops)
        state.ticked = {c.id for c in state.candidates if c.key in keep}

    @app.get("/", response_class=HTMLResponse)
    def index(request: Request, tab: str = "model"):
        return page(request, tab if tab in dict(TABS) else "model")

    @app.get("/tab/{tab}", response_class=HTMLResponse)
    def show_tab(request: Request, tab: str):
        if tab not in dict(TABS):
            return PlainTextResponse(f"no tab {tab!r}", status_code=404)
        return page(request, tab)

    @app.post("/model/open", response_class=HTMLResponse)
    def model_open(request: Request, path: str = Form(...), requirements: str = Form(""), model_class: str = Form("")):
        return act(request, "model", lambda: open_model(existing(state.workdir, path), requirements, model_class))

    @app.post("/model/upload", response_class=HTMLResponse)
    async def model_upload(request: Request, file: UploadFile):
        from sra_aug.atomic import atomic_write_bytes

        data = await file.read(MAX_UPLOAD + 1)

        def work():
            name, _netlist = check_upload(file.filename or "", data)  # parsed before anything is kept
            target = inside(state.workdir, Path("uploads") / name)
            target.parent.mkdir(exist_ok=True)
            atomic_write_bytes(target, data)
            return open_model(target)

        return await run_in_threadpool(act, request, "model", work)

    # --- Candidates tab --------------------------------------------------------------------------
    def _need_model():
        if state.nominal is None:
            raise InputError("open a model first (Model tab)")

    def read_form_ticks(form) -> None:
        state.ticked = {int(v) for v in form.getlist("cand") if str(v).isdigit()}
        state.include, state.exclude = str(form.get("include", "")), str(form.get("exclude", ""))
        state.bridges = str(form.get("bridges", ""))
        try:
            state.hops = int(form.get("hops", 1) or 1)
        except ValueError:
            raise InputError(f"bridge hops: expected a whole number, got {form.get('hops')!r}") from None

    def bridge_pairs() -> list[tuple[str, str]]:
        pairs = []
        for line in state.bridges.splitlines():
            parts = line.replace("~", " ").replace(",", " ").split()
            if not parts:
                continue
            if len(parts) != 2:
                raise InputError(f"bridge pair {line.strip()!r}: give two ports, e.g. 'R1.p C1.n'")
            pairs.append((parts[0], parts[1]))
        return pairs

    def current_selection():
        return cand.selection_for(state.candidates, state.ticked, _split(state.include), _split(state.exclude),
                                  state.hops, bridge_pairs())

    @app.post("/candidates/globs", response_class=HTMLResponse)
    async def candidates_globs(request: Request):
        form = await request.form()

        def work():
            _need_model()
            read_form_ticks(form)
            list_candidates()

        return await run_in_threadpool(act, request, "candidates", work)

    @app.post("/candidates/save", response_class=HTMLResponse)
    async def candidates_save(request: Request):
        form = await request.form()

        def work():
            from sra_aug.rules.selection import save_selection

            _need_model()
            read_form_ticks(form)
            selection = current_selection()
            target = inside(state.workdir, str(form.get("file") or "selection.yaml"))
            if target.suffix not in (".yaml", ".yml"):
                raise InputError(f"{form.get('file')}: a selection file is .yaml")
            save_selection(selection, target)
            state.selection = state.rel(target)
            state.extra = cand.extra_faults(state.nominal, selection, state.candidates, state.ticked)
            state.selection_note = f"saved {state.selection}: {len(state.ticked)} candidates ticked"

        return await run_in_threadpool(act, request, "candidates", work)

    @app.post("/candidates/load", response_class=HTMLResponse)
    def candidates_load(request: Request, file: str = Form(...)):
        def work():
            from sra_aug.rules.selection import load_selection

            _need_model()
            path = existing(state.workdir, file)
            selection = load_selection(path)
            state.include, state.exclude = ", ".join(selection.include), ", ".join(selection.exclude)
            state.hops = selection.bridge_hops
            state.candidates = cand.list_candidates(state.nominal, selection.include, selection.exclude, state.hops)
            state.ticked, other = cand.ticked_by(state.nominal, selection, state.candidates)
            far = [f.target.replace("~", " ") for f in other if f.fault_class == "bridge"]
            state.bridges = "\n".join(far)
            state.selection, state.extra = state.rel(path), [f for f in other if f.fault_class != "bridge"]
            state.selection_note = f"loaded {state.selection}: {len(state.ticked)} candidates ticked"

        return act(request, "candidates", work)

    # --- Augmentation tab ------------------------------------------------------------------------
    def _augment_context() -> dict:
        from sra_aug.netlist.fault_values import fault_rows
        from sra_aug.netlist.model import Profile
        from sra_aug.report.diagram import diagram_svg

        ctx: dict = {"diagram": None, "faults": [], "scale": jobs.get("scale"),
                     "profiles": Profile.model_fields["type"].annotation.__args__}
        if state.augmented is not None:
            netlist = state.aug_netlist()
            ctx["diagram"] = diagram_svg(netlist)
            ctx["faults"] = fault_rows(netlist)
        return ctx

    @app.post("/augment", response_class=HTMLResponse)
    def augment_start(request: Request):
        def work():
            from sra_aug.atomic import atomic_write_text
            from sra_aug.netlist.io import save
            from sra_aug.netlist.resolve import resolve
            from sra_aug.report.diff import build_diff, render
            from sra_aug.rules.pipeline import augment

            _need_model()
            if not state.ticked and not bridge_pairs():
                raise InputError("no candidates ticked: choose them on the Candidates tab")
            result = augment(state.nominal, current_selection())
            resolve(result.netlist)
            stem = Path(state.model).stem
            out = inside(state.workdir, f"{stem}_aug.yaml")
            save(result.netlist, out)
            diff_path = inside(state.workdir, f"{stem}_diff.html")
            atomic_write_text(diff_path, render(build_diff(state.nominal, result.netlist), "html",
                                                state.nominal, result.netlist))
            state.augmented, state.diff = state.rel(out), state.rel(diff_path)
            return {"note": f"{len(result.added)} faults added -> {state.augmented}", "warnings": result.warnings}

        return act(request, "augment", work)

    @app.post("/augment/values", response_class=HTMLResponse)
    async def augment_values(request: Request):
        form = await request.form()

        def work():
            from sra_aug.netlist.fault_values import edit_faults
            from sra_aug.netlist.io import save

            netlist = state.aug_netlist()
            values: dict = {}
            for f in netlist.faults:
                discrete = f.active is not None and f.intensity is None  # set by 'active', not intensity
                for fld in ("scale", "t_on") if discrete else ("intensity", "scale", "t_on"):
                    raw = str(form.get(f"{f.name}.{fld}", "")).strip()
                    if raw:
                        values[f"{f.name}.{fld}"] = raw
                if discrete:
                    values[f"{f.name}.active"] = f"{f.name}.active" in form
                profile = str(form.get(f"{f.name}.profile", "")).strip()
                if profile:
                    values[f"{f.name}.profile"] = profile
            save(edit_faults(netlist, values), existing(state.workdir, state.augmented))
            return {"note": f"fault values written to {state.augmented}"}

        return await run_in_threadpool(act, request, "augment", work)

    @app.post("/augment/scale", response_class=HTMLResponse)
    def augment_scale(request: Request, method: str = Form("force"), faults: str = Form("")):
        def work():
            path = existing(state.workdir, state.augmented or "")
            netlist = state.aug_netlist()
            names = _split(faults) or None

            def run(job):
                from sra_aug.netlist.io import save
                from sra_aug.scale import scale_model

                outcome = scale_model(netlist, method, names, True, progress=job.message)
                save(outcome.netlist, path)
                return outcome

            jobs.start("scale", run)

        return act(request, "augment", work)

    @app.get("/augment/scale/status", response_class=HTMLResponse)
    def augment_scale_status(request: Request):
        return templates.TemplateResponse(request, "scale_status.html", {"scale": jobs.get("scale"), "s": state})

    @app.get("/augment/diff", response_class=HTMLResponse)
    def augment_diff():
        if state.diff is None:
            return HTMLResponse("<p>no diff yet</p>")
        return FileResponse(existing(state.workdir, state.diff), media_type="text/html")

    # --- Simulation and sweep tab ----------------------------------------------------------------
    def _simulate_context() -> dict:
        netlist = state.aug_netlist() if state.augmented else state.nominal
        faults = list(netlist.faults) if netlist is not None else []
        specs = [f"{f.name}.active" if f.intensity is None else f"{f.name}=0:1:0.25" for f in faults[:2]]
        return {"sim": jobs.get("simulate"), "sweep": jobs.get("sweep"), "modes": SWEEP_MODES,
                "fault_specs": "\n".join(specs),
                "outputs": ", ".join(netlist.outputs) if netlist is not None else "",
                "resumable": _journal_of(state.table) if state.table else False}

    def _journal_of(table: str) -> bool:
        from sra_aug.sweep.table import sidecar

        return sidecar(inside(state.workdir, table), "journal.jsonl").exists()

    @app.post("/simulate", response_class=HTMLResponse)
    def simulate(request: Request, signals: str = Form(""), settings: str = Form(""), t_end: str = Form("")):
        state.forms["simulate"] = {"signals": signals, "settings": settings, "t_end": t_end}

        def work():
            from sra_aug.analysis import compile_requirements
            from sra_aug.report.plots import overlay_figure
            from sra_aug.scenario import run as run_scenario
            from sra_aug.scenario.prepare import parse_overrides

            netlist = state.aug_netlist() if state.augmented else state.nominal
            if netlist is None:
                raise InputError("open a model first (Model tab)")
            overrides = parse_overrides(_split(settings))
            names = _split(signals) or list(netlist.outputs)
            # the model's outputs stay (its requirements read them), the chosen signals join them
            keep = list(dict.fromkeys([*netlist.outputs, *names])) if netlist.outputs else None
            end = _number(t_end, "t_end") if t_end.strip() else None
            checks = compile_requirements(netlist.requirements, netlist.source)

            def run(job):
                result = run_scenario(netlist, overrides, t_end=end, outputs=keep)
                job.message("plotting")
                shown = [n for n in names if n in result] or result.names[:4]
                runs = {}
                if overrides:
                    runs = {"with " + ", ".join(f"{k}={v}" for k, v in overrides.items()): result}
                    result = run_scenario(netlist, {}, t_end=end, outputs=keep)
                return {"plot": _png(overlay_figure(result, runs, shown)),
                        "outcomes": [o.to_dict() for o in checks.evaluate(next(iter(runs.values()), result))]}

            jobs.start("simulate", run)

        return act(request, "simulate", work)

    @app.get("/simulate/status", response_class=HTMLResponse)
    def simulate_status(request: Request):
        return templates.TemplateResponse(request, "sim_status.html", {"sim": jobs.get("simulate")})

    @app.post("/sweep/start", response_class=HTMLResponse)
    async def sweep_start(request: Request):
        form = await request.form()
        return await run_in_threadpool(act, request, "simulate", lambda: start_sweep(form, resume=False))

    @app.post("/sweep/resume", response_class=HTMLResponse)
    async def sweep_resume(request: Request):
        form = await request.form()
        return await run_in_threadpool(act, request, "simulate", lambda: start_sweep(form, resume=True))

    def start_sweep(form, resume: bool) -> None:
        state.forms["sweep"] = {k: str(v) for k, v in form.items()}
        from sra_aug.sweep.evaluate import NetlistModel
        from sra_aug.sweep.plan import check_axes, make_plan, parse_fault_option, plan_size

        path = existing(state.workdir, state.augmented or "")
        model = NetlistModel(state.aug_netlist())
        axes = [parse_fault_option(line.strip()) for line in str(form.get("faults", "")).splitlines() if line.strip()]
        check_axes(axes, model.faults())
        mode = str(form.get("mode", "one-at-a-time"))
        numbers = {}
        for key in ("samples", "seed", "workers", "limit"):
            raw = str(form.get(key, "")).strip()
            if raw:
                if not raw.isdigit():
                    raise InputError(f"{key}: expected a whole number, got {raw!r}")
                numbers[key] = int(raw)
        limit = numbers.get("limit", 2000)
        size = plan_size(axes, mode, samples=numbers.get("samples"))  # counted before it is built
        if size > limit:
            raise InputError(f"the plan has {size} scenarios, over the limit {limit}")
        plan = make_plan(axes, mode, samples=numbers.get("samples"), seed=numbers.get("seed"))
        table = inside(state.workdir, str(form.get("table") or "sweep.csv"))
        if table.suffix not in (".csv", ".parquet"):
            raise InputError(f"{form.get('table')}: the table is .csv or .parquet")
        threshold = "threshold" in form
        tol = _number(str(form.get("tol") or 0.05), "tol")
        scheduler = str(form.get("scheduler", "")).strip()
        records = {f.name: {"class": f.fault_class, "kind": f.kind, "domain": f.domain, "target": f.target}
                   for f in model.netlist.faults}
        info = {"name": model.netlist.model, "path": str(path), "faults": {a.fault: records[a.fault] for a in axes}}
        state.table = state.rel(table)

        def run(job):
            from sra_aug.sweep.execute import run_sweep

            if scheduler:
                from sra_aug.sweep.runner_dask import DaskRunner

                runner = DaskRunner(scheduler)
            else:
                from sra_aug.sweep.runner_local import LocalRunner

                runner = LocalRunner(numbers.get("workers", 1))
            job.note = runner.describe()
            with runner:
                return run_sweep(model, plan, table, runner, resume=resume, threshold_tol=tol if threshold else None,
                                 model_info=info, progress=job)

        jobs.start("sweep", run)

    @app.get("/sweep/status", response_class=HTMLResponse)
    def sweep_status(request: Request):
        return templates.TemplateResponse(request, "sweep_status.html", {"sweep": jobs.get("sweep"), "s": state})

    @app.post("/sweep/cancel", response_class=HTMLResponse)
    def sweep_cancel(request: Request):
        job = jobs.get("sweep")
        if job is not None:
            job.cancel()
        return templates.TemplateResponse(request, "sweep_status.html", {"sweep": job, "s": state})

    # --- Post-processing tab ---------------------------------------------------------------------
    def _post_context() -> dict:
        from sra_aug.report.fmea import fmea_lines
        from sra_aug.report.plots import sweep_figures
        from sra_aug.sweep.table import read_sweep
        from sra_aug.sweep.threshold import thresholds_beside

        ctx: dict = {"tables": [t for t in state.files((".csv", ".parquet")) if _has_manifest(t)], "table": None}
        if state.table is None or not inside(state.workdir, state.table).exists():
            return ctx
        path = inside(state.workdir, state.table)
        table, manifest = read_sweep(path)
        stamp = (str(path), path.stat().st_mtime_ns, path.stat().st_size)
        if state.figures[0] != stamp:  # drawn once per table version, not on every action of the tab
            state.figures = (stamp, [(title, _png(fig)) for _stem, title, fig in sweep_figures(table)])
        ctx.update(table=table, figures=state.figures[1],
                   thresholds=thresholds_beside(path), fmea=fmea_lines(table, manifest.get("model", {}).get("faults")))
        return ctx

    def _has_manifest(name: str) -> bool:
        from sra_aug.sweep.table import sidecar

        return sidecar(inside(state.workdir, name), "manifest.json").exists()

    @app.post("/post/table", response_class=HTMLResponse)
    def post_table(request: Request, table: str = Form(...)):
        def work():
            state.table = state.rel(existing(state.workdir, table))

        return act(request, "post", work)

    @app.post("/post/runs", response_class=HTMLResponse)
    def post_runs(request: Request, scenarios: str = Form(...), signals: str = Form(""), trajectory: str = Form("")):
        def work():
            from sra_aug.report.plots import (cones_of, nominal_row_of, overlay_figure, scenario_label,
                                              trajectory_data, trajectory_figure)
            from sra_aug.sweep.rerun import resimulate, signal_names
            from sra_aug.sweep.table import read_sweep

            if state.table is None:
                raise InputError("choose a sweep table first")
            path = existing(state.workdir, state.table)
            table, manifest = read_sweep(path)
            smodel, nominal, runs, by_id = resimulate(path, table, manifest, scenarios)
            plots = []
            if signals.strip():
                plots.append(("signals against nominal",
                              _png(overlay_figure(nominal, runs, signal_names(signals, "signals", nominal)))))
            if trajectory.strip():
                names = signal_names(trajectory, "trajectory", nominal)
                if not 2 <= len(names) <= 3:
                    raise InputError("trajectory: give X,Y or X,Y,YAW signals")
                row = nominal_row_of(table)
                labelled = {scenario_label(row, "nominal") if row else "nominal": nominal}
                labelled.update({scenario_label(by_id[i]): r for i, r in runs.items() if by_id[i] is not row})
                data = trajectory_data(labelled, names[0], names[1], names[2] if len(names) == 3 else None,
                                       cones_of(smodel.netlist))
                plots.append(("trajectory", _png(trajectory_figure(data))))
            if not plots:
                raise InputError("give signals to overlay or X,Y[,YAW] signals for the trajectory")
            return {"run_plots": plots}

        return act(request, "post", work)

    @app.get("/download")
    def download(path: str, fmt: str = ""):
        try:
            file = existing(state.workdir, path)
            if fmt == "parquet":
                from sra_aug.sweep.table import read_table

                data = _to_parquet(read_table(file))
                return Response(data, media_type="application/vnd.apache.parquet",
                                headers={"Content-Disposition": f'attachment; filename="{file.stem}.parquet"'})
            if fmt == "report":
                from sra_aug.report.html import sweep_report
                from sra_aug.sweep.table import read_sweep

                nominal = existing(state.workdir, state.model) if state.model else None
                return HTMLResponse(sweep_report(file, *read_sweep(file), nominal),
                                    headers={"Content-Disposition": f'attachment; filename="{file.stem}_report.html"'})
            return FileResponse(file, filename=file.name)
        except SraError as err:
            return PlainTextResponse(str(err), status_code=400)

    if model is not None:
        with state.lock:
            try:
                open_model(existing(state.workdir, model))
            except SraError as err:
                print(f"studio: {err}")
    return app


def _num(value) -> str:
    """A number for a table cell: 6 significant digits; anything else as it is."""
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def _to_parquet(table) -> bytes:
    """The table as Parquet bytes, written by the table's own writer through a temporary file."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "table.parquet"
        table.save(out)
        return out.read_bytes()
