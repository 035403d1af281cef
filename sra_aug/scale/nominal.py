"""The nominal run that scales are estimated from, and the amplitudes measured on it.

One simulation of the model with every fault neutral (so elided: the compiled structure is the
nominal one) and every variable recorded. Faults are located on the nodes of that nominal model:
a fault's ``target`` names ports (``R1.p``) or components (``R1``) that survive elision.

Amplitudes are taken of an *effort* e and a *flow* f at a port: e is the across variable (its
rate, speed, in mechanics, where the across variable is a position) and f the through variable.
A rigid two-port (no drop across it) is measured against the reference instead. The three
methods reduce a port's signals to one resistance-like figure e/f:

- force:  peak|e| / peak|f|
- power:  peak|e|^2 / peak|e*f|   (the resistance that carries the peak power at the peak effort)
- energy: integral(e^2) / integral(|e*f|)   (the same over the whole run, energy-weighted)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sra_aug.library.domains import DOMAINS
from sra_aug.netlist.model import Netlist
from sra_aug.netlist.resolved import ResolvedModel
from sra_aug.sim.result import Result

METHODS = ("force", "power", "energy", "base-unit")
MECHANICAL = ("translational", "rotational")


def with_all_outputs(netlist: Netlist) -> Netlist:
    """The netlist recording every variable (an empty output list means all of them)."""
    out = netlist.model_copy(update={"outputs": []})
    out._source = netlist.source
    return out


def counted_run(netlist: Netlist, overrides: dict | None = None) -> tuple[Result, int]:
    """(result, right-hand-side evaluations of the integration): the solver's effort, which is
    the same on every machine and under any load (CPU seconds are not: the verdicts of
    ``sra scale`` must not depend on where it runs)."""
    from sra_aug.scenario import run

    result = run(netlist, overrides)
    return result, int(result.stats.get("nfev", 0))


@dataclass
class Nominal:
    """The nominal result, the elided model it ran, and its nodes by port."""

    result: Result
    model: ResolvedModel
    evaluations: int

    @classmethod
    def simulate(cls, netlist: Netlist) -> "Nominal":
        from sra_aug.scenario.prepare import prepare

        full = with_all_outputs(netlist)
        result, evaluations = counted_run(full)
        model, _ = prepare(full, None)
        return cls(result, model, evaluations)

    @property
    def duration(self) -> float:
        t = self.result.time
        return float(t[-1] - t[0]) if t.size else 0.0

    def node_of(self, port: str) -> list[tuple[str, str]] | None:
        """The node (list of (component, port)) that ``component.port`` belongs to, or None."""
        comp, _, name = port.rpartition(".")
        for node in self.model.nodes:
            if (comp, name) in node:
                return node
        return None

    def domain_of(self, comp: str, port: str) -> str:
        return self.model.components[comp].type.port(port).domain

    def effort(self, comp: str, port: str, reference: float = 0.0, across_only: bool = False) -> np.ndarray:
        """The effort at a port: its across variable (speed in mechanics) relative to the component's
        other port of the same domain, or to ``reference`` when it has none (or ``across_only``)."""
        domain = self.domain_of(comp, port)
        own = self._rate(f"{comp}.{port}.{DOMAINS[domain].across}", domain)
        if not across_only:
            others = [p.name for p in self.model.components[comp].type.ports
                      if p.domain == domain and p.name != port]
            if len(others) == 1:
                drop = own - self._rate(f"{comp}.{others[0]}.{DOMAINS[domain].across}", domain)
                # a rigid element (an inertia, a wire) has no drop: what it presents is the rest of
                # the system beyond it, seen against the reference
                if peak(drop) > 0.0:
                    return drop
        return own - (0.0 if domain in MECHANICAL else reference)

    def flow(self, comp: str, port: str) -> np.ndarray:
        return self.result[f"{comp}.{port}.{DOMAINS[self.domain_of(comp, port)].through}"]

    def flow_floor(self, node: list[tuple[str, str]]) -> float:
        """Flows below this on ``node`` are solver residue (1e-9 of the node's largest flow)."""
        return 1e-9 * max((peak(self.flow(c, p)) for c, p in node), default=0.0)

    def signal(self, name: str) -> np.ndarray:
        return self.result[name]

    def _rate(self, name: str, domain: str) -> np.ndarray:
        x = self.result[name]
        return rate(self.result.time, x) if domain in MECHANICAL else x


def rate(t: np.ndarray, x: np.ndarray) -> np.ndarray:
    """dx/dt on the (possibly uneven, event-duplicated) output grid."""
    if t.size < 2:
        return np.zeros_like(x)
    keep = np.concatenate([[True], np.diff(t) > 0])
    tk, xk = t[keep], x[keep]
    if tk.size < 2:
        return np.zeros_like(x)
    return np.interp(t, tk, np.gradient(xk, tk))


def peak(x: np.ndarray) -> float:
    return float(np.max(np.abs(x))) if x.size else 0.0


def integral(t: np.ndarray, x: np.ndarray) -> float:
    return float(np.trapezoid(x, t)) if t.size > 1 else 0.0


def resistance(t: np.ndarray, e: np.ndarray, f: np.ndarray, method: str, flow_floor: float = 0.0) -> float:
    """e/f of one port by ``method`` (see the module doc); inf where the port carries no flow
    (its peak flow is at most ``flow_floor``: numerical residue, not a load)."""
    if peak(f) <= flow_floor:
        return float("inf")
    if method == "force":
        num, den = peak(e), peak(f)
    elif method == "power":
        num, den = peak(e) ** 2, peak(e * f)
    elif method == "energy":
        num, den = integral(t, e * e), integral(t, np.abs(e * f))
    else:
        raise ValueError(f"resistance: method {method!r}")
    if den <= 1e-300:
        return float("inf")
    return num / den


def effort_peak(t: np.ndarray, e: np.ndarray, f: np.ndarray, method: str) -> float:
    """The through amplitude that ``method`` attributes to a port: peak|f| (force), peak|e*f|/peak|e|
    (power), integral|e*f|/integral|e| (energy)."""
    if method == "force":
        return peak(f)
    if method == "power":
        pe = peak(e)
        return peak(e * f) / pe if pe > 0 else 0.0
    if method == "energy":
        ie = integral(t, np.abs(e))
        return integral(t, np.abs(e * f)) / ie if ie > 0 else 0.0
    raise ValueError(f"effort_peak: method {method!r}")
