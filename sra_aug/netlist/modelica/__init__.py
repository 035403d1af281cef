"""Modelica source files (``.mo``, or a package folder with ``package.mo``) as netlists.

The reader (:mod:`.reader`) maps a model class onto the netlist, the writer (:mod:`.writer`)
writes a netlist as Modelica source; see docs/modelica.md.
"""

from __future__ import annotations

from pathlib import Path


_PARSED: dict[tuple, list] = {}
_CACHE_SIZE = 8


def load(path: str | Path, model: str | None = None):
    """The netlist of a model class (``model``: its full or trailing name) in a file or package.

    A source is parsed once per process while it is unchanged (its subsystems read it again).
    """
    from sra_aug.netlist.modelica.parse import parse_path, source_files
    from sra_aug.netlist.modelica.reader import read_files

    files = source_files(path)
    try:
        key = tuple((str(f.resolve()), f.stat().st_mtime_ns, f.stat().st_size) for f in files)
    except OSError:
        key = None
    parsed = _PARSED.get(key) if key is not None else None
    if parsed is None:
        parsed = parse_path(path)
        if key is not None:
            if len(_PARSED) >= _CACHE_SIZE:
                _PARSED.pop(next(iter(_PARSED)))
            _PARSED[key] = parsed
    return read_files(parsed, model, str(path))


def loads(text: str, file: str = "<string>", model: str | None = None):
    """The netlist of a model class in one Modelica source text."""
    from sra_aug.netlist.modelica.parse import parse_text
    from sra_aug.netlist.modelica.reader import read_files

    return read_files([parse_text(text, file)], model, file)
