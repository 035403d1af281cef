"""Functions of the parameters computed a shape at a time give the general code's values to the
bit (issue 18, branch compilegen): every ``p, tb`` function that ``sim.shapes`` writes, on every
bundled kind of model and two chains, against the function written one entry at a time, on one
parameter vector and on a batch of them."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np
import pytest

from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.sim import build as compiler
from sra_aug.sim.compile import clear_cache, compile_model
from sra_aug.sim import runtime, shapes
from sra_aug.sim.batch_explicit import stack_rows

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
from bench_chain import chain_model  # noqa: E402

MODELS = ["examples/models/drivetrain_brake.yaml", "examples/models/oscillators_fig1.yaml",
          "examples/models/circuit_fig2.yaml", "examples/models/vehicle_dlc.yaml"]


def _calls(model, monkeypatch):
    """The (name, results, names, relations) of every function of the parameters compiled."""
    calls = []
    general = compiler._parameter_function

    def record(name, results, names, rels, pidx=None):
        calls.append((name, list(results), names, rels))
        return general(name, results, names, rels, pidx)

    monkeypatch.setattr(compiler, "_parameter_function", record)
    clear_cache()
    compile_model(model)
    clear_cache()
    return calls


def _run(source: str, name: str, p: np.ndarray):
    ns = runtime.namespace()
    exec(compile(source, "<test>", "exec"), ns)
    with np.errstate(all="ignore"):
        return ns[name](p, {})


def _check(calls, at_least: int) -> int:
    rng = np.random.default_rng(7)
    made = 0
    for name, results, names, rels in calls:
        fast = shapes.source(name, results, names, rels)
        if fast is None:
            continue
        made += 1
        one = compiler._function(name, "p, tb", [], results, names, rels)
        n_p = 1 + max((int(i) for i in re.findall(r"p\[(\d+)\]", one + fast)), default=0)
        P = rng.uniform(0.2, 3.0, size=(n_p, 3)) * rng.choice([-1.0, 1.0], size=(n_p, 3))
        single = np.array(_run(one, name, P[:, 0].copy()), dtype=float)
        assert np.array_equal(np.array(_run(fast, name, P[:, 0].copy())), single, equal_nan=True), name
        batch = stack_rows(_run(one, name, P), len(results), (3,))
        assert np.array_equal(_run(fast, name, P), batch, equal_nan=True), name
    assert made >= at_least
    return made


@pytest.mark.parametrize("path", MODELS)
def test_every_shape_gives_the_general_codes_values_on_the_examples(path, monkeypatch):
    calls = _calls(resolve(load(path)), monkeypatch)
    monkeypatch.setattr(shapes, "MIN_FUNCTION", 1)  # every function by shape
    _check(calls, 0)


def test_a_chain_computes_its_coefficients_by_shape_with_the_general_values(monkeypatch):
    calls = _calls(chain_model(150), monkeypatch)
    monkeypatch.setattr(shapes, "MIN_FUNCTION", 300)
    # affine and initial (300 entries each, or more); the chain has no rest rows: nothing is hoisted
    assert _check(calls, 2) == 2
    name, results, names, rels = next(c for c in calls if c[0] == "affine")
    fast = shapes.source(name, results, names, rels)
    # most of the 1,346 entries computed by shape: few written one at a time, few statements
    assert len(re.findall(r"\n    _r\[\d+\] = ", fast)) < 0.15 * len(results)
    assert fast.count("\n") < 0.5 * len(results)


def test_a_small_function_is_written_as_before(monkeypatch):
    """The vehicle's (at most 207 entries) keep their code on floats (sim.scalar)."""
    calls = _calls(resolve(load("examples/models/vehicle_dlc.yaml")), monkeypatch)
    assert calls and all(shapes.source(*c) is None for c in calls)
    monkeypatch.setattr(shapes, "MIN_FUNCTION", 1)
    assert any(shapes.source(*c) is not None for c in calls)


def test_the_parameters_indices_shared_by_the_functions_give_the_same_text(monkeypatch):
    """The three functions by shape of one compile share the parameters' indices (branch gen4):
    each is the text written with its own, and every index is the one its code ``p[i]`` names."""
    calls = _calls(chain_model(150), monkeypatch)
    monkeypatch.setattr(shapes, "MIN_FUNCTION", 300)
    shared: dict = {}
    for name, results, names, rels in calls:
        alone = shapes.source(name, results, names, rels)
        assert shapes.source(name, results, names, rels, shared) == alone
    assert shared and all(names[s] == f"p[{i}]" for s, i in shared.items())
    assert len(shared) == sum(1 for code in names.values() if re.fullmatch(r"p\[\d+\]", code))
