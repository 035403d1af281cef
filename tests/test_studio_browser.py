"""`sra studio` driven in a real headless Chromium: the paper's Figure-2 workflow, tab by tab.

Open the Figure-2 circuit with its requirements, tick the Figure-2 candidates in the tree, save
them as a selection file, start the augmentation and find the fault elements in the diagram, run
a 2-fault grid sweep with the progress bar, then read the Figure-17 table and a plot. Each step
asserts on the page; a screenshot of every tab goes to the artefact folder (``SRA_STUDIO_SHOTS``,
default a pytest tmp folder; docs/img/studio/ holds the ones docs/studio.md shows).

Needs Debian's ``chromium`` and ``chromium-driver`` and the ``selenium`` client (.ci/run installs
them); skipped, saying what is missing, where they are not there.
"""

from __future__ import annotations

import os
import shutil
import socket
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="sra studio needs its extra: pip install -e '.[studio]'")
webdriver = pytest.importorskip("selenium.webdriver", reason="the browser test needs selenium (pip install selenium)")

from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support.ui import Select, WebDriverWait  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-dev-shm-usage", "--window-size=1400,1000")
TOKEN = "browser-test-token"
FIG2 = {"component/parametric/R1", "connector/loose_contact/R2.p", "connector/short_to_ground/L1.n",
        "bridge/short/R2.n~L1.n"}  # the bridge across L1: between two junctions of consuming components


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def studio(tmp_path_factory):
    import uvicorn

    from sra_aug.studio.app import create_app

    work = tmp_path_factory.mktemp("studio")
    shutil.copy(ROOT / "examples/models/circuit_fig2.yaml", work / "circuit_fig2.yaml")
    shutil.copy(ROOT / "examples/requirements/circuit_fig2.yaml", work / "requirements.yaml")
    port = _free_port()
    server = uvicorn.Server(uvicorn.Config(create_app(work, TOKEN), host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 20
    while not server.started:
        assert time.monotonic() < deadline, "the studio server did not start"
        time.sleep(0.05)
    yield work, f"http://127.0.0.1:{port}"
    server.should_exit = True
    thread.join(10)


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    if not (CHROMIUM and DRIVER):
        pytest.skip("no chromium/chromedriver on this machine (apt-get install chromium chromium-driver)")
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in FLAGS:
        options.add_argument(flag)
    options.add_argument(f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}")
    driver = webdriver.Chrome(options=options, service=webdriver.ChromeService(executable_path=DRIVER))
    driver.set_page_load_timeout(30)
    yield driver
    driver.quit()


@pytest.fixture(scope="module")
def shots(tmp_path_factory) -> Path:
    folder = Path(os.environ.get("SRA_STUDIO_SHOTS") or tmp_path_factory.mktemp("studio-screenshots"))
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def _wait(driver, css: str, timeout: float = 30):
    return WebDriverWait(driver, timeout).until(lambda d: d.find_element(By.CSS_SELECTOR, css))


def _shot(driver, folder: Path, name: str) -> None:
    driver.execute_script("window.scrollTo(0, 0)")
    height = driver.execute_script(
        "return document.documentElement.scrollHeight + window.outerHeight - window.innerHeight")
    driver.set_window_size(1400, min(max(height, 700), 2400))
    driver.save_screenshot(str(folder / f"{name}.png"))
    driver.set_window_size(1400, 1000)
    assert (folder / f"{name}.png").stat().st_size > 10_000


def _tab(driver, name: str) -> None:
    driver.find_element(By.ID, f"tab-{name}").click()
    shown = "const s = document.querySelector('#main > section'); return s && s.dataset.tab"
    WebDriverWait(driver, 15).until(lambda d: d.execute_script(shown) == name)


def test_figure2_workflow_in_the_browser(studio, browser, shots):
    from sra_aug.netlist.io import load
    from sra_aug.rules.selection import load_selection
    from sra_aug.studio.candidates import placed

    work, url = studio
    d = browser
    d.get(f"{url}/?token={TOKEN}")
    assert d.find_element(By.CSS_SELECTOR, "header h1").text == "sra studio"

    # Model tab: open the circuit with its requirements; the diagram and the SI table appear
    d.find_element(By.ID, "model-path").send_keys("circuit_fig2.yaml")
    d.find_element(By.ID, "req-path").send_keys("requirements.yaml")
    d.find_element(By.ID, "open-model").click()
    _wait(d, "#model-diagram svg")
    boxes = {e.get_attribute("data-component") for e in d.find_elements(By.CSS_SELECTOR, "#model-diagram g.comp")}
    assert boxes == {"V1", "R1", "R2", "L1", "C1", "G"}
    rows = {r.find_elements(By.TAG_NAME, "td")[0].text: r.text for r in d.find_elements(By.CSS_SELECTOR, "#components tbody tr")}
    assert "C = 0.001" in rows["C1"] and "R = 220" in rows["R2"]  # 1 mF and 220 Ohm in SI
    assert "charged" in d.find_element(By.ID, "requirements").text
    _shot(d, shots, "model")

    # Candidates tab: tick the four Figure-2 candidates, save the selection file
    _tab(d, "candidates")
    leaves = {e.get_attribute("data-candidate"): e for e in d.find_elements(By.CSS_SELECTOR, "#tree input[name=cand]")}
    assert FIG2 <= leaves.keys() and len(leaves) == 38  # every rule's candidates that can act on this circuit
    for key in sorted(FIG2):
        d.execute_script("arguments[0].scrollIntoView()", leaves[key])
        leaves[key].click()
    sel = d.find_element(By.ID, "sel-file")
    sel.clear()
    sel.send_keys("fig2_selection.yaml")
    d.find_element(By.ID, "save-selection").click()
    assert "4 candidates ticked" in _wait(d, "#sel-note").text
    saved = load_selection(work / "fig2_selection.yaml")
    nominal = load(work / "circuit_fig2.yaml")
    paper = load_selection(ROOT / "examples/selections/circuit_fig2.yaml")
    assert {k for k, _ in placed(nominal, saved)} == {k for k, _ in placed(nominal, paper)}  # the paper's faults
    _shot(d, shots, "candidates")

    # Augmentation tab: start it; the fault elements are red boxes in the diagram
    _tab(d, "augment")
    d.find_element(By.ID, "start-augmentation").click()
    assert "4 faults added" in _wait(d, "#aug-note").text
    red = {e.get_attribute("data-component") for e in d.find_elements(By.CSS_SELECTOR, "#aug-diagram g.comp.fault")}
    assert red == {"looseContact1", "shortToGround1", "short1"}
    carrier = d.find_element(By.CSS_SELECTOR, "#aug-diagram g.comp.carrier")
    assert carrier.get_attribute("data-component") == "R1"
    assert d.find_element(By.CSS_SELECTOR, "#aug-diagram g.comp.fault rect").get_attribute("fill") == "#e34a33"
    faults = [r.find_elements(By.TAG_NAME, "td")[0].text for r in d.find_elements(By.CSS_SELECTOR, "#faults tbody tr")]
    assert faults == ["R1.R", "looseContact1", "shortToGround1", "short1"]
    _shot(d, shots, "augment")

    # Simulation and sweep tab: one faulted run (plot + outcomes), then a 2-fault grid sweep
    _tab(d, "simulate")
    d.find_element(By.ID, "sim-settings").send_keys("shortToGround1.intensity=0.3")
    d.find_element(By.ID, "simulate").click()
    _wait(d, "#sim-plot")
    outcomes = d.find_element(By.ID, "sim-outcomes").text
    assert "charged violated" in outcomes and "supply_current fulfilled" in outcomes
    box = d.find_element(By.ID, "sweep-faults")
    box.clear()
    box.send_keys("shortToGround1=0,0.5,1\nlooseContact1=0,0.5,1")
    Select(d.find_element(By.ID, "sweep-mode")).select_by_visible_text("grid")
    d.find_element(By.ID, "start-sweep").click()
    done = _wait(d, "#sweep-done", timeout=60)
    assert done.text.startswith("9 rows (9 computed")
    bar = d.find_element(By.ID, "sweep-progress")
    assert bar.get_attribute("value") == bar.get_attribute("max") == "9"
    _shot(d, shots, "simulate")

    # Post-processing tab: the Figure-17 table with coloured checks, and the plots
    d.find_element(By.ID, "to-post").click()
    table = _wait(d, "#sweep-table")
    head = [th.text for th in table.find_elements(By.CSS_SELECTOR, "thead th")]
    assert head == ["scenario", "shortToGround1.intensity", "looseContact1.intensity", "charged", "supply_current", "status"]
    cells = {tuple(td.text for td in r.find_elements(By.TAG_NAME, "td")[1:3]): r.find_elements(By.TAG_NAME, "td")
             for r in table.find_elements(By.CSS_SELECTOR, "tbody tr")}
    assert len(cells) == 9
    nominal_row, shorted = cells[("0", "0")], cells[("1", "0")]
    assert nominal_row[3].text == "1" and "c1" in nominal_row[3].get_attribute("class")
    assert shorted[3].text == "0" and "c0" in shorted[3].get_attribute("class")  # drained through the short
    plots = d.find_elements(By.CSS_SELECTOR, "#sweep-plots img")
    assert len(plots) >= 3  # effect over each fault and a heat map per requirement
    assert all(d.execute_script("return arguments[0].naturalWidth", p) > 200 for p in plots)
    assert any("heat" in p.get_attribute("alt") or " x " in p.get_attribute("alt") for p in plots)
    # filtering hides rows; the FMEA draft names the short as the fault that breaks 'charged'
    d.find_element(By.ID, "filter").send_keys("s000008")
    visible = [r for r in table.find_elements(By.CSS_SELECTOR, "tbody tr") if r.is_displayed()]
    assert [r.find_element(By.TAG_NAME, "td").text for r in visible] == ["s000008"]
    d.find_element(By.ID, "filter").send_keys(Keys.CONTROL, "a", Keys.DELETE)
    assert all(r.is_displayed() for r in table.find_elements(By.CSS_SELECTOR, "tbody tr"))
    fmea = d.find_element(By.ID, "fmea").text
    assert "shortToGround1" in fmea and "charged" in fmea
    _shot(d, shots, "post")
