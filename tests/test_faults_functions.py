"""Fault functions (1)-(4) against their formulas, exactness at zero, monotonic growth."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from faults_evaluate import evaluate
from sra_aug import expr as ex
from sra_aug.library.faults.functions import FUNCTIONS, fault_function

pos = st.floats(0.01, 100.0)
unit = st.floats(0.0, 1.0)


@given(p0=pos, i=unit, scale=pos, c0=st.floats(-2, 2), n=st.floats(0.5, 3))
def test_multiplicative_is_equation_1(p0, i, scale, c0, n):
    expected = p0 * (1 + c0 * (scale * i) ** n)
    assert fault_function("multiplicative", p0, i, scale, {"c0": c0, "n": n}) == pytest.approx(expected, rel=1e-14)


@given(p0=pos, i=unit, scale=st.floats(0.01, 3), c0=st.floats(-2, 2), n=st.floats(0.5, 3))
def test_exponential_is_equation_2(p0, i, scale, c0, n):
    expected = p0 * math.exp(c0 * (scale * i) ** n)
    assert fault_function("exponential", p0, i, scale, {"c0": c0, "n": n}) == pytest.approx(expected, rel=1e-14)


@given(p0=pos, scale=pos, d0=st.floats(0.0, 5.0))
def test_proportional_is_equation_3(p0, scale, d0):
    assert fault_function("proportional", p0, 1.0, scale, {"d0": d0}) == p0 * d0 * scale
    assert fault_function("proportional", p0, 0.0, scale, {"d0": d0}) == p0


@given(p0=pos, scale=pos, p1=st.floats(-5.0, 5.0))
def test_alternative_is_equation_4(p0, scale, p1):
    assert fault_function("alternative", p0, 1.0, scale, {"p1": p1}) == p1 * scale
    assert fault_function("alternative", p0, 0.0, scale, {"p1": p1}) == p0


@pytest.mark.parametrize("name", sorted(FUNCTIONS))
def test_symbolic_form_equals_numeric_form_and_is_exact_at_zero(name):
    p0, lvl, scale = ex.sym("p0"), ex.sym("level"), ex.sym("scale")
    coeffs = {c: ex.sym(c) for c, _ in FUNCTIONS[name].coefficients}
    e = fault_function(name, p0, lvl, scale, coeffs)
    values = {"p0": 2.5, "scale": 1.7, "c0": 0.3, "n": 2.0, "d0": 0.4, "p1": 3.0}
    for level in (0.0, 0.35, 1.0):
        numeric = fault_function(name, 2.5, level, 1.7, {c: values[c] for c in coeffs})
        assert evaluate(e, {**values, "level": level}) == pytest.approx(numeric, rel=1e-15)
    # at level 0 the expression collapses to the nominal symbol itself
    at_zero = ex.subs(e, {lvl: ex.ZERO, **{s: ex.const(values[c]) for c, s in coeffs.items()}, scale: ex.const(1.7)})
    assert at_zero is p0


@given(i1=unit, i2=unit, c0=st.floats(0.01, 2), n=st.floats(0.5, 3), scale=st.floats(0.1, 3))
def test_continuous_faults_grow_with_intensity(i1, i2, c0, n, scale):
    lo, hi = sorted((i1, i2))
    for name in ("multiplicative", "exponential"):
        assert fault_function(name, 1.0, lo, scale, {"c0": c0, "n": n}) <= fault_function(name, 1.0, hi, scale, {"c0": c0, "n": n})


def test_unknown_function_and_coefficient_are_errors():
    with pytest.raises(ValueError, match="unknown fault function 'linear'"):
        fault_function("linear", 1.0, 0.5, 1.0)
    with pytest.raises(ValueError, match="no coefficient 'd0'"):
        fault_function("multiplicative", 1.0, 0.5, 1.0, {"d0": 2.0})


def test_each_function_is_its_formula_text():
    """The formula text is the function's only definition: a new text is a new function, and the
    table of docs/faults.md shows each text as the code holds it."""
    from pathlib import Path

    from sra_aug.library.faults.functions import FaultFunction

    toy = FaultFunction("toy", False, (("c0", 1.0),), "p = p0 + c0*scale*intensity", "a toy")
    assert toy.value(2.0, 0.5, 4.0, {"c0": 3.0}) == 2.0 + 3.0 * 4.0 * 0.5
    switched = FaultFunction("toy_switch", True, (), "p = 2*p0 when active", "a toy")
    assert (switched.value(3.0, 1.0, 1.0, {}), switched.value(3.0, 0.0, 1.0, {})) == (6.0, 3.0)
    with pytest.raises(ValueError, match="names 'q'"):
        FaultFunction("bad", False, (), "p = q*p0", "").value(1.0, 0.0, 1.0, {})
    with pytest.raises(ValueError, match="ending in 'when active'"):
        _ = FaultFunction("bad", True, (), "p = p0", "").tree
    table = (Path(__file__).resolve().parents[1] / "docs" / "faults.md").read_text()
    for f in FUNCTIONS.values():
        coefficients = ", ".join(f"{c} = {v:g}" for c, v in f.coefficients)
        assert f"| {f.name} | {'discrete' if f.discrete else 'continuous'} | {f.formula} | {coefficients} |" in table
