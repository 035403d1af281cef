"""Load and save netlists: YAML or XML chosen by file suffix, saved deterministically and atomically."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Literal

from sra_aug.errors import InputError, file_pos, option_pos, os_input_error
from sra_aug.gcpause import paused_gc
from sra_aug.atomic import atomic_write_bytes, atomic_write_text
from sra_aug.netlist.build import to_netlist
from sra_aug.netlist.model import Netlist, SourcePos
from sra_aug.netlist.yaml_io import dump_yaml, read_yaml

Format = Literal["yaml", "xml", "ssd", "ssp", "modelica"]

#: Larger inputs are refused before parsing: a hand-written or generated model is far smaller,
#: and parsing with positions costs memory proportional to the input.
MAX_INPUT_BYTES = 20 * 1024 * 1024

_SUFFIXES: dict[str, Format] = {
    ".yaml": "yaml", ".yml": "yaml", ".xml": "xml", ".ssd": "ssd", ".ssp": "ssp", ".mo": "modelica",
}


def format_of(path: str | Path) -> Format:
    """The format implied by a file name (a folder with package.mo is Modelica); an unknown
    suffix is an InputError."""
    if Path(path).is_dir() and (Path(path) / "package.mo").is_file():
        return "modelica"
    suffix = Path(path).suffix.lower()
    if suffix not in _SUFFIXES:
        raise InputError(f"unknown model format {suffix or '(no suffix)'!r} (use .yaml, .yml, .xml, .ssd, .ssp or .mo)",
                         file_pos(path))
    return _SUFFIXES[suffix]


def loads(data: str | bytes, fmt: Format, file: str = "<string>", model: str | None = None) -> Netlist:
    """Parse a model from text; positions in errors name ``file``; ``model`` picks the class
    of a Modelica source."""
    raw = data.encode("utf-8") if isinstance(data, str) else data
    if len(raw) > MAX_INPUT_BYTES:
        raise InputError(f"input is {len(raw)} bytes, more than the limit of {MAX_INPUT_BYTES}", file_pos(file))
    if fmt == "modelica":  # Modelica source, see docs/modelica.md
        from sra_aug.netlist import modelica

        return modelica.loads(_text(raw, file), file, model)
    if fmt in ("ssd", "ssp"):  # SSP interchange, see docs/ssp.md
        from sra_aug.netlist import ssp

        return ssp.loads(raw, fmt, file)
    with paused_gc():  # a large model is many small containers that all stay alive (sra_aug.gcpause)
        if fmt == "xml":
            from sra_aug.netlist.xml_io import read_xml  # lxml only for XML: YAML start-up stays light

            doc, smap = read_xml(raw, file)
        else:
            doc, smap = read_yaml(_text(raw, file), file)
        return to_netlist(doc, smap)


def _text(raw: bytes, file: str) -> str:
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as err:
        line = raw[: err.start].count(b"\n") + 1
        raise InputError("file is not valid UTF-8", SourcePos(file=file, line=line, col=1)) from None


def load(path: str | Path, model: str | None = None) -> Netlist:
    """Read a model file (YAML, XML, SSP or Modelica by suffix); the netlist keeps its SourceMap
    in ``_source``. ``model`` picks the class of a Modelica source (else its only model)."""
    fmt = format_of(path)
    name = str(path)
    if fmt == "modelica":
        from sra_aug.netlist import modelica

        return modelica.load(path, model)
    if model is not None:
        raise InputError(f"{name}: --model picks a class of a Modelica source (.mo), not of a {fmt} file",
                         option_pos("--model"))
    try:
        size = os.stat(path).st_size
        if size > MAX_INPUT_BYTES:
            raise InputError(f"file is {size} bytes, more than the limit of {MAX_INPUT_BYTES}", file_pos(name))
        with open(path, "rb") as fh:
            raw = fh.read(MAX_INPUT_BYTES + 1)
    except OSError as err:
        raise os_input_error(err, name, "read") from None
    return loads(raw, fmt, name)


def to_document(netlist: Netlist) -> dict[str, Any]:
    """The netlist as plain values in field order, defaults left out (the canonical form)."""
    return netlist.model_dump(mode="python", by_alias=True, exclude_defaults=True)


def dumps(netlist: Netlist, fmt: Format = "yaml") -> str:
    """The canonical text of a netlist: the same netlist always gives the same bytes."""
    if fmt in ("ssd", "ssp"):
        from sra_aug.netlist import ssp

        if fmt == "ssp":
            raise InputError("an .ssp archive is binary: save it to a file")
        return ssp.dumps_bytes(netlist, fmt).decode("utf-8")
    if fmt == "modelica":
        from sra_aug.netlist.modelica.writer import modelica_source

        return modelica_source(netlist)
    doc = to_document(netlist)
    if fmt == "xml":
        from sra_aug.netlist.xml_io import dump_xml

        return dump_xml(doc)
    return dump_yaml(doc)


def save(netlist: Netlist, path: str | Path) -> None:
    """Write a netlist to ``path`` (format by suffix) through a temporary file and a rename."""
    fmt = format_of(path)
    if fmt in ("ssd", "ssp"):
        from sra_aug.netlist import ssp

        atomic_write_bytes(path, ssp.dumps_bytes(netlist, fmt))
        return
    atomic_write_text(path, dumps(netlist, fmt))
