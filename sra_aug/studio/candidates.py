"""The candidate tree (domain -> class -> kind -> target) and the selection file it stands for.

The candidates are what the library's own rules would place: one augmentation of the model per
rule, with the include/exclude globs and bridge hops of the form, each placed fault a leaf. A set
of ticked leaves becomes a :class:`~sra_aug.rules.selection.Selection` — the rules and kinds
ticked, and per target list either the bulk choice (every candidate of that list ticked, so the
globs decide) or the explicit targets — saved as the file ``sra augment --select`` reads. A
selection file loaded back ticks the leaves its own augmentation places, rule by rule.

A selection file is kinds x targets per class, so ticking kind A on one target and kind B on
another of the same class also selects A on the second: :func:`extra_faults` names what a
selection places beyond the ticks, and the page shows it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from sra_aug.netlist.model import Netlist
from sra_aug.rules.bridge import BridgeOptions
from sra_aug.rules.component import ComponentOptions
from sra_aug.rules.connector import ConnectorOptions
from sra_aug.rules.pipeline import CLASS_RULES, augment, rule_names
from sra_aug.rules.selection import Selection, Target
from sra_aug.rules.signal import SignalOptions

RULE_ORDER = tuple(r for rules in CLASS_RULES.values() for r in rules)
#: Which explicit target list of the rules' options a rule's candidates go to (by rule prefix).
_LIST_OF = {"component.": "components", "connector.two-pin": "two_pin", "connector.one-pin": "one_pin",
            "bridge.": "bridges", "signal.": "signals"}


def list_of(rule: str) -> str:
    return next(v for k, v in _LIST_OF.items() if rule.startswith(k))


@dataclass(frozen=True)
class Candidate:
    """One leaf of the tree: a fault the rule would place, and the key that finds it again."""

    id: int
    rule: str
    fault_class: str
    kind: str
    domain: str
    target: str
    key: tuple


def _node_keys(netlist: Netlist) -> dict[str, int]:
    from sra_aug.netlist.resolve import resolve

    return {f"{c}.{p}": i for i, node in enumerate(resolve(netlist).nodes) for c, p in node}


def _key(rule: str, kind: str, target: str, nodes: dict[str, int]) -> tuple:
    """Targets on nodes (one-pin, bridge, signal) compare by node, so R1.p~C1.n is V1.p~C1.n."""
    where = list_of(rule)
    if where in ("one_pin", "signals"):
        return rule, kind, nodes.get(target, target)
    if where == "bridges":
        a, _, b = target.partition("~")
        return rule, kind, frozenset((nodes.get(a, a), nodes.get(b, b)))
    return rule, kind, target


def placed(netlist: Netlist, selection: Selection) -> list[tuple[tuple, object]]:
    """(key, fault) of every fault ``selection`` places, found rule by rule."""
    nodes = _node_keys(netlist)
    out = []
    for rule in rule_names(selection):
        for f in augment(netlist, replace(selection, rules=(rule,))).added:
            out.append((_key(rule, f.kind, f.target, nodes), f))
    return out


def list_candidates(netlist: Netlist, include=(), exclude=(), hops: int = 1) -> list[Candidate]:
    """Every fault the rules would place on ``netlist`` with these globs, in rule order."""
    base = Selection(include=tuple(include), exclude=tuple(exclude), options=(BridgeOptions(hops=hops),))
    nodes = _node_keys(netlist)
    out: list[Candidate] = []
    for rule in RULE_ORDER:
        for f in augment(netlist, replace(base, rules=(rule,))).added:
            out.append(Candidate(len(out), rule, f.fault_class, f.kind, f.domain, f.target,
                                 _key(rule, f.kind, f.target, nodes)))
    return out


def tree(candidates: list[Candidate]) -> dict[str, dict[str, dict[str, list[Candidate]]]]:
    """Candidates nested by domain, class and kind (insertion order kept)."""
    out: dict = {}
    for c in candidates:
        out.setdefault(c.domain, {}).setdefault(c.fault_class, {}).setdefault(c.kind, []).append(c)
    return out


def _target(where: str, text: str) -> Target:
    if where == "bridges":
        a, _, b = text.partition("~")
        return Target((a, b))
    return Target(text)


def selection_for(candidates: list[Candidate], ticked: set[int], include=(), exclude=(), hops: int = 1,
                  bridges: list[tuple[str, str]] = ()) -> Selection:
    """The selection the ticked leaves (and extra bridge pairs) stand for."""
    chosen = [c for c in candidates if c.id in ticked]
    rules = [r for r in RULE_ORDER if any(c.rule == r for c in chosen)]
    if bridges and "bridge.node-pair" not in rules:
        rules.append("bridge.node-pair")
    kinds = list(dict.fromkeys(c.kind for c in chosen))
    if bridges and "short" not in kinds:
        kinds.append("short")
    lists: dict[str, tuple[Target, ...] | None] = {}
    for where in dict.fromkeys(list_of(r) for r in rules):
        mine = [c for c in candidates if list_of(c.rule) == where and c.rule in rules]
        targets = list(dict.fromkeys(c.target for c in chosen if list_of(c.rule) == where))
        full = all(c.id in ticked for c in mine) and not (where == "bridges" and bridges)
        lists[where] = None if full else tuple(_target(where, t) for t in targets)
    if bridges:
        lists["bridges"] = (lists.get("bridges") or ()) + tuple(Target(p) for p in bridges)
    if lists.get("two_pin") is not None or lists.get("one_pin") is not None:
        # a selection file names both connector lists or neither: a bulk half is written out in full
        for where in ("two_pin", "one_pin"):
            if lists.get(where) is None:
                lists[where] = tuple(Target(c.target) for c in chosen if list_of(c.rule) == where)
    classes = tuple(dict.fromkeys(c.fault_class for c in chosen)) or Selection().classes
    if bridges and "bridge" not in classes:
        classes += ("bridge",)
    return Selection(classes=classes, kinds=tuple(kinds), include=tuple(include), exclude=tuple(exclude),
                     rules=tuple(rules), options=(
                         ComponentOptions(lists.get("components")), SignalOptions(lists.get("signals")),
                         ConnectorOptions(lists.get("two_pin"), lists.get("one_pin")),
                         BridgeOptions(lists.get("bridges"), hops)))


def ticked_by(netlist: Netlist, selection: Selection, candidates: list[Candidate]) -> tuple[set[int], list]:
    """The leaves a loaded selection places, and the faults it places that are no leaf (e.g. far bridges)."""
    by_key = {c.key: c.id for c in candidates}
    ticked, other = set(), []
    for key, fault in placed(netlist, selection):
        if key in by_key:
            ticked.add(by_key[key])
        else:
            other.append(fault)
    return ticked, other


def extra_faults(netlist: Netlist, selection: Selection, candidates: list[Candidate], ticked: set[int]) -> list:
    """Faults the selection places that were not ticked (kinds x targets reaches further)."""
    wanted = {c.key for c in candidates if c.id in ticked}
    return [f for key, f in placed(netlist, selection) if key not in wanted]
