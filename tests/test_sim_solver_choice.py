"""solver: auto — LSODA for small models, a stiffness probe (spectral radius times the horizon)
choosing explicit or BDF for large ones, BDF where the choice fails; every choice checked against
the RC low-pass's closed form v = V*(1 - exp(-(t - t_step)/RC))."""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.sparse import block_diag, diags
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.sim import stiffness
from sra_aug.sim.compile import compile_model

RC = "examples/models/rc_lowpass.yaml"  # V = 10 V stepped at 0.1 s, RC = 0.1 s


def rc_exact(t):
    return np.where(t > 0.1, 10.0 * (1.0 - np.exp(-(t - 0.1) / 0.1)), 0.0)


@pytest.fixture(scope="module")
def rc():
    return compile_model(resolve(load(RC)))


def test_lsoda_by_name_gets_a_callable_jacobian_and_follows_the_closed_form(rc):
    r = rc.simulate(solver="LSODA")
    assert r.solver["method"] == "LSODA" and r.solver["requested"] == "LSODA"
    np.testing.assert_allclose(r["C1.v"], rc_exact(r.time), atol=1e-4)


def test_auto_picks_lsoda_for_a_small_model(rc):
    r = rc.simulate()
    assert r.solver["requested"] == "auto" and r.solver["method"] == "LSODA"
    assert "switches between Adams" in r.solver["reason"]
    np.testing.assert_allclose(r["C1.v"], rc_exact(r.time), atol=1e-4)


def test_the_probe_picks_an_explicit_method_for_a_non_stiff_model(rc, monkeypatch):
    monkeypatch.setattr(stiffness, "SWITCHING_LIMIT", 0)
    r = rc.simulate()
    # rho = 1/RC = 10 1/s over 1 s: an index of 10, far below the limit; rtol 1e-6 takes DOP853
    assert r.solver["method"] == "DOP853" and r.solver["spectral_radius"] == pytest.approx(10.0, rel=1e-9)
    assert r.solver["stiffness_index"] == pytest.approx(10.0, rel=1e-9)
    np.testing.assert_allclose(r["C1.v"], rc_exact(r.time), atol=1e-4)
    assert rc.simulate(rtol=1e-3).solver["method"] == "RK45"


def test_an_explicit_run_past_its_budget_is_finished_by_bdf(rc, monkeypatch):
    monkeypatch.setattr(stiffness, "SWITCHING_LIMIT", 0)
    monkeypatch.setattr(stiffness, "explicit_budget", lambda choice, span: 5)
    r = rc.simulate()
    assert r.ok and r.solver["method"] == "BDF" and "BDF from t = " in r.solver["reason"]
    np.testing.assert_allclose(r["C1.v"], rc_exact(r.time), atol=1e-3)


def test_a_failing_lsoda_falls_back_to_bdf(rc, monkeypatch):
    import types

    import scipy.integrate

    original = scipy.integrate.solve_ivp

    def lsoda_fails(fun, span, y0, method, **kw):
        if method == "LSODA":  # what scipy returns when LSODA gives up at the start
            return types.SimpleNamespace(status=-1, message="Unexpected istate in LSODA.", sol=None,
                                         t=np.array([span[0]]), y=np.asarray(y0, dtype=float)[:, None])
        return original(fun, span, y0, method=method, **kw)

    monkeypatch.setattr(scipy.integrate, "solve_ivp", lsoda_fails)
    r = rc.simulate()
    assert r.ok and r.solver["method"] == "BDF" and "LSODA failed at t = 0" in r.solver["reason"]
    np.testing.assert_allclose(r["C1.v"], rc_exact(r.time), atol=1e-3)


@pytest.mark.parametrize("matrix", [True, False])
def test_power_iteration_finds_the_spectral_radius_of_a_large_model(matrix):
    n = 400
    decay = diags(-np.linspace(1.0, 3e4, n))  # real eigenvalues, the largest 3e4 in modulus
    spin = block_diag([np.array([[0.0, 40.0], [-40.0, 0.0]])] * (n // 2), format="csr")  # +-40i
    for a, rho in ((decay.tocsr(), 3e4), (spin, 40.0)):
        rhs = lambda t, x, a=a: a @ x  # noqa: E731
        est = stiffness.spectral_radius(rhs, a if matrix else None, n, 0.0, np.ones(n))
        assert est == pytest.approx(rho, rel=0.05)
    stiff = stiffness.choose(lambda t, x: decay @ x, decay.tocsr(), n, 0.0, np.ones(n), 1.0, 1e-6)
    calm = stiffness.choose(lambda t, x: spin @ x, spin, n, 0.0, np.ones(n), 1.0, 1e-6)
    assert stiff.method == "BDF" and "stiff:" in stiff.reason
    assert calm.method == "DOP853" and "not stiff" in calm.reason


def test_the_choice_is_in_simulate_and_compile_json():
    runner = CliRunner()
    res = runner.invoke(app, ["simulate", RC, "--json"])
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["solver"]["method"] == "LSODA"
    res = runner.invoke(app, ["compile", RC, "--emit", "blt", "--json"])
    assert res.exit_code == 0, res.output
    assert json.loads(res.stdout)["solver"]["method"] == "LSODA"
    res = runner.invoke(app, ["compile", RC, "--emit", "blt"])
    assert "solver: auto -> LSODA" in res.stderr
