"""The .tir reader: the bundled files, and located errors for every kind of bad input."""

import pytest

from sra_aug.errors import InputError
from sra_aug.library.driving import tir

GOOD = """\
[MDI_HEADER]
FILE_TYPE = 'tir'       $ header: syntax only
(COMMENTS)
{comment_string}
 'Tire Dimension - 205/60 R15'
[UNITS]
LENGTH = 'meter'
ANGLE = 'radians'
[MODEL]
FITTYP = 52
TYRESIDE = 'Right'
MFSAFE3 =
[SHAPE]
{radial width}
 1.0    0.0
 0.9    1.0
[DIMENSION]
UNLOADED_RADIUS = 0.31
[VERTICAL]
FNOMIN = 4.0E+03        $ nominal load
[SCALING_COEFFICIENTS]
LMUY = 0.9
lgaz = 1                $ known, not used; keys are case-insensitive
[LONGITUDINAL_COEFFICIENTS]
PCX1 = 1.6
PDX1 = 1.1
PKX1 = 21
RBX1 = 13
RCX1 = 1.2
[LATERAL_COEFFICIENTS]
PCY1 = 1.3
PDY1 = 1.0
PKY1 = -20
PKY2 = 1.7
RBY1 = 7
RCY1 = 1.1
"""


def _error(text: str) -> InputError:
    with pytest.raises(InputError) as info:
        tir.parse(text, "t.tir")
    return info.value


def test_reads_a_good_file():
    m = tir.parse(GOOD, "t.tir", "good")
    assert (m.name, m.side, m.fz0, m.radius) == ("good", "RIGHT", 4000.0, 0.31)
    assert m.PKY2 == 1.7 and m.PDX2 == 0.0  # absent coefficients are 0
    assert m.scaling.LMUY == 0.9 and m.scaling.LMUX == 1.0
    with pytest.raises(AttributeError):
        m.NOT_A_KEY  # noqa: B018
    with pytest.raises(Exception):
        m.name = "other"  # frozen


@pytest.mark.parametrize("name", ["commonroad_vehicle1", "commonroad_vehicle2", "commonroad_vehicle3"])
def test_bundled_files_hold_the_commonroad_coefficients(name):
    m = tir.bundled(name)
    assert (m.PCX1, m.PDX1, m.PEX1, m.PKX1) == (1.6411, 1.1739, 0.46403, 22.303)
    assert (m.PCY1, m.PDY1, m.PKY1, m.RVY6) == (1.3507, 1.0489, -21.92, -10.704)
    assert m.radius == 0.344 and m.VERTICAL_STIFFNESS > 1e5
    assert (m.scaling.LHY, m.scaling.LVY) == (0.0, 0.0)


def test_unknown_bundled_name_lists_the_choices():
    with pytest.raises(InputError, match="commonroad_vehicle2"):
        tir.bundled("nope")


def _line(text: str) -> int:
    return GOOD[: GOOD.index(text)].count("\n") + 1


# (old text, new text), the line of the error relative to the old text's line and its column
@pytest.mark.parametrize("edit, where, message", [
    (("PKX1 = 21", "PKX1 21"), (0, 1), "expected KEY = value"),
    (("PKX1 = 21", "PKX9 = 21"), (0, 1), "unknown key PKX9"),
    (("PKX1 = 21", "PKX1 = 21\npkx1 = 22"), (1, 1), "duplicate key PKX1 (first at line"),
    (("PKX1 = 21", "PKX1 = nan"), (0, 8), "not a finite number"),
    (("PKX1 = 21", "PKX1 = 1e999"), (0, 8), "not a finite number"),
    (("PKX1 = 21", "PKX1 = 2_1"), (0, 8), "expected a number"),
    (("PKX1 = 21", "PKX1 = __import__('os')"), (0, 8), "expected a number"),
    (("PKX1 = 21", "PKX1 = 'x'"), (0, 8), "must be a number"),
    (("PKX1 = 21", "PKX1 ="), (0, 7), "missing value"),
    (("LENGTH = 'meter'", "LENGTH = 'mm'"), (0, 10), "not supported"),
    (("LENGTH = 'meter'", "LENGTH = 'meter"), (0, 10), "unterminated string"),
    (("FITTYP = 52", "FITTYP = 61"), (0, 10), "not a Magic Formula 5.x"),
    (("TYRESIDE = 'Right'", "TYRESIDE = 'up'"), (0, 12), "TYRESIDE"),
    (("[SHAPE]", "[WHEEL]"), (0, 1), "unknown section [WHEEL]"),
    (("RCY1 = 1.1", "RCY1 = 1.1\n[ vertical ]"), (1, 1), "duplicate section [vertical]"),
    (("{radial width}", "radial width"), (0, 1), "expected KEY = value in [SHAPE]"),
    (("FITTYP = 52", "FITTYP = 61\n[LATERAL_COEFFICIENTS]\nPKY4 = 2"), (0, 10), "not a Magic Formula 5.x"),
    (("FNOMIN = 4.0E+03", "FNOMIN = -4"), (0, 10), "FNOMIN must be positive"),
    (("PKY2 = 1.7", "PKY2 = 0"), (0, 8), "PKY2 must not be zero"),
])
def test_bad_input_is_located(edit, where, message):
    old, new = edit
    err = _error(GOOD.replace(old, new, 1))
    assert message in err.message
    assert (err.pos.file, err.pos.line, err.pos.col) == ("t.tir", _line(old) + where[0], where[1])


def test_missing_coefficient_is_located_at_its_section():
    err = _error(GOOD.replace("PKY2 = 1.7\n", ""))
    assert err.message == "missing required coefficient PKY2 in [LATERAL_COEFFICIENTS]"
    assert (err.pos.line, err.pos.col) == (_line("[LATERAL_COEFFICIENTS]"), 1)


def test_content_before_a_section_and_a_missing_section():
    err = _error("PCX1 = 1\n" + GOOD)
    assert err.pos.line == 1 and "before the first" in err.message
    no_vertical = GOOD.replace("[VERTICAL]\nFNOMIN = 4.0E+03        $ nominal load\n", "")
    err = _error(no_vertical)
    assert "FNOMIN" in err.message and (err.pos.line, err.pos.col) == (1, 1)


def test_file_size_is_bounded_and_encoding_checked(tmp_path):
    big = tmp_path / "big.tir"
    big.write_bytes(b"$" * (tir.MAX_BYTES + 1))
    with pytest.raises(InputError, match="larger than") as info:
        tir.load(big)
    assert str(info.value).startswith(f"{big}:1:1:")
    bad = tmp_path / "bad.tir"
    bad.write_bytes(GOOD.encode() + b"\n$ \xff\n")
    with pytest.raises(InputError, match="UTF-8") as info:
        tir.load(bad)
    assert info.value.pos.line == GOOD.count("\n") + 2
    with pytest.raises(InputError, match="cannot read"):
        tir.load(tmp_path / "missing.tir")
    good = tmp_path / "mine.tir"
    good.write_text(GOOD)
    assert tir.load(good).name == "mine"


def test_cli_prints_the_characteristics_and_exits_2_on_a_bad_file(tmp_path):
    import json

    from typer.testing import CliRunner

    from sra_aug.cli import app

    runner = CliRunner()
    result = runner.invoke(app, ["tyre", "commonroad_vehicle2", "--loads", "3000", "--json"])
    assert result.exit_code == 0, result.stderr
    row = json.loads(result.stdout)["loads"][0]
    assert row["mu_x"] == pytest.approx(1.1739, rel=1e-4)  # PDX1: CommonRoad's tyre has no load dependence
    assert row["Kx"] == pytest.approx(22.303 * 3000)
    bad = tmp_path / "bad.tir"
    bad.write_text(GOOD.replace("PKY1 = -20", "PKY1 = -20\nPKY1 = -21"))
    result = runner.invoke(app, ["tyre", str(bad)])
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr.startswith(f"{bad}:{_line('PKY1 = -20') + 1}:1: duplicate key PKY1")


def test_mutated_files_fail_only_with_located_input_errors():
    """Characters dropped, doubled or replaced anywhere: a TyreModel or a located InputError."""
    import random

    rng = random.Random(19)
    alphabet = "[]=$!'\"{}()-+.eE0123456789 ABCXYZ_\n\t"
    for _ in range(300):
        text = list(GOOD)
        for _ in range(rng.randint(1, 4)):
            i = rng.randrange(len(text))
            op = rng.choice(("drop", "double", "replace"))
            if op == "drop":
                del text[i]
            elif op == "double":
                text.insert(i, text[i])
            else:
                text[i] = rng.choice(alphabet)
        try:
            tir.parse("".join(text), "m.tir")
        except InputError as err:
            assert err.pos is not None and err.pos.file == "m.tir" and err.pos.line >= 1 and err.pos.col >= 1
