"""Common subexpressions in generated code: a square's compound base is computed once, and a
constant linear block yields only the unknowns a function reads."""

import math

from sra_aug import expr as ex
from sra_aug.sim import codegen, runtime
from sra_aug.sim.blt import Explicit, Linear
from sra_aug.sim.build import _needed_blocks


def test_square_of_a_sum_computes_the_sum_once():
    a, b = ex.sym("a"), ex.sym("b")
    root = ex.power(ex.add(1.0, ex.power(ex.add(ex.fn("sin", a), b), 2.0)), 1.5)
    em = codegen.Emitter({a: "x[0]", b: "x[1]"}, {}, [root])
    code = em.expr(root)
    src = "\n".join(em.lines + [f"    return {code}"])
    assert src.count("_np.sin") == 1  # the base sin(a) + b is one temporary, read twice
    ns = runtime.namespace()
    exec("def f(x):\n" + src, ns)
    # (1 + (sin(0.3) + 2)^2)^1.5, by hand
    assert ns["f"]([0.3, 2.0]) == (1.0 + (math.sin(0.3) + 2.0) * (math.sin(0.3) + 2.0)) ** 1.5


def test_only_the_needed_unknowns_of_a_constant_linear_block():
    u, v, w, y = (ex.sym(n) for n in "uvwy")
    lin = Linear((u, v), ((ex.const(1.0), ex.const(0.0)), (ex.const(0.0), ex.const(1.0))),
                 (ex.mul(-1.0, w), ex.mul(-2.0, w)), ("row 1", "row 2"),
                 solution=(w, ex.mul(2.0, w)))
    wdef = Explicit(w, ex.sym("x"), "w")
    ydef = Explicit(y, ex.mul(3.0, v), "y")
    blocks = _needed_blocks([wdef, lin, ydef], [y])
    assert [b.var for b in blocks] == [w, v, y]  # u is never read: not emitted
    assert blocks[1].value is lin.solution[1]
    assert _needed_blocks([wdef, lin, ydef], [w]) == [wdef]
