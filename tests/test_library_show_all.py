"""`sra library show` of every registered type: bounded time and memory, never an internal error.

Fault counterparts have a function and a profile choice per faultable parameter (up to 1e21
combinations): their equations are shown for the defaults, other cases on request (--case)."""

import time
import tracemalloc

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.library import registry
from sra_aug.library.reference import MAX_CASES, combination_count, type_markdown

cli = CliRunner()


def test_every_registered_type_is_shown_quickly_and_in_little_memory():
    reg = registry()
    slowest = 0.0
    for name in reg.names():
        t0 = time.perf_counter()
        text = type_markdown(reg[name])
        slowest = max(slowest, time.perf_counter() - t0)
        assert text.startswith(f"### `{name}`") and "Equations" in text
    assert slowest < 2.0
    worst = sorted(reg.names(), key=lambda n: combination_count(reg[n]))[-3:]
    assert combination_count(reg[worst[-1]]) > 1e20  # the Driver counterpart: what blew up before
    tracemalloc.start()
    for name in worst:
        type_markdown(reg[name])
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 200e6


def test_cli_shows_the_diode_counterpart_and_offers_the_other_cases():
    res = cli.invoke(app, ["library", "show", "faults.electrical.Diode"])
    assert res.exit_code == 0, res.output
    assert "combinations of structural parameters" in res.stdout and "--case NAME=VALUE" in res.stdout
    res = cli.invoke(app, ["library", "show", "faults.electrical.Resistor", "--case", "R_function=multiplicative"])
    assert res.exit_code == 0 and "v - i_law*R*((R_scale*R_intensity)^R_n*R_c0 + 1)" in res.stdout


@pytest.mark.parametrize("args", [["--case", "open_profile=signal"], ["--case", "open_profile=signal", "--json"]])
def test_a_case_that_cannot_stand_alone_is_said_so_not_an_internal_error(args):
    res = cli.invoke(app, ["library", "show", "faults.electrical.Resistor", *args])
    assert res.exit_code == 0, res.output
    assert "a signal profile needs the u_fault input" in res.stdout


def test_a_wrong_case_is_a_usage_error():
    res = cli.invoke(app, ["library", "show", "faults.electrical.Resistor", "--case", "R_function=exp"])
    assert res.exit_code == 2 and "R_function takes none, multiplicative" in res.stderr
    assert MAX_CASES >= 2  # nominal types (at most 2 cases) keep every case in docs/library.md
