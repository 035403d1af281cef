"""One run of a model: overrides applied, compiled (cached by structure), simulated.

This is the single function behind ``sra simulate``, ``sra check`` and every sweep scenario.
Overrides name component parameters (``R1.R``: a number in SI or a quantity such as ``"2 kOhm"``),
start values (``C1.v.start``) or fault values (``sticking1.intensity``, handled by the fault
library). Real parameters and start values are runtime inputs of the compiled model, so runs
that differ only in them share one compilation; structural parameters (booleans, choices)
select equations and are applied to the netlist before compiling.
"""

from __future__ import annotations

import difflib
from typing import Any

from sra_aug.errors import InputError, option_pos
from sra_aug.netlist.expand import split_name
from sra_aug.netlist.model import Netlist
from sra_aug.sim.result import Result


def run(netlist: Netlist, overrides: dict[str, Any] | None = None, *, t_end: float | None = None,
        outputs: list[str] | None = None, **settings: Any) -> Result:
    """Simulate ``netlist`` with ``overrides``; ``settings`` are those of
    :meth:`~sra_aug.sim.model.CompiledModel.simulate` (solver, rtol, atol, interval, init, ...).

    Raises InputError for an unknown name or a bad value, SimulationError (with the partial
    result) when the solver fails.
    """
    compiled, params = compiled_scenario(netlist, overrides)
    return compiled.simulate(params, t_end=t_end, outputs=outputs, **settings)


def compiled_scenario(netlist: Netlist, overrides: dict[str, Any] | None = None, cache: dict | None = None):
    """(CompiledModel, runtime parameters in SI) of one scenario: what :func:`run` simulates.

    Scenarios whose compiled models share ``.structure`` can be integrated as one batch
    (:mod:`sra_aug.sim.batch`). ``cache`` (a dict the caller keeps for many scenarios of one
    netlist) memoises resolving and compiling per prepared model, so that scenarios differing
    only in runtime values skip both."""
    from sra_aug.library.faults.scenario import prepare
    from sra_aug.netlist.resolve import resolve
    from sra_aug.sim.compile import compile_model

    model_netlist, runtime = prepare(netlist, overrides)
    structural, values = _split(model_netlist, runtime)
    if structural:
        model_netlist = _with_structural(model_netlist, structural)
    # resolving and compiling read no fault records (their values are in ``values`` by now)
    key = model_netlist.model_dump_json(exclude={"faults"}) if cache is not None else None
    if key is not None and key in cache:
        resolved, compiled = cache[key]
    else:
        resolved = resolve(model_netlist)
        compiled = compile_model(resolved)
        if key is not None:
            cache[key] = (resolved, compiled)
    params = {name: _si_value(resolved, name, raw) for name, raw in values.items()}
    return compiled, params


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
        unit = next((v.unit for v in t.variables if v.name == var), None)
        if unit is None:
            unit = _port_unit(t, var)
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


def _port_unit(t, var: str) -> str | None:
    from sra_aug.library.domains import DOMAINS

    for port in t.ports:
        d = DOMAINS[port.domain]
        if var == f"{port.name}.{d.across}":
            return d.across_unit
        if var == f"{port.name}.{d.through}":
            return d.through_unit
    return None
