"""Expanding subsystems in place: the components of an included file become components of the
including model, named by their path (``f1.R1``, ``f1.g.R2``).

Faults inside a subsystem are placed by expanding it (see docs/decisions.md, "Faults inside
subsystems"): the augmentation then edits ordinary components and nets, and every later stage
(fault values, neutral elision, sweeps, the compiler) sees the names a result already has. The
expansion follows the resolver's semantics exactly, so an expanded model resolves to the same
flat model as the original: ``params`` overrides become parameter values of the inner
components (the outermost wins), a reference to an exposed port becomes the inner port it
names, an exposed port connected inside and outside joins both connections into one, and the
included file's outputs are kept with the prefix. Nested subsystems of an expanded one are
expanded with it.

The included file's experiment, requirements and fault records are not part of the including
model (the resolver ignores them too); a file with fault records of its own is refused, since
expanding it would silently drop them.
"""

from __future__ import annotations

import os
from typing import Any

from sra_aug.errors import InputError
from sra_aug.netlist.io import load
from sra_aug.netlist.model import Change, Component, Netlist, SourceMap, Subsystem

#: The change-log operation an expansion records (read by `sra diff`).
EXPAND_OP = "expand_subsystem"

#: Deeper include chains are refused (as the resolver does).
MAX_DEPTH = 32


def split_name(name: str, components) -> tuple[str, str]:
    """``(component, local)`` of a dotted runtime name, the component being the longest known
    prefix: ``f1.R1.p.v`` -> ``("f1.R1", "p.v")`` when ``f1.R1`` is a component.

    Without a known prefix the name splits at its first dot, as names of flat models do.
    """
    head = name
    while "." in head:
        head = head.rpartition(".")[0]
        if head in components:
            return head, name[len(head) + 1:]
    comp, _, local = name.partition(".")
    return comp, local


def subsystem_file(netlist: Netlist, sub: Subsystem) -> str:
    """The path of a subsystem's file: relative to the file of the model that includes it."""
    src = netlist.source.file if netlist.source is not None else None
    base = os.path.dirname(src) if src and not src.startswith("<") else "."
    return os.path.normpath(os.path.join(base, sub.file))


def _load_inner(netlist: Netlist, sub: Subsystem) -> Netlist:
    file = subsystem_file(netlist, sub)
    pos = netlist.source.lookup(("subsystems", netlist.subsystems.index(sub), "file")) if netlist.source else None
    if not os.path.isfile(file):
        raise InputError(f"subsystem {sub.name!r}: file {sub.file!r} not found", pos)
    inner = load(file, sub.model)
    if inner.faults:
        raise InputError(f"subsystem {sub.name!r}: {sub.file} has fault records of its own; "
                         "augment the including model from the nominal file", pos)
    return inner


def _overrides(sub: Subsystem, prefix: str, outer: dict[str, dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Parameter overrides for the components under ``prefix``: the subsystem's own ``params``,
    then those of the including files (the outermost wins)."""
    mine: dict[str, dict[str, Any]] = {}
    for key, value in sub.params.items():
        comp, _, pname = key.rpartition(".")
        if not comp:
            raise InputError(f"subsystem {sub.name!r}: override {key!r} must be written <component>.<parameter>")
        mine.setdefault(prefix + comp, {})[pname] = value
    for flat, values in outer.items():
        if flat.startswith(prefix):
            mine.setdefault(flat, {}).update(values)
    return mine


class _Flat:
    """One included file, flattened: components with their path names, its connections (lists
    of flat port references) and what its exposed ports stand for."""

    def __init__(self, netlist: Netlist, prefix: str, overrides: dict[str, dict[str, Any]], depth: int,
                 only: set[str] | frozenset[str] | None = None) -> None:
        if depth > MAX_DEPTH:
            raise InputError(f"subsystems nested deeper than {MAX_DEPTH} (at {prefix.rstrip('.')!r})")
        self.components: list[Component] = []
        self.types = list(netlist.types)  # user types, declared where the expanded components now live
        self.connections: list[list[str]] = []
        self.outputs = [prefix + ref for ref in netlist.outputs]
        self.exposed: dict[str, dict[str, str]] = {}  # subsystem -> exposed name -> flat port
        for comp in netlist.components:
            flat = prefix + comp.name
            params = {**comp.params, **overrides.get(flat, {})}
            self.components.append(comp.model_copy(update={"name": flat, "params": params}))
        for sub in netlist.subsystems:
            if only is None or sub.name in only:
                self.include(netlist, sub, prefix, overrides, depth)
        self.connections += [[self.port(ref, prefix) for ref in conn] for conn in netlist.connections]
        names = {c.name for c in self.components}
        for flat in overrides:
            if flat not in names:
                raise InputError(f"subsystem override names {flat!r}, which is no component")

    def include(self, netlist: Netlist, sub: Subsystem, prefix: str,
                overrides: dict[str, dict[str, Any]], depth: int) -> None:
        """Flatten one subsystem of ``netlist`` into this one."""
        inner_prefix = f"{prefix}{sub.name}."
        inner = _Flat(_load_inner(netlist, sub), inner_prefix, _overrides(sub, inner_prefix, overrides), depth + 1)
        self.components += inner.components
        mine = {u.name: u for u in self.types}
        for t in inner.types:
            if t.name in mine and mine[t.name] != t:
                raise InputError(f"subsystem {inner_prefix.rstrip('.')!r} declares type {t.name!r} differently "
                                 "from the model that includes it")
            if t.name not in mine:
                self.types.append(t)
        self.connections += inner.connections
        self.outputs += inner.outputs
        self.exposed[sub.name] = {name: inner.port(ref, inner_prefix) for name, ref in sub.expose.items()}

    def port(self, ref: str, prefix: str) -> str:
        """The flat port a reference written in this file names (an exposed port: its inner port)."""
        head, _, rest = ref.partition(".")
        if head in self.exposed:
            if rest not in self.exposed[head]:
                raise InputError(f"subsystem {prefix}{head!r} exposes no port {rest!r}")
            return self.exposed[head][rest]
        return prefix + ref


def _merge(connections: list[list[str]]) -> list[list[str]]:
    """Connections that share a port joined into one (an exposed port connected on both sides),
    in the order of their first appearance, each port once."""
    groups: list[list[str]] = []
    where: dict[str, int] = {}
    for conn in connections:
        hits = sorted({where[r] for r in conn if r in where})
        if not hits:
            target = len(groups)
            groups.append([])
        else:
            target = hits[0]
            for other in hits[1:]:
                for r in groups[other]:
                    where[r] = target
                groups[target] += groups[other]
                groups[other] = []
        for r in conn:
            if r not in where:
                where[r] = target
                groups[target].append(r)
    return [g for g in groups if len(g) >= 2]


def expand(netlist: Netlist, names: set[str] | frozenset[str]) -> Netlist:
    """The model with the named subsystems expanded in place, each expansion in the change log."""
    missing = set(names) - {s.name for s in netlist.subsystems}
    if missing:
        raise InputError(f"the model has no subsystem {sorted(missing)[0]!r}")
    if not names:
        return netlist
    chosen = [s for s in netlist.subsystems if s.name in names]
    flat = _Flat(netlist, "", {}, 0, names)
    changes = [c.model_copy(deep=True) for c in netlist.changes]
    for sub in chosen:
        inner = {c.name: {"type": c.type, "params": dict(c.params)} for c in flat.components
                 if c.name.startswith(sub.name + ".")}
        changes.append(Change(op=EXPAND_OP, target=sub.name,
                              before={"file": sub.file, "params": dict(sub.params), "expose": dict(sub.expose)},
                              after={"components": inner}))
    out = netlist.model_copy(deep=True, update={
        "components": flat.components, "types": flat.types, "connections": _merge(flat.connections),
        "outputs": list(dict.fromkeys(flat.outputs)),
        "subsystems": [s for s in netlist.subsystems if s.name not in names], "changes": changes,
    })
    out._source = None  # positions of the input file do not describe the expanded model
    return out


def rebase_files(netlist: Netlist, source: str | os.PathLike, target: str | os.PathLike) -> Netlist:
    """The model as it must be written to ``target`` when it was read from ``source``: the files
    of its (kept) subsystems named relative to the new place, and its files found from there."""
    src_dir = os.path.dirname(os.path.abspath(source))
    dst_dir = os.path.dirname(os.path.abspath(target))
    subs = [s.model_copy(update={"file": os.path.relpath(os.path.join(src_dir, s.file), dst_dir).replace(os.sep, "/")})
            for s in netlist.subsystems]
    out = netlist.model_copy(update={"subsystems": subs})
    out._source = SourceMap(str(target))
    return out
