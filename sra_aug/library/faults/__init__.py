"""The SRA fault library: fault functions, activation profiles, fault elements, counterparts.

Importing it registers the fault elements ``faults.<domain>.<Kind>`` (connector, bridge and
signal faults) and, for every nominal type of the other library modules, its fault-augmented
counterpart ``faults.<nominal type>``. The other library modules are imported first, so the order
of ``sra_aug.library._MODULES`` does not matter.
"""

from __future__ import annotations

import importlib

from sra_aug.library import _MODULES
from sra_aug.library.faults import bridges, connectors, signals  # noqa: F401  (register elements)
from sra_aug.library.faults.counterparts import register_counterparts
from sra_aug.library.types import REGISTRY

for _name in _MODULES:
    if _name != __name__:
        importlib.import_module(_name)

register_counterparts(REGISTRY)
