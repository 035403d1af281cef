"""The equation language of user-defined types: ``lhs = rhs`` text parsed into a checked tree.

The grammar is the expression subset of Modelica: numbers, names (dotted, ``flange_a.f``),
``time``, ``+ - * / ^``, parentheses, ``< <= > >=``, ``and``/``or``/``not``, ``true``/``false``,
``if c then a elseif c2 then b else d`` and calls of the functions in :data:`FUNCTIONS`
(``der`` among them). A hand-written recursive-descent parser reads it; nothing is ever
evaluated by Python. The text is bounded in length and nesting before it is parsed.

A parsed equation is a tree of tuples; :func:`dimension` checks the physical dimensions of a tree
against the units of its names (numbers fit any dimension, as Modelica literals do), and
:func:`build` turns it into :mod:`sra_aug.expr` expressions over a symbol lookup.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from fractions import Fraction

from sra_aug import expr as ex

MAX_LENGTH = 2000
MAX_DEPTH = 60

Node = tuple
#: A dimension vector (exponents of m, kg, s, A, K, mol, cd), or None where it is free (a number).
Dim = tuple | None

_TOKEN = re.compile(r"\s*(?:(?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)|(?P<name>[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*)*)"
                    r"|(?P<op><=|>=|==|<>|[-+*/^(),<>=]))")
KEYWORDS = frozenset({"if", "then", "elseif", "else", "and", "or", "not", "true", "false"})

#: Callable functions: name -> (number of arguments, builder over expressions).
FUNCTIONS: dict[str, tuple[int, Callable[..., ex.Expr]]] = {
    "der": (1, ex.der), "sin": (1, ex.sin), "cos": (1, ex.cos), "tan": (1, ex.tan), "asin": (1, ex.asin),
    "acos": (1, ex.acos), "atan": (1, ex.atan), "atan2": (2, ex.atan2), "exp": (1, ex.exp), "log": (1, ex.log),
    "sqrt": (1, ex.sqrt), "sinh": (1, ex.sinh), "cosh": (1, ex.cosh), "tanh": (1, ex.tanh),
    "abs": (1, ex.absolute), "sign": (1, ex.sign), "min": (2, ex.smin), "max": (2, ex.smax),
}
_TRANSCENDENTAL = frozenset({"sin", "cos", "tan", "asin", "acos", "atan", "exp", "log", "sinh", "cosh", "tanh"})


class EquationError(ValueError):
    """A malformed or ill-dimensioned equation; ``offset`` is the 0-based character it is about."""

    def __init__(self, message: str, offset: int = 0) -> None:
        super().__init__(message)
        self.message = message
        self.offset = offset


class _Parser:
    def __init__(self, text: str) -> None:
        if len(text) > MAX_LENGTH:
            raise EquationError(f"equation is longer than {MAX_LENGTH} characters")
        self.tokens: list[tuple[str, str, int]] = []
        at = 0
        while at < len(text):
            m = _TOKEN.match(text, at)
            if m is None:
                if text[at:].strip() == "":
                    break
                bad = at + len(text[at:]) - len(text[at:].lstrip())
                raise EquationError(f"unexpected character {text[bad]!r}", bad)
            kind = m.lastgroup
            value, start = m.group(kind), m.start(kind)
            if kind == "name" and value in KEYWORDS:
                kind = "kw"
            self.tokens.append((kind, value, start))
            at = m.end()
        self.tokens.append(("end", "", len(text)))
        self.i = 0
        self.depth = 0

    def peek(self) -> tuple[str, str, int]:
        return self.tokens[self.i]

    def take(self) -> tuple[str, str, int]:
        tok = self.tokens[self.i]
        self.i += 1
        return tok

    def accept(self, value: str) -> bool:
        if self.peek()[1] == value and self.peek()[0] in ("op", "kw"):
            self.i += 1
            return True
        return False

    def expect(self, value: str) -> None:
        if not self.accept(value):
            kind, got, at = self.peek()
            raise EquationError(f"expected {value!r}, found {got!r}" if kind != "end" else f"expected {value!r} at the end", at)

    def nested(self, fn: Callable[[], Node]) -> Node:
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise EquationError(f"equation nested deeper than {MAX_DEPTH}", self.peek()[2])
        try:
            return fn()
        finally:
            self.depth -= 1

    def equation(self) -> tuple[Node, Node]:
        lhs = self.expression()
        self.expect("=")
        rhs = self.expression()
        kind, got, at = self.peek()
        if kind != "end":
            raise EquationError(f"unexpected {got!r} after the equation", at)
        return lhs, rhs

    def expression(self) -> Node:
        return self.nested(self._expression)

    def _expression(self) -> Node:
        at = self.peek()[2]
        if self.accept("if"):
            cond = self.expression()
            self.expect("then")
            a = self.expression()
            if self.peek()[1] == "elseif" and self.peek()[0] == "kw":
                self.tokens[self.i] = ("kw", "if", self.peek()[2])  # elseif c then ... is if c then ...
                return ("if", at, cond, a, self.expression())
            self.expect("else")
            return ("if", at, cond, a, self.expression())
        return self.disjunction()

    def _logic(self, word: str, operand: Callable[[], Node]) -> Node:
        node = operand()
        while self.peek()[:2] == ("kw", word):
            at = self.take()[2]
            node = (word, at, node, operand())
        return node

    def disjunction(self) -> Node:
        return self._logic("or", self.conjunction)

    def conjunction(self) -> Node:
        return self._logic("and", self.negation)

    def negation(self) -> Node:
        at = self.peek()[2]
        if self.accept("not"):
            return ("not", at, self.nested(self.negation))
        return self.relation()

    def relation(self) -> Node:
        node = self.arithmetic()
        kind, op, at = self.peek()
        if kind == "op" and op in ("<", "<=", ">", ">=", "==", "<>"):
            if op in ("==", "<>"):
                raise EquationError(f"'{op}' compares reals exactly and has no margin; use < or > instead", at)
            self.take()
            node = ("rel", at, op, node, self.arithmetic())
        return node

    def arithmetic(self) -> Node:
        at = self.peek()[2]
        if self.accept("-"):
            node: Node = ("neg", at, self.term())
        else:
            self.accept("+")
            node = self.term()
        while self.peek()[0] == "op" and self.peek()[1] in "+-":
            _, op, at = self.take()
            node = ("bin", at, op, node, self.term())
        return node

    def term(self) -> Node:
        node = self.factor()
        while self.peek()[0] == "op" and self.peek()[1] in ("*", "/"):
            _, op, at = self.take()
            node = ("bin", at, op, node, self.factor())
        return node

    def factor(self) -> Node:
        node = self.primary()
        if self.peek()[:2] == ("op", "^"):
            at = self.take()[2]
            node = ("bin", at, "^", node, self.primary())
        return node

    def primary(self) -> Node:
        kind, value, at = self.take()
        if kind == "num":
            return ("num", at, float(value))
        if kind == "kw" and value in ("true", "false"):
            return ("bool", at, value == "true")
        if kind == "name":
            if self.accept("("):
                if value not in FUNCTIONS:
                    known = ", ".join(sorted(FUNCTIONS))
                    raise EquationError(f"unknown function {value!r} (known: {known})", at)
                args = [self.expression()]
                while self.accept(","):
                    args.append(self.expression())
                self.expect(")")
                if len(args) != FUNCTIONS[value][0]:
                    raise EquationError(f"{value}() takes {FUNCTIONS[value][0]} argument(s), got {len(args)}", at)
                return ("call", at, value, tuple(args))
            return ("name", at, value)
        if kind == "op" and value == "(":
            node = self.expression()
            self.expect(")")
            return node
        if kind == "end":
            raise EquationError("the expression ends too early", at)
        raise EquationError(f"unexpected {value!r}", at)


def parse_equation(text: str) -> tuple[Node, Node]:
    """The (lhs, rhs) trees of ``lhs = rhs``; raises EquationError with the offending offset."""
    return _Parser(text).equation()


def parse_expression(text: str) -> Node:
    """The tree of one expression (a computed signal's, ``C1.v + C2.v``); raises EquationError."""
    parser = _Parser(text)
    node = parser.expression()
    kind, got, at = parser.peek()
    if kind != "end":
        raise EquationError(f"unexpected {got!r} after the expression", at)
    return node


def calls(node: Node) -> set[str]:
    """The functions a tree calls."""
    out: set[str] = set()
    stack = [node]
    while stack:
        n = stack.pop()
        if n[0] == "call":
            out.add(n[2])
            stack.extend(n[3])
        elif n[0] != "name":
            stack.extend(c for c in n[2:] if isinstance(c, tuple))
    return out


def rename(text: str, node: Node, new_name: Callable[[str], str]) -> str:
    """``text`` (the source of the tree ``node``) with every name but ``time`` replaced by
    ``new_name(name)``."""
    for name, offset in sorted(names(node), key=lambda n: -n[1]):
        if name != "time":
            text = text[:offset] + new_name(name) + text[offset + len(name):]
    return text


def names(node: Node) -> list[tuple[str, int]]:
    """Every name a tree uses, with its offset (``time`` included)."""
    out: list[tuple[str, int]] = []
    stack = [node]
    while stack:
        n = stack.pop()
        if n[0] == "name":
            out.append((n[2], n[1]))
        elif n[0] == "call":
            stack.extend(n[3])
        else:
            stack.extend(c for c in n[2:] if isinstance(c, tuple))
    return out


DIMENSIONLESS = (Fraction(0),) * 7
SECOND = (Fraction(0), Fraction(0), Fraction(1), Fraction(0), Fraction(0), Fraction(0), Fraction(0))


def format_dimension(d: tuple) -> str:
    """A dimension as unit text (``m.kg/s2``; ``1`` when dimensionless)."""
    from sra_aug.units import format_dim

    return format_dim(d) or "1"


def same_dimension(a: Dim, b: Dim, at: int, what: str) -> Dim:
    if a is not None and b is not None and a != b:
        raise EquationError(f"unit mismatch in {what}: {format_dimension(a)} and {format_dimension(b)}", at)
    return a if a is not None else b


def _literal(node: Node) -> float | None:
    """The value of a number or a negated number, else None."""
    if node[0] == "num":
        return node[2]
    if node[0] == "neg" and node[2][0] == "num":
        return -node[2][2]
    return None


def dimension(node: Node, dims: Mapping[str, Dim]) -> Dim:
    """The dimension of a tree, ``dims`` giving each name's; an inconsistency is an EquationError.

    Numbers are free (they take the dimension their place needs); a relation or logic value
    has none. The arguments of transcendental functions must be dimensionless.
    """
    kind, at = node[0], node[1]
    if kind in ("num", "bool"):
        return None
    if kind == "name":
        return dims.get(node[2])
    if kind == "neg":
        return dimension(node[2], dims)
    if kind == "bin":
        op, a, b = node[2], dimension(node[3], dims), dimension(node[4], dims)
        if op in "+-":
            return same_dimension(a, b, at, f"'{op}'")
        if op == "^":
            exponent = _literal(node[4])
            if exponent is None:
                same_dimension(b, DIMENSIONLESS, at, "the exponent")
                return same_dimension(a, DIMENSIONLESS, at, "a power with a variable exponent")
            return None if a is None else tuple(x * Fraction(exponent).limit_denominator(1000) for x in a)
        if a is None or b is None:
            return None
        sign = 1 if op == "*" else -1
        return tuple(x + sign * y for x, y in zip(a, b))
    if kind == "call":
        fname, args = node[2], [dimension(a, dims) for a in node[3]]
        if fname == "der":
            return None if args[0] is None else tuple(x - y for x, y in zip(args[0], SECOND))
        if fname in _TRANSCENDENTAL:
            same_dimension(args[0], DIMENSIONLESS, at, f"the argument of {fname}()")
            return DIMENSIONLESS
        if fname == "sqrt":
            return None if args[0] is None else tuple(x / 2 for x in args[0])
        if fname == "sign":
            return DIMENSIONLESS
        if fname == "atan2":
            same_dimension(args[0], args[1], at, "the arguments of atan2()")
            return DIMENSIONLESS
        if fname in ("min", "max"):
            return same_dimension(args[0], args[1], at, f"the arguments of {fname}()")
        return args[0]  # abs
    if kind == "rel":
        same_dimension(dimension(node[3], dims), dimension(node[4], dims), at, f"'{node[2]}'")
        return None
    if kind in ("and", "or"):
        dimension(node[2], dims)
        dimension(node[3], dims)
        return None
    if kind == "not":
        dimension(node[2], dims)
        return None
    # if
    dimension(node[2], dims)
    return same_dimension(dimension(node[3], dims), dimension(node[4], dims), at, "the branches of if-then-else")


def build(node: Node, lookup: Callable[[str], ex.Expr]) -> ex.Expr:
    """The expression of a tree, names looked up by ``lookup`` (``time`` is simulation time)."""
    kind = node[0]
    if kind == "num":
        return ex.const(node[2])
    if kind == "bool":
        return ex.TRUE if node[2] else ex.FALSE
    if kind == "name":
        return ex.TIME if node[2] == "time" else lookup(node[2])
    if kind == "neg":
        return -build(node[2], lookup)
    if kind == "bin":
        a, b = build(node[3], lookup), build(node[4], lookup)
        return {"+": ex.add, "-": lambda x, y: ex.add(x, -y), "*": ex.mul,
                "/": lambda x, y: x / y, "^": ex.power}[node[2]](a, b)
    if kind == "call":
        return FUNCTIONS[node[2]][1](*(build(a, lookup) for a in node[3]))
    if kind == "rel":
        a, b = build(node[3], lookup), build(node[4], lookup)
        op = node[2]
        return ex.rel(op, a, b) if op in (">", ">=") else ex.rel({"<": ">", "<=": ">="}[op], b, a)
    if kind == "and":
        return ex.logical_and(build(node[2], lookup), build(node[3], lookup))
    if kind == "or":
        return ex.logical_or(build(node[2], lookup), build(node[3], lookup))
    if kind == "not":
        return ex.logical_not(build(node[2], lookup))
    return ex.ifelse(build(node[2], lookup), build(node[3], lookup), build(node[4], lookup))
