"""The two-port and one-port partials of the conductive domains, written once over the domain record.

Hydraulic and thermal elements share one shape: an across difference ``drop`` between port_a and
port_b and one through quantity flowing from port_a through the element to port_b. Each domain
module derives its partials here (as the mechanical modules derive theirs in
:mod:`sra_aug.library.components.mechanics`), so names and units come from
:data:`sra_aug.library.domains.DOMAINS` and the equations exist once.
"""

from __future__ import annotations

from sra_aug.library.domains import Domain
from sra_aug.library.types import ComponentType, Port, Variable, define


def two_port(d: Domain, local: str, drop_word: str, flow_word: str, port_docs: tuple[str, str]) -> ComponentType:
    """Partial with ports a, b, the drop ``a.across - b.across`` and the through flow from a to b."""
    (a, b), acr, thr, drop = d.ports, d.across, d.through, d.drop
    return define(
        d.qualified(local),
        f"Two ports with the {drop_word} {drop} = {a}.{acr} - {b}.{acr} and the {flow_word} {thr} from {a} "
        f"through to {b}.",
        ports=(Port(a, d.name, port_docs[0]), Port(b, d.name, port_docs[1])),
        variables=(
            Variable(drop, d.across_unit, f"{drop_word} {a}.{acr} - {b}.{acr}"),
            Variable(thr, d.through_unit, f"{flow_word} from {a} to {b}"),
        ),
        equations=lambda s: [
            s[drop] - (s[f"{a}.{acr}"] - s[f"{b}.{acr}"]),
            s[f"{a}.{thr}"] + s[f"{b}.{thr}"],
            s[thr] - s[f"{a}.{thr}"],
        ],
        abstract=True,
    )


def one_port(d: Domain, doc: str, port_doc: str) -> ComponentType:
    """Partial with the domain's single port."""
    return define(d.qualified("PartialOnePort"), doc, ports=(Port(d.port, d.name, port_doc),), abstract=True)
