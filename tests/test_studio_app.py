"""`sra studio` without a browser: the token, the work-folder fence, uploads, cancel and resume.

Requests go through Starlette's TestClient (httpx) to the real app; the library calls behind the
routes are the same as in the browser test, so here the checks are the refusals and the job life
cycle, each against what the files on disk say.
"""

from __future__ import annotations

import os
import shutil
import time
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="sra studio needs its extra: pip install -e '.[studio]'")

from fastapi.testclient import TestClient  # noqa: E402

from sra_aug.studio.app import create_app  # noqa: E402
from sra_aug.studio.security import MAX_BODY, MAX_UPLOAD, inside, token_ok  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
TOKEN = "t0ken-for-tests"
HX = {"hx-request": "true"}


@pytest.fixture
def work(tmp_path) -> Path:
    folder = tmp_path / "work"
    folder.mkdir()
    shutil.copy(ROOT / "examples/models/circuit_fig2.yaml", folder / "fig2.yaml")
    shutil.copy(ROOT / "examples/selections/circuit_fig2.yaml", folder / "fig2_select.yaml")
    shutil.copy(ROOT / "examples/requirements/circuit_fig2.yaml", folder / "req.yaml")
    (tmp_path / "secret.yaml").write_text("sra: 1\nmodel: secret\ncomponents: []\nconnections: []\n")
    return folder


@pytest.fixture
def client(work):
    app = create_app(work, TOKEN)
    with TestClient(app) as c:
        c.get(f"/?token={TOKEN}")  # the first visit sets the cookie
        yield c


def _wait(client, kind: str, timeout: float = 60):
    job = client.app.state.jobs.get(kind)
    deadline = time.monotonic() + timeout
    while job.running:
        assert time.monotonic() < deadline, f"{kind} job still running"
        time.sleep(0.05)
    return job


def test_requests_without_the_token_are_refused(work):
    app = create_app(work, TOKEN)
    with TestClient(app) as c:
        for method, url in (("get", "/"), ("get", "/tab/model"), ("get", "/static/htmx.min.js"),
                            ("get", "/download?path=fig2.yaml"), ("post", "/model/open")):
            r = getattr(c, method)(url)
            assert r.status_code == 403 and "access token" in r.text, url
        assert c.get("/?token=wrong").status_code == 403
        c.cookies.set("sra_studio_token", TOKEN[:-1] + "x")
        assert c.get("/").status_code == 403
        c.cookies.clear()
        r = c.get(f"/?token={TOKEN}")
        assert r.status_code == 200 and "sra studio" in r.text
        cookie = r.headers["set-cookie"]
        assert "httponly" in cookie.lower() and "samesite=strict" in cookie.lower()
        assert c.get("/static/htmx.min.js").status_code == 200  # the cookie now stands for the token
    with TestClient(app) as c:  # no cookie: the header stands for the token too
        assert c.get("/tab/model", headers={"x-studio-token": TOKEN}).status_code == 200


def test_token_comparison():
    assert token_ok("abc", "abc") and not token_ok("abd", "abc") and not token_ok(None, "abc") and not token_ok("", "abc")


def test_paths_outside_the_work_folder_are_refused(client, work, tmp_path):
    for name in ("../secret.yaml", str(tmp_path / "secret.yaml"), "/etc/passwd", "sub/../../secret.yaml"):
        r = client.post("/model/open", data={"path": name}, headers=HX)
        assert r.status_code == 400 and "outside the work folder" in r.text, name
        r = client.get("/download", params={"path": name})
        assert r.status_code == 400 and "outside the work folder" in r.text, name
    os.symlink(tmp_path / "secret.yaml", work / "link.yaml")  # a link inside that points out
    r = client.post("/model/open", data={"path": "link.yaml"}, headers=HX)
    assert r.status_code == 400 and "outside the work folder" in r.text
    r = client.post("/candidates/save", data={"file": "../escape.yaml"}, headers=HX)
    assert r.status_code == 400  # no model yet, or outside: nothing written either way
    assert not (tmp_path / "escape.yaml").exists()
    with pytest.raises(Exception, match="outside the work folder"):
        inside(work, "..")


def test_malformed_and_oversized_uploads_are_refused(client, work):
    r = client.post("/model/upload", files={"file": ("bad.yaml", b"sra: 1\nmodel: [\n")}, headers=HX)
    assert r.status_code == 400 and "bad.yaml:3:1: malformed YAML" in r.text
    r = client.post("/model/upload", files={"file": ("evil.yaml", b"sra: 1\nmodel: !!python/object:os.system x\n")},
                    headers=HX)
    assert r.status_code == 400  # the safe loader builds no objects from tags
    r = client.post("/model/upload", files={"file": ("big.yaml", b"#" * (MAX_UPLOAD + 10))}, headers=HX)
    assert r.status_code == 400 and "larger than" in r.text
    r = client.post("/model/upload", files={"file": ("huge.yaml", b"#" * (MAX_BODY + 1))}, headers=HX)
    assert r.status_code == 413  # refused from its Content-Length, before the body is read
    r = client.post("/model/upload", files={"file": ("notes.txt", b"hello")}, headers=HX)
    assert r.status_code == 400 and "a model is .yaml" in r.text
    assert not (work / "uploads").exists() or not any((work / "uploads").iterdir())  # nothing kept
    good = (ROOT / "examples/models/rc_lowpass.yaml").read_bytes()
    r = client.post("/model/upload", files={"file": ("../../rc.yaml", good)}, headers=HX)
    assert r.status_code == 200 and (work / "uploads" / "rc.yaml").read_bytes() == good
    assert "rc_lowpass" in r.text


def test_validation_error_shown_at_its_line(client, work):
    text = (work / "fig2.yaml").read_text().replace("{R: 220 Ohm}", "{R: 220 kg}")
    (work / "broken.yaml").write_text(text)
    line = next(i for i, ln in enumerate(text.splitlines(), 1) if "220 kg" in ln)
    r = client.post("/model/open", data={"path": "broken.yaml"}, headers=HX)
    assert r.status_code == 400
    assert f"broken.yaml:{line}:" in r.text
    assert f'<span class="mark">{line:5d}' in r.text and "220 kg" in r.text


def test_selection_round_trip_and_augmentation(client, work):
    from sra_aug.netlist.io import load
    from sra_aug.rules.selection import load_selection
    from sra_aug.studio.candidates import placed

    assert client.post("/model/open", data={"path": "fig2.yaml"}, headers=HX).status_code == 200
    r = client.post("/candidates/load", data={"file": "fig2_select.yaml"}, headers=HX)
    assert r.status_code == 200 and "4 candidates ticked" in r.text
    ticked = sorted(client.app.state.session.ticked)
    r = client.post("/candidates/save", data={"cand": [str(i) for i in ticked], "file": "again.yaml", "hops": "1"},
                    headers=HX)
    assert r.status_code == 200
    nominal = load(work / "fig2.yaml")
    ours = {k for k, _ in placed(nominal, load_selection(work / "again.yaml"))}
    paper = {k for k, _ in placed(nominal, load_selection(work / "fig2_select.yaml"))}
    assert ours == paper and len(ours) == 4
    r = client.post("/augment", headers=HX)
    assert r.status_code == 200 and "4 faults added" in r.text
    assert {f.name for f in load(work / "fig2_aug.yaml").faults} == {"R1.R", "looseContact1", "shortToGround1", "short1"}
    diff = client.get("/augment/diff").text
    assert "Model diff" in diff and "shortToGround1" in diff
    r = client.post("/augment/values", data={"shortToGround1.intensity": "0.4", "short1.intensity": "2"}, headers=HX)
    assert r.status_code == 400 and "[0, 1]" in r.text  # intensity 2 refused, file unchanged
    assert all(f.intensity == 0 for f in load(work / "fig2_aug.yaml").faults)
    r = client.post("/augment/values", data={"shortToGround1.intensity": "0.4", "shortToGround1.profile": "step",
                                             "shortToGround1.t_on": "0.5", "short1.scale": "250"}, headers=HX)
    assert r.status_code == 200
    f = {f.name: f for f in load(work / "fig2_aug.yaml").faults}
    assert f["shortToGround1"].intensity == 0.4 and f["shortToGround1"].profile.type == "step"
    assert f["shortToGround1"].profile.t_on == 0.5 and f["short1"].scale == 250


def test_sweep_cancel_resume_runs_and_scale(client, work):
    from sra_aug.netlist.io import load
    from sra_aug.sweep.table import read_table, sidecar

    client.post("/model/open", data={"path": "fig2.yaml", "requirements": "req.yaml"}, headers=HX)
    client.post("/candidates/load", data={"file": "fig2_select.yaml"}, headers=HX)
    client.post("/augment", headers=HX)
    form = {"faults": "shortToGround1=0,0.5,1\nlooseContact1=0,0.5,1", "mode": "one-at-a-time",
            "workers": "1", "table": "sw.csv", "limit": "2000"}
    app = client.app
    r = client.post("/sweep/start", data=form, headers=HX)
    assert r.status_code == 200
    app.state.jobs.get("sweep").cancel()  # takes effect at the first finished chunk
    job = _wait(client, "sweep")
    assert job.status == "cancelled" and 0 < job.done < 5
    journal = sidecar(work / "sw.csv", "journal.jsonl")
    assert journal.exists() and not (work / "sw.csv").exists()
    assert "disabled" not in client.get("/tab/simulate", headers=HX).text.split('id="resume-sweep"')[1].split(">")[0]
    r = client.post("/sweep/start", data=form, headers=HX)  # a fresh start would overwrite: refused
    assert "unfinished sweep" in _wait(client, "sweep").error
    client.post("/sweep/resume", data=form, headers=HX)
    job = _wait(client, "sweep")
    assert job.status == "done", job.error
    assert job.result.resumed > 0 and job.result.resumed + job.result.computed == 5
    table = read_table(work / "sw.csv")
    assert len(table.rows) == 5 and not journal.exists()
    by_values = {tuple(v for _, v in row.values): dict(row.checks) for row in table.rows}
    assert by_values[(0.0, 0.0)]["charged"] == 1 and by_values[(1.0, 0.0)]["charged"] == 0
    status = client.get("/sweep/status").text
    assert 'id="sweep-done"' in status and "5 rows" in status

    # downloads: the table as CSV and Parquet (the same rows), the report page, the augmented model
    import pyarrow.parquet as pq

    assert client.get("/download", params={"path": "sw.csv"}).text == (work / "sw.csv").read_text()
    parquet = client.get("/download", params={"path": "sw.csv", "fmt": "parquet"})
    (work / "sw.parquet").write_bytes(parquet.content)
    assert pq.read_table(work / "sw.parquet").column("scenario").to_pylist() == [r.scenario for r in table.rows]
    report = client.get("/download", params={"path": "sw.csv", "fmt": "report"}).text
    assert "Fault sweep of circuit_fig2" in report and "shortToGround1" in report
    assert client.get("/download", params={"path": "fig2_aug.yaml"}).text == (work / "fig2_aug.yaml").read_text()
    r = client.post("/sweep/start", data={**form, "mode": "grid", "faults": "short1=0:1:0.001\nR1.R=0:1:0.001"},
                    headers=HX)
    assert r.status_code == 400 and "1002001 scenarios, over the limit 2000" in r.text

    # a scenario of the finished sweep re-simulated against nominal; an unknown id is refused
    r = client.post("/post/runs", data={"scenarios": "s000001", "signals": "C1.v", "trajectory": "C1.v,L1.i"},
                    headers=HX)
    assert r.status_code == 200
    runs = r.text.split('id="run-plots"')[1]
    assert runs.count("data:image/png;base64,") == 2 and 'alt="signals against nominal"' in runs
    assert 'alt="trajectory"' in runs  # the Figure-15 path plot (here without cones: no ConeCheck)
    r = client.post("/post/runs", data={"scenarios": "s000009", "signals": "C1.v"}, headers=HX)
    assert r.status_code == 400 and "no scenario &#39;s000009&#39;" in r.text

    # the scale of one fault, estimated and verified in the background, written into the model
    assert client.post("/augment/scale", data={"method": "force", "faults": "shortToGround1"},
                       headers=HX).status_code == 200
    job = _wait(client, "scale")
    assert job.status == "done", job.error
    page = client.get("/augment/scale/status").text
    assert 'id="scale-verification"' in page and page.count("<tr class=") == len(job.result.checks) > 0
    written = {f.name: f.scale for f in load(work / "fig2_aug.yaml").faults}
    assert all(written[e.fault] == e.scale for e in job.result.estimates if e.estimated)


def test_static_files_and_templates_ship_in_the_wheel():
    """pyproject's package-data globs (expanded as setuptools does) cover every studio asset."""
    import glob
    import tomllib

    package = ROOT / "sra_aug"
    patterns = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]["sra_aug"]
    shipped = {(package / p).resolve() for pat in patterns for p in glob.glob(pat, root_dir=package, recursive=True)}
    assets = [p.resolve() for sub in ("static", "templates") for p in (package / "studio" / sub).iterdir()]
    assert {p.name for p in assets} >= {"htmx.min.js", "htmx.LICENSE.txt", "studio.js", "studio.css", "page.html"}
    assert not [str(p) for p in assets if p not in shipped]


def test_the_command_checks_its_options_and_prints_the_tokened_url(tmp_path, monkeypatch, capsys):
    import uvicorn
    from typer.testing import CliRunner

    from sra_aug.cli.common import app as cli
    from sra_aug.studio.server import serve

    runner = CliRunner()
    done = runner.invoke(cli, ["studio", "--workdir", str(tmp_path / "nowhere")])
    assert done.exit_code == 2 and "no such folder" in done.output
    done = runner.invoke(cli, ["studio", "--workdir", str(tmp_path), "--port", "70000"])
    assert done.exit_code == 2 and "out of range" in done.output
    calls = []
    monkeypatch.setattr(uvicorn, "run", lambda app, host, port, log_level: calls.append((host, port)))
    serve(None, 8765, tmp_path)
    out = capsys.readouterr()
    assert calls == [("127.0.0.1", 8765)] and "warning" not in out.err
    url = out.out.strip().split()[-1]
    assert url.startswith("http://127.0.0.1:8765/?token=") and len(url.split("=")[1]) >= 32
    serve(None, 9000, tmp_path, host="0.0.0.0")
    out = capsys.readouterr()
    assert calls[-1] == ("0.0.0.0", 9000) and "warning: the studio listens on 0.0.0.0" in out.err
    assert out.out.split("=")[1] != url.split("=")[1]  # a new token for every start


def test_a_modelica_source_opens_through_the_importer(client, work):
    from sra_aug.netlist.io import load

    source = ROOT / "tests/data/msl/Mechanics.Translational.Examples.Damper/Damper.mo"
    shutil.copy(source, work / "Damper.mo")
    r = client.post("/model/open", data={"path": "Damper.mo"}, headers=HX)
    assert r.status_code == 200
    names = {c.name for c in load(work / "Damper.mo").components}
    assert names and all(f'data-component="{n}"' in r.text for n in names)
    r = client.post("/model/open", data={"path": "Damper.mo", "model_class": "NoSuchClass"}, headers=HX)
    assert r.status_code == 400 and "NoSuchClass" in r.text
