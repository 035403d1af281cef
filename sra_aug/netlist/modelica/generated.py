"""The mark that ties a generated Modelica class back to the library type it was written from.

The writer generates a model for every library type without an MSL class (fault-augmented
counterparts, fault elements, hydraulics, the vehicle). Each carries the vendor annotation
Modelica provides for tool-specific data (``__`` followed by a tool name, MLS 3.6 section 18):

    annotation(__sra(typeName="faults.electrical.Resistor",
                     structural(R_function="exponential", R_profile="constant"), digest="3f0c..."));

``typeName`` and ``structural`` are the library type and the structural values its equations
were written with (``userType`` names the class of the user type a counterpart was derived
from, which the reader reads first: its counterpart exists once it is declared); the reader maps an instance of the class onto that type as it maps an MSL
class, so the import is the netlist that was written (no counterpart derived again from a
counterpart). ``digest`` is a hash of the class text as written (whitespace-insensitive), the
mark's line included but for the digest's own value: a class changed after writing (an equation,
or the type or structural values its mark names) is not that type's law any more and is
refused, so an edited equation is never dropped silently.
"""

from __future__ import annotations

import hashlib
import re
from typing import Any

#: The vendor annotation's name.
VENDOR = "__sra"
#: Entries of a model's own mark: the recorded signals and the experiment settings that
#: ``experiment(...)`` has no place for (annotation entry -> netlist experiment key).
EXPERIMENT = {"solver": "solver", "atol": "atol", "maxStep": "max_step", "init": "init"}
MODEL_ENTRIES = frozenset({"outputs", *EXPERIMENT})

_END = r"^\s*end\s+{name}\s*;"


_DIGEST = re.compile(r'digest\s*=\s*"[^"]*"')


def digest(lines: list[str], mark: str) -> str:
    """The digest of a class's text lines and of its mark (``mark``: the mark's line, its digest
    value left out), so that neither the equations nor the type and structural values the mark
    names can change unnoticed."""
    text = "\n".join(" ".join(line.split()) for line in [*lines, _DIGEST.sub('digest=""', mark)] if line.strip())
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:32]


def annotation(type_name: str, structural: dict[str, Any], text_lines: list[str], user_type: str | None = None) -> str:
    """The annotation line of a generated class with these text lines (header to equations);
    ``user_type``: for the counterpart of a user type, the class of that type (read first)."""
    from sra_aug.netlist.modelica.writer import literal

    values = ", ".join(f"{k}={literal(v)}" for k, v in sorted(structural.items()))
    base = f", userType={literal(user_type)}" if user_type else ""
    line = f"    annotation({VENDOR}(typeName={literal(type_name)}, structural({values}){base}, digest=\"\"));"
    head, _, tail = line.rpartition('digest=""')
    return f"{head}digest={literal(digest(text_lines, line))}{tail}"


def class_lines(text: str, start_line: int, name: str) -> tuple[list[str], str] | None:
    """(the lines of class ``name`` starting at ``start_line`` (1-based) up to its ``end`` without
    the line of the mark, the mark's line) (None where no ``end name;`` or no mark line follows)."""
    lines = text.splitlines()[start_line - 1:]
    end = re.compile(_END.format(name=re.escape(name)))
    for k, line in enumerate(lines):
        if end.match(line):
            marks = [x for x in lines[:k] if x.lstrip().startswith(f"annotation({VENDOR}(")]
            if len(marks) != 1:
                return None
            return [x for x in lines[:k] if x is not marks[0]], marks[0]
    return None
