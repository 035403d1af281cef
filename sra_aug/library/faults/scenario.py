"""One scenario's model: fault values applied, neutral faults elided, carriers parameterised.

This is the fault library's part of :func:`sra_aug.scenario.run`: it takes the overrides of a run
(``--set`` values or a sweep's scenario), keeps the component overrides (``R1.R``) as they are and
turns the fault values (``sticking1.intensity``) into the structure and runtime parameters of the
model to compile.
"""

from __future__ import annotations

from typing import Any

from sra_aug.library.faults.neutral import neutralize
from sra_aug.library.faults.values import carry_faults, split_key
from sra_aug.netlist.model import Netlist


def prepare(netlist: Netlist, overrides: dict[str, Any] | None = None) -> tuple[Netlist, dict[str, Any]]:
    """(model to compile, runtime overrides) for one run; component overrides win over faults."""
    overrides = dict(overrides or {})
    fault_values = {k: v for k, v in overrides.items() if split_key(k, netlist) is not None}
    rest = {k: v for k, v in overrides.items() if k not in fault_values}
    model, runtime = carry_faults(neutralize(netlist, fault_values))
    runtime.update(rest)
    return model, runtime
