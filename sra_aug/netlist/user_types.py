"""User-defined component types: the ``types:`` records of a netlist turned into registry types.

A user type extends one library partial (``translational.PartialCompliant``,
``electrical.OnePort``, ``signal.SISO`` ...), adds parameters and variables, and states its
law as equations ``lhs = rhs`` in the equation language of :mod:`sra_aug.library.equation_text`.
At load time every name is checked, the dimensions of both sides of every equation are
compared, and the type must be balanced: as many equations (its partial's and its own) as
unknowns, the unknowns being its variables, one per physical port (the flow sums are the
connection's) and its signal outputs. Each problem is an InputError at the offending value.

The built type is an ordinary :class:`ComponentType`, registered with its derived fault
counterpart (``faults.<name>``) in the registry's user layer, so every later stage (resolve,
augment, compile) treats it like a library type.
"""

from __future__ import annotations

import hashlib
import importlib
import pkgutil
import re
from collections.abc import Callable

from sra_aug.errors import InputError, SourcePos
from sra_aug.library import equation_text as et
from sra_aug.library import registry
from sra_aug.library.domains import DOMAINS
from sra_aug.library.types import ComponentType, Parameter, Scope, Variable, define
from sra_aug.netlist.model import UserType
from sra_aug.units import UnitError, dimension_of, parse_quantity

Where = Callable[[tuple], SourcePos]

_PARTIALS: dict[str, ComponentType] = {}


def partials() -> dict[str, ComponentType]:
    """The partial (abstract) types of the component library, by name."""
    if not _PARTIALS:
        import sra_aug.library.components as pkg

        for info in pkgutil.iter_modules(pkg.__path__):
            module = importlib.import_module(f"{pkg.__name__}.{info.name}")
            for value in vars(module).values():
                if isinstance(value, ComponentType) and value.abstract:
                    _PARTIALS.setdefault(value.name, value)
    return _PARTIALS


def _unit(text: str, what: str, at: SourcePos) -> tuple:
    try:
        return dimension_of(text) if text else et.DIMENSIONLESS
    except UnitError as err:
        raise InputError(f"{what}: {err}", at) from None


#: Names a type's own parameters and variables may not have: the equation language's words and
#: functions, and ``time`` (the simulation time in every equation).
_RESERVED = et.KEYWORDS | set(et.FUNCTIONS) | {"time"}
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def _check_name(type_name: str, what: str, name: str, at: SourcePos) -> None:
    if not _IDENT.fullmatch(name) or name in _RESERVED:
        why = "reserved (time, or a word or function of the equation language)" if name in _RESERVED \
            else "not a plain identifier"
        raise InputError(f"type {type_name!r}: {what} name {name!r} is {why}", at)


def _no_derivative_of(tree: et.Node, constants: set[str]) -> None:
    """der() of a parameter or of time is refused: it is no state, and the compiler would take
    the parameter for an unknown."""
    stack = [tree]
    while stack:
        n = stack.pop()
        if n[0] == "call" and n[2] == "der" and n[3] and n[3][0][0] == "name" and n[3][0][2] in constants:
            raise et.EquationError(f"der() of {n[3][0][2]!r}, which is not a variable", n[1])
        if n[0] == "call":
            stack.extend(n[3])
        elif n[0] != "name":
            stack.extend(c for c in n[2:] if isinstance(c, tuple))


def _port_dims(t: ComponentType) -> dict[str, et.Dim]:
    dims: dict[str, et.Dim] = {}
    for port in t.ports:
        d = DOMAINS[port.domain]
        if d.is_signal:
            dims[port.name] = None  # a signal carries whatever its source gives
        else:
            dims[f"{port.name}.{d.across}"] = dimension_of(d.across_unit)
            dims[f"{port.name}.{d.through}"] = dimension_of(d.through_unit)
    return dims


def unknowns(t: ComponentType) -> int:
    """Equations a balanced type needs: variables, one per physical port, signal outputs."""
    ports = sum(1 for p in t.ports if not DOMAINS[p.domain].is_signal or p.causality == "output")
    return len(t.variables) + ports


def build_type(rec: UserType, path: tuple, where: Where) -> ComponentType:
    """The checked component type of one ``types:`` record at ``path`` of its document."""
    base = partials().get(rec.extends)
    if base is None:
        known = ", ".join(sorted(partials()))
        raise InputError(f"type {rec.name!r}: unknown partial {rec.extends!r} to extend (known: {known})",
                         where(path + ("extends",)))
    taken = set(base.symbol_names()) | {p.name for p in base.parameters}
    dims = _port_dims(base)
    params, variables = [], []
    for name, p in rec.parameters.items():
        ppath = path + ("parameters", name)
        _check_name(rec.name, "parameter", name, where(ppath))
        if name in taken:
            raise InputError(f"type {rec.name!r}: parameter {name!r} is already a name of {base.name}", where(ppath))
        dims[name] = _unit(p.unit, f"type {rec.name!r}: parameter {name!r}", where(ppath + ("unit",)))
        default = None
        if p.default is not None:
            try:
                default = parse_quantity(p.default, p.unit)
            except UnitError as err:
                raise InputError(f"type {rec.name!r}: parameter {name!r}: {err}", where(ppath + ("default",))) from None
        params.append(Parameter(name, p.unit, default, p.doc or name))
        taken.add(name)
    for name, v in rec.variables.items():
        vpath = path + ("variables", name)
        _check_name(rec.name, "variable", name, where(vpath))
        if name in taken:
            raise InputError(f"type {rec.name!r}: variable {name!r} is already a name of the type", where(vpath))
        dims[name] = _unit(v.unit, f"type {rec.name!r}: variable {name!r}", where(vpath + ("unit",)))
        variables.append(Variable(name, v.unit, v.doc or name, start=v.start))
        taken.add(name)
    for p in base.parameters:
        if not p.structural and p.kind == "real":
            dims[p.name] = dimension_of(p.unit) if p.unit else et.DIMENSIONLESS
    for v in base.variables:
        dims[v.name] = dimension_of(v.unit) if v.unit else et.DIMENSIONLESS
    dims["time"] = et.SECOND
    trees = []
    for k, text in enumerate(rec.equations):
        at = where(path + ("equations", k))
        try:
            lhs, rhs = et.parse_equation(text)
            for name, offset in et.names(lhs) + et.names(rhs):
                if name not in dims:
                    raise et.EquationError(f"unknown name {name!r} (the type has {', '.join(sorted(dims))})", offset)
            et.same_dimension(et.dimension(lhs, dims), et.dimension(rhs, dims), len(text), "the two sides")
            for tree in (lhs, rhs):
                _no_derivative_of(tree, rec.parameters.keys() | {p.name for p in base.parameters} | {"time"})
        except et.EquationError as err:
            raise InputError(f"type {rec.name!r}: equation {text!r}: {err.message} (at character {err.offset + 1})",
                             at) from None
        trees.append((lhs, rhs))
    digest = hashlib.blake2b(repr((rec.extends, rec.equations)).encode(), digest_size=8).hexdigest()

    def equations(s: Scope) -> list:
        return [et.build(lhs, s.__getitem__) - et.build(rhs, s.__getitem__) for lhs, rhs in trees]

    # The compile cache tells equation functions apart by name: two types with one name but
    # different equations must not share compiled code.
    equations.__qualname__ = f"user_type.{rec.name}.{digest}"
    t = define(rec.name, rec.doc or f"user-defined type extending {base.name}", extends=(base,),
               parameters=params, variables=variables, equations=equations, tags=("user",))
    need, have = unknowns(t), len(t.equations(""))
    if need != have:
        own = len(rec.equations)
        raise InputError(f"type {rec.name!r} is not balanced: {have} equations ({have - own} of {base.name}, "
                         f"{own} of its own) for {need} unknowns", where(path + ("equations",)))
    return t


def install(types: list[UserType], where: Where) -> list[ComponentType]:
    """Build the types of a model and register them (with their fault counterparts)."""
    from sra_aug.library.faults.counterparts import register_counterpart

    reg = registry()
    seen: set[str] = set()
    built = []
    for i, rec in enumerate(types):
        if rec.name in seen:
            raise InputError(f"type {rec.name!r} declared twice", where(("types", i, "name")))
        if rec.name in reg and not reg.is_user(rec.name):
            raise InputError(f"type {rec.name!r} has the name of a library type", where(("types", i, "name")))
        seen.add(rec.name)
        built.append(build_type(rec, ("types", i), where))
    for t in built:
        reg.register_user(t)
        register_counterpart(t, reg.register_user)
    return built
