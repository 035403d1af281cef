"""The SRA fault library: fault functions, activation profiles, fault elements, counterparts.

:func:`register_faults` registers the fault elements ``faults.<domain>.<Kind>`` (connector,
bridge and signal faults) and, for every nominal type already registered, its fault-augmented
counterpart ``faults.<nominal type>``. The registry runs it on first need
(:mod:`sra_aug.library`), so importing a module of this package (the profiles, the catalogue)
registers nothing by itself.
"""

from __future__ import annotations

from sra_aug.library.types import Registry


def register_faults(registry: Registry) -> None:
    """Register the fault elements and the counterparts of the registry's nominal types."""
    from sra_aug.library.faults import bridges, connectors, signals  # noqa: F401  (register elements)
    from sra_aug.library.faults.counterparts import register_counterparts

    register_counterparts(registry)
