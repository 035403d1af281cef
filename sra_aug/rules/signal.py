"""Signal faults: an accuracy-loss element between a signal output and its inputs.

As the paper places ``accuracyLoss`` between the driver and the vehicle: the output leaves its
signal node, feeds the element's input on a fresh node, and the element's output drives the
original inputs. One element per signal node (per kind), named ``<prefix><n>``, targeting the
output port.
"""

from __future__ import annotations

from dataclasses import dataclass

from sra_aug.errors import InputError
from sra_aug.rules.base import connected_port, register_rule
from sra_aug.rules.editor import GraphEditor
from sra_aug.rules.graph import ModelGraph, split_ref
from sra_aug.rules.kinds import FaultKind, element_ports, fault_record, placeable
from sra_aug.rules.selection import Selection


@dataclass(frozen=True)
class SignalCandidate:
    output: str
    kind: FaultKind


def signal_output(graph: ModelGraph, net: int) -> str | None:
    """The output port reference driving a signal net, if any."""
    for ref in graph.net_ports(net):
        p = graph.port(ref)
        if p is not None and p.causality == "output":
            return ref
    return None


def _check_signals(graph: ModelGraph, selection: Selection) -> list[str]:
    """Explicit signal targets are ports on signal nodes."""
    for t in selection.signals or ():
        domain = graph.net_domain(connected_port(graph, str(t.value), t))
        if domain != "signal":
            raise InputError(f"signals: {t.value} is not a signal port (it is {domain})", t.pos)
    return []


@register_rule
@dataclass(frozen=True)
class AccuracyLoss:
    """A signal fault (accuracy loss) between an output and the inputs it feeds."""

    name = "signal.accuracy-loss"
    fault_class = "signal"
    check_targets = staticmethod(_check_signals)
    selection: Selection

    def _outputs(self, graph: ModelGraph) -> list[str]:
        if self.selection.signals is not None:
            nets = [graph.resolve_net(str(t.value)) for t in self.selection.signals]
        else:
            nets = [n for n in graph.nets() if graph.net_domain(n) == "signal"]
        out = []
        for net in nets:
            output = signal_output(graph, net)
            if output is None or graph.is_fault_element(split_ref(output)[0]):
                continue
            readers = [r for r in graph.nominal_ports([net]) if r != output]
            if self.selection.signals is None and not (
                readers and any(self.selection.picks(graph, split_ref(r)[0]) for r in [output, *readers])
            ):
                continue
            out.append(output)
        return out

    def candidates(self, graph: ModelGraph) -> list[SignalCandidate]:
        if "signal" not in self.selection.domains:
            return []
        placed = graph.placed("signal")
        out = []
        for output in self._outputs(graph):
            for kind in placeable("signal", "signal", None, self.selection.kinds):
                if (kind.kind, output) not in placed:
                    out.append(SignalCandidate(output, kind))
        return out

    def rewrite(self, candidate: SignalCandidate, editor: GraphEditor) -> None:
        name = editor.graph.fresh_name(candidate.kind.prefix)
        node_port, port_port = element_ports(candidate.kind, editor.graph.registry[candidate.kind.element])
        editor.insert_between(candidate.output, name, candidate.kind.element, node_port=node_port, port_port=port_port)
        editor.add_fault(fault_record(candidate.kind, name, candidate.output, name))
