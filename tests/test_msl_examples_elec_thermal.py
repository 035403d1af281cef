"""MSL v4.0.0 examples (electrical, thermal, blocks), rebuilt from the library as netlists, land
inside the 2e-3 tube of the official reference results on every signal of their
comparisonSignals.txt (tests/data/msl/README.md)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import expm

from sra_aug.netlist.io import load
from sra_aug.scenario import run
from sra_aug.sim.compare import compare
from sra_aug.sim.result import read_result

DATA = Path(__file__).parent / "data" / "msl"

EXAMPLES = ["TwoMasses", "ControlledTemperature", "CauerLowPassAnalog", "CharacteristicIdealDiodes",
            "HeatingRectifier"]


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_inside_the_reference_tube(name):
    reference = read_result(DATA / f"{name}.csv")
    result = run(load(DATA / f"{name}.yaml"), {})
    assert result.status == "ok"
    deviations = compare(reference, result, tol=2e-3)
    assert len(deviations) == len(reference.names) - ("time" in reference.names)
    outside = [(d.name, d.deviation, d.time) for d in deviations if not d.inside]
    assert not outside, outside


def _motor_exact(times: np.ndarray) -> dict[str, np.ndarray]:
    """MSL's Motor solved in closed form: between the table's breakpoints the losses are constant,
    so the two temperatures obey x' = A x + b, x(t + h) = e^(A h) x + A^-1 (e^(A h) - I) b (one
    matrix exponential of the augmented system per piece). The winding's loss grows by alpha per
    kelvin above T_ref: Cw*Tw' = Qw*(1 + alpha*(Tw - T_ref)) - G*(Tw - Tc); the core's:
    Cc*Tc' = Qc + G*(Tw - Tc) - Gc*(Tc - T_amb). Qw = 100 W on [0, 360) of every 600 s, 1000 W on
    [360, 600); Qc = 500 W."""
    cw, cc, g, gc, t_amb, t_ref, alpha = 2500.0, 25000.0, 10.0, 25.0, 293.15, 368.15, 3.03e-3
    flows: dict[tuple[float, float], np.ndarray] = {}  # e^(M h) by (Qw, h): the steps repeat

    def flow(qw: float, h: float) -> np.ndarray:
        if (qw, h) not in flows:
            m = np.zeros((3, 3))
            m[:2, :2] = [[(qw * alpha - g) / cw, g / cw], [g / cc, -(g + gc) / cc]]
            m[:2, 2] = [qw * (1.0 - alpha * t_ref) / cw, (500.0 + gc * t_amb) / cc]
            flows[qw, h] = expm(m * h)
        return flows[qw, h]

    x, t, out = np.array([t_amb, t_amb]), 0.0, []
    for t_next in times:
        while t < t_next:
            phase = t % 600.0
            qw, stop = (100.0, t - phase + 360.0) if phase < 360.0 else (1000.0, t - phase + 600.0)
            stop = min(stop, t_next)
            x = (flow(qw, round(stop - t, 9)) @ np.r_[x, 1.0])[:2]
            t = stop
        out.append(x)
    w, c = np.array(out).T
    return {"winding.T": w, "core.T": c}


def test_motor_inside_the_tube_of_its_closed_form(tmp_path):
    # MSL's reference result of Thermal.HeatTransfer.Examples.Motor is not in the stored copies of
    # MAP-LIB_ReferenceResults (its CSV is listed but absent); the linear model with piecewise
    # constant losses is solved exactly instead (comparisonSignals.txt: core.T, winding.T)
    times = np.arange(0.0, 7201.0, 5.0)
    exact = _motor_exact(times)
    path = tmp_path / "Motor.csv"
    path.write_text("time,core.T,winding.T\n" + "".join(
        f"{t:g},{float(c)!r},{float(w)!r}\n" for t, c, w in zip(times, exact["core.T"], exact["winding.T"])))
    folder = DATA / "Thermal.HeatTransfer.Examples.Motor"  # the original source, imported
    signals = (folder / "comparisonSignals.txt").read_text().split()[1:]
    assert sorted(signals) == ["core.T", "winding.T"]
    # the source's Interval (0.01 s over 7200 s) is a Modelica tool's output grid; 1 s here
    result = run(load(folder / "Motor.mo"), {}, interval=1.0, outputs=signals)
    deviations = compare(read_result(path), result, tol=2e-3)
    assert len(deviations) == 2 and all(d.inside for d in deviations), deviations
    # and far inside: the breakpoints are events, so the run is as exact as its tolerance
    for name in ("core.T", "winding.T"):
        assert np.interp(times, result.time, result[name]) == pytest.approx(exact[name], abs=1e-3)


def _chua_rhs(t, x):
    """Chua's circuit as MSL wires it, written out by hand: node a (C2, L.p, G.p), node b (C1,
    G.n, Nr.p), L.n through Ro to ground; Nr's current Ga*v inside |v| <= Ve, Gb*(v -+ Ve) +- Ga*Ve
    outside."""
    v1, v2, i = x
    ga, gb, ve = -0.757576, -0.409091, 1.0
    i_nr = ga * v1 if abs(v1) <= ve else gb * (v1 - np.sign(v1) * ve) + np.sign(v1) * ga * ve
    return [(0.565 * (v2 - v1) - i_nr) / 10.0, (-i - 0.565 * (v2 - v1)) / 100.0, (v2 - 12.5e-3 * i) / 18.0]


def test_chua_circuit_inside_the_reference_tube_and_an_independent_solution(tmp_path):
    # the MSL 4.0.0 reference (MAP-LIB_ReferenceResults, cut at 3000 s: the trajectory turns
    # chaotic later) at every 20 s, compared at its own points; and a solution of the
    # hand-written equations at a tolerance ten thousand times tighter than the run's, in the
    # csv-compare tube
    from scipy.integrate import solve_ivp

    folder = DATA / "Electrical.Analog.Examples.ChuaCircuit"  # the original source, imported
    signals = (folder / "comparisonSignals.txt").read_text().split()[1:]
    result = run(load(folder / "ChuaCircuit.mo"), {}, t_end=3000.0, interval=0.5, outputs=signals)
    reference = read_result(folder / "ChuaCircuit.csv")
    assert reference.names == signals
    assert reference.time[-1] == result.time[-1] == 3000.0
    for name in signals:
        got = np.interp(reference.time, result.time, result[name])
        assert np.max(np.abs(got - reference[name])) <= 2e-3 * np.ptp(reference[name]), name
    times = np.arange(0.0, 3000.0 + 1.0, 2.0)
    sol = solve_ivp(_chua_rhs, (0.0, 3000.0), [4.0, 0.0, 0.0], method="DOP853", t_eval=times, rtol=1e-10,
                    atol=1e-12)
    path = tmp_path / "chua.csv"
    path.write_text("time,C1.v,C2.v,L.i\n" + "".join(
        f"{t:g},{a!r},{b!r},{c!r}\n" for t, a, b, c in zip(times, *map(lambda r: [float(v) for v in r], sol.y))))
    outside = [d for d in compare(read_result(path), result, tol=2e-3) if not d.inside]
    assert not outside, outside
