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
counterpart). ``digest`` is a hash of the class text as written (whitespace-insensitive,
annotation line left out): a class changed after writing is not that type's law any more and is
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


def digest(lines: list[str]) -> str:
    """The digest of a class's text lines (the mark's own line excluded by the caller)."""
    text = "\n".join(" ".join(line.split()) for line in lines if line.strip())
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:32]


def annotation(type_name: str, structural: dict[str, Any], text_lines: list[str], user_type: str | None = None) -> str:
    """The annotation line of a generated class with these text lines (header to equations);
    ``user_type``: for the counterpart of a user type, the class of that type (read first)."""
    from sra_aug.netlist.modelica.writer import literal

    values = ", ".join(f"{k}={literal(v)}" for k, v in sorted(structural.items()))
    base = f", userType={literal(user_type)}" if user_type else ""
    return (f"    annotation({VENDOR}(typeName={literal(type_name)}, structural({values}){base}, "
            f"digest={literal(digest(text_lines))}));")


def class_lines(text: str, start_line: int, name: str) -> list[str] | None:
    """The lines of class ``name`` starting at ``start_line`` (1-based) up to its ``end``, without
    the line of the mark (None where no ``end name;`` follows)."""
    lines = text.splitlines()[start_line - 1:]
    end = re.compile(_END.format(name=re.escape(name)))
    for k, line in enumerate(lines):
        if end.match(line):
            return [x for x in lines[:k] if not x.lstrip().startswith(f"annotation({VENDOR}(")]
    return None
