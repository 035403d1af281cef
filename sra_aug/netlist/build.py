"""Plain document values -> :class:`Netlist`, with pydantic errors mapped back to positions."""

from __future__ import annotations

from typing import Any

from pydantic import ValidationError

from sra_aug.errors import InputError
from sra_aug.netlist.model import FORMAT_VERSION, Netlist, SourceMap


def _path_text(loc: tuple) -> str:
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _document_path(loc: tuple, smap: SourceMap) -> tuple:
    """The longest prefix of a pydantic location that is a path of the document.

    Pydantic appends union-member names ('bool', 'list[float]') to a location; those are not
    keys of the document and are dropped.
    """
    loc = tuple(loc)
    for n in range(len(loc), -1, -1):
        if loc[:n] in smap.positions or loc[:n] in smap.key_positions:
            return loc[:n]
    return ()


def _message(errors: list[dict], first: dict, path: tuple) -> str:
    """One message; for a value that matches no member of a union, the members it could be."""
    members = [str(e["loc"][len(path)]) for e in errors
               if tuple(e["loc"][: len(path)]) == path and len(e["loc"]) > len(path)]
    if len(members) > 1:
        shown = repr(first["input"])
        shown = shown if len(shown) <= 60 else shown[:57] + "..."  # a 5000-digit number stays readable
        return f"invalid value {shown} (expected {' or '.join(dict.fromkeys(members))})"
    msg = first["msg"]
    return msg[:1].lower() + msg[1:]


def to_netlist(data: Any, smap: SourceMap) -> Netlist:
    """Validate a document against the Netlist model; the first error is reported at its source."""
    if not isinstance(data, dict):
        raise InputError("a model file must be a mapping (sra: 1, model: ..., components: ...)", smap.lookup(()))
    version = data.get("sra")
    if version is None:
        raise InputError(f"missing format version 'sra: {FORMAT_VERSION}'", smap.lookup(()))
    if version != FORMAT_VERSION or isinstance(version, bool):
        raise InputError(f"unknown format version {version!r} (this is sra format {FORMAT_VERSION})", smap.lookup(("sra",)))
    try:
        netlist = Netlist.model_validate(data)
    except ValidationError as err:
        first = err.errors()[0]
        path = _document_path(first["loc"], smap)
        if first["type"] == "extra_forbidden":
            pos = smap.lookup_key(path)
            msg = f"unknown key {path[-1]!r}" if path else "unknown key"
            where = _path_text(path[:-1])
            raise InputError(f"{where}: {msg}" if where else msg, pos) from None
        pos = smap.lookup(path)
        where = _path_text(tuple(first["loc"]) if first["type"] == "missing" else path)
        raise InputError(f"{where}: {_message(err.errors(), first, path)}", pos) from None
    netlist._source = smap
    if netlist.types:  # user-defined types are checked and registered as the model is read
        from sra_aug.netlist.user_types import install

        install(netlist.types, smap.lookup)
    return netlist
