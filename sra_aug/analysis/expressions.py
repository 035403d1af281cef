"""The feature expression language: a strict allow-list compiler from Python's ``ast`` to closures.

An expression such as ``at(vehicle.v, cross(brake.u, 0.5) + 7) < q(1, "km/h")`` is parsed with
:func:`ast.parse` and every node is checked against a short allow-list: numbers, signal names
(dotted names like ``C1.v`` or ``R1.p.i`` name signals of the result; ``time`` is the time
grid), ``+ - * / **`` (the exponent a number of at most 64 in size), unary minus, comparisons, ``and``/``or``/``not``, and calls of the
functions in :data:`FUNCTIONS`. Nothing is ever evaluated by Python: attribute access on values,
subscripts, lambdas, comprehensions and calls of anything else are rejected at compile time.

Values are numbers (scalars) or signals (arrays on the result's time grid); arithmetic works
element-wise. Comparisons and logic produce *margins*, positive when true:
``a < b`` and ``a <= b`` give ``b - a``; ``a > b`` and ``a >= b`` give ``a - b``; a chain
``lo < x < hi`` gives the smaller of its two margins; ``p and q`` is ``min(p, q)``, ``p or q`` is
``max(p, q)``, ``not p`` is ``-p``. Equality has no margin and is not allowed.
"""

from __future__ import annotations

import ast
import difflib
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from sra_aug.analysis import features as F
from sra_aug.analysis import features_batch as FB
from sra_aug.errors import InputError
from sra_aug.netlist.model import SourcePos

MAX_LENGTH = 2000
MAX_DEPTH = 60
MAX_EXPONENT = 64.0
MAX_COUNT = 1_000_000  # the n-th pulse: more than a run can hold, and its text stays short

SCALAR, SIGNAL = "scalar", "signal"


class Context:
    """What an expression is evaluated on: a time grid and named signals (a Result, or a dict)."""

    def __init__(self, time: np.ndarray, signals: Any) -> None:
        self.time = np.asarray(time, dtype=float)
        self._signals = signals
        self._cache: dict[str, np.ndarray] = {}

    def signal(self, name: str) -> np.ndarray:
        if name == "time":
            return self.time
        if name not in self._cache:
            self._cache[name] = np.asarray(self._signals[name], dtype=float)
        return self._cache[name]


class Runs(Context):
    """Many runs at once: time and signals as (runs, samples) arrays. An expression that allows it
    (:attr:`Expression.batched`) gives each scalar as a (runs, 1) array; ``bad`` marks the runs
    that its features leave to a single-run evaluation (:mod:`sra_aug.analysis.features_batch`)."""

    def __init__(self, time: np.ndarray, signals: Any) -> None:
        super().__init__(time, signals)
        self.bad = np.zeros(self.time.shape[0], dtype=bool)


Eval = Callable[[Context], Any]


@dataclass(frozen=True)
class Param:
    """A formal parameter of a function: its name, what it accepts and its default."""

    name: str
    kind: str  # "signal", "scalar", "any", "numbers", "choice", "unit", "count"
    default: Any = ...
    choices: tuple[str, ...] = ()


@dataclass(frozen=True)
class Function:
    """A callable of the language: parameters, result kind, implementation and one-line doc."""

    params: tuple[Param, ...]
    impl: Callable[..., Any]
    doc: str
    result: str = SCALAR  # or "signal", or "like" (same kind as the first argument)
    batched: bool = True  # the implementation also evaluates on :class:`Runs`


def _feature(fn: Callable, *params: Param, doc: str, many: Callable | None = None) -> Function:
    """A feature of a signal: the implementation gets (time, x, other arguments...); ``many``, its
    version of :mod:`sra_aug.analysis.features_batch`, evaluates it on :class:`Runs`."""

    def impl(ctx: Context, x, *rest):
        if isinstance(ctx, Runs):
            value, bad = many(ctx.time, _as_signal(ctx, x), *rest)
            ctx.bad |= bad
            return value[:, None]
        return fn(ctx.time, _as_signal(ctx, x), *rest)

    return Function(params, impl, doc, batched=many is not None)


def _as_signal(ctx: Context, v) -> np.ndarray:
    return np.broadcast_to(np.asarray(v, dtype=float), ctx.time.shape)


def _table(ctx: Context, u, xs, ys):
    """Piecewise-linear through (xs, ys), held beyond the ends; a repeated x is a step, and at the
    step the value after it applies (a lane edge that jumps at a cone)."""
    u = np.asarray(u, dtype=float)
    i = np.clip(np.searchsorted(xs, u, side="right") - 1, 0, len(xs) - 2)
    x0, x1 = xs[i], xs[i + 1]
    wide = x1 > x0
    w = np.where(wide, (u - x0) / np.where(wide, x1 - x0, 1.0), u >= x0)
    return ys[i] + np.clip(w, 0.0, 1.0) * (ys[i + 1] - ys[i])


def _quantity(ctx: Context, value, unit):
    from sra_aug.units import parse_unit

    u = parse_unit(unit)  # checked when the expression was compiled
    if np.ndim(value):  # one value per run (Runs)
        return np.array([[float(float(v) * u.factor + u.offset)] for v in np.ravel(value)])
    return float(value * u.factor + u.offset)


_X = Param("x", SIGNAL)
_T0, _T1 = Param("t0", SCALAR, None), Param("t1", SCALAR, None)

#: The functions of the language, by name.
FUNCTIONS: dict[str, Function] = {
    "at": _feature(F.value_at, _X, Param("t", SCALAR), doc="value of x at time t (interpolated)", many=FB.value_at),
    "initial": _feature(F.initial, _X, doc="first value of x", many=FB.initial),
    "final": _feature(F.final, _X, doc="last value of x", many=FB.final),
    "cross": _feature(
        F.crossing_time, _X, Param("level", SCALAR),
        Param("direction", "choice", "rising", ("rising", "falling", "either")),
        Param("hysteresis", SCALAR, 0.0), Param("after", SCALAR, None),
        doc="time of the first crossing of level after `after`, with hysteresis", many=FB.crossing_time,
    ),
    "pulse_time": _feature(
        F.pulse_time, _X, Param("prominence", SCALAR), Param("width", SCALAR, 0.0), Param("n", "count", 1),
        doc="leading edge (half prominence) of the n-th pulse of at least that prominence and width",
    ),
    "pulse_count": _feature(
        F.pulse_count, _X, Param("prominence", SCALAR), Param("width", SCALAR, 0.0),
        doc="number of pulses of at least that prominence and width [s]",
    ),
    "band": _feature(
        F.band_margin, _X, Param("lo", "any"), Param("hi", "any"), _T0, _T1,
        doc="smallest distance of x to the band edges lo..hi over [t0, t1], negative outside",
    ),
    "min": _feature(F.minimum, _X, _T0, _T1, doc="minimum over [t0, t1]; min(a, b, ...) is element-wise",
                    many=FB.minimum),
    "max": _feature(F.maximum, _X, _T0, _T1, doc="maximum over [t0, t1]; max(a, b, ...) is element-wise",
                    many=FB.maximum),
    "mean": _feature(F.mean, _X, _T0, _T1, doc="time-weighted mean over [t0, t1]"),
    "rms": _feature(F.rms, _X, _T0, _T1, doc="root mean square over [t0, t1]"),
    "integral": _feature(F.integral, _X, _T0, _T1, doc="integral over [t0, t1]"),
    "settling_time": _feature(
        F.settling_time, _X, Param("tol", SCALAR), Param("final", SCALAR, None), Param("t0", SCALAR, None),
        doc="time from t0 until x stays within final +- tol (final defaults to the last value)",
    ),
    "overshoot": _feature(
        F.overshoot, _X, Param("initial", SCALAR, None), Param("final", SCALAR, None), _T0, _T1,
        doc="overshoot of a step as a fraction of the step",
    ),
    "rise_time": _feature(
        F.rise_time, _X, Param("low", SCALAR, 0.1), Param("high", SCALAR, 0.9),
        Param("initial", SCALAR, None), Param("final", SCALAR, None), _T0, _T1,
        doc="time from the low to the high fraction of a step (10 % to 90 % by default)",
    ),
    "abs": Function((Param("x", "any"),), lambda ctx, x: np.abs(x), "absolute value, element-wise", "like"),
    "table": Function(
        (Param("u", "any"), Param("xs", "numbers"), Param("ys", "numbers")), _table,
        "piecewise-linear function of u through (xs, ys), held beyond the ends; a repeated x is a step",
        "like",
    ),
    "q": Function(
        (Param("value", SCALAR), Param("unit", "unit")), _quantity,
        "a quantity in SI, e.g. q(100, \"km/h\") = 27.78", SCALAR,
    ),
}

_ELEMENTWISE = {"min": np.minimum, "max": np.maximum}

_FORBIDDEN = {
    ast.Lambda: "a lambda", ast.ListComp: "a comprehension", ast.SetComp: "a comprehension",
    ast.DictComp: "a comprehension", ast.GeneratorExp: "a comprehension", ast.Subscript: "indexing",
    ast.IfExp: "a conditional expression", ast.NamedExpr: "an assignment", ast.Starred: "unpacking",
    ast.JoinedStr: "an f-string", ast.Dict: "a dict", ast.Set: "a set", ast.Await: "await",
    ast.Yield: "yield", ast.YieldFrom: "yield", ast.List: "a list (lists are only table points)",
    ast.Tuple: "a tuple",
}


class _Reject(Exception):
    """A complaint about one node at compile time (turned into an InputError with context)."""

    def __init__(self, message: str, node: ast.AST | None = None) -> None:
        super().__init__(message)
        self.node = node


@dataclass(frozen=True)
class Expression:
    """A compiled expression: its text, kind (scalar or signal), signals used, and the closure;
    ``batched``: it evaluates on :class:`Runs` too (every function it calls has a batched version;
    a power has not, numpy's array and scalar powers may differ in the last bit)."""

    text: str
    kind: str
    signals: frozenset[str]
    fn: Eval = field(repr=False)
    batched: bool = False

    def __call__(self, ctx: Context):
        with np.errstate(all="ignore"):
            return self.fn(ctx)


def compile_expression(text: str, where: str = "expression", pos: SourcePos | None = None) -> Expression:
    """Compile ``text``; errors are InputErrors that name ``where`` and the column in the text."""
    if not isinstance(text, str) or not text.strip():
        raise InputError(f"{where}: empty expression", pos)
    text = text.strip()
    if len(text) > MAX_LENGTH:
        raise InputError(f"{where}: expression longer than {MAX_LENGTH} characters", pos)
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as err:
        raise InputError(f"{where}: syntax error at column {err.offset or 1} of {_quote(text)}: {err.msg}", pos) from None
    except (RecursionError, MemoryError, ValueError):
        raise InputError(f"{where}: expression nested too deeply", pos) from None
    compiler = _Compiler()
    try:
        _check_depth(tree.body)
        kind, fn = compiler.node(tree.body)
    except _Reject as err:
        col = f" at column {err.node.col_offset + 1}" if getattr(err.node, "col_offset", None) is not None else ""
        raise InputError(f"{where}: {err}{col} of {_quote(text)}", pos) from None
    return Expression(text, kind, frozenset(compiler.signals), fn, compiler.batched)


def _quote(text: str) -> str:
    return repr(text if len(text) <= 80 else text[:77] + "...")


def _check_depth(root: ast.AST) -> None:
    stack = [(root, 1)]
    while stack:
        node, depth = stack.pop()
        if depth > MAX_DEPTH:
            raise _Reject(f"expression nested deeper than {MAX_DEPTH} levels", node)
        stack.extend((child, depth + 1) for child in ast.iter_child_nodes(node))


def _dotted(node: ast.AST) -> str | None:
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if not isinstance(node, ast.Name):
        return None
    parts.append(node.id)
    return ".".join(reversed(parts))


def _number(node: ast.AST) -> float:
    """A numeric literal, possibly negated; bool, complex and non-finite numbers are refused."""
    sign = 1.0
    while isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        sign = -sign if isinstance(node.op, ast.USub) else sign
        node = node.operand
    if not isinstance(node, ast.Constant) or isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
        raise _Reject("expected a number", node)
    try:
        value = float(node.value)
    except OverflowError:
        raise _Reject("number too large", node) from None
    if not math.isfinite(value):
        raise _Reject("number too large", node)
    return sign * value


class _Compiler:
    """Walks the allow-listed tree and builds closures; records the signal names it meets."""

    def __init__(self) -> None:
        self.signals: set[str] = set()
        self.batched = True

    def node(self, node: ast.AST) -> tuple[str, Eval]:
        method = getattr(self, "_" + type(node).__name__, None)
        if method is None:
            what = _FORBIDDEN.get(type(node), type(node).__name__)
            raise _Reject(f"{what} is not allowed", node)
        return method(node)

    def _Constant(self, node: ast.Constant):
        value = _number(node)
        return SCALAR, lambda ctx: value

    def _Name(self, node: ast.Name):
        return self._signal(node, node.id)

    def _Attribute(self, node: ast.Attribute):
        name = _dotted(node)
        if name is None:
            raise _Reject("attribute access is not allowed (only dotted signal names such as C1.v)", node)
        return self._signal(node, name)

    def _signal(self, node: ast.AST, name: str):
        if any(part.startswith("_") for part in name.split(".")):
            raise _Reject(f"names starting with '_' are not allowed: {name!r}", node)
        if name in FUNCTIONS:
            raise _Reject(f"{name!r} is a function; call it as {name}(...)", node)
        self.signals.add(name)
        return SIGNAL, lambda ctx: ctx.signal(name)

    def _UnaryOp(self, node: ast.UnaryOp):
        kind, fn = self.node(node.operand)
        if isinstance(node.op, ast.UAdd):
            return kind, fn
        if isinstance(node.op, (ast.USub, ast.Not)):
            return kind, lambda ctx: -fn(ctx)
        raise _Reject("bitwise operators are not allowed", node)

    _BIN = {ast.Add: np.add, ast.Sub: np.subtract, ast.Mult: np.multiply, ast.Div: np.true_divide}

    def _BinOp(self, node: ast.BinOp):
        lk, lf = self.node(node.left)
        if isinstance(node.op, ast.Pow):
            return lk, self._power(node, lf)
        op = self._BIN.get(type(node.op))
        if op is None:
            raise _Reject(f"operator {type(node.op).__name__} is not allowed (use + - * / **)", node)
        rk, rf = self.node(node.right)
        return _join(lk, rk), lambda ctx: op(lf(ctx), rf(ctx))

    def _power(self, node: ast.BinOp, base: Eval) -> Eval:
        try:
            exponent = _number(node.right)
        except _Reject:
            raise _Reject(f"an exponent must be a number between -{MAX_EXPONENT:g} and {MAX_EXPONENT:g}",
                          node.right) from None
        if abs(exponent) > MAX_EXPONENT:
            raise _Reject(f"exponent {exponent:g} exceeds the bound {MAX_EXPONENT:g}", node.right)
        self.batched = False
        return lambda ctx: np.power(base(ctx), exponent)

    def _BoolOp(self, node: ast.BoolOp):
        parts = [self.node(v) for v in node.values]
        combine = np.minimum if isinstance(node.op, ast.And) else np.maximum
        kind = SIGNAL if any(k == SIGNAL for k, _ in parts) else SCALAR
        fns = [f for _, f in parts]

        def fold(ctx):
            acc = fns[0](ctx)
            for f in fns[1:]:
                acc = combine(acc, f(ctx))
            return acc

        return kind, fold

    def _Compare(self, node: ast.Compare):
        operands = [self.node(node.left)] + [self.node(c) for c in node.comparators]
        margins = []
        for op, (ak, af), (bk, bf) in zip(node.ops, operands, operands[1:]):
            if isinstance(op, (ast.Lt, ast.LtE)):
                margins.append((_join(ak, bk), lambda ctx, a=af, b=bf: b(ctx) - a(ctx)))
            elif isinstance(op, (ast.Gt, ast.GtE)):
                margins.append((_join(ak, bk), lambda ctx, a=af, b=bf: a(ctx) - b(ctx)))
            else:
                raise _Reject("only < <= > >= compare (equality of reals has no margin; use abs(a - b) < tol)", node)
        kind = SIGNAL if any(k == SIGNAL for k, _ in margins) else SCALAR
        fns = [f for _, f in margins]
        if len(fns) == 1:
            return kind, fns[0]
        return kind, lambda ctx: _fold(np.minimum, [f(ctx) for f in fns])

    def _Call(self, node: ast.Call):
        name = node.func.id if isinstance(node.func, ast.Name) else None
        if name is None:
            raise _Reject("only the feature functions can be called", node)
        if name not in FUNCTIONS:
            hint = difflib.get_close_matches(name, FUNCTIONS, n=1)
            extra = f" (did you mean {hint[0]!r}?)" if hint else ""
            raise _Reject(f"unknown function {name!r}{extra}; known: {', '.join(sorted(FUNCTIONS))}", node)
        if any(k.arg is None for k in node.keywords):
            raise _Reject("** arguments are not allowed", node)
        if name in _ELEMENTWISE and len(node.args) >= 2 and not node.keywords:
            parts = [self.node(a) for a in node.args]
            op = _ELEMENTWISE[name]
            fns = [f for _, f in parts]
            kind = SIGNAL if any(k == SIGNAL for k, _ in parts) else SCALAR
            return kind, lambda ctx: _fold(op, [f(ctx) for f in fns])
        return self._bind(name, FUNCTIONS[name], node)

    def _bind(self, name: str, spec: Function, node: ast.Call):
        params = spec.params
        if len(node.args) > len(params):
            raise _Reject(f"{name}() takes at most {len(params)} argument(s), got {len(node.args)}", node)
        given: dict[str, ast.AST] = {p.name: a for p, a in zip(params, node.args)}
        names = [p.name for p in params]
        for kw in node.keywords:
            if kw.arg not in names:
                hint = difflib.get_close_matches(kw.arg, names, n=1)
                extra = f" (did you mean {hint[0]!r}?)" if hint else ""
                raise _Reject(f"{name}() has no argument {kw.arg!r}{extra}; it takes {', '.join(names)}", kw)
            if kw.arg in given:
                raise _Reject(f"{name}() got argument {kw.arg!r} twice", kw)
            given[kw.arg] = kw.value
        points = [given.get(k) for k in ("xs", "ys")]
        if all(isinstance(n, (ast.List, ast.Tuple)) for n in points) and len(points[0].elts) != len(points[1].elts):
            raise _Reject(f"{name}(): xs and ys must have the same number of points", node)
        args: list[Eval] = []
        first_kind = SCALAR
        for i, p in enumerate(params):
            if p.name not in given:
                if p.default is ...:
                    raise _Reject(f"{name}() is missing its argument {p.name!r} ({', '.join(names)})", node)
                args.append(lambda ctx, v=p.default: v)
                continue
            kind, fn = self._argument(name, p, given[p.name])
            if i == 0:
                first_kind = kind
            args.append(fn)
        impl = spec.impl
        self.batched &= spec.batched
        kind = {"like": first_kind, SIGNAL: SIGNAL}.get(spec.result, SCALAR)
        return kind, lambda ctx: impl(ctx, *[a(ctx) for a in args])

    def _argument(self, fname: str, p: Param, node: ast.AST) -> tuple[str, Eval]:
        if p.kind == "choice":
            if not (isinstance(node, ast.Constant) and node.value in p.choices):
                raise _Reject(f"{fname}(): {p.name} must be one of {', '.join(map(repr, p.choices))}", node)
            value = node.value
            return SCALAR, lambda ctx: value
        if p.kind == "unit":
            from sra_aug.units import UnitError, parse_unit

            if not (isinstance(node, ast.Constant) and isinstance(node.value, str)):
                raise _Reject(f"{fname}(): {p.name} must be a quoted unit such as \"km/h\"", node)
            value = node.value
            try:
                parse_unit(value)
            except UnitError as err:
                raise _Reject(f"{fname}(): bad unit {value!r}: {err}", node) from None
            return SCALAR, lambda ctx: value
        if p.kind == "count":
            value = _number(node)
            if value != int(value) or not 1 <= value <= MAX_COUNT:
                raise _Reject(f"{fname}(): {p.name} must be a whole number from 1 to {MAX_COUNT}", node)
            return SCALAR, lambda ctx, n=int(value): n
        if p.kind == "numbers":
            if not isinstance(node, (ast.List, ast.Tuple)) or len(node.elts) < 2:
                raise _Reject(f"{fname}(): {p.name} must be a list of at least two numbers, e.g. [0, 10, 20]", node)
            values = np.array([_number(e) for e in node.elts])
            steps = np.diff(values)
            if p.name == "xs" and (np.any(steps < 0) or np.any((steps[1:] == 0) & (steps[:-1] == 0))):
                raise _Reject(f"{fname}(): {p.name} must be increasing (a value may repeat once, for a step)", node)
            return SCALAR, lambda ctx: values
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            raise _Reject(f"{fname}(): {p.name} must be a number or a signal, not text", node)
        kind, fn = self.node(node)
        if p.kind == SIGNAL and kind != SIGNAL:
            raise _Reject(f"{fname}(): {p.name} must be a signal (e.g. C1.v), not a number", node)
        if p.kind == SCALAR and kind != SCALAR:
            raise _Reject(
                f"{fname}(): {p.name} must be a number, not a signal (reduce it with a feature such as max(...))", node
            )
        return kind, fn


def _join(a: str, b: str) -> str:
    return SIGNAL if SIGNAL in (a, b) else SCALAR


def _fold(op, values):
    acc = values[0]
    for v in values[1:]:
        acc = op(acc, v)
    return acc
