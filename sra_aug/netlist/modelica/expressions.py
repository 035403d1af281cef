"""Modelica expressions of the pymoca AST: evaluated to numbers (parameter values) or written
as text of the equation language (the equations of user-defined types).

Evaluation knows numbers, booleans, strings, ``+ - * / ^``, the elementary functions, ``if``
expressions, ``Modelica.Constants`` and names given by a lookup (the model's parameters). It
tracks dimensions as :mod:`sra_aug.library.equation_text` does (numbers are free), so that a
modifier ``J=L`` with a length ``L`` is a unit mismatch. Anything else is :class:`Unsupported`.
"""

from __future__ import annotations

import math
from fractions import Fraction
from collections.abc import Callable

from sra_aug.library import equation_text as et

Value = tuple[object, et.Dim]  # (number, bool or str; its dimension or None)


class Unsupported(ValueError):
    """A construct the reader does not map; ``node`` is where it is (for the position)."""

    def __init__(self, message: str, node: object = None) -> None:
        super().__init__(message)
        self.message = message
        self.node = node


_FUNCS: dict[str, Callable[..., float]] = {
    "sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin, "acos": math.acos, "atan": math.atan,
    "atan2": math.atan2, "exp": math.exp, "log": math.log, "sqrt": math.sqrt, "sinh": math.sinh,
    "cosh": math.cosh, "tanh": math.tanh, "abs": abs, "min": min, "max": max, "log10": math.log10,
}
_BINARY = {"+", "-", "*", "/", "^", "<", "<=", ">", ">=", "==", "<>", "and", "or"}
#: Bound on the nesting of one expression (each level is a Python frame here).
MAX_DEPTH = 60


def dotted(ref) -> str:
    """The text of a pymoca ComponentRef (``a.b.c``); subscripts are unsupported."""
    parts = []
    while ref is not None:
        if any(i is not None and getattr(i, "value", None) is not None for row in ref.indices for i in row):
            raise Unsupported("array subscripts", ref)
        parts.append(ref.name)
        ref = ref.child[0] if ref.child else None
    return ".".join(parts)


def subscripted(ref) -> tuple[str, tuple[int, ...]]:
    """(the text, the subscripts) of a ComponentRef whose last part may carry integer literal
    subscripts (``lossTable.y[1]`` -> ``("lossTable.y", (1,))``); a subscript elsewhere or one
    that is not a literal integer is unsupported."""
    parts, subscripts = [], ()
    while ref is not None:
        given = [i for row in ref.indices for i in row if i is not None]
        last = not ref.child
        if given and not last:
            raise Unsupported("array subscripts inside a name (a[1].b)", ref)
        if given:
            if not all(isinstance(getattr(i, "value", None), int) and not isinstance(i.value, bool) for i in given):
                raise Unsupported("an array subscript other than an integer literal", ref)
            subscripts = tuple(i.value for i in given)
        parts.append(ref.name)
        ref = ref.child[0] if ref.child else None
    return ".".join(parts), subscripts


def table(node, lookup: Callable[[str, object], Value], limit: int = 100_000) -> list[list[float]]:
    """The rows of a table value ``[x1, y1; x2, y2]`` (or ``{{x1, y1}, ...}``) of numbers, each
    entry an expression :func:`evaluate` knows; at most ``limit`` entries. One row (``[0, 0.5]``)
    is a matrix of one row, as in Modelica."""
    if _kind(node) != "Array":
        raise Unsupported("a table value other than a matrix of rows [x1, y1; x2, y2]", node)
    rows_of = node.values if all(_kind(r) == "Array" for r in node.values) else [node]
    if any(_kind(v) == "Array" for r in rows_of for v in r.values):
        raise Unsupported("a table value other than a matrix of rows [x1, y1; x2, y2]", node)
    if sum(len(r.values) for r in rows_of) > limit:
        raise Unsupported(f"a table of more than {limit} entries", node)
    rows = []
    for r in rows_of:
        row = [evaluate(v, lookup)[0] for v in r.values]
        if not all(isinstance(v, float) for v in row):
            raise Unsupported("a table entry that is not a number", r)
        rows.append(row)
    return rows


def split_ref(text: str) -> tuple[str, str, str]:
    """``comp.rest`` -> (comp, ".", rest) like ``str.partition``, where ``comp`` may be a quoted
    identifier holding dots (``'f1.R1'.p``: the component ``f1.R1`` of an expanded subsystem, as
    the writer names it); the quotes are taken off."""
    if text.startswith("'") and "'" in text[1:]:
        end = text.index("'", 1)
        rest = text[end + 1:]
        return text[1:end], rest[:1], rest[1:]
    return text.partition(".")


def _kind(node) -> str:
    return type(node).__name__


def evaluate(node, lookup: Callable[[str, object], Value], depth: int = 0) -> Value:
    """(value, dimension) of an expression; ``lookup(name, node)`` gives a name's."""
    if depth > MAX_DEPTH:
        raise Unsupported(f"expression nested deeper than {MAX_DEPTH}", node)
    kind = _kind(node)
    if kind == "Primary":
        v = node.value
        if isinstance(v, (bool, int, float, str)):
            return (float(v) if isinstance(v, int) and not isinstance(v, bool) else v), None
        raise Unsupported(f"value {v!r}", node)
    if kind == "ComponentRef":
        name = dotted(node)
        if name in ("true", "false"):
            return name == "true", None
        return lookup(name, node)
    if kind == "IfExpression":
        for cond, branch in zip(node.conditions, node.expressions):
            c, _ = evaluate(cond, lookup, depth + 1)
            if not isinstance(c, bool):
                raise Unsupported("an if condition that is not a Boolean", node)
            if c:
                return evaluate(branch, lookup, depth + 1)
        return evaluate(node.expressions[-1], lookup, depth + 1)
    if kind == "Array":
        raise Unsupported("an array value", node)
    if kind != "Expression":
        raise Unsupported(f"expression of kind {kind}", node)
    op, args = node.operator, [evaluate(a, lookup, depth + 1) for a in node.operands]
    op = op if isinstance(op, str) else dotted(op)
    try:
        return _apply(op, args, node)
    except (ArithmeticError, ValueError, TypeError) as err:
        if isinstance(err, Unsupported):
            raise
        raise Unsupported(f"cannot evaluate {op}: {err}", node) from None


def _apply(op: str, args: list[Value], node) -> Value:
    vals = [a[0] for a in args]
    dims = [a[1] for a in args]
    if op in ("-", "+") and len(args) == 1:
        return (-vals[0] if op == "-" else vals[0]), dims[0]
    if op == "not":
        return (not vals[0]), None
    if op in _BINARY and len(args) == 2:
        a, b = vals
        if op in ("and", "or"):
            return (a and b) if op == "and" else (a or b), None
        if isinstance(a, (bool, str)) or isinstance(b, (bool, str)):
            raise Unsupported(f"'{op}' on a non-number", node)
        if op in "+-":
            return (a + b if op == "+" else a - b), _same(dims, node)
        if op in ("<", "<=", ">", ">=", "==", "<>"):
            _same(dims, node)
            return {"<": a < b, "<=": a <= b, ">": a > b, ">=": a >= b, "==": a == b, "<>": a != b}[op], None
        if op == "^":
            if dims[1] not in (None, et.DIMENSIONLESS):
                raise Unsupported("an exponent with a unit", node)
            if a < 0 and not float(b).is_integer():
                raise Unsupported(f"cannot evaluate ^: a negative base ({a:g}) to a fractional power", node)
            return a ** b, None if dims[0] is None else tuple(x * Fraction(b).limit_denominator(1000) for x in dims[0])
        if dims[0] is None or dims[1] is None:
            dim = None
        else:
            sign = 1 if op == "*" else -1
            dim = tuple(x + sign * y for x, y in zip(dims[0], dims[1]))
        return (a * b if op == "*" else a / b), dim
    if op in _FUNCS:
        if any(isinstance(v, (bool, str)) for v in vals):
            raise Unsupported(f"{op}() of a non-number", node)
        result = float(_FUNCS[op](*vals))
        if op == "sqrt":
            return result, None if dims[0] is None else tuple(x / 2 for x in dims[0])
        if op in ("abs", "min", "max"):
            return result, _same(dims, node)
        return result, et.DIMENSIONLESS
    raise Unsupported(f"function or operator {op!r} in a parameter expression", node)


def _same(dims: list[et.Dim], node) -> et.Dim:
    known = [d for d in dims if d is not None]
    if any(d != known[0] for d in known):
        raise Unsupported(f"unit mismatch: {' and '.join(et.format_dimension(d) for d in known)}", node)
    return known[0] if known else None


# -- equation text ----------------------------------------------------------------------------

_PREC = {"or": 1, "and": 2, "not": 3, "<": 4, "<=": 4, ">": 4, ">=": 4, "+": 5, "-": 5, "*": 6, "/": 6, "^": 7}


def to_text(node, depth: int = 0, rename: Callable[[str, object], str] | None = None) -> str:
    """The equation-language text of an expression: names kept as written, or as
    ``rename(name, node)`` gives them."""
    if depth > MAX_DEPTH:
        raise Unsupported(f"expression nested deeper than {MAX_DEPTH}", node)
    kind = _kind(node)
    if kind == "Primary":
        v = node.value
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, (int, float)):
            return repr(float(v)) if isinstance(v, float) else str(v)
        raise Unsupported(f"value {v!r} in an equation", node)
    if kind == "ComponentRef":
        return dotted(node) if rename is None else rename(dotted(node), node)
    if kind == "IfExpression":
        parts = []
        for cond, branch in zip(node.conditions, node.expressions):
            parts.append(f"if {to_text(cond, depth + 1, rename)} then {to_text(branch, depth + 1, rename)} else ")
        return "(" + "".join(parts) + to_text(node.expressions[-1], depth + 1, rename) + ")"
    if kind != "Expression":
        raise Unsupported(f"{kind} in an equation", node)
    op = node.operator if isinstance(node.operator, str) else dotted(node.operator)
    args = [to_text(a, depth + 1, rename) for a in node.operands]
    if op in ("-", "+") and len(args) == 1:
        return f"({op}{args[0]})"
    if op == "not":
        return f"(not {args[0]})"
    if op in _PREC and len(args) == 2:
        return f"({args[0]} {op} {args[1]})"
    if op in et.FUNCTIONS:
        return f"{op}({', '.join(args)})"
    raise Unsupported(f"function or operator {op!r} in an equation", node)
