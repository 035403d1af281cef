"""Equations renamed from a per-type template are the very nodes the equation functions build.

Flatten asks each (type, structural parameters) for its equations once and renames them for
every further instance (sra_aug/sim/templates.py). Expressions are hash-consed, so the check is
identity: for every type of the library, fault counterparts included, under every value of
each structural parameter, the renamed equations of a second instance must be the objects that
``type.equations`` returns for it.
"""

from __future__ import annotations

import gc

from sra_aug import expr as ex
from sra_aug.errors import SraError
from sra_aug.gcpause import paused_gc
from sra_aug.library import registry
from sra_aug.sim.templates import Instantiator, Template


#: alternative structural values tried per type (a vehicle's fault counterpart has hundreds)
ALTERNATIVES = 4


def _cases(t):
    """Default structural parameters, then each alternative value of one of them at a time."""
    yield {}
    alternatives = [{p.name: v} for p in t.parameters if p.structural
                    for v in (p.choices if p.kind == "choice" else (True, False) if p.kind == "bool" else ())
                    if v != p.default]
    yield from alternatives[:ALTERNATIVES]


def _own(equations, prefix: str, local: frozenset) -> bool:
    """Whether every symbol and table of the equations is the instance's own (or time)."""
    names = [n.args[0] for n in ex.topological(equations) if n.kind in ("sym", "table", "tableslope")]
    return all(n == "time" or (n.startswith(prefix + ".") and n[len(prefix) + 1:] in local) for n in names)


def test_every_type_renamed_from_its_template_is_what_its_equation_functions_build():
    reg = registry()
    checked = 0
    for name in reg.names():
        t = reg[name]
        if t.abstract:
            continue
        local = frozenset(t.symbol_names())
        for structural in _cases(t):
            try:
                first = t.equations("A", structural)
            except (SraError, ValueError):
                continue  # a combination the type refuses
            template = Template.of(first, "A", local)
            assert (template is not None) == _own(first, "A", local), (name, structural)
            if template is None:
                continue  # built per instance (a halt's message rides as a symbol)
            again = template.instantiate("sub.B")
            direct = t.equations("sub.B", structural)
            assert len(again) == len(direct) and all(a is d for a, d in zip(again, direct)), (name, structural)
            checked += 1
    assert checked > 300


def test_equations_naming_another_symbol_are_built_per_instance():
    # a message riding as a symbol's name (expr.halt) is no symbol of the instance: no renaming
    assert Template.of([ex.sym("A.x") - ex.sym("component 'A': out of range")], "A", frozenset({"x"})) is None
    assert Template.of([ex.table("B.tab", ex.sym("A.x"))], "A", frozenset({"x", "tab"})) is None
    calls = []

    class Counting:
        """A type whose equations mention a foreign symbol, counting the calls."""

        def symbol_names(self):
            return ["x"]

        def equations(self, instance, structural):
            calls.append(instance)
            return [ex.sym(f"{instance}.x") - ex.sym("elsewhere")]

    inst = Instantiator()
    t = Counting()
    out = [inst.equations(t, n, {}) for n in ("A", "B", "C")]
    assert calls == ["A", "B", "C"]
    assert out[2][0][0] is ex.sym("C.x") - ex.sym("elsewhere")
    assert not any(plain for _, plain in out)


def test_one_template_per_type_and_structural_values():
    reg = registry()
    t = reg["translational.Mass"]
    inst = Instantiator()
    a, plain_a = inst.equations(t, "M1", {})
    b, plain_b = inst.equations(t, "M2", {})
    assert plain_a and plain_b  # residuals of the instance's own symbols, the first instance's too
    assert all(x is y for x, y in zip(b, t.equations("M2", {})))
    assert ex.sym("M2.s") in {s for e in b for s in ex.free_symbols(e)}
    assert not {s for e in b for s in ex.free_symbols(e)} & {s for e in a for s in ex.free_symbols(e)}


def test_objects_made_in_a_pause_skip_the_young_generations():
    with paused_gc():
        made = [[k] for k in range(50)]
    young = gc.get_objects(generation=0) + gc.get_objects(generation=1)
    assert not any(o is made for o in young)
    assert any(o is made for o in gc.get_objects(generation=2))


def test_a_programs_own_frozen_objects_stay_frozen():
    gc.freeze()
    try:
        frozen = gc.get_freeze_count()
        with paused_gc():
            [[k] for k in range(10)]
        assert gc.get_freeze_count() >= frozen > 0
    finally:
        gc.unfreeze()
