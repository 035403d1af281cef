"""The SI quantity parser against hand conversions and hostile input."""

import math

import pytest

from sra_aug.units import UnitError, dimension_of, format_dim, parse_quantity


@pytest.mark.parametrize(
    "text, unit, expected",
    [
        ("1 kOhm", "Ohm", 1000.0),
        ("100 uF", "F", 1e-4),
        ("100 \u00b5F", "F", 1e-4),
        ("100 km/h", "m/s", 100 / 3.6),
        ("2 bar", "Pa", 2e5),
        ("30 degC", "K", 303.15),
        ("-40 degC", "K", 233.15),
        ("3 N.m", "N.m", 3.0),
        ("2 kg.m2", "kg.m2", 2.0),
        ("3 kg.m/s2", "N", 3.0),
        ("5 m.s-2", "m/s2", 5.0),
        ("1 L/min", "m3/s", 1e-3 / 60),
        ("1500 rpm", "rad/s", 1500 * 2 * math.pi / 60),
        ("1500 rpm", "1/s", 1500 * 2 * math.pi / 60),
        ("90 deg", "rad", math.pi / 2),
        ("2 W/(m2.K)", "W/(m2.K)", 2.0),
        ("1 mbar.s/L", "Pa.s/m3", 100.0 / 1e-3),
        ("0.5 Pa.s/m3", "Pa.s/m3", 0.5),
        ("10 mH", "H", 0.01),
        ("1.5 GPa", "Pa", 1.5e9),
        ("2 h", "s", 7200.0),
        ("3 min", "s", 180.0),
        ("1 t", "kg", 1000.0),
        ("50 %", "", 0.5),
        ("1e3", "", 1000.0),
        ("7", "Ohm", 7.0),
        (7, "Ohm", 7.0),
        ("2k", "Ohm", 2000.0),
        ("2 k", "Ohm", 2000.0),
        ("4.7u", "F", 4.7e-6),
        ("2m", "Ohm", 2e-3),  # a bare prefix written against the number
        ("2 m", "m", 2.0),  # the unit wins where its dimension fits
    ],
)
def test_quantities_convert_to_si(text, unit, expected):
    assert parse_quantity(text, unit) == pytest.approx(expected, rel=1e-15)


def test_decimal_prefixes_are_exact():
    # 100 * 1e-6 in floating point is 9.999999999999999e-05; the parser rounds once, exactly
    assert parse_quantity("100 uF", "F") == 1e-4
    assert parse_quantity("0.1 mm", "m") == 1e-4
    assert parse_quantity("4.7 kOhm", "Ohm") == 4700.0


@pytest.mark.parametrize(
    "unit, dim",
    [
        ("N.m", (2, 1, -2, 0, 0, 0, 0)),
        ("Pa.s/m3", (-4, 1, -1, 0, 0, 0, 0)),
        ("", (0,) * 7),
        ("1/s", (0, 0, -1, 0, 0, 0, 0)),
        ("Ohm", (2, 1, -3, -2, 0, 0, 0)),
        ("V/A", (2, 1, -3, -2, 0, 0, 0)),
        ("J/K", (2, 1, -2, 0, -1, 0, 0)),
    ],
)
def test_dimensions(unit, dim):
    assert dimension_of(unit) == dim


def test_ohm_is_volt_per_ampere_and_watt_is_volt_ampere():
    assert dimension_of("Ohm") == dimension_of("V/A")
    assert dimension_of("W") == dimension_of("V.A") == dimension_of("N.m/s")
    assert format_dim(dimension_of("N")) == "m.kg/s2"


@pytest.mark.parametrize(
    "text, unit, fragment",
    [
        ("3 Nm", "N.m", "unknown unit 'Nm'"),
        ("1 V", "Ohm", "expected Ohm"),
        ("1 kg", "m", "dimension kg"),
        ("30 degC", "m", "expected m"),
        ("1 degC/s", "K/s", "absolute temperature scale: use it alone"),
        ("2 W/degC", "W/K", "in a compound unit write K"),
        ("abc", "m", "not a quantity"),
        ("1e999 m", "m", "out of range"),
        ("1 m99", "m", "out of range"),
        ("1 kg.m/(s", "N", "missing ')'"),
        ("1 m/s/s", "m/s2", "unexpected text"),
        ("3 m", "s", "expected s"),  # with a space, 'm' is the metre, never milli
    ],
)
def test_bad_quantities_are_errors(text, unit, fragment):
    with pytest.raises(UnitError, match=None) as info:
        parse_quantity(text, unit)
    assert fragment in str(info.value)


def test_booleans_are_not_numbers():
    with pytest.raises(UnitError):
        parse_quantity(True, "")


@pytest.mark.parametrize("text", ["9**9**9 m", "1e99999999 m", "1 m" + "^9" * 90, "(" * 100 + "m", "1 " + "m." * 500 + "m"])
def test_hostile_input_is_refused(text):
    with pytest.raises(UnitError):
        parse_quantity(text, "m")


