"""A composed user model (a model whose instances are other models) -> a netlist subsystem.

The instance ``drive(J=2)`` of ``model Drive ... end Drive;`` becomes the subsystem record
``{name: drive, file: <this source>, model: Pkg.Drive, params: {...}, expose: {...}}``: the
composed model is read as a netlist of its own (resolve loads it again from the same source),
its connectors become the exposed ports (each stands for the first component connector of its
connect set), and parameter modifiers of the instance become overrides of the inner component
parameters they change (found by reading the class once with and once without them).
"""

from __future__ import annotations

import os
from typing import Any

from sra_aug.errors import InputError
from sra_aug.units import dimension_of


def _reader(outer, full: str, overrides: dict[str, tuple]):
    """(the reader, the document) of class ``full`` read with ``overrides``; read once per source
    without them (nested subsystems would be read again at every level above them)."""
    from sra_aug.netlist.modelica.reader import ModelReader

    nominal = outer.index.nominal
    if not overrides and full in nominal:
        return nominal[full]
    inner = ModelReader(outer.index, full)
    inner.stack = outer.stack + (full,)
    inner.overrides = overrides
    out = inner, inner.document()
    if not overrides:
        nominal[full] = out
    return out


def _changed(before: dict, after: dict, pf, sym) -> dict[str, Any]:
    """Overrides ``<component>.<parameter>`` (and ``<sub>.<...>`` further in) that turn the
    document ``before`` into ``after``."""
    from sra_aug.netlist.modelica.reader import unsupported

    out: dict[str, Any] = {}
    for a, b in zip(before.get("components", []), after.get("components", [])):
        if a.get("init") != b.get("init") or a.get("guess") != b.get("guess"):
            raise unsupported(f"a parameter of {sym.name!r} used in a start value inside it", pf, sym)
        for key, value in b.get("params", {}).items():
            if a.get("params", {}).get(key) != value:
                out[f"{a['name']}.{key}"] = value
    for a, b in zip(before.get("subsystems", []), after.get("subsystems", [])):
        for key, value in b.get("params", {}).items():
            if a.get("params", {}).get(key) != value:
                out[f"{a['name']}.{key}"] = value
    return out


def read_subsystem(outer, sym, full: str, path: tuple) -> dict[str, Any]:
    """The subsystem record of instance ``sym`` of the composed class ``full``."""
    from sra_aug.netlist.modelica.reader import arguments, split_modifier, unsupported

    pf = outer.pf
    if full in outer.stack:
        raise unsupported(f"model {full} contains itself", pf, sym)
    if outer.index.root.startswith("<"):
        raise unsupported("composed models in a source that is not a file", pf, sym)
    inner, nominal = _reader(outer, full, {})
    overrides: dict[str, tuple] = {}
    for arg in arguments(sym.class_modification):
        name, value, nested = split_modifier(arg, pf)
        if nested:
            raise unsupported(f"modifier {name}(...) of a component inside subsystem {sym.name!r} (give the "
                               f"composed model a parameter for it)", pf, arg, sym)
        if value is None or name not in inner.params:
            known = ", ".join(sorted(inner.params)) or "none"
            raise InputError(f"subsystem {sym.name!r}: unknown modifier {name!r} (the parameters of "
                             f"{full.rpartition('.')[2]}: {known})", outer.pos(arg, sym))
        v, dim = outer.value(value)
        unit = inner.unit_of(inner.params[name][0], full)
        if unit and dim is not None and dim != dimension_of(unit):
            raise InputError(f"subsystem {sym.name!r}: unit mismatch: parameter {name!r} is in {unit}",
                             outer.pos(value, arg))
        overrides[name] = (v, dim)
    params = _changed(nominal, _reader(outer, full, overrides)[1], pf, sym) if overrides else {}
    base = os.path.dirname(outer.smap.file)
    rec: dict[str, Any] = {"name": sym.name, "file": os.path.relpath(outer.index.root, base or "."),
                           "model": full}
    if params:
        rec["params"] = params
    if inner.exposed:
        rec["expose"] = dict(inner.exposed)
    for key in ((), ("name",), ("file",), ("model",)):
        outer.mark(path + key, sym)
    for key in params:
        outer.mark(path + ("params", key), sym)
    return rec
