"""Sweep tables on disk: the append-only journal, the final table and the manifest.

While a sweep runs, every finished row is appended to a journal (one JSON line, flushed), so a
Ctrl-C, a ``kill -9`` or a lost worker loses at most the rows still in flight; ``--resume``
reads the journal back (a torn last line is dropped) and computes only what is missing. At the
end the table is written atomically, sorted by scenario id, with canonical number formatting,
so the same plan gives the same bytes whatever the runner or the number of workers.

Layout beside a table ``sweep.csv``: ``sweep.manifest.json`` (model hash, plan, tool version,
seeds), ``sweep.journal.jsonl`` (only while a sweep is unfinished), ``sweep.thresholds.csv``.
The table's columns follow the paper's Figure 17: ``scenario``, ``<fault>.intensity`` /
``<fault>.active``, ``<requirement>.check``, ``<requirement>.margin``, ``status``, ``reason``.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from sra_aug.errors import InputError, file_pos, os_input_error
from sra_aug.atomic import atomic_write_bytes, atomic_write_text
from sra_aug.netlist.model import SourcePos
from sra_aug.sweep.evaluate import Row


_COMPACT = json.JSONEncoder(separators=(",", ":"))  # json.dumps(..., separators=) makes one per call


def format_value(value) -> str:
    """Canonical text of a table cell: shortest round-trip floats, 1/0 for booleans, '' for none."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, int):
        return str(value)
    x = float(value)
    if math.isnan(x):
        return "nan"
    if x == 0.0:
        return "0.0"  # -0.0 and 0.0 are the same intensity and margin
    return repr(x)


def sidecar(table: str | Path, kind: str) -> Path:
    """Path of a file beside the table: kind is 'manifest.json', 'journal.jsonl' or 'thresholds.csv'."""
    table = Path(table)
    return table.with_name(f"{table.stem}.{kind}")


@dataclass
class SweepTable:
    """A sweep table in memory: fault columns, requirement names and rows sorted by id."""

    columns: list[str]
    requirements: list[str]
    rows: list[Row]

    def header(self) -> list[str]:
        return (
            ["scenario", *self.columns]
            + [f"{r}.check" for r in self.requirements]
            + [f"{r}.margin" for r in self.requirements]
            + ["status", "reason"]
        )

    def records(self) -> Iterable[list]:
        for row in self.rows:
            values, checks, margins = dict(row.values), dict(row.checks), dict(row.margins)
            yield (
                [row.scenario, *(values[c] for c in self.columns)]
                + [checks[r] for r in self.requirements]
                + [margins[r] for r in self.requirements]
                + [row.status, row.reason]
            )

    def to_csv(self) -> str:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(self.header())
        for rec in self.records():
            w.writerow([format_value(v) if not isinstance(v, str) else v for v in rec])
        return buf.getvalue()

    def save(self, path: str | Path) -> None:
        """Write CSV, or Parquet for a ``.parquet`` path, atomically."""
        path = Path(path)
        if path.suffix == ".parquet":
            import pyarrow as pa
            import pyarrow.parquet as pq

            cols = list(zip(*self.records())) if self.rows else [[] for _ in self.header()]
            arrays = {}
            for name, col in zip(self.header(), cols):
                if name.endswith(".check"):
                    arrays[name] = pa.array(col, type=pa.int8())
                elif name.endswith(".active"):
                    arrays[name] = pa.array([bool(v) for v in col], type=pa.bool_())
                elif name.endswith((".intensity", ".margin")):
                    arrays[name] = pa.array(col, type=pa.float64())
                else:
                    arrays[name] = pa.array(col, type=pa.string())
            sink = pa.BufferOutputStream()
            pq.write_table(pa.table(arrays), sink)
            atomic_write_bytes(path, sink.getvalue().to_pybytes())
        else:
            atomic_write_text(path, self.to_csv())


def _cell(name: str, text):
    if name.endswith(".active"):
        return bool(int(text)) if isinstance(text, str) else bool(text)
    if name.endswith(".intensity"):
        return float(text)
    if name.endswith(".check"):
        return int(text)
    if name.endswith(".margin"):
        return None if text in ("", None) else float(text)
    return text


def read_table(path: str | Path) -> SweepTable:
    """Read a table written by :meth:`SweepTable.save` (CSV or Parquet)."""
    path = Path(path)
    try:
        if path.suffix == ".parquet":
            import pyarrow.parquet as pq

            t = pq.read_table(path)
            header = t.column_names
            body = list(zip(*(t.column(n).to_pylist() for n in header)))
        else:
            with open(path, newline="", encoding="utf-8") as fh:
                rows = list(csv.reader(fh))
            header, body = (rows[0], rows[1:]) if rows else ([], [])
    except OSError as err:
        raise os_input_error(err, path, "read") from None
    except (UnicodeDecodeError, csv.Error, ValueError) as err:
        raise InputError(f"not a sweep table: {err}", file_pos(path)) from None
    if not header or header[0] != "scenario" or header[-2:] != ["status", "reason"]:
        raise InputError("not a sweep table (columns must run scenario ... status, reason)", file_pos(path))
    columns = [h for h in header if h.endswith((".intensity", ".active"))]
    reqs = [h[: -len(".check")] for h in header if h.endswith(".check")]
    out = []
    for line, rec in enumerate(body, start=2):
        where = SourcePos(file=str(path), line=line, col=1)
        if len(rec) != len(header):
            raise InputError(f"row has {len(rec)} cells, the header {len(header)}", where)
        try:
            cells = {h: _cell(h, v) for h, v in zip(header, rec)}
        except (TypeError, ValueError) as err:
            raise InputError(f"not a sweep table row: {err}", where) from None
        out.append(
            Row(
                cells["scenario"],
                tuple((c, cells[c]) for c in columns),
                tuple((r, cells[f"{r}.check"]) for r in reqs),
                tuple((r, cells[f"{r}.margin"]) for r in reqs),
                cells["status"],
                cells["reason"] or "",
            )
        )
    return SweepTable(columns, reqs, out)


class Journal:
    """Append-only JSON-lines log of finished rows; the first row for an id wins.

    The journal is also the sweep's lock: :meth:`open` holds an advisory POSIX record lock on it
    until :meth:`close`, so a second sweep (or a second ``--resume``) writing the same table is
    refused at once instead of both computing and one silently replacing the other's table.
    A record lock belongs to the process (pool workers forked later do not inherit it) and the
    kernel drops it when the process dies, so a ``kill -9`` leaves no stale lock. Such a lock
    also ends when the process closes *any* descriptor of the file, so while it is held the
    journal is read through its own descriptor only.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._fd: int | None = None

    def load(self) -> dict[str, Row]:
        """Rows already recorded; a torn last line (a kill mid-write) is cut off the file."""
        if self._fd is None:
            if not self.path.exists():
                return {}
            with open(self.path, "r+b") as fh:
                return _load_rows(fh.fileno())
        return _load_rows(self._fd)

    def open(self, fresh: bool) -> None:
        """Create (``fresh``: it must not exist) or reopen the journal, and lock it for this process.

        InputError if another process holds it, or if ``fresh`` and an unfinished sweep left one.
        """
        self.path.parent.mkdir(parents=True, exist_ok=True)
        flags = os.O_RDWR | os.O_APPEND | os.O_CREAT | getattr(os, "O_CLOEXEC", 0)
        try:
            fd = os.open(self.path, flags | (os.O_EXCL if fresh else 0), 0o644)
            existed = False
        except FileExistsError:
            fd, existed = os.open(self.path, flags, 0o644), True
        try:
            _lock(fd, self.path)
            if existed and fresh:
                raise InputError(f"an unfinished sweep left its journal {self.path}: continue it with --resume, or delete the journal")
        except BaseException:
            os.close(fd)
            raise
        self._fd = fd

    def append(self, rows: list[Row]) -> None:
        """The rows as lines, in one write (a chunk's rows reach the file together)."""
        if rows:
            line = _COMPACT.encode
            os.write(self._fd, "".join(line(r.to_json()) + "\n" for r in rows).encode())

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def remove(self) -> None:
        """Delete the journal (unlinked while still locked, so no other writer slips in)."""
        try:
            os.unlink(self.path)
        except FileNotFoundError:
            pass
        self.close()


def _load_rows(fd: int) -> dict[str, Row]:
    size = os.fstat(fd).st_size
    data = os.pread(fd, size, 0) if size else b""
    end = data.rfind(b"\n") + 1
    rows: dict[str, Row] = {}
    for line in data[:end].splitlines():
        if line.strip():
            row = Row.from_json(json.loads(line))
            rows.setdefault(row.scenario, row)
    if end != len(data):
        os.ftruncate(fd, end)
    return rows


def _lock(fd: int, path: Path) -> None:
    """Take an exclusive advisory lock on ``fd`` without waiting (POSIX; elsewhere no lock)."""
    try:
        import fcntl
    except ImportError:  # Windows: no advisory locks; one sweep per output is then the user's care
        return
    try:
        fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        raise InputError(f"another sweep is writing {path} right now: wait for it to finish or use another --out") from None


def write_manifest(table: str | Path, manifest: dict) -> None:
    atomic_write_text(sidecar(table, "manifest.json"), json.dumps(manifest, indent=2, sort_keys=True) + "\n")


def read_manifest(table: str | Path) -> dict | None:
    path = sidecar(table, "manifest.json")
    if not path.exists():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as err:
        raise os_input_error(err, path, "read") from None
    except json.JSONDecodeError as err:
        raise InputError(f"unreadable sweep manifest: {err.msg}", SourcePos(file=str(path), line=err.lineno, col=err.colno)) from None
    except ValueError as err:
        raise InputError(f"unreadable sweep manifest: {err}", file_pos(path)) from None
    _check_manifest(data, path)
    return data


def _check_manifest(data, path: Path) -> None:
    """The shape the readers of a manifest rely on: an object whose ``model`` is an object with a
    text name, path and digest and an object of fault records."""
    model = data.get("model", {}) if isinstance(data, dict) else None
    if not isinstance(model, dict):
        raise InputError("not a sweep manifest: expected a JSON object with a 'model' object", file_pos(path))
    for key, kind in (("name", str), ("path", str), ("digest", str), ("faults", dict)):
        if key in model and not isinstance(model[key], kind):
            raise InputError(f"not a sweep manifest: model.{key} must be a JSON {'text' if kind is str else 'object'}",
                             file_pos(path))
    if any(not isinstance(record, dict) for record in model.get("faults", {}).values()):
        raise InputError("not a sweep manifest: each of model.faults must be a JSON object", file_pos(path))


def sorted_rows(rows: Iterable[Row]) -> list[Row]:
    return sorted(rows, key=lambda r: r.scenario)


def make_table(columns: Sequence[str], requirements: Sequence[str], rows: Iterable[Row]) -> SweepTable:
    return SweepTable(list(columns), list(requirements), sorted_rows(rows))


def read_sweep(path: str | Path) -> tuple[SweepTable, dict]:
    """The sweep table at ``path`` and its manifest (empty when there is none)."""
    return read_table(path), read_manifest(path) or {}


def sweep_inputs(path: str | Path, manifest: dict) -> list[Path]:
    """The files that reading a sweep reads besides its table: the sidecars and the model."""
    model = manifest.get("model", {}).get("path")
    return [sidecar(path, "manifest.json"), sidecar(path, "thresholds.csv")] + ([Path(model)] if model else [])
