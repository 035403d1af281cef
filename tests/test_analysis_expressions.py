"""The expression language: arithmetic and margins by hand, features through names, hostile input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sra_aug.analysis.expressions import FUNCTIONS, Context, compile_expression
from sra_aug.analysis.features import FeatureUndefined
from sra_aug.errors import InputError
from sra_aug.netlist.model import SourcePos

T = np.linspace(0.0, 10.0, 1001)
SIGNALS = {
    "C1.v": np.sin(T),
    "R1.p.i": 2.0 * T,
    "vehicle.x": 10.0 * T,
    "vehicle.y": 0.2 * T,  # drifts 0.02 m per metre travelled
    "driver.brake": np.clip(T - 1.5, 0.0, 1.0),  # brake pedal ramps from 1.5 s to 2.5 s
}
CTX = Context(T, SIGNALS)


def ev(text: str):
    return compile_expression(text)(CTX)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("2 + 3 * 4 ** 2", 50.0),
        ("-2 ** 2", -4.0),
        ("(1 - 4) / 2", -1.5),
        ("3 < 5", 2.0),
        ("3 <= 5", 2.0),
        ("5 > 3", 2.0),
        ("5 >= 7", -2.0),
        ("1 < 2 < 4", 1.0),
        ("1 < 5 < 4", -1.0),
        ("not (3 < 5)", -2.0),
        ("(1 < 2) and (5 < 3)", -2.0),
        ("(1 < 2) or (5 < 3)", 1.0),
        ("min(3, -1, 2)", -1.0),
        ("max(3, -1, 2)", 3.0),
        ("abs(-2.5)", 2.5),
        ('q(100, "km/h")', 100 / 3.6),
        ('q(30, "degC")', 303.15),
        ("table(15, [0, 10, 20], [1, 2, 4])", 3.0),
        ("table(25, [0, 10, 20], [1, 2, 4])", 4.0),
        ("table(-5, [0, 10, 20], [1, 2, 4])", 1.0),
        ("table(9.5, [0, 10, 10, 20], [1, 1, 3, 3])", 1.0),  # a step at 10
        ("table(10, [0, 10, 10, 20], [1, 1, 3, 3])", 3.0),  # the value after the step
        ("table(0, [0, 0, 20], [1, 2, 4])", 2.0),
        ("table(-1, [0, 0, 20], [1, 2, 4])", 1.0),
        ("table(30, [0, 20, 20], [1, 2, 4])", 4.0),
    ],
)
def test_scalar_arithmetic_and_margins(text, expected):
    assert float(ev(text)) == pytest.approx(expected, abs=1e-12)


def test_dotted_names_are_signals_and_features_reduce_them():
    assert ev("max(R1.p.i)") == pytest.approx(20.0)
    assert ev("at(C1.v, 1.5)") == pytest.approx(math.sin(1.5), abs=1e-5)
    assert ev("mean(R1.p.i, t0=2, t1=4)") == pytest.approx(6.0)
    assert ev("integral(time)") == pytest.approx(50.0)
    assert compile_expression("C1.v * 2").kind == "signal"
    assert compile_expression("max(C1.v)").kind == "scalar"
    assert compile_expression("C1.v < 2 and R1.p.i > 0").signals == {"C1.v", "R1.p.i"}
    assert np.allclose(ev("min(C1.v, 0)"), np.minimum(np.sin(T), 0))  # element-wise with 2 arguments


def test_value_at_an_event_plus_a_delay():
    # braking starts at 2 s: the brake signal crosses 0.5 there
    assert ev("cross(driver.brake, 0.5) + 7") == pytest.approx(9.0)
    assert ev("at(R1.p.i, cross(driver.brake, 0.5) + 7)") == pytest.approx(18.0)
    with pytest.raises(FeatureUndefined, match="outside the run"):
        ev("at(R1.p.i, cross(driver.brake, 0.5) + 9)")


def test_band_with_bounds_as_a_function_of_another_signal():
    # lateral limit +-1 m up to 50 m travelled, widening linearly to 3 m at 100 m
    hi = "table(vehicle.x, [0, 50, 100], [{a}, {a}, 3])"
    assert ev(f"band(vehicle.y, -1, {hi.format(a=1.2)})") == pytest.approx(0.2, abs=1e-12)  # at x = 50 m
    assert ev(f"band(vehicle.y, -1, {hi.format(a=0.8)})") == pytest.approx(-0.2, abs=1e-12)
    assert ev(f"band(vehicle.y, -1, {hi.format(a=0.8)}, t1=2)") == pytest.approx(0.4, abs=1e-12)


def test_crossing_options_by_keyword():
    assert ev('cross(C1.v, 0.5, direction="falling")') == pytest.approx(5 * math.pi / 6, abs=1e-5)
    assert ev("cross(C1.v, 0.5, after=3)") == pytest.approx(2 * math.pi + math.pi / 6, abs=1e-5)


def bad(text: str) -> str:
    with pytest.raises(InputError) as info:
        compile_expression(text, "assertion 1", SourcePos(file="m.yaml", line=4, col=9))
    assert str(info.value).startswith("m.yaml:4:9: assertion 1: ")
    return info.value.message


@pytest.mark.parametrize(
    "text, message",
    [
        ("__import__('os').system('true')", "only the feature functions can be called"),
        ("__import__('os')", "unknown function '__import__'"),
        ("().__class__.__bases__", "attribute access is not allowed"),
        ("C1.__class__", "names starting with '_'"),
        ("__builtins__", "names starting with '_'"),
        ("lambda: 1", "a lambda is not allowed"),
        ("[x for x in C1.v]", "a comprehension is not allowed"),
        ("max(x for x in C1.v)", "a comprehension is not allowed"),
        ("C1.v[0]", "indexing is not allowed"),
        ("1 if C1.v else 2", "a conditional expression is not allowed"),
        ("open('/etc/passwd')", "unknown function 'open'"),
        ("C1.v.max()", "only the feature functions can be called"),
        ("9 ** 9 ** 9", "an exponent must be a number"),
        ("C1.v ** 1000", "exponent 1000 exceeds the bound"),
        ("2 ** C1.v", "an exponent must be a number"),
        ("1e999 < 2", "number too large"),
        ("9" * 400 + " < 1", "number too large"),
        ("True", "expected a number"),
        ("'text'", "expected a number"),
        ("C1.v == 1", "only < <= > >= compare"),
        ("C1.v @ C1.v", "operator MatMult is not allowed"),
        ("max(**{'x': 1})", "** arguments are not allowed"),
        ("f'{C1.v}'", "an f-string is not allowed"),
        ("(y := 3)", "an assignment is not allowed"),
        ("min", "'min' is a function"),
    ],
)
def test_hostile_and_malformed_expressions_are_rejected(text, message):
    assert message in bad(text)


@pytest.mark.parametrize(
    "text, message",
    [
        ("at(C1.v)", "at() is missing its argument 't'"),
        ("at(C1.v, 1, 2)", "at() takes at most 2 argument(s), got 3"),
        ("cross(C1.v, 1, diretion='rising')", "did you mean 'direction'"),
        ("cross(C1.v, 1, direction='up')", "direction must be one of 'rising', 'falling', 'either'"),
        ("cross(C1.v, 1, level=2)", "got argument 'level' twice"),
        ("max(3)", "x must be a signal"),
        ("at(C1.v, R1.p.i)", "t must be a number, not a signal"),
        ("sine(C1.v)", "unknown function 'sine'"),
        ("settling(C1.v, 0.1)", "did you mean 'settling_time'"),
        ('q(1, "furlong")', "bad unit 'furlong'"),
        ("table(C1.v, [0, 1, 1, 1], [1, 2, 3, 4])", "xs must be increasing (a value may repeat once"),
        ("table(C1.v, [0, 2, 1], [1, 2, 3])", "xs must be increasing"),
        ("table(C1.v, 3, [1, 2])", "xs must be a list of at least two numbers"),
        ("table(C1.v, [0, 1, 2], [1, 2])", "xs and ys must have the same number of points"),
        ("pulse_time(C1.v, 0.5, n=1.5)", "n must be a whole number"),
        ("pulse_time(C1.v, 0.5, n=1e300)", "n must be a whole number from 1 to 1000000"),
        ("C1.v <", "syntax error"),
        ("", "empty expression"),
    ],
)
def test_wrong_arity_and_types_give_clear_errors(text, message):
    assert message in bad(text)


def test_error_names_the_column_in_the_expression():
    assert "at column 11 of 'max(C1.v, t9=1)'" in bad("max(C1.v, t9=1)")


def test_length_and_depth_are_bounded():
    assert "longer than" in bad("1 + " * 600 + "1")
    assert "nested" in bad("-(" * 100 + "1" + ")" * 100)
    assert "nested" in bad("-" * 500 + "1")


def test_every_function_is_documented():
    assert all(f.doc for f in FUNCTIONS.values())
