"""Modelica source files (``.mo``, or a package folder with ``package.mo``) as netlists.

The reader (:mod:`.reader`) maps a model class onto the netlist, the writer (:mod:`.writer`)
writes a netlist as Modelica source; see docs/modelica.md.
"""

from __future__ import annotations

from pathlib import Path


def load(path: str | Path, model: str | None = None):
    """The netlist of a model class (``model``: its full or trailing name) in a file or package."""
    from sra_aug.netlist.modelica.parse import parse_path
    from sra_aug.netlist.modelica.reader import read_files

    return read_files(parse_path(path), model, str(path))


def loads(text: str, file: str = "<string>", model: str | None = None):
    """The netlist of a model class in one Modelica source text."""
    from sra_aug.netlist.modelica.parse import parse_text
    from sra_aug.netlist.modelica.reader import read_files

    return read_files([parse_text(text, file)], model, file)
