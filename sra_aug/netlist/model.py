"""The netlist: the model as written by a person (YAML or XML), before any resolution.

Values stay as written (``"1 kOhm"`` stays a string) so that load -> save is lossless and diffs
stay small; :mod:`sra_aug.netlist.resolve` turns them into SI numbers against the registry.
Source positions are kept beside the model in a :class:`SourceMap`, so every later check can
point at ``file:line:col``.
"""

from __future__ import annotations

from typing import Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr

from sra_aug.errors import SourcePos
from sra_aug.library.faults.profiles import PROFILES

FORMAT_VERSION = 1

#: A parameter value as written: a number (SI), a quantity string ("1 kOhm"), a boolean or
#: choice (structural parameters), or a table given as rows of numbers.
ParamValue = Union[bool, int, float, str, list[list[float]], list[float]]


class SourceMap:
    """Positions of the values of a loaded document, keyed by their path of keys and indices.

    ``lookup(("components", 3, "params", "R"))`` gives the position of that value, or of the
    nearest enclosing element that has one.
    """

    def __init__(
        self,
        file: str,
        positions: dict[tuple, tuple[int, int]] | None = None,
        key_positions: dict[tuple, tuple[int, int]] | None = None,
    ) -> None:
        self.file = file
        self.positions = positions or {}
        self.key_positions = key_positions or {}

    def lookup_key(self, path: tuple) -> SourcePos:
        """Position of the key that names ``path`` (for unknown or duplicate names), else lookup."""
        found = self.key_positions.get(tuple(path))
        if found is None:
            return self.lookup(path)
        return SourcePos(file=self.file, line=found[0], col=found[1])

    def lookup(self, path: tuple) -> SourcePos:
        path = tuple(path)
        while path:
            if path in self.positions:
                line, col = self.positions[path]
                return SourcePos(file=self.file, line=line, col=col)
            path = path[:-1]
        line, col = self.positions.get((), (1, 1))
        return SourcePos(file=self.file, line=line, col=col)


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True, defer_build=True)


class Component(_Strict):
    """One component instance: a name, a registered type, parameter values and start values.

    A dotted name (``f1.R1``) is a component of an expanded subsystem (sra_aug.netlist.expand).
    """

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")
    type: str
    params: dict[str, ParamValue] = Field(default_factory=dict)
    init: dict[str, Union[float, int, str]] = Field(default_factory=dict)
    #: start values that are only guesses (Modelica's ``start`` without ``fixed=true``): the
    #: initial value of a state that the given inits and initial equations leave free, and the
    #: first Newton iterate of the variable otherwise; never an initial equation
    guess: dict[str, Union[float, int, str]] = Field(default_factory=dict)
    doc: str | None = None


class Experiment(_Strict):
    """Simulation settings. ``init: steady`` asks for a steady state as initial condition."""

    t_start: Union[float, str] = 0.0
    t_end: Union[float, str] = 1.0
    solver: Literal["auto", "BDF", "Radau", "LSODA", "RK45", "DOP853", "CVODE"] = "auto"
    rtol: float = 1e-6
    atol: float = 1e-8
    max_step: Union[float, str, None] = None
    interval: Union[float, str, None] = None
    init: Literal["given", "steady"] = "given"


#: The profile types: those of the library's profile records (adding one is one record there).
ProfileType = Literal[tuple(PROFILES)]


class Profile(_Strict):
    """Activation profile of a fault's intensity in time (see sra_aug.library.faults)."""

    type: ProfileType = "constant"
    t_on: Union[float, str, None] = None
    t_off: Union[float, str, None] = None
    t_start: Union[float, str, None] = None
    t_end: Union[float, str, None] = None
    duration: Union[float, str, None] = None
    period: Union[float, str, None] = None
    duty: float | None = None
    rate: Union[float, str, None] = None
    mttf: Union[float, str, None] = None
    seed: int | None = None
    signal: str | None = None


class Fault(_Strict):
    """A fault record: what it is, where it sits, and its value. Faults are data.

    ``element`` names the component that carries the fault (a connector/bridge/signal fault
    element, or the fault-augmented component itself for component faults). ``scale`` None
    leaves the carrier's own scale parameter as it is.
    """

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_.]*$")
    fault_class: Literal["component", "connector", "bridge", "signal"] = Field(alias="class")
    kind: str
    domain: str
    target: str
    element: str
    parameter: str | None = None
    function: Literal["multiplicative", "exponential", "proportional", "alternative"] | None = None
    coefficients: dict[str, float] = Field(default_factory=dict)
    scale: Union[float, str, None] = None
    intensity: float | None = None
    active: bool | None = None
    profile: Profile = Field(default_factory=Profile)
    doc: str | None = None
    scale_method: dict[str, Any] | None = None


class Requirement(_Strict):
    """A requirement: assertions (positive = fulfilled) under a validity indicator, combined.

    Either ``assert`` expressions, or ``of`` (names of other requirements), combined by
    ``combine``. See sra_aug.analysis.requirements for the semantics (Table 1 of the paper).
    """

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")
    assertions: list[str] = Field(default_factory=list, alias="assert")
    of: list[str] = Field(default_factory=list)
    combine: Literal["all", "any", "none"] = "all"
    validity: str | None = None
    doc: str | None = None


class Subsystem(_Strict):
    """An included model file; its components appear as ``<name>.<component>``.

    ``expose`` maps a port name of this subsystem to an inner port reference; ``model`` picks
    the class of a Modelica file (a composed model of an imported source).
    """

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")
    file: str
    model: str | None = None  # the class to read when the file is Modelica source
    params: dict[str, ParamValue] = Field(default_factory=dict)
    expose: dict[str, str] = Field(default_factory=dict)


class TypeParameter(_Strict):
    """A parameter of a user-defined type: its SI unit ('' dimensionless) and default value."""

    unit: str = ""
    default: Union[float, int, str, None] = None
    doc: str | None = None


class TypeVariable(_Strict):
    """A variable of a user-defined type: its SI unit and default start value."""

    unit: str = ""
    start: float = 0.0
    doc: str | None = None


class UserType(_Strict):
    """A component type declared by the model: a library partial it extends, parameters,
    variables and equations ``lhs = rhs`` in the equation language (docs/user-types.md)."""

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")
    extends: str
    doc: str | None = None
    parameters: dict[str, TypeParameter] = Field(default_factory=dict)
    variables: dict[str, TypeVariable] = Field(default_factory=dict)
    equations: list[str] = Field(default_factory=list)


class Change(_Strict):
    """One editor operation recorded in the model (provenance for `sra diff` and `sra faults`)."""

    op: str
    rule: str | None = None
    target: str
    before: dict[str, Any] | None = None
    after: dict[str, Any] | None = None


class Netlist(_Strict):
    """A model: components, connections (each a list of port references) and the sections."""

    sra: int
    model: str
    description: str | None = None
    types: list[UserType] = Field(default_factory=list)
    components: list[Component] = Field(default_factory=list)
    connections: list[list[str]] = Field(default_factory=list)
    outputs: list[str] = Field(default_factory=list)
    #: other names of result signals, the name a source tool gives a signal -> the netlist's
    #: (an imported MSL model's ``torque.tau`` -> ``torque.u``): results carry both
    aliases: dict[str, str] = Field(default_factory=dict)
    experiment: Experiment = Field(default_factory=Experiment)
    subsystems: list[Subsystem] = Field(default_factory=list)
    faults: list[Fault] = Field(default_factory=list)
    requirements: list[Requirement] = Field(default_factory=list)
    changes: list[Change] = Field(default_factory=list)

    _source: SourceMap | None = PrivateAttr(default=None)

    @property
    def source(self) -> SourceMap | None:
        return self._source

    def component(self, name: str) -> Component:
        for c in self.components:
            if c.name == name:
                return c
        raise KeyError(name)
