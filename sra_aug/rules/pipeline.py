"""The augmentation pipeline: selection -> rules -> augmented netlist.

:func:`augment` builds the model graph, checks the explicit candidates of the selection against
it (a name that does not exist is an error at its position in the selection file), builds the
rules the selection asks for, runs them on a copy of the graph in declared order through a
:class:`GraphEditor`, checks the graph's invariants after each rule, and returns the augmented
netlist with its fault records and change log. Selectors that match nothing are warnings.
"""

from __future__ import annotations

import difflib
import fnmatch
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

from sra_aug.errors import InputError
from sra_aug.library.types import Registry
from sra_aug.netlist.expand import expand
from sra_aug.netlist.model import Fault, Netlist
from sra_aug.rules import bridge, component, connector, signal  # noqa: F401  (register the rules)
from sra_aug.rules.acting import explicit_warnings
from sra_aug.rules.base import RULES, Rule, class_rules
from sra_aug.rules.editor import GraphEditor
from sra_aug.rules.graph import ModelGraph, split_ref
from sra_aug.rules.kinds import check_kinds
from sra_aug.rules.selection import Selection

#: The rules of each fault class, in the order they run, as the library registers them (the
#: pipeline itself asks :func:`class_rules`, which also sees a rule registered later).
CLASS_RULES: dict[str, tuple[str, ...]] = class_rules()

Trace = Callable[[str, Netlist], None]


@dataclass
class Augmented:
    """The result of an augmentation: the model, the faults it added, and the warnings."""

    netlist: Netlist
    added: list[Fault]
    warnings: list[str] = field(default_factory=list)

    def summary(self) -> dict[str, dict[str, int]]:
        """Added faults counted per class and per domain."""
        return {
            "class": dict(sorted(Counter(f.fault_class for f in self.added).items())),
            "domain": dict(sorted(Counter(f.domain for f in self.added).items())),
        }


def rule_names(selection: Selection) -> list[str]:
    """The rules to run: the selection's explicit list, or the rules of its classes."""
    names = list(selection.rules) or [r for c in selection.classes for r in class_rules()[c]]
    for name in names:
        if name not in RULES:
            hint = difflib.get_close_matches(name, RULES, n=1)
            did = f" (did you mean {hint[0]!r}?)" if hint else ""
            raise InputError(f"unknown rule {name!r}{did}; known rules: {', '.join(sorted(RULES))}")
    return names


def check_targets(graph: ModelGraph, selection: Selection) -> list[str]:
    """Raise a located InputError for explicit candidates that do not exist; warn on empty globs.

    Each rule checks the entries it reads (shared checks run once), in the order of the classes."""
    checks = dict.fromkeys(RULES[n].check_targets for names in class_rules().values() for n in names)
    return [w for check in checks for w in check(graph, selection)]


def reached_subsystems(netlist: Netlist, selection: Selection) -> set[str]:
    """The subsystems a selection reaches into: those with an inner component (full name
    ``f1.R1``) that an include pattern or an explicit candidate names. Bulk selection without
    patterns stays in the including model, as excludes do."""
    named = [str(t.value) for t in selection.components or ()]
    named += [split_ref(r)[0] for t in (*(selection.two_pin or ()), *(selection.one_pin or ()), *(selection.signals or ()))
              for r in [str(t.value)] if "." in r]
    named += [split_ref(r)[0] for t in selection.bridges or () for r in t.value if "." in r]
    patterns = [*selection.include, *named]
    if not netlist.subsystems or not patterns:
        return set()
    subs = {s.name for s in netlist.subsystems}
    full = expand(netlist, subs)
    return {c.name.partition(".")[0] for c in full.components
            if c.name.partition(".")[0] in subs and any(fnmatch.fnmatchcase(c.name, p) or fnmatch.fnmatchcase(c.type, p)
                                                        for p in patterns)}


def run_rules(graph: ModelGraph, rules: list[Rule], trace: Trace | None = None) -> tuple[ModelGraph, dict[str, int]]:
    """Run rules in order on a copy of ``graph``, checking the invariants after each rule.

    Returns the new graph and the number of candidates each rule rewrote.
    """
    out = graph.copy()
    rewritten: dict[str, int] = {}
    for rule in rules:
        found = rule.candidates(out)
        editor = GraphEditor(out, rule.name)
        for cand in found:
            rule.rewrite(cand, editor)
        rewritten[rule.name] = len(found)
        out.check()
        if trace is not None:
            trace(rule.name, out.to_netlist())
    return out, rewritten


def augment(
    netlist: Netlist,
    selection: Selection,
    registry: Registry | None = None,
    trace: Trace | None = None,
) -> Augmented:
    """Augment a netlist with the faults the selection asks for (idempotent).

    Warnings name the selectors that matched nothing: patterns, domains, kinds, and the classes
    (or the rules, when they were named) that placed nothing new.
    """
    netlist = expand(netlist, reached_subsystems(netlist, selection))
    graph = ModelGraph.from_netlist(netlist, registry)
    names = rule_names(selection)
    check_kinds(selection.kinds)
    warnings = selection.unmatched(graph) + check_targets(graph, selection) + explicit_warnings(graph, selection)
    rules = [RULES[n](selection=selection) for n in names]
    before = {f.name for f in graph.faults}
    out, rewritten = run_rules(graph, rules, trace)
    added = [f for f in out.faults if f.name not in before]
    if selection.rules:
        warnings += [f"rule {n}: nothing (new) to augment" for n in names if not rewritten[n]]
    else:
        warnings += [f"class {c}: nothing (new) to augment" for c in selection.classes
                     if not any(rewritten[n] for n in class_rules()[c])]
    placed = {f.kind for f in added}
    warnings += [f"kind {k!r} placed nowhere" for k in selection.kinds if k not in placed]
    return Augmented(out.to_netlist(), added, warnings)
