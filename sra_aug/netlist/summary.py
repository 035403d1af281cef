"""A resolved model as JSON-ready data (what `sra show --json` prints and the studio shows)."""

from __future__ import annotations

from typing import Any

from sra_aug.library.domains import DOMAINS
from sra_aug.library.reference import plain_value
from sra_aug.netlist.resolved import ResolvedModel


def _domain_of(resolved: ResolvedModel, node) -> str:
    comp, port = node[0]
    return resolved.components[comp].type.port(port).domain


def model_summary(resolved: ResolvedModel) -> dict[str, Any]:
    """The resolved model as JSON-ready data: SI parameter values, nodes with their domain."""
    return {
        "model": resolved.name,
        "components": [
            {
                "name": c.name,
                "type": c.type.name,
                "params": {k: plain_value(v) for k, v in c.params.items()},
                "structural": dict(c.structural),
                "init": dict(c.init),
            }
            for c in resolved.components.values()
        ],
        "nodes": [
            {"domain": _domain_of(resolved, node), "ports": [f"{c}.{p}" for c, p in node]} for node in resolved.nodes
        ],
        "outputs": list(resolved.outputs),
        "experiment": vars(resolved.experiment),
    }


def domains_of(resolved: ResolvedModel) -> list[str]:
    """The domains the model's components use, in the order of the domain table."""
    used = {d for c in resolved.components.values() for d in c.type.domains}
    return [d for d in DOMAINS if d in used]
