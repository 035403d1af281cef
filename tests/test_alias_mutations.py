"""Path compression of the alias table keeps every coefficient, shift and offset of a chain.

Each link is ``name = coef * der^shift(root) + offset``; a chain folded into one link must give
the composition computed by hand, and the same again once the path is compressed (a dropped
coefficient in the fold changes the folded link, not only a downstream simulation result).
"""

from __future__ import annotations

import pytest

from library_models import evaluate

from sra_aug import expr as ex
from sra_aug.sim.alias import AliasTable, Link

PARAMS = {"P1": 1.0, "P7": 7.0}


def _table() -> AliasTable:
    return AliasTable(lambda s: s.args[0] in PARAMS)


def _offset(link: Link) -> float:
    return evaluate(link.offset, PARAMS)


def test_a_chain_of_three_links_folds_into_their_composition():
    t = _table()
    # a = 2*b, b = 3*c + P1, c = 5*d + P7  =>  a = 30*d + 2*(3*P7 + P1) = 30*d + 44
    t.attach("a", Link("b", 2.0, 0, ex.ZERO))
    t.attach("b", Link("c", 3.0, 0, ex.sym("P1")))
    t.attach("c", Link("d", 5.0, 0, ex.sym("P7")))
    link = t.find("a")
    assert (link.root, link.coef, link.shift) == ("d", 30.0, 0)
    assert _offset(link) == pytest.approx(44.0)
    # the compressed path points every member at the root with its own composition
    b = t.parent["b"]
    assert (b.root, b.coef, _offset(b)) == ("d", 15.0, pytest.approx(22.0))
    again = t.find("a")
    assert (again.root, again.coef, _offset(again)) == ("d", 30.0, pytest.approx(44.0))


def test_a_derivative_in_the_chain_adds_shifts_and_drops_the_offset_below_it():
    t = _table()
    # a = -2*b + P1, b = 3*der(c), c = 0.5*d + P7  =>  a = -3*der(d) + P1: the constant offset
    # P7 has no derivative, the offset of a (order 0) stays
    t.attach("a", Link("b", -2.0, 0, ex.sym("P1")))
    t.attach("b", Link("c", 3.0, 1, ex.ZERO))
    t.attach("c", Link("d", 0.5, 0, ex.sym("P7")))
    link = t.find("a")
    assert (link.root, link.coef, link.shift) == ("d", -3.0, 1)
    assert _offset(link) == pytest.approx(1.0)
    assert t.value(ex.sym("b")) == ex.mul(1.5, ex.sym("d", 1))
    assert t.value(ex.sym("c")) == ex.add(ex.mul(0.5, ex.sym("d")), ex.sym("P7"))


def test_value_of_a_member_of_a_long_chain():
    t = _table()
    names = [f"x{k}" for k in range(6)]
    for k in range(5):
        t.attach(names[k], Link(names[k + 1], 2.0, 0, ex.sym("P1")))
    # x0 = 2*x1 + 1 = ... = 32*x5 + (1 + 2 + 4 + 8 + 16)
    v = t.value(ex.sym("x0"))
    assert evaluate(v, {**PARAMS, "x5": 1.0}) == pytest.approx(32.0 + 31.0)
    assert evaluate(t.value(ex.sym("x2")), {**PARAMS, "x5": 1.0}) == pytest.approx(8.0 + 7.0)
