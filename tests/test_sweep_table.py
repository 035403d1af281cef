"""Sweep tables: canonical cells, CSV and Parquet round trips, the journal after a torn write."""

import math

import pytest

from sra_aug.errors import InputError
from sra_aug.sweep.evaluate import Row
from sra_aug.sweep.table import Journal, format_value, make_table, read_table

ROWS = [
    Row("s000001", (("a.intensity", 0.1), ("b.active", True)), (("r", 0),), (("r", -0.25),), "ok", ""),
    Row("s000000", (("a.intensity", 0.0), ("b.active", False)), (("r", 1),), (("r", 1 / 3),), "ok", ""),
    Row("s000002", (("a.intensity", 1.0), ("b.active", False)), (("r", -1),), (("r", None),), "failed", 'bad, "quoted"\nreason'),
]


def test_canonical_cells():
    assert format_value(0.1 + 0.2) == "0.30000000000000004"  # exact round trip, not rounded
    assert float(format_value(1 / 3)) == 1 / 3
    assert format_value(-0.0) == format_value(0.0) == "0.0"
    assert (format_value(True), format_value(False), format_value(None)) == ("1", "0", "")
    assert format_value(math.nan) == "nan" and format_value(-1) == "-1"


try:
    import pyarrow  # noqa: F401  (Parquet is the optional extra 'parquet')
    HAS_PYARROW = True
except ImportError:
    HAS_PYARROW = False


@pytest.mark.parametrize("suffix", [".csv", pytest.param(".parquet", marks=pytest.mark.skipif(
    not HAS_PYARROW, reason="Parquet needs the optional pyarrow: pip install -e '.[parquet]'"))])
def test_round_trip_sorted_by_id(tmp_path, suffix):
    table = make_table(["a.intensity", "b.active"], ["r"], ROWS)
    assert [r.scenario for r in table.rows] == ["s000000", "s000001", "s000002"]
    path = tmp_path / f"t{suffix}"
    table.save(path)
    back = read_table(path)
    assert back.columns == ["a.intensity", "b.active"] and back.requirements == ["r"]
    assert back.rows == table.rows


def test_csv_header_follows_figure_17():
    text = make_table(["a.intensity", "b.active"], ["r"], ROWS).to_csv()
    assert text.splitlines()[0] == "scenario,a.intensity,b.active,r.check,r.margin,status,reason"
    assert text.splitlines()[1] == "s000000,0.0,0,1,0.3333333333333333,ok,"


def test_journal_drops_a_torn_last_line_and_keeps_first_rows(tmp_path):
    j = Journal(tmp_path / "j.jsonl")
    j.open(fresh=True)
    j.append(ROWS[:2])
    j.append(ROWS[2:])
    j.append([ROWS[0]])  # the same id again (a chunk that ran twice) is ignored on load
    j.close()
    with open(j.path, "ab") as fh:
        fh.write(b'{"scenario": "s000009", "val')  # killed mid-write
    rows = Journal(j.path).load()
    assert sorted(rows) == ["s000000", "s000001", "s000002"]
    assert rows["s000002"] == ROWS[2]
    assert j.path.read_bytes().endswith(b"\n")  # the torn tail was cut, appends stay parseable


def test_not_a_sweep_table(tmp_path):
    p = tmp_path / "x.csv"
    p.write_text("time,v\n0,1\n")
    with pytest.raises(InputError, match="not a sweep table"):
        read_table(p)
