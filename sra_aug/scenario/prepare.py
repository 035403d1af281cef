"""One scenario's model: overrides applied, neutral faults elided, fault values lowered, resolved.

The scenario stage sits between the rules and the simulator: it takes a netlist and the overrides
of one run (``--set`` values or a sweep's scenario) and returns the :class:`ResolvedModel` to
compile with the runtime parameters (in SI) to simulate it with. Overrides name component
parameters (``R1.R``: a number in SI or a quantity such as ``"2 kOhm"``), start values
(``C1.v.start``) or fault values (``sticking1.intensity``). Fault values edit the fault records;
faults neutral for the whole run are elided (:mod:`sra_aug.scenario.neutral`); every remaining
record is lowered onto parameters of its carrier (:func:`sra_aug.netlist.fault_values.carry_faults`).
Real parameters and start values are runtime inputs of the compiled model, so runs that differ only
in them share one compilation; structural parameters (booleans, choices) select equations and are
applied to the netlist before resolving. The experiment is parsed once, and the model resolved
once, per scenario (or once per distinct prepared model with a :class:`ScenarioCache`).
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, field
from typing import Any

from sra_aug.errors import InputError, option_pos
from sra_aug.netlist.expand import split_name
from sra_aug.netlist.fault_values import carrier_prefix, carry_faults, edit_faults, split_key
from sra_aug.netlist.model import Netlist
from sra_aug.netlist.resolve import resolve, resolve_experiment, start_units
from sra_aug.netlist.resolved import ResolvedExperiment, ResolvedModel
from sra_aug.scenario.neutral import neutralize


@dataclass(frozen=True)
class Lowered:
    """One scenario before resolving: the netlist to resolve (fault values applied, neutral faults
    elided, structural values set), its experiment, and the runtime overrides as written."""

    netlist: Netlist
    experiment: ResolvedExperiment
    runtime: dict[str, Any]


@dataclass
class ScenarioCache:
    """Resolved and compiled models of many scenarios of one netlist, by prepared model:
    scenarios that differ only in runtime values share one of each."""

    #: the elided netlist per set of neutral faults (:func:`sra_aug.scenario.neutral.neutralize`)
    elided: dict[frozenset, Netlist] = field(default_factory=dict)
    resolved: dict[str, ResolvedModel] = field(default_factory=dict)
    #: id of a resolved model of ``resolved`` -> that model and its compiled model
    compiled: dict[int, tuple[ResolvedModel, Any]] = field(default_factory=dict)


def parse_overrides(items: list[str]) -> dict[str, float | bool | str]:
    """``NAME=VALUE`` pairs: numbers become floats, true/false booleans, anything else stays text
    (a quantity such as ``0.2 kN.m`` is converted by the model's resolver against its unit)."""
    out: dict[str, float | bool | str] = {}
    for item in items:
        name, sep, value = item.partition("=")
        value_col = len(name) + 2  # where the value starts in the option's text
        name, value = name.strip(), value.strip()
        if not sep or not name or not value:
            raise InputError(f"cannot read {item!r}: expected NAME=VALUE, e.g. --set brake.mu=0.16",
                             option_pos("--set", value_col if name else 1))
        if name in out:
            raise InputError(f"--set {name}: given twice", option_pos("--set"))
        if value.lower() in ("true", "false"):
            out[name] = value.lower() == "true"
            continue
        try:
            number = float(value)
        except ValueError:
            out[name] = value
        else:
            if not math.isfinite(number):
                shown = value if len(value) <= 40 else value[:37] + "..."
                raise InputError(f"--set {name}: the value must be finite, got {shown}", option_pos("--set", value_col))
            out[name] = number
    return out


def lower(netlist: Netlist, overrides: dict[str, Any] | None = None, cache: ScenarioCache | None = None) -> Lowered:
    """The netlist of one run, ready to resolve; component overrides win over faults.

    Raises the located InputError of a bad fault value, of a record its carrier cannot carry,
    or of a bad experiment. ``cache`` memoises the neutral elision (see :class:`ScenarioCache`)."""
    overrides = dict(overrides or {})
    fault_values = {k: v for k, v in overrides.items() if split_key(k, netlist) is not None}
    rest = {k: v for k, v in overrides.items() if k not in fault_values}
    model = edit_faults(netlist, fault_values) if fault_values else netlist
    experiment = resolve_experiment(model)
    model, runtime = carry_faults(neutralize(model, experiment, cache.elided if cache else None), experiment)
    runtime.update(rest)
    structural, values = _split(model, runtime)
    if structural:
        model = _with_structural(model, structural)
    return Lowered(model, experiment, values)


def prepare(netlist: Netlist, overrides: dict[str, Any] | None = None,
            cache: ScenarioCache | None = None) -> tuple[ResolvedModel, dict[str, Any]]:
    """(resolved model, runtime parameters in SI) of one scenario: what sim compiles and runs.

    ``cache`` (kept by the caller for many scenarios of one netlist) memoises the elision and
    resolving per prepared model."""
    low = lower(netlist, overrides, cache)
    # resolving reads no fault records (their values are in ``runtime`` by now)
    key = low.netlist.model_dump_json(exclude={"faults"}) if cache is not None else None
    resolved = cache.resolved.get(key) if cache is not None else None
    if resolved is None:
        resolved = resolve(low.netlist, low.experiment)
        if cache is not None:
            cache.resolved[key] = resolved
    values = {name: _si_value(resolved, name, raw) for name, raw in low.runtime.items()}
    return resolved, {**linked_starts(resolved, values), **values}


def family(netlist: Netlist, overrides: dict[str, Any]) -> tuple[tuple, dict[str, float]]:
    """(key, swept intensities) of one scenario of a sweep: scenarios with equal keys differ only
    in fault intensities that keep their faults live (in (0, 1]), so they share one prepared model
    and their parameters differ only where those intensities are lowered to (:func:`intensity_slots`).
    Every other override is part of the key as written."""
    key, swept = [], {}
    for name in sorted(overrides):
        value = overrides[name]
        found = split_key(name, netlist)
        if found is not None and found[1] == "intensity" and isinstance(value, (float, int)) \
                and not isinstance(value, bool) and 0.0 < value <= 1.0:
            swept[name] = float(value)
            key.append((name, "live"))
        else:
            key.append((name, type(value).__name__, repr(value)))
    return tuple(key), swept


@dataclass(frozen=True)
class Slot:
    """Where a swept fault intensity lands: the runtime parameter of its carrier, and that
    parameter's record (whose bounds each scenario's value must keep)."""

    name: str
    parameter: Any


def intensity_slots(netlist: Netlist, resolved: ResolvedModel, params: dict[str, Any],
                    swept: dict[str, float]) -> dict[str, Slot] | None:
    """Column -> :class:`Slot` of the swept intensities of a family whose first scenario
    ``prepare`` gave (resolved, params); None where a column is not lowered one to one onto a
    runtime parameter (its value not found there, or a parameter a start value is linked to):
    then each scenario of the family is prepared on its own."""
    faults = {f.name: f for f in netlist.faults}
    linked = _link_inputs(resolved)
    out = {}
    for column, value in swept.items():
        fault = faults[split_key(column, netlist)[0]]
        local = f"{carrier_prefix(fault)}intensity"
        name = f"{fault.element}.{local}"
        comp = resolved.components.get(fault.element)
        if params.get(name) != value or name in linked or comp is None or not comp.type.has_parameter(local):
            return None
        out[column] = Slot(name, comp.type.parameter(local))
    return out


def _link_inputs(resolved: ResolvedModel) -> set[str]:
    """The parameters whose values :func:`linked_starts` reads."""
    out = set()
    for comp in resolved.components.values():
        for link in comp.type.start_links:
            out.add(f"{comp.name}.{link.param}")
            for name in _connected(resolved, comp.name, link.port):
                out.update(f"{name}.{divisor}" for _, divisor in link.starts if divisor is not None)
    return out


def linked_starts(resolved: ResolvedModel, values: dict[str, Any]) -> dict[str, float]:
    """Start values that parameters set on the components at their ports (the types' ``StartLink``
    records: a driver's entry speed starts the vehicle it drives), in SI, from the parameters'
    values of this run (``values`` over the model's); a start given in the target's ``init`` or
    ``guess`` or in ``values`` is the user's and stays."""
    out: dict[str, float] = {}
    for comp in resolved.components.values():
        for link in comp.type.start_links:
            value = float(values.get(f"{comp.name}.{link.param}", comp.params[link.param]))
            for name in _connected(resolved, comp.name, link.port):
                target = resolved.components[name]
                known = start_units(target.type)  # what takes a start value: variables, ports
                for var, divisor in link.starts:
                    key = f"{name}.{var}.start"
                    if var not in known or var in target.init or var in target.guess or key in values:
                        continue
                    scale = 1.0 if divisor is None else float(values.get(f"{name}.{divisor}", target.params[divisor]))
                    out[key] = value / scale
    return out


def _connected(resolved: ResolvedModel, component: str, port: str) -> list[str]:
    """The components connected at ``component.port``, through the fault elements that the rules
    insert into connections (a gain error on the speed signal sits between driver and vehicle)."""
    found: list[str] = []
    todo, seen = [(component, port)], set()
    while todo:
        at = todo.pop()
        for k, node in enumerate(resolved.nodes):
            if at not in node or k in seen:
                continue
            seen.add(k)
            for name, pin in node:
                tags = resolved.components[name].type.tags
                if name == component:
                    continue
                if "fault" in tags and "fault.component" not in tags:  # an inserted element: through it
                    todo.extend((name, p.name) for p in resolved.components[name].type.ports if p.name != pin)
                elif name not in found:
                    found.append(name)
    return found


def _split(netlist: Netlist, runtime: dict[str, Any]) -> tuple[dict, dict]:
    """(structural parameter overrides, runtime overrides)."""
    from sra_aug.library import registry

    reg = registry()
    structural, values = {}, {}
    types = {c.name: c.type for c in netlist.components}
    for name, raw in runtime.items():
        comp, local = split_name(name, types)
        tname = types.get(comp)
        if tname is not None and tname in reg and reg[tname].has_parameter(local) and reg[tname].parameter(local).structural:
            structural[name] = raw
        else:
            values[name] = raw
    return structural, values


def _with_structural(netlist: Netlist, structural: dict[str, Any]) -> Netlist:
    by_comp: dict[str, dict] = {}
    names = {c.name for c in netlist.components}
    for name, raw in structural.items():
        comp, local = split_name(name, names)
        by_comp.setdefault(comp, {})[local] = raw
    comps = [c.model_copy(update={"params": {**c.params, **by_comp[c.name]}}) if c.name in by_comp else c
             for c in netlist.components]
    out = netlist.model_copy(update={"components": comps})
    out._source = netlist.source
    return out


def _si_value(resolved, name: str, raw: Any):
    """SI value of an override: a parameter against its unit, a start value against its variable's."""
    from sra_aug.netlist.resolve import resolve_value
    from sra_aug.units import UnitError, parse_quantity

    comp_name, local = split_name(name, resolved.components)
    comp = resolved.components.get(comp_name)
    if comp is None:
        hint = difflib.get_close_matches(comp_name, list(resolved.components), n=1, cutoff=0.5)
        raise InputError(f"--set {name}: no component '{comp_name}'" + (f" (did you mean '{hint[0]}'?)" if hint else ""),
                         option_pos("--set"))
    at_value = option_pos("--set", len(name) + 2)
    t = comp.type
    if t.has_parameter(local):
        try:
            return resolve_value(t.parameter(local), raw)
        except InputError as err:
            raise InputError(f"--set {name}: {err.message}", at_value) from None
    if local.endswith(".start"):
        var = local[: -len(".start")]
        unit = start_units(t).get(var)
        if unit is None:
            raise InputError(f"--set {name}: component '{comp_name}' has no variable '{var}'", option_pos("--set"))
        try:
            return float(raw) if isinstance(raw, (int, float)) else parse_quantity(str(raw), unit)
        except UnitError as err:
            raise InputError(f"--set {name}: {err}", at_value) from None
    known = [p.name for p in t.parameters] + [f"{v.name}.start" for v in t.variables]
    hint = [k for k in known if k.lower() == local.lower()] or difflib.get_close_matches(local, known, n=1)
    raise InputError(f"--set {name}: component '{comp_name}' ({t.name}) has no parameter '{local}'"
                     + (f" (did you mean '{hint[0]}'?)" if hint else ""), option_pos("--set"))
