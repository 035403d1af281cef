"""A small, fast symbolic expression DAG for component equations and the compiler.

Why not sympy: the compiler needs only construction with light canonicalisation, substitution,
partial and time derivatives, linear-coefficient extraction and code generation, on tens of
thousands of nodes. Sympy's automatic simplification and assumptions make each of those 10-100x
slower than this module (see docs/decisions.md).

Every node is immutable and hash-consed: structurally equal expressions are the same object, so
equality is identity and common subexpressions are shared for free. Ordering of the terms of sums
and products uses a deterministic structural key (not Python's salted ``hash``), so generated code
is identical from run to run and process to process.

Normal forms:
- ``Add``: ``const + sum(coef_i * term_i)``, terms are never Add or Const, coefficients are floats
  and never zero, terms are sorted by key.
- ``Mul``: product of factors (never Const, Add-with-one-term or Mul), each ``Pow`` or plain;
  the numeric coefficient lives in the enclosing Add.
- ``Pow``: ``base ** exponent``.
- ``Sym``: a named scalar; ``order`` counts time derivatives (``der(x)`` is ``Sym(x, 1)``).
- ``Fn``: a named elementary function of one or more arguments.
- ``If``: ``ifelse(cond, a, b)`` where cond is a relation or a logical combination.
- ``Rel``: ``lhs > 0`` style relation, kept as ``(op, lhs - rhs)``; relations become
  zero-crossing functions in the compiler. A *latch* (:func:`latch`) is a relation with memory,
  ``("latch", latch(set, reset))``: true once ``set > 0``, false once ``reset > 0``, held between.
"""

from __future__ import annotations

import hashlib
import math
import operator
from collections.abc import Callable, Iterable, Mapping
from typing import Union

Number = Union[int, float]

_INTERN: dict[tuple, "Expr"] = {}


# a small integer per node kind for the structural key
_KIND_CODE = {k: i for i, k in enumerate(
    ("const", "sym", "add", "mul", "pow", "fn", "rel", "bool", "and", "or", "not", "if", "table", "tableslope"))}
_NAME_CODE: dict[str, int] = {}
_BLAKE8 = hashlib.blake2b(digest_size=8)  # copied per name: cheaper than a new hasher with its parameters


def _name_code(name: str) -> int:
    """A process-independent integer for a name (str hashes are salted per process): the first 8
    bytes of its BLAKE2b digest (digest size 8), little-endian."""
    code = _NAME_CODE.get(name)
    if code is None:
        h = _BLAKE8.copy()
        h.update(name.encode())
        code = _NAME_CODE[name] = int.from_bytes(h.digest(), "little")
    return code


_NAN_CODE = _name_code("not a number")


def _num(v: float):
    """A number as key material (float hashes are not salted; NaN hashes by identity)."""
    return v if v == v else _NAN_CODE


def _structural_key(kind: str, args: tuple) -> int:
    """Deterministic 64-bit key of a new node from its kind and the keys of its (interned)
    children: int, float and tuple hashes are not salted, names enter through their code."""
    code = _KIND_CODE[kind]
    if kind == "add":  # _num inlined: the most common new node
        return hash((code, _num(args[0]), tuple([(c if c == c else _NAN_CODE, t.key) for c, t in args[1]])))
    if kind in ("mul", "pow", "and", "or", "not", "if"):
        if len(args) == 2:  # most products and every power: the same tuple, without a comprehension
            return hash((code, args[0].key, args[1].key))
        return hash((code, *[a.key for a in args]))
    if kind == "const" or kind == "bool":
        return hash((code, _num(args[0])))
    if kind == "sym":
        return hash((code, _name_code(args[0]), args[1]))
    if kind == "fn":
        return hash((code, _name_code(args[0]), *[x.key for x in args[1]]))
    return hash((code, _name_code(args[0]), args[1].key))  # rel (op, g), table and tableslope (name, x)


def _children_of(kind: str, args: tuple) -> tuple:
    """The operands of a new node, computed once: every pass over the DAG asks for them."""
    if kind == "add":
        return tuple([t for _, t in args[1]])
    if kind in ("mul", "pow", "and", "or", "not", "if"):
        return args
    if kind == "fn":
        return args[1]
    if kind in ("rel", "table", "tableslope"):
        return (args[1],)
    return ()


class Expr:
    """Base of all expression nodes. Build with the helper functions and operators."""

    # ``__hash__`` is a slot holding the bound ``conjugate`` of the node's key (an int's
    # ``conjugate`` is the int itself): hashing a node (every dict and set of nodes does) then
    # runs no Python code, at the value a method returning the key would give (the structural
    # key, not id(): set orders of expressions, and with them the BLT blocks and the generated
    # code, do not depend on memory addresses). ``conjugate`` rather than ``__int__``: a plain
    # builtin method, called through vectorcall, where ``__int__`` is a slot wrapper called
    # through a tuple of arguments (about 50 of some 320 machine instructions per hash)
    __slots__ = ("kind", "args", "key", "_free", "__hash__", "_kids")

    kind: str
    args: tuple
    key: int

    def __new__(cls, kind: str, args: tuple):
        return intern_node(kind, args)

    def __eq__(self, other: object) -> bool:  # identity thanks to hash-consing
        return self is other

    # arithmetic -------------------------------------------------------------------------
    def __add__(self, o):
        return add(self, o)

    def __radd__(self, o):
        return add(o, self)

    def __sub__(self, o):
        return add(self, mul(-1.0, o))

    def __rsub__(self, o):
        return add(o, mul(-1.0, self))

    def __mul__(self, o):
        return mul(self, o)

    def __rmul__(self, o):
        return mul(o, self)

    def __truediv__(self, o):
        return mul(self, power(o, -1.0))

    def __rtruediv__(self, o):
        return mul(o, power(self, -1.0))

    def __pow__(self, o):
        return power(self, o)

    def __rpow__(self, o):
        return power(o, self)

    def __neg__(self):
        return mul(-1.0, self)

    def __pos__(self):
        return self

    # relations (return Rel nodes, not booleans) --------------------------------------------
    def __gt__(self, o):
        return rel(">", self, o)

    def __ge__(self, o):
        return rel(">=", self, o)

    def __lt__(self, o):
        return rel(">", o, self)

    def __le__(self, o):
        return rel(">=", o, self)

    def __bool__(self):
        raise TypeError("a symbolic expression has no truth value; use ifelse(cond, a, b)")

    def __repr__(self) -> str:
        return to_str(self)


def intern_node(kind: str, args: tuple) -> Expr:
    """``Expr(kind, args)``: the node where it exists already (hash-consing), else a new one;
    the constructors call this directly (a call of the class costs as much again)."""
    ident = (kind, args)
    found = _INTERN.get(ident)
    if found is not None:
        return found
    if kind == "add":
        return _new_add(ident)
    if kind == "sym":
        return _new_sym(ident)
    self = object.__new__(Expr)
    self.kind = kind
    self.args = args
    # the key is built only for a new node, from the keys of its interned children: O(1) per node
    key = self.key = _structural_key(kind, args)
    self.__hash__ = key.conjugate
    self._free = _NO_SYMBOLS if kind == "const" or kind == "bool" else None
    self._kids = _children_of(kind, args)
    _INTERN[ident] = self
    return self


def _new_add(ident: tuple) -> Expr:
    """A new sum (the most common new node): :func:`intern_node`'s work, its key and operands
    inlined; a sum of one, two or three terms (most of a flattened model's equations) has them
    written out, without the comprehensions."""
    self = object.__new__(Expr)
    self.kind = "add"
    self.args = args = ident[1]
    c0, items = args
    n = len(items)
    if n == 2:
        (c1, t1), (c2, t2) = items
        kids: tuple = (t1, t2)
        keys: tuple = ((c1 if c1 == c1 else _NAN_CODE, t1.key), (c2 if c2 == c2 else _NAN_CODE, t2.key))
    elif n == 1:
        (c1, t1), = items
        kids = (t1,)
        keys = ((c1 if c1 == c1 else _NAN_CODE, t1.key),)
    elif n == 3:
        (c1, t1), (c2, t2), (c3, t3) = items
        kids = (t1, t2, t3)
        keys = ((c1 if c1 == c1 else _NAN_CODE, t1.key), (c2 if c2 == c2 else _NAN_CODE, t2.key),
                (c3 if c3 == c3 else _NAN_CODE, t3.key))
    else:  # one loop for both (a comprehension is a function call each)
        kids = []
        keys = []
        for c, t in items:
            kids.append(t)
            keys.append((c if c == c else _NAN_CODE, t.key))
        kids = tuple(kids)
        keys = tuple(keys)
    key = self.key = hash((_ADD_CODE, c0 if c0 == c0 else _NAN_CODE, keys))
    self.__hash__ = key.conjugate
    self._free = None
    self._kids = kids
    _INTERN[ident] = self
    return self


def _new_sym(ident: tuple) -> Expr:
    """A new symbol, its own free-symbol set made at once (every pass asks for it)."""
    self = object.__new__(Expr)
    self.kind = "sym"
    self.args = args = ident[1]
    key = self.key = hash((_SYM_CODE, _name_code(args[0]), args[1]))
    self.__hash__ = key.conjugate
    self._free = frozenset((self,))
    self._kids = ()
    _INTERN[ident] = self
    return self


_NO_SYMBOLS: frozenset = frozenset()
_union = frozenset().union  # the union of sets as a new one: an empty set, each merged in turn
_FREE = operator.attrgetter("_free")
_ADD_CODE, _SYM_CODE = _KIND_CODE["add"], _KIND_CODE["sym"]


# ----------------------------------------------------------------------------------------
# constructors

def const(value: Number) -> Expr:
    v = float(value)
    if v == 0.0:
        v = 0.0  # fold -0.0
    return intern_node("const", (v,))


ZERO = const(0.0)
ONE = const(1.0)


def sym(name: str, order: int = 0) -> Expr:
    """A named scalar; ``order`` > 0 is its ``order``-th time derivative."""
    return intern_node("sym", (name, order))


TIME = sym("time")


def der(x: Expr) -> Expr:
    """Time derivative of a symbol (the compiler differentiates general expressions)."""
    x = as_expr(x)
    if x.kind != "sym":
        raise TypeError("der() applies to a variable; use time_derivative() for expressions")
    return sym(x.args[0], x.args[1] + 1)


def as_expr(x: Expr | Number) -> Expr:
    if isinstance(x, Expr):
        return x
    if isinstance(x, bool):
        raise TypeError("booleans are not expressions")
    if isinstance(x, (int, float)):
        return const(x)
    raise TypeError(f"cannot make an expression from {type(x).__name__}")


def is_const(e: Expr) -> bool:
    return e.kind == "const"


def value(e: Expr) -> float:
    return e.args[0]


def _split_coef(e: Expr) -> tuple[float, Expr | None]:
    """e == coef * term with term non-const (None means e is the constant coef)."""
    if e.kind == "const":
        return e.args[0], None
    if e.kind == "add" and e.args[0] == 0.0 and len(e.args[1]) == 1:
        (c, t), = e.args[1]
        return c, t
    return 1.0, e


def _term_key(ct: tuple[float, Expr]) -> int:
    return ct[1].key


def sorted_terms(items: list[tuple[float, Expr]]) -> tuple:
    """The (coefficient, term) pairs of a sum in its order: by the terms' keys, stable (what
    ``sorted(items, key=...)`` gives); two terms, the commonest sum, by one comparison."""
    if len(items) == 2:
        a, b = items
        return (a, b) if a[1].key <= b[1].key else (b, a)
    return tuple(sorted(items, key=_term_key))


def _make_add(c0: float, terms: dict[Expr, float]) -> Expr:
    """The canonical sum ``c0 + sum(c * t)`` of a dict of terms: its nonzero terms in key order,
    a number where none is left, the term itself where it is ``1.0 * t`` alone."""
    n = len(terms)
    if n == 1:  # the most common sum (c0 + c*t): nothing to sort
        (t, c), = terms.items()
        items: tuple = () if c == 0.0 else ((c, t),)
    elif n == 2:  # the nonzero ones, two in key order by one comparison (sorted_terms)
        (t1, c1), (t2, c2) = terms.items()
        if c1 == 0.0:
            items = () if c2 == 0.0 else ((c2, t2),)
        elif c2 == 0.0:
            items = ((c1, t1),)
        else:
            items = ((c1, t1), (c2, t2)) if t1.key <= t2.key else ((c2, t2), (c1, t1))
    else:
        nonzero = []
        for t, c in terms.items():
            if c != 0.0:
                nonzero.append((c, t))
        items = sorted_terms(nonzero)
    if not items:
        return const(c0)
    if c0 == 0.0 and len(items) == 1 and items[0][0] == 1.0:
        return items[0][1]
    c0 = 0.0 if c0 == 0.0 else c0
    return intern_node("add", (c0, items))


def add(*xs: Expr | Number) -> Expr:
    c0 = 0.0
    terms: dict[Expr, float] = {}
    for x in xs:
        x = as_expr(x)
        if x.kind == "const":
            c0 += x.args[0]
        elif x.kind == "add":
            c0 += x.args[0]
            for c, t in x.args[1]:
                terms[t] = terms.get(t, 0.0) + c
        else:
            terms[x] = terms.get(x, 0.0) + 1.0
    return _make_add(c0, terms)


def _make_mul(coef: float, factors: dict[Expr, Expr]) -> Expr:
    items = []
    for base, ex in factors.items():
        f = power(base, ex) if not (ex.kind == "const" and ex.args[0] == 1.0) else base
        if f.kind == "const":
            coef *= f.args[0]
        else:
            items.append(f)
    if coef == 0.0:
        return ZERO
    if not items:
        return const(coef)
    items.sort(key=lambda f: f.key)
    if len(items) == 1:
        core = items[0]
    else:
        core = intern_node("mul", tuple(items))
    if core.kind == "add":
        return add(mul(coef, core.args[0]), *(mul(coef * c, t) for c, t in core.args[1]))
    if coef == 1.0:
        return core
    return _make_add(0.0, {core: coef})


#: kinds whose product by a number is ``_scale``'s: a power too, since ``power(b, n)`` of a
#: power's own base and exponent is that power (it is made only where no rewrite applies)
_SCALABLE = frozenset({"const", "add", "sym", "fn", "if", "table", "tableslope", "pow"})


def scalable(x: Expr) -> bool:
    """Whether ``mul(c, x)`` for a number c is ``_scale(c, x)``: the kinds of _SCALABLE, and a
    product the general product rebuilds from its factors: no factor a product, no two factors
    over one base. Nearly every product is; one is not where merged exponents made a power over
    a base another factor has (``(y^2)^0.5 * (y^2)^1.5 * y``: the factors ``y^4`` and ``y``)."""
    if x.kind != "mul":
        return x.kind in _SCALABLE
    bases = [f.args[0] if f.kind == "pow" else f for f in x.args]
    return len(set(bases)) == len(bases) and all(f.kind != "mul" for f in x.args)


def _scale(c: float, x: Expr) -> Expr:
    """c * x for a number c: the result of the general product, built without its factor
    bookkeeping (negation and subtraction make this the most common product)."""
    if c == 0.0:
        return ZERO
    if c == 1.0:
        return x
    k = x.kind
    if k == "const":
        return const(c * x.args[0])
    if k == "add":
        terms: dict[Expr, float] = {}
        for ct, t in x.args[1]:
            terms[t] = c * ct
        return _make_add(c * x.args[0], terms)
    return intern_node("add", (0.0, ((c, x),)))  # _make_add(0.0, {x: c}) for c neither 0 nor 1


def _factor(x: Expr) -> tuple[float, Expr, Expr] | None:
    """(number, term, its base) of a factor of :func:`_mul2`, None where the general product
    takes it apart (a product) or folds it (a number)."""
    c, t = 1.0, x
    if x.kind == "add" and x.args[0] == 0.0 and len(x.args[1]) == 1:
        (c, t), = x.args[1]
    k = t.kind
    if k == "mul" or k == "const":
        return None
    return c, t, (t.args[0] if k == "pow" else t)


def _mul2(a: Expr, b: Expr) -> Expr | None:
    """``mul(a, b)`` of two expressions, each a term or a number times one, none a product,
    over two bases (else None): what the general product makes of them, built directly. Each
    term is a factor as it is (a power's own base and exponent give it back), the two in key
    order (stable), their numbers' product the coefficient of the one-term sum. A term times
    zero is zero where its number is finite (zeros put into sums make these)."""
    if a is ZERO or b is ZERO:
        f = _factor(b if a is ZERO else a)
        return ZERO if f is not None and f[0] * 0.0 == 0.0 else None
    fa = _factor(a)
    if fa is None:
        return None
    fb = _factor(b)
    if fb is None or fa[2] is fb[2]:
        return None
    coef = fa[0] * fb[0]
    if coef == 0.0:
        return ZERO
    ta, tb = fa[1], fb[1]
    core = intern_node("mul", (ta, tb) if ta.key <= tb.key else (tb, ta))
    return core if coef == 1.0 else _make_add(0.0, {core: coef})


def mul(*xs: Expr | Number) -> Expr:
    if len(xs) == 2 and type(xs[0]) is float and type(xs[1]) is Expr and (
            xs[1].kind in _SCALABLE or xs[1].kind == "mul" and scalable(xs[1])):
        return _scale(xs[0], xs[1])
    if len(xs) == 2 and type(xs[0]) is Expr and type(xs[1]) is Expr:
        found = _mul2(xs[0], xs[1])
        if found is not None:
            return found
    coef = 1.0
    factors: dict[Expr, Expr] = {}

    def put(base: Expr, ex: Expr) -> None:
        old = factors.get(base)
        factors[base] = ex if old is None else add(old, ex)

    for x in xs:
        x = as_expr(x)
        c, t = _split_coef(x)
        coef *= c
        if t is None:
            continue
        if t.kind == "mul":
            for f in t.args:
                b, e = (f.args if f.kind == "pow" else (f, ONE))
                put(b, e)
        elif t.kind == "pow":
            put(*t.args)
        elif t.kind == "add":
            # a sum with several terms stays a factor (no expansion: keeps the DAG small)
            put(t, ONE)
        else:
            put(t, ONE)
    if coef == 0.0:
        return ZERO
    # distribute a pure coefficient over a single sum factor so that 2*(a+b) == 2a+2b
    if len(factors) == 1:
        (b, e), = factors.items()
        if b.kind == "add" and e is ONE:
            return add(mul(coef, b.args[0]), *(mul(coef * c, t) for c, t in b.args[1]))
    return _make_mul(coef, factors)


def power(base: Expr | Number, exponent: Expr | Number) -> Expr:
    base, exponent = as_expr(base), as_expr(exponent)
    if exponent.kind == "const":
        n = exponent.args[0]
        if n == 0.0:
            return ONE
        if n == 1.0:
            return base
        if base.kind == "const":
            b = base.args[0]
            try:
                return const(b ** n) if not (b < 0 and not float(n).is_integer()) else const(math.nan)
            except (OverflowError, ZeroDivisionError):
                return const(math.inf)
        if base.kind == "pow" and base.args[1].kind == "const" and float(n).is_integer():
            return power(base.args[0], base.args[1].args[0] * n)
        c, t = _split_coef(base)
        if t is not None and c != 1.0 and float(n).is_integer():
            return mul(c ** n, power(t, n))
    elif base.kind == "const" and base.args[0] == 1.0:
        return ONE
    return intern_node("pow", (base, exponent))


# elementary functions ----------------------------------------------------------------------
_FN1: dict[str, Callable[[float], float]] = {
    "sin": math.sin, "cos": math.cos, "tan": math.tan, "exp": math.exp, "log": math.log,
    "sqrt": math.sqrt, "abs": abs, "tanh": math.tanh, "sinh": math.sinh, "cosh": math.cosh,
    "atan": math.atan, "asin": math.asin, "acos": math.acos,
    "sign": lambda x: (x > 0) - (x < 0),
}
_FN2: dict[str, Callable[[float, float], float]] = {"atan2": math.atan2, "min": min, "max": max}


def fn(name: str, *args: Expr | Number) -> Expr:
    """Apply an elementary function by name; constants fold."""
    xs = tuple(as_expr(a) for a in args)
    table = _FN1 if len(xs) == 1 else _FN2
    if name not in table:
        raise ValueError(f"unknown function {name}/{len(xs)}")
    if all(x.kind == "const" for x in xs):
        try:
            return const(table[name](*(x.args[0] for x in xs)))
        except (ValueError, OverflowError):
            return const(math.nan)
    if name == "sqrt":
        return power(xs[0], 0.5)
    return intern_node("fn", (name, xs))


def sin(x): return fn("sin", x)
def cos(x): return fn("cos", x)
def tan(x): return fn("tan", x)
def exp(x): return fn("exp", x)
def log(x): return fn("log", x)
def sqrt(x): return fn("sqrt", x)
def tanh(x): return fn("tanh", x)
def sinh(x): return fn("sinh", x)
def cosh(x): return fn("cosh", x)
def atan(x): return fn("atan", x)
def asin(x): return fn("asin", x)
def acos(x): return fn("acos", x)
def sign(x): return fn("sign", x)
def atan2(y, x): return fn("atan2", y, x)
def smin(a, b): return fn("min", a, b)
def smax(a, b): return fn("max", a, b)


def absolute(x):
    return fn("abs", x)


# relations and branches --------------------------------------------------------------------
def rel(op: str, lhs: Expr | Number, rhs: Expr | Number) -> Expr:
    """``lhs op rhs`` with op in '>', '>='; stored as (op, lhs - rhs)."""
    if op not in (">", ">="):
        raise ValueError(op)
    g = add(lhs, mul(-1.0, rhs))
    if g.kind == "const":
        v = g.args[0]
        return TRUE if (v > 0 or (op == ">=" and v == 0)) else FALSE
    return intern_node("rel", (op, g))


Condition = Union["Expr", Number, list]


def latch(set_: Condition, reset: Condition) -> Expr:
    """A relation with memory: it becomes true where ``set`` holds, false where ``reset`` holds,
    and keeps its value in between (a set-reset flip-flop).

    A condition is an expression (holds where > 0) or a list of alternatives, each an
    expression or a list of expressions that must all be > 0: ``[[-v, -a], -v - v_small]`` is
    "(v < 0 and a < 0) or v < -v_small". Alternatives may differ in unit; the compiler makes one
    crossing function of them (max over the alternatives of the min over each one's terms),
    which is ``set`` while the latch is false and ``-reset`` while it is true, so that the held
    modes carry the memory: a friction element's "sliding forward" holds until the relative
    speed turns back, while the same near-zero speed in the stuck mode leaves it unset. The
    condition nodes (functions ``latch``, ``any``, ``all``) only ever sit under a latch; no code is
    generated for them."""
    return intern_node("rel", ("latch", _cond("latch", [_any(set_), _any(reset)])))


def _cond(name: str, items: list) -> Expr:
    return intern_node("fn", (name, tuple(items)))


def _any(c: Condition) -> Expr:
    alts = c if isinstance(c, list) else [c]
    return _cond("any", [_cond("all", [as_expr(t) for t in (a if isinstance(a, list) else [a])]) for a in alts])


def reinit(when: Expr, target: Expr, value: Expr | Number) -> Expr:
    """Not a residual but an event action a component lists among its equations: where the
    relation ``when`` becomes true, the state behind the variable ``target`` jumps to ``value``
    (Modelica's ``when c then reinit(x, v)``: a hard stop sets a speed to zero). The compiler
    takes it out of the equations (:func:`is_reinit`)."""
    return _cond("reinit", [when, as_expr(target), as_expr(value)])


def is_reinit(e: Expr) -> bool:
    return e.kind == "fn" and e.args[0] == "reinit"


def halt(when: Expr, guard: Expr | Number, message: str) -> Expr:
    """Not a residual but an event action, as :func:`reinit`: where the relation ``when``
    becomes true, or holds at the start, and ``guard`` > 0 there, the run stops with an error
    that carries ``message`` (Modelica's ``when c then assert(false, message)``: a table without
    extrapolation at the end of its range). The message rides as the name of a symbol that is
    never an unknown; the compiler takes the action out of the equations (:func:`is_halt`)."""
    return _cond("halt", [when, as_expr(guard), sym(message)])


def is_halt(e: Expr) -> bool:
    return e.kind == "fn" and e.args[0] == "halt"


def is_event_action(e: Expr) -> bool:
    """A reinit or a halt: listed among a component's equations, but no residual."""
    return is_reinit(e) or is_halt(e)


def latch_parts(e: Expr) -> tuple[Expr, Expr]:
    """(set, reset) of a latch relation as crossing functions (> 0 where they hold)."""
    def value(c: Expr) -> Expr:
        alts = [_fold(smin, list(a.args[1])) for a in c.args[1]]
        return _fold(smax, alts)
    set_, reset = e.args[1].args[1]
    return value(set_), value(reset)


def _fold(f, xs: list) -> Expr:
    out = xs[0]
    for x in xs[1:]:
        out = f(out, x)
    return out


TRUE = intern_node("bool", (True,))
FALSE = intern_node("bool", (False,))


def logical_and(a: Expr, b: Expr) -> Expr:
    if a is FALSE or b is FALSE:
        return FALSE
    if a is TRUE:
        return b
    if b is TRUE:
        return a
    return intern_node("and", (a, b))


def logical_or(a: Expr, b: Expr) -> Expr:
    if a is TRUE or b is TRUE:
        return TRUE
    if a is FALSE:
        return b
    if b is FALSE:
        return a
    return intern_node("or", (a, b))


def logical_not(a: Expr) -> Expr:
    if a is TRUE:
        return FALSE
    if a is FALSE:
        return TRUE
    return intern_node("not", (a,))


def ifelse(cond: Expr, a: Expr | Number, b: Expr | Number) -> Expr:
    """``a`` where ``cond`` holds, else ``b``. A state-dependent cond becomes an event."""
    a, b = as_expr(a), as_expr(b)
    if cond is TRUE:
        return a
    if cond is FALSE:
        return b
    if a is b:
        return a
    return intern_node("if", (cond, a, b))


def table(name: str, x: Expr | Number) -> Expr:
    """Piecewise-linear interpolation in the table parameter ``name`` (full symbol name, rows of
    (x, y)), holding the end values outside the table's range."""
    x = as_expr(x)
    return intern_node("table", (name, x))


def table_slope(name: str, x: Expr | Number) -> Expr:
    """Derivative of :func:`table` with respect to its argument (piecewise constant)."""
    x = as_expr(x)
    return intern_node("tableslope", (name, x))


_CONDITION_KINDS = frozenset({"rel", "bool", "and", "or", "not"})
_CONDITION_FNS = frozenset({"latch", "any", "all", "reinit"})  # a latch's conditions; an event action


# ----------------------------------------------------------------------------------------
# queries and transformations

def children(e: Expr) -> tuple[Expr, ...]:
    """The operands of e (the terms of a sum without their coefficients), in order."""
    return e._kids


def topological(roots: Iterable[Expr], known=None) -> list[Expr]:
    """All nodes reachable from roots, children before parents (iterative: no recursion limit).

    Nodes in ``known`` (a memo of an earlier pass) are neither listed nor entered, so passes
    that share a memo over many expressions visit each node once in total.
    """
    seen: set[int] = set()
    out: list[Expr] = []
    stack: list[tuple[Expr, bool]] = [(r, False) for r in reversed(list(roots))]
    while stack:
        node, done = stack.pop()
        if done:
            out.append(node)
            continue
        if id(node) in seen or (known is not None and node in known):
            continue
        seen.add(id(node))
        stack.append((node, True))
        for c in reversed(node._kids):
            if id(c) not in seen:
                stack.append((c, False))
    return out


def free_symbols(e: Expr) -> frozenset[Expr]:
    """All Sym nodes in e (cached per node: a node's set is its only child's, or the union of
    its children's, so it does not depend on the order in which the nodes are visited)."""
    found = e._free
    if found is not None:
        return found
    stack = [e]
    while stack:
        node = stack[-1]
        if node._free is not None:
            stack.pop()
            continue
        cs = node._kids
        waiting = False
        for c in cs:
            if c._free is None:
                stack.append(c)
                waiting = True
        if waiting:
            continue
        stack.pop()
        if not cs:
            node._free = frozenset((node,)) if node.kind == "sym" else _NO_SYMBOLS
        elif len(cs) == 1:
            node._free = cs[0]._free
        elif len(cs) == 2 and cs[0]._free is not cs[1]._free:
            # ``a | b`` makes the set that ``frozenset().union(a, b)`` makes (an empty set, a's
            # entries merged, then b's), so iteration orders are those of the union, 5x faster;
            # not for one set twice: ``a | a`` copies a, the union merges a again (and resizes)
            node._free = cs[0]._free | cs[1]._free
        else:
            node._free = _union(*map(_FREE, cs))  # the children's sets in order
    return e._free


def combine(c0: float, pairs) -> Expr:
    """``c0 + sum(c * t)`` for (number, expression) pairs: what ``add(c0, *(mul(c, t) ...))``
    builds, without the one-term sums that each product by a number would make first."""
    terms: dict[Expr, float] = {}
    for c, t in pairs:
        k = t.kind
        if k == "const":
            c0 += c * t.args[0]
        elif k == "add":
            c0 += c * t.args[0]
            for ct, tt in t.args[1]:
                terms[tt] = terms.get(tt, 0.0) + c * ct
        else:
            terms[t] = terms.get(t, 0.0) + c
    return _make_add(c0, terms)


def rebuild(e: Expr, new_children: list[Expr]) -> Expr:
    """The node e with its children replaced (same kind)."""
    k = e.kind
    if k == "add":
        return combine(e.args[0], ((c, t) for (c, _), t in zip(e.args[1], new_children)))
    if k == "mul":
        return mul(*new_children)
    if k == "pow":
        return power(*new_children)
    if k == "fn":
        if e.args[0] in _CONDITION_FNS:
            return _cond(e.args[0], list(new_children))
        return fn(e.args[0], *new_children)
    if k == "rel":
        if e.args[0] == "latch":
            return intern_node("rel", ("latch", new_children[0]))
        return rel(e.args[0], new_children[0], 0.0)
    if k == "and":
        return logical_and(*new_children)
    if k == "or":
        return logical_or(*new_children)
    if k == "not":
        return logical_not(new_children[0])
    if k == "if":
        return ifelse(*new_children)
    if k == "table":
        return table(e.args[0], new_children[0])
    if k == "tableslope":
        return table_slope(e.args[0], new_children[0])
    return e


def _post_order(root: Expr, memo: dict, leaf: Callable[[Expr], Expr | None]) -> list[Expr]:
    """The nodes under root that need a value, children before parents, for passes that compute
    ``memo[node]`` bottom-up: a node already in memo is skipped, and where ``leaf(node)`` gives a
    value (the node's own: nothing in it changes) that value is memoised and its subtree is not
    entered, so a substitution or derivative costs the part of the expression it changes."""
    out: list[Expr] = []
    stack: list[tuple[Expr, bool]] = [(root, False)]
    while stack:
        node, done = stack.pop()
        if done:
            out.append(node)
            continue
        if node in memo:
            continue
        value = leaf(node)
        if value is not None:
            memo[node] = value
            continue
        stack.append((node, True))
        for c in reversed(node._kids):
            if c not in memo:
                stack.append((c, False))
    return out


def substitute(exprs: Iterable[Expr], mapping: Mapping[Expr, Expr], memo: dict | None = None,
               keep_relations: bool = False) -> list[Expr]:
    """Replace symbols (keys of mapping) everywhere; shares one memo over all expressions.

    ``keep_relations`` leaves relation nodes as they are (their arguments unsubstituted): a
    relation is a mode held between events, and rebuilding it over other arguments would make a
    second relation, with a mode of its own, for the same condition."""
    memo = {} if memo is None else memo
    keys = frozenset(mapping)
    return [substituted(root, mapping, keys, memo, keep_relations) for root in exprs]


def substituted(root: Expr, mapping: Mapping[Expr, Expr], keys, memo: dict,
                keep_relations: bool = False) -> Expr:
    """:func:`substitute` of one expression, ``keys`` a set of the symbols ``mapping`` replaces
    in it (a caller that grows one mapping over many expressions keeps it as a set beside)."""
    if free_symbols(root).isdisjoint(keys):  # every node below root has its set now
        return root
    found = memo.get(root)
    if found is not None:
        return found
    if root.kind == "sym":
        return mapping[root]
    if keep_relations and root.kind == "rel":
        return root
    # the nodes over the keys, each followed by None once entered: then its operands have their
    # values (in memo; an operand free of the keys is its own value, not entered: the walk costs
    # the part of the expression that changes)
    stack = [root]
    while stack:
        node = stack.pop()
        if node is None:
            node = stack.pop()
            if node.kind == "add":  # rebuild of a sum: one combine of its terms' values
                memo[node] = combine(node.args[0], [(c, memo.get(t, t)) for c, t in node.args[1]])
            else:
                memo[node] = rebuild(node, [memo.get(c, c) for c in node._kids])
        elif node not in memo:
            stack.append(node)
            stack.append(None)
            for c in node._kids:
                if c in memo or c._free.isdisjoint(keys):
                    continue
                if c.kind == "sym":
                    memo[c] = mapping[c]
                elif keep_relations and c.kind == "rel":
                    memo[c] = c
                else:
                    stack.append(c)
    return memo[root]


def replace_nodes(e: Expr, mapping: Mapping[Expr, Expr], memo: dict) -> Expr:
    """e with the nodes that are keys of mapping replaced (any kind of node, not only symbols:
    the compiler turns relations into mode symbols); ``memo`` is shared over many expressions."""
    if e in memo:
        return memo[e]
    for node in topological([e], memo):
        if node in mapping:
            memo[node] = mapping[node]
            continue
        cs = node._kids
        new = [memo[c] for c in cs]
        memo[node] = node if all(a is b for a, b in zip(new, cs)) else rebuild(node, new)
    return memo[e]


def subs(e: Expr, mapping: Mapping[Expr, Expr]) -> Expr:
    return substitute([e], mapping)[0]


def diff(e: Expr, x: Expr, memo: dict | None = None) -> Expr:
    """Partial derivative of e with respect to the symbol x."""
    memo = {} if memo is None else memo
    if x not in free_symbols(e):
        return ZERO
    for node in _post_order(e, memo, lambda node: None if x in free_symbols(node) else ZERO):
        memo[node] = _diff_node(node, x, memo)
    return memo[e]


def _diff_node(node: Expr, x: Expr, d: dict) -> Expr:
    k = node.kind
    if k == "sym":
        return ONE if node is x else ZERO
    if k == "add":
        return combine(0.0, ((c, d[t]) for c, t in node.args[1]))
    if k == "mul":
        fs = node.args
        terms = []
        for i, f in enumerate(fs):
            if d[f] is ZERO:
                continue
            terms.append(mul(d[f], *(g for j, g in enumerate(fs) if j != i)))
        return add(*terms)
    if k == "pow":
        b, n = node.args
        out = []
        if d[b] is not ZERO:
            out.append(mul(n, power(b, add(n, -1.0)), d[b]))
        if d[n] is not ZERO:
            out.append(mul(node, fn("log", b), d[n]))
        return add(*out)
    if k == "fn":
        name, xs = node.args
        if name in _CONDITION_FNS:  # the conditions of a latch: no value to differentiate
            return ZERO
        if len(xs) == 1:
            a = xs[0]
            da = d[a]
            outer = {
                "sin": lambda: cos(a), "cos": lambda: -sin(a), "tan": lambda: 1 + tan(a) ** 2,
                "exp": lambda: node, "log": lambda: power(a, -1.0),
                "abs": lambda: sign(a), "tanh": lambda: 1 - node ** 2, "sinh": lambda: cosh(a),
                "cosh": lambda: sinh(a), "atan": lambda: power(1 + a ** 2, -1.0),
                "asin": lambda: power(1 - a ** 2, -0.5), "acos": lambda: -power(1 - a ** 2, -0.5),
                "sign": lambda: ZERO,
            }[name]()
            return mul(outer, da)
        a, b = xs
        if name == "atan2":  # atan2(y, x)
            return mul(add(mul(b, d[a]), mul(-1.0, a, d[b])), power(add(mul(a, a), mul(b, b)), -1.0))
        if name == "min":
            return ifelse(rel(">", b, a), d[a], d[b])
        if name == "max":
            return ifelse(rel(">", a, b), d[a], d[b])
    if k == "if":
        c, a, b = node.args
        return ifelse(c, d[a], d[b])
    if k == "table":
        return mul(table_slope(node.args[0], node.args[1]), d[node.args[1]])
    if k in _CONDITION_KINDS or k == "tableslope":
        return ZERO
    raise TypeError(f"cannot differentiate {k}")


def time_derivative(e: Expr, is_parameter: Callable[[Expr], bool]) -> Expr:
    """Total time derivative: sum of partial derivatives times der(symbol), plus d/d(time).

    Parameters (``is_parameter``) are constant in time; ``time`` has derivative one.
    """
    terms = []
    for s in sorted(free_symbols(e), key=lambda s: s.key):
        if s is TIME:
            terms.append(diff(e, s))
        elif not is_parameter(s):
            terms.append(mul(diff(e, s), der(s)))
    return add(*terms)


def linear_coefficient(e: Expr, x: Expr) -> tuple[Expr, Expr] | None:
    """(a, b) with e == a*x + b and neither a nor b depending on x; None if e is nonlinear in x."""
    if x not in free_symbols(e):
        return ZERO, e
    a = diff(e, x)
    if x in free_symbols(a):
        return None
    b = subs(e, {x: ZERO})
    return a, b


_HAS_RELATION: dict[Expr, bool] = {}


def contains_relation(e: Expr) -> bool:
    """Whether a relation occurs in e (memoised per node: nodes are interned and immutable)."""
    found = _HAS_RELATION.get(e)
    if found is not None:
        return found
    for node in topological([e], _HAS_RELATION):
        _HAS_RELATION[node] = node.kind == "rel" or any(_HAS_RELATION[c] for c in node._kids)
    return _HAS_RELATION[e]


# ----------------------------------------------------------------------------------------
# printing

_PREC = {"add": 1, "mul": 2, "pow": 3}


def to_str(e: Expr) -> str:
    """Readable infix form (for --emit and error messages)."""
    k = e.kind
    if k == "const":
        v = e.args[0]
        return repr(int(v)) if v.is_integer() and abs(v) < 1e15 else repr(v)
    if k == "sym":
        name, order = e.args
        s = name
        for _ in range(order):
            s = f"der({s})"
        return s
    if k == "add":
        parts = []
        c0, items = e.args
        for c, t in items:
            ts = _paren(t, 1)
            if c == 1.0:
                parts.append(("+", ts))
            elif c == -1.0:
                parts.append(("-", ts))
            else:
                parts.append(("-" if c < 0 else "+", f"{to_str(const(abs(c)))}*{_paren(t, 2)}"))
        if c0 != 0.0:
            parts.append(("-" if c0 < 0 else "+", to_str(const(abs(c0)))))
        first_sign, first = parts[0]
        s = ("-" if first_sign == "-" else "") + first
        for sg, p in parts[1:]:
            s += f" {sg} {p}"
        return s
    if k == "mul":
        return "*".join(_paren(f, 2) for f in e.args)
    if k == "pow":
        b, n = e.args
        if n.kind == "const" and n.args[0] == -1.0:
            return f"1/{_paren(b, 3)}"
        return f"{_paren(b, 3)}^{_paren(n, 3)}"
    if k == "fn":
        return f"{e.args[0]}({', '.join(to_str(a) for a in e.args[1])})"
    if k == "rel":
        if e.args[0] == "latch":
            set_, reset = latch_parts(e)
            return f"latch(set {to_str(set_)} > 0, reset {to_str(reset)} > 0)"
        return f"{to_str(e.args[1])} {e.args[0]} 0"
    if k == "bool":
        return "true" if e.args[0] else "false"
    if k == "and":
        return f"({to_str(e.args[0])}) and ({to_str(e.args[1])})"
    if k == "or":
        return f"({to_str(e.args[0])}) or ({to_str(e.args[1])})"
    if k == "not":
        return f"not ({to_str(e.args[0])})"
    if k == "if":
        return f"if {to_str(e.args[0])} then {to_str(e.args[1])} else {to_str(e.args[2])}"
    if k in ("table", "tableslope"):
        return f"{k}({e.args[0]}, {to_str(e.args[1])})"
    return f"<{k}>"


def _paren(e: Expr, prec: int) -> str:
    s = to_str(e)
    p = _PREC.get(e.kind, 9)
    if e.kind == "const" and e.args[0] < 0:
        p = 0
    return f"({s})" if p < prec or (e.kind == "if") else s
