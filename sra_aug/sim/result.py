"""Simulation results: time series of named signals, with the run's status.

A result is what every later stage reads (features, requirements, sweeps, plots); it knows
nothing of how it was computed. CSV columns are ``time`` then ``<component>.<variable>``.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

Status = Literal["ok", "failed"]


@dataclass
class Result:
    """Signals on a common time grid. ``result["C1.v"]`` is a numpy array like ``result.time``.

    ``status`` is 'failed' when the solver stopped early; the signals then end at the failure
    time and ``message`` says why. ``events`` lists (time, description) of located events;
    ``solver`` says which method integrated it and why (``solver: auto`` chooses by stiffness).
    """

    time: np.ndarray
    values: dict[str, np.ndarray]
    status: Status = "ok"
    message: str = ""
    events: list[tuple[float, str]] = field(default_factory=list)
    stats: dict[str, float] = field(default_factory=dict)
    solver: dict = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "time":
            return self.time
        try:
            return self.values[name]
        except KeyError:
            import difflib

            hint = difflib.get_close_matches(name, self.values, n=1)
            extra = f" (did you mean {hint[0]!r}?)" if hint else ""
            raise KeyError(f"no signal named {name!r} in the result{extra}") from None

    def __contains__(self, name: str) -> bool:
        return name == "time" or name in self.values

    @property
    def names(self) -> list[str]:
        return list(self.values)

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def select(self, names: list[str]) -> "Result":
        """A result with only the named signals (raises KeyError on an unknown name)."""
        return Result(self.time, {n: self[n] for n in names}, self.status, self.message, self.events, self.stats,
                      self.solver)

    def to_csv_text(self) -> str:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        names = self.names
        w.writerow(["time", *names])
        cols = [self.time, *(self.values[n] for n in names)]
        for row in zip(*cols):
            w.writerow([repr(float(v)) for v in row])
        return buf.getvalue()

    def save(self, path: str | Path) -> None:
        """Write CSV or Parquet (by suffix), atomically."""
        from sra_aug.atomic import atomic_write_bytes

        path = Path(path)
        if path.suffix == ".parquet":
            import pyarrow as pa
            import pyarrow.parquet as pq

            table = pa.table({"time": self.time, **self.values})
            sink = pa.BufferOutputStream()
            pq.write_table(table, sink)
            atomic_write_bytes(path, sink.getvalue().to_pybytes())
        else:
            atomic_write_bytes(path, self.to_csv_text().encode())


def read_result(path: str | Path) -> Result:
    """Read a result written by :meth:`Result.save` (CSV or Parquet)."""
    path = Path(path)
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq

        table = pq.read_table(path)
        data = {name: np.asarray(table.column(name)) for name in table.column_names}
    else:
        with open(path, newline="") as fh:
            rows = list(csv.reader(fh))
        if not rows or not rows[0] or rows[0][0] != "time":
            raise ValueError("not a result file (first column must be 'time')")
        header, body = rows[0], rows[1:]
        arr = np.array([[float(v) for v in r] for r in body], dtype=float).reshape(len(body), len(header))
        data = {name: arr[:, i] for i, name in enumerate(header)}
    time = data.pop("time")
    return Result(time=time, values=data)
