"""A separate requirements file: a YAML document with one key, ``requirements:``, as in a model.

It lets one set of requirements judge several models (or a model file that should not change);
signals are referred to by name exactly as in the model's own ``requirements:`` section, and
positions in errors point into this file.
"""

from __future__ import annotations

from pathlib import Path

from pydantic import BaseModel, ConfigDict, ValidationError

from sra_aug.errors import InputError, read_text_bounded
from sra_aug.netlist.model import Requirement, SourceMap

MAX_BYTES = 1024 * 1024


class _File(BaseModel):
    model_config = ConfigDict(extra="forbid")
    requirements: list[Requirement]


def load_requirements(path: str | Path) -> tuple[list[Requirement], SourceMap]:
    """Read a requirements file; returns the requirements and their source positions."""
    from sra_aug.netlist.yaml_io import read_yaml

    name = str(path)
    text = read_text_bounded(path, MAX_BYTES, "requirements file")
    doc, smap = read_yaml(text, name)
    try:
        return _File.model_validate(doc).requirements, smap
    except ValidationError as err:
        first = err.errors()[0]
        loc = tuple(first["loc"])
        known = next((loc[:n] for n in range(len(loc), -1, -1) if loc[:n] in smap.positions), ())
        if first["type"] == "extra_forbidden":
            raise InputError(f"unknown key {loc[-1]!r}", smap.lookup_key(loc)) from None
        where = ".".join(str(p) for p in loc)
        raise InputError(f"{where}: {first['msg'].lower()}", smap.lookup(known)) from None
