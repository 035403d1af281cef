"""The component library: nominal components, the SRA fault library, the driving-maneuvers library.

:func:`registry` imports the nominal library modules once (each registers its types) and returns
the registry; the fault library (fault elements and every nominal type's counterpart) is
registered on first need: a ``faults.`` name looked up, a listing, the fault catalogue read
(:meth:`Registry.complete`). A model without faults is validated and compiled without it. Modules
register at import, so adding a component never touches another file than its own module (and
the lists below when a new module is added).
"""

from __future__ import annotations

import importlib

from sra_aug.library.types import REGISTRY, Registry

_NOMINAL = (
    "sra_aug.library.components",
    "sra_aug.library.driving",
)

_loaded = False


def _load_nominal() -> None:
    for name in _NOMINAL:
        importlib.import_module(name)


def _load_all() -> None:
    """The nominal modules, then the fault library over them (its counterparts need them all)."""
    _load_nominal()
    from sra_aug.library.faults import register_faults

    register_faults(REGISTRY)


REGISTRY.defer(_load_all)


def registry() -> Registry:
    """The global registry with the nominal library loaded (the rest loads on first need)."""
    global _loaded
    if not _loaded:
        _load_nominal()
        _loaded = True
    return REGISTRY
