"""The component library: nominal components, the SRA fault library, the driving-maneuvers library.

:func:`registry` imports every library module once (each registers its types) and returns the
registry. Modules register at import, so adding a component never touches another file than its
own module (and the list below when a new module is added).
"""

from __future__ import annotations

import importlib

from sra_aug.library.types import REGISTRY, Registry

_MODULES = (
    "sra_aug.library.components",
    "sra_aug.library.faults",
    "sra_aug.library.driving",
)

_loaded = False


def registry() -> Registry:
    """The global registry with every library module loaded."""
    global _loaded
    if not _loaded:
        for name in _MODULES:
            importlib.import_module(name)
        _loaded = True
    return REGISTRY
