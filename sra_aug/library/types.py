"""Component types are data: ports, parameters, variables and a function returning equations.

A type is a frozen record. Shared topology lives in partial types (``abstract=True``) that leaves
extend, the way the Modelica Standard Library layers ``OnePort`` under ``Resistor``: the leaf then
holds only its law. Equations are residuals ``expr == 0`` written with :mod:`sra_aug.expr` over a
:class:`Scope` that names the instance's parameters, variables and port variables.

Because a type is data, tools derive from it: the fault-augmented counterpart (same ports, each
faultable parameter replaced by a fault function), the library reference (``sra library show``),
and the netlist checks (known parameters, units, bounds, required ports).
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

from sra_aug import expr as ex
from sra_aug.library.domains import DOMAINS

Causality = Literal["input", "output"]
ParamKind = Literal["real", "bool", "integer", "table", "choice", "matrix"]


@dataclass(frozen=True)
class Port:
    """A typed connector.

    Physical ports carry ``<port>.<across>`` and ``<port>.<through>``; an unconnected physical
    port has zero through variable unless ``required``. A signal port carries the single variable
    ``<port>`` and has a causality; an unconnected signal input is an error unless it has a
    ``default``.
    """

    name: str
    domain: str
    doc: str = ""
    causality: Causality | None = None
    required: bool = False
    default: float | None = None
    #: a conditional port (MSL's ``if useHeatPort``): always there, used only when the type's
    #: structural flag says so, and not counted among the type's domains
    conditional: bool = False

    def __post_init__(self) -> None:
        if self.domain not in DOMAINS:
            raise ValueError(f"port {self.name}: unknown domain {self.domain!r}")
        if DOMAINS[self.domain].is_signal and self.causality is None:
            raise ValueError(f"signal port {self.name} needs a causality")

    def variables(self) -> tuple[str, ...]:
        """Names of the scalar variables this port contributes, e.g. ('p.v', 'p.i')."""
        d = DOMAINS[self.domain]
        if d.is_signal:
            return (self.name,)
        return (f"{self.name}.{d.across}", f"{self.name}.{d.through}")


@dataclass(frozen=True)
class Parameter:
    """A parameter with its SI unit ('' for dimensionless), default and bounds.

    ``kind`` other than 'real' and 'table' is *structural*: it selects equations at compile time
    (e.g. an ideal or an exponential diode). Real and table parameters are runtime inputs of the
    compiled model. A 'matrix' is a structural table (rows of numbers, as a tuple of tuples) whose
    entries become constants of the equations (MSL's CombiTimeTable: its breakpoints are time
    events). ``default=None`` means the netlist must give a value.
    """

    name: str
    unit: str
    default: float | bool | int | str | tuple | None
    doc: str
    min: float | None = None
    max: float | None = None
    min_inclusive: bool = True
    max_inclusive: bool = True
    faultable: bool = True
    kind: ParamKind = "real"
    choices: tuple[str, ...] = ()

    @property
    def structural(self) -> bool:
        return self.kind in ("bool", "integer", "choice", "matrix")

    def check_bounds(self, value: float) -> str | None:
        """A message if value violates the bounds, else None."""
        if self.min is not None and (value < self.min or (not self.min_inclusive and value == self.min)):
            op = ">=" if self.min_inclusive else ">"
            return f"parameter '{self.name}' must be {op} {self.min:g}, got {value:g}"
        if self.max is not None and (value > self.max or (not self.max_inclusive and value == self.max)):
            op = "<=" if self.max_inclusive else "<"
            return f"parameter '{self.name}' must be {op} {self.max:g}, got {value:g}"
        return None


@dataclass(frozen=True)
class Variable:
    """An internal variable; ``start`` is its default initial value when it becomes a state.

    ``given``: the start is an initial condition of the model, as if written in the component's
    ``init`` (a fault element's relative position starts at 0, so an inserted connection does not
    take over the initial deflection of the nominal model's spring)."""

    name: str
    unit: str
    doc: str
    start: float = 0.0
    given: bool = False


class Scope:
    """The symbols of one component instance, as seen by its equation function.

    ``s.R`` or ``s["R"]`` is the parameter R, ``s["p.v"]`` the across variable of pin p,
    ``s.der(s.v)`` a time derivative, ``s.time`` the simulation time and ``s.param("ideal")`` the
    compile-time value of a structural parameter. Symbols are named ``<instance>.<name>``.
    """

    __slots__ = ("_prefix", "_names", "_structural", "_override", "_cache")

    def __init__(
        self,
        prefix: str,
        names: Iterable[str],
        structural: Mapping[str, object] | None = None,
        override: Mapping[str, ex.Expr] | None = None,
    ) -> None:
        self._prefix = prefix
        self._names = frozenset(names)
        self._structural = dict(structural or {})
        self._override = dict(override or {})
        self._cache: dict[str, ex.Expr] = {}

    def __getitem__(self, name: str) -> ex.Expr:
        found = self._cache.get(name)
        if found is not None:
            return found
        if name in self._override:
            e = self._override[name]
        elif name in self._names:
            e = ex.sym(f"{self._prefix}.{name}" if self._prefix else name)
        else:
            raise KeyError(f"no parameter, variable or port variable named {name!r}")
        self._cache[name] = e
        return e

    def __getattr__(self, name: str) -> ex.Expr:
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self[name]
        except KeyError as err:
            raise AttributeError(str(err)) from None

    @property
    def time(self) -> ex.Expr:
        return ex.TIME

    @property
    def instance(self) -> str:
        """The instance's name (for messages about its structural parameters)."""
        return self._prefix

    @staticmethod
    def der(x: ex.Expr) -> ex.Expr:
        return ex.der(x)

    def table(self, name: str, x: ex.Expr) -> ex.Expr:
        """Interpolation in this instance's table parameter ``name`` at ``x``."""
        if name not in self._names:
            raise KeyError(f"no table parameter named {name!r}")
        return ex.table(f"{self._prefix}.{name}" if self._prefix else name, x)

    def param(self, name: str) -> object:
        """Compile-time value of a structural parameter."""
        return self._structural[name]

    def with_override(self, override: Mapping[str, ex.Expr]) -> "Scope":
        """The same instance with some local names replaced by expressions (derived types use it
        to run a base type's equations with a fault function in place of a parameter)."""
        merged = dict(self._override)
        merged.update(override)
        return Scope(self._prefix, self._names, self._structural, merged)


EquationFn = Callable[[Scope], list[ex.Expr]]


@dataclass(frozen=True)
class StartLink:
    """A parameter that sets start values of the components connected at one of the type's
    ports, where those are not given (an ``init`` or a ``--set NAME.start``): each
    ``(variable, divisor)`` of ``starts`` starts at the parameter's value, divided by the target
    component's parameter ``divisor`` where one is named. A driver's entry speed starts the body
    of the vehicle at its speed input and spins its wheels at that speed over their rolling
    radius. A target without the variable is left alone (applied by ``scenario.prepare``)."""

    param: str
    port: str
    starts: tuple[tuple[str, str | None], ...]


@dataclass(frozen=True)
class ComponentType:
    """A component type: the merged record of itself and the partial types it extends."""

    name: str
    doc: str
    ports: tuple[Port, ...] = ()
    parameters: tuple[Parameter, ...] = ()
    variables: tuple[Variable, ...] = ()
    equation_fns: tuple[EquationFn, ...] = ()
    abstract: bool = False
    extends: tuple[str, ...] = ()
    tags: frozenset[str] = field(default_factory=frozenset)
    start_links: tuple[StartLink, ...] = ()

    @property
    def domains(self) -> tuple[str, ...]:
        """The domains of its ports (conditional ones aside), in port order, without repeats."""
        return tuple(dict.fromkeys(p.domain for p in self.ports if not p.conditional))

    @property
    def physical_domains(self) -> tuple[str, ...]:
        return tuple(d for d in self.domains if d != "signal")

    def port(self, name: str) -> Port:
        for p in self.ports:
            if p.name == name:
                return p
        raise KeyError(name)

    @cached_property
    def _parameter_index(self) -> dict[str, Parameter]:
        """Parameters by name (the first of a name wins): looked up per scenario by the fault
        lowering of a sweep."""
        return {p.name: p for p in reversed(self.parameters)}

    def parameter(self, name: str) -> Parameter:
        try:
            return self._parameter_index[name]
        except KeyError:
            raise KeyError(name) from None

    def has_parameter(self, name: str) -> bool:
        return name in self._parameter_index

    def symbol_names(self) -> list[str]:
        """Local names of all symbols of an instance: parameters, variables, port variables."""
        names = [p.name for p in self.parameters if not p.structural]
        names += [v.name for v in self.variables]
        for port in self.ports:
            names += port.variables()
        return names

    def equations(
        self,
        instance: str,
        structural: Mapping[str, object] | None = None,
        override: Mapping[str, ex.Expr] | None = None,
    ) -> list[ex.Expr]:
        """The residual equations of one instance, with symbols prefixed by its name.

        ``override`` replaces local names by expressions (fault-augmented counterparts use it to
        put a fault function in place of a nominal parameter).
        """
        defaults = {p.name: p.default for p in self.parameters if p.structural}
        defaults.update(structural or {})
        scope = Scope(instance, self.symbol_names(), defaults, override)
        out: list[ex.Expr] = []
        for fn in self.equation_fns:
            out.extend(ex.as_expr(e) for e in fn(scope))
        return out


def define(
    name: str,
    doc: str,
    *,
    extends: Iterable[ComponentType] = (),
    ports: Iterable[Port] = (),
    parameters: Iterable[Parameter] = (),
    variables: Iterable[Variable] = (),
    equations: EquationFn | None = None,
    abstract: bool = False,
    tags: Iterable[str] = (),
    start_links: Iterable[StartLink] = (),
) -> ComponentType:
    """Build a type, merging the partial types it extends (later definitions win by name)."""
    bases = tuple(extends)

    def merged(attr: str, own: Iterable):
        out: dict[str, object] = {}
        for b in bases:
            for item in getattr(b, attr):
                out[item.name] = item
        for item in own:
            out[item.name] = item
        return tuple(out.values())

    fns: list[EquationFn] = []
    for b in bases:
        fns.extend(f for f in b.equation_fns if f not in fns)
    if equations is not None:
        fns.append(equations)
    all_tags = frozenset(tags).union(*(b.tags for b in bases)) if bases else frozenset(tags)
    return ComponentType(
        name=name,
        doc=doc,
        ports=merged("ports", ports),
        parameters=merged("parameters", parameters),
        variables=merged("variables", variables),
        equation_fns=tuple(fns),
        abstract=abstract,
        extends=tuple(b.name for b in bases),
        tags=all_tags,
        start_links=tuple(dict.fromkeys([k for b in bases for k in b.start_links] + list(start_links))),
    )


class UnknownTypeError(KeyError):
    """Raised for an unknown component type; the message carries a 'did you mean'."""

    def __str__(self) -> str:
        return str(self.args[0])


class Registry:
    """All concrete component types, looked up by qualified name (``electrical.Resistor``).

    Beside the library types it holds the user-defined types of the models loaded so far
    (:mod:`sra_aug.netlist.user_types`): found by name like any other, but not listed by
    :meth:`names`, and replaced when a model declares a type of the same name anew.
    """

    def __init__(self) -> None:
        self._types: dict[str, ComponentType] = {}
        self._user: dict[str, ComponentType] = {}
        self._pending: Callable[[], None] | None = None

    def defer(self, load: Callable[[], None]) -> None:
        """Leave part of the library to ``load``, run on first need: a name not found (or a user
        type's name to check against the library), a listing, :meth:`complete`."""
        self._pending = load

    def complete(self) -> Registry:
        """The registry with every deferred type registered (listings, hints and the fault
        catalogue need them all); returns itself."""
        load, self._pending = self._pending, None
        if load is not None:
            load()
        return self

    def register(self, t: ComponentType) -> ComponentType:
        if t.abstract:
            raise ValueError(f"{t.name} is a partial type and cannot be registered")
        if t.name in self._types:
            raise ValueError(f"component type {t.name} registered twice")
        self._types[t.name] = t
        return t

    def unregister(self, name: str) -> None:
        """Remove a library type (a kind registered for a while, as the extension test does)."""
        del self._types[name]

    def register_user(self, t: ComponentType) -> ComponentType:
        """Register (or replace) a user-defined type; a library type's name is refused."""
        if t.name not in self._types:
            self.complete()
        if t.name in self._types:
            raise ValueError(f"{t.name!r} is the name of a library type")
        self._user[t.name] = t
        return t

    def is_user(self, name: str) -> bool:
        return name in self._user

    def __contains__(self, name: str) -> bool:
        if name not in self._types and name not in self._user and self._pending is not None:
            self.complete()
        return name in self._types or name in self._user

    def __getitem__(self, name: str) -> ComponentType:
        found = self._types.get(name) or self._user.get(name)
        if found is None and self._pending is not None:
            found = self.complete()._types.get(name)
        if found is None:
            hint = difflib.get_close_matches(name, self._types, n=1, cutoff=0.6)
            if not hint:  # try the bare name: 'Resistor' -> 'electrical.Resistor'
                bare = [k for k in self._types if k.rsplit(".", 1)[-1].lower() == name.rsplit(".", 1)[-1].lower()]
                hint = bare[:1]
            msg = f"unknown component type {name!r}" + (f" (did you mean {hint[0]!r}?)" if hint else "")
            raise UnknownTypeError(msg)
        return found

    def names(self) -> list[str]:
        return sorted(self.complete()._types)

    def by_domain(self, domain: str | None = None) -> list[ComponentType]:
        return [self._types[n] for n in self.names() if domain is None or domain in self._types[n].domains]


REGISTRY = Registry()


def register(t: ComponentType) -> ComponentType:
    """Register a concrete type in the global registry and return it (usable as a one-liner)."""
    return REGISTRY.register(t)
