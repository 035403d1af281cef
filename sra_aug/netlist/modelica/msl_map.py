"""The writer's view of the one MSL class map (:data:`classmap.CLASSES`, shared with the
reader): for a library type and its structural values, the MSL class to instantiate and the
MSL names of its parameters, ports and variables.

A type has an MSL class when the map lists one whose ``fixed`` structural values are the
instance's (``electrical.Diode`` is ``Ideal.IdealDiode`` or ``Semiconductors.Diode`` by
``ideal``) and every other structural parameter keeps its default; otherwise the writer
generates a model of the type's own equations.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from sra_aug.library.types import ComponentType
from sra_aug.netlist.modelica.classmap import CLASSES, Choice


@dataclass(frozen=True)
class MslExport:
    """One MSL class as the writer uses it: its path and the library-to-MSL renames."""

    path: str
    renames: dict[str, str]
    #: structural flags written as modifiers (``useSupport=true`` of a type with a moving support)
    flags: dict[str, bool] = field(default_factory=dict)
    #: library parameters that are one-element arrays of the MSL class (KinematicPTP's ``deltaq={1}``)
    vectors: frozenset[str] = frozenset()
    #: MSL enumeration parameters that stand for start values (Integrator's initType)
    choices: dict[str, Choice] = field(default_factory=dict)

    def choice_modifiers(self, init: dict) -> tuple[list[str], set[str]]:
        """(the modifiers of the choices whose start values ``init`` holds, the start values they
        stand for): ``init: {x: 0}`` of an Integrator is MSL's default, ``{}`` its NoInit."""
        mods, implied = [], set()
        for name, choice in self.choices.items():
            literal = choice.literal_of(init)
            if literal is None:
                continue  # other start values: written as they are
            implied |= set(choice.starts[literal])
            if literal != choice.default:
                mods.append(f"{name}={choice.enumeration}.{literal}")
        return mods, implied

    def name(self, local: str) -> str:
        """The MSL name of a parameter, port or variable (``u`` -> ``tau``; ``p.v`` stays)."""
        head, dot, rest = local.partition(".")
        return self.renames.get(head, head) + dot + rest


def _by_type() -> dict[str, list[tuple[str, Any]]]:
    out: dict[str, list[tuple[str, Any]]] = {}
    for path, cls in CLASSES.items():
        out.setdefault(cls.type, []).append((path, cls))
    return out


_BY_TYPE = _by_type()


def msl_class(t: ComponentType, structural: dict[str, Any]) -> MslExport | None:
    """The MSL class of a library type with these structural values, or None."""
    for path, cls in _BY_TYPE.get(t.name, ()):
        # a type's own useSupport is the MSL class's (the support is a port of both)
        passed = {"useSupport"} if cls.support is not None and t.has_parameter("useSupport") else set()
        wanted = {p.name: cls.fixed.get(p.name, p.default)
                  for p in t.parameters if p.structural and p.name not in passed}
        if all(structural.get(k, v) == v for k, v in wanted.items()):
            renames = {lib: msl for names in (cls.params, cls.ports, cls.variables) for msl, lib in names.items()}
            # array elements: CombiTimeTable's port y1 is MSL's y[1], KinematicPTP's y its y[1]
            ports = {p.name for p in t.ports}
            for msl in cls.vectors:
                k = 1
                while cls.element(msl, k) in ports:
                    renames[cls.element(msl, k)] = f"{msl}[{k}]"
                    k += 1
            vectors = frozenset(cls.element(msl, 1) for msl in cls.vectors if t.has_parameter(cls.element(msl, 1)))
            return MslExport(path, renames, {k: bool(structural[k]) for k in passed if structural.get(k)}, vectors,
                             dict(cls.choices))
    return None
