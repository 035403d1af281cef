"""Fault values: editing fault records, and lowering them onto parameters of their carriers.

Both are operations on netlist records (the registry and the fault library say what the records
mean): the scenario stage (:mod:`sra_aug.scenario`) lowers the records of each run, the Modelica
writer those of the exported file. The fault record (``netlist.faults``) is the one place where a fault's value lives. The command
line and sweeps address it as ``<fault>.<field>`` (``sticking1.intensity=0.4``,
``R1.R.function=exponential``, ``open1.active=true``, ``leak1.t_on=2``); :func:`edit_faults`
checks and applies such values, and :func:`carry_faults` maps every record to parameters of the
component that carries it, drawing the seeded random quantities of the scenario on the way:

- structural choices (the function on a parameter, the profile type) go into the component's
  parameters of the netlist, because they select equations;
- everything else (intensity, active, scale, coefficients, profile times, drawn tables) is returned
  as runtime overrides ``{"<component>.<parameter>": value}`` for the compiled model.
"""

from __future__ import annotations

import difflib
import math
from typing import Any

from sra_aug.errors import InputError
from sra_aug.library.faults.functions import FUNCTIONS
from sra_aug.library.faults.noise import noise_samples, noise_table
from sra_aug.library.faults.profiles import PROFILES, Lowering
from sra_aug.netlist.model import Fault, Netlist, SourceMap, SourcePos
from sra_aug.netlist.resolved import ResolvedExperiment
from sra_aug.netlist.scalars import int_from_text
from sra_aug.units import UnitError, parse_quantity

_PROFILE_TIMES = ("t_on", "t_off", "t_start", "t_end", "duration", "period", "rate", "mttf")
#: Every field that ``<fault>.<field>`` may set.
FIELDS = ("intensity", "active", "scale", "function", "profile", "duty", "seed", "signal",
          *_PROFILE_TIMES, *sorted({c for f in FUNCTIONS.values() for c, _ in f.coefficients}))


def _pos(netlist: Netlist, path: tuple) -> SourcePos | None:
    src: SourceMap | None = netlist.source
    return src.lookup(path) if src is not None else None


def split_key(key: str, netlist: Netlist) -> tuple[str, str] | None:
    """``(fault, field)`` when ``key`` addresses a fault of the model, else None."""
    head, dot, tail = key.rpartition(".")
    if dot and any(f.name == head for f in netlist.faults):
        return head, tail
    return None


def _hint(name: str, known: list[str]) -> str:
    found = difflib.get_close_matches(name, known, n=1, cutoff=0.5)
    return f" (did you mean {found[0]!r}?)" if found else ""


def _number(raw: Any, unit: str, what: str) -> float:
    try:
        return parse_quantity(raw if not isinstance(raw, str) else raw.strip(), unit)
    except UnitError as err:
        raise InputError(f"{what}: {err}") from None


def _seed(raw: Any, what: str) -> int:
    """A random seed: a non-negative integer, however it came (1 from YAML or a plan file, "1"
    from `sra set`, 1.0 from `--set` on the command line, which reads numbers as floats)."""
    value: Any = raw
    if isinstance(raw, str):
        text = raw.strip()
        try:
            value = int_from_text(text)
        except ValueError:
            try:
                value = float(text)
            except ValueError:
                value = None
    if isinstance(value, float) and math.isfinite(value) and value.is_integer():
        value = int(value)
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise InputError(f"{what} takes a non-negative integer, got {raw!r}")
    return value


def _boolean(raw: Any, what: str) -> bool:
    if isinstance(raw, bool):
        return raw
    if isinstance(raw, (int, float)) and raw in (0, 1):
        return bool(raw)
    if isinstance(raw, str) and raw.strip().lower() in ("true", "false", "1", "0", "on", "off"):
        return raw.strip().lower() in ("true", "1", "on")
    raise InputError(f"{what} takes true or false, got {raw!r}")


def _set_field(fault: Fault, field: str, raw: Any) -> Fault:
    what = f"fault '{fault.name}': {field}"
    data = fault.model_dump(by_alias=True)
    kind_discrete = fault.active is not None and fault.intensity is None
    if field == "intensity":
        if kind_discrete:
            raise InputError(f"fault '{fault.name}' is discrete: set '{fault.name}.active' instead")
        value = _number(raw, "", what)
        if not 0.0 <= value <= 1.0:
            raise InputError(f"{what} must lie in [0, 1], got {value:g}")
        data["intensity"] = value
    elif field == "active":
        if not kind_discrete:
            raise InputError(f"fault '{fault.name}' is continuous: set '{fault.name}.intensity' instead")
        data["active"] = _boolean(raw, what)
    elif field == "scale":
        try:
            number = float(raw) if isinstance(raw, str) else raw
        except ValueError:
            number = None
        value = None if number is None else _number(number, "", what)
        if value is None:
            # keep a quantity as written ('2 kN'); its unit is checked against the carrier later
            data["scale"] = raw.strip()
        else:
            if not value > 0:
                raise InputError(f"{what} must be positive, got {value:g}")
            data["scale"] = value
    elif field == "function":
        if fault.fault_class != "component" or fault.parameter is None:
            raise InputError(f"fault '{fault.name}' has no parameter function (only parametric component faults do)")
        if raw not in FUNCTIONS:
            raise InputError(f"{what} must be one of {', '.join(FUNCTIONS)}, got {raw!r}{_hint(str(raw), list(FUNCTIONS))}")
        continuous = not FUNCTIONS[raw].discrete
        data["function"] = raw
        data["intensity"] = (fault.intensity or 0.0) if continuous else None
        data["active"] = None if continuous else bool(fault.active)
    elif field in ("c0", "n", "d0", "p1"):
        data["coefficients"] = {**fault.coefficients, field: _number(raw, "", what)}
    elif field == "profile":
        if raw not in PROFILES:
            raise InputError(f"{what} must be one of {', '.join(PROFILES)}, got {raw!r}{_hint(str(raw), list(PROFILES))}")
        data["profile"]["type"] = raw
    elif field in _PROFILE_TIMES or field == "duty":
        value = _number(raw, "" if field == "duty" else ("1/s" if field == "rate" else "s"), what)
        if field in ("period", "rate", "mttf", "duration") and not value > 0:
            raise InputError(f"{what} must be positive, got {value:g}")
        if field == "duty" and not 0.0 < value < 1.0:
            raise InputError(f"{what} must lie in (0, 1), got {value:g}")
        data["profile"][field] = value
    elif field == "seed":
        data["profile"]["seed"] = _seed(raw, what)
    elif field == "signal":
        data["profile"]["signal"] = str(raw)
    else:
        raise InputError(f"fault '{fault.name}' has no field {field!r}{_hint(field, list(FIELDS))}; "
                         f"fields: {', '.join(FIELDS)}")
    return Fault.model_validate(data)


def edit_faults(netlist: Netlist, values: dict[str, Any]) -> Netlist:
    """A copy of the netlist with fault values ``{"<fault>.<field>": value}`` applied.

    Unknown faults (with a 'did you mean'), unknown fields and invalid values raise InputError,
    located at the fault record when the netlist was loaded from a file.
    """
    names = [f.name for f in netlist.faults]
    faults = list(netlist.faults)
    for key, raw in values.items():
        found = split_key(key, netlist)
        if found is None:
            head = key.rpartition(".")[0] or key
            extra = _hint(head, names) or (f"; faults: {', '.join(names)}" if names else "; the model has no faults")
            raise InputError(f"unknown fault {head!r} in {key!r}{extra}", _pos(netlist, ("faults",)))
        name, field = found
        i = names.index(name)
        try:
            faults[i] = _set_field(faults[i], field, raw)
        except InputError as err:
            raise InputError(err.message, _pos(netlist, ("faults", i, field))) from None
    out = netlist.model_copy(update={"faults": faults})
    out._source = netlist.source
    return out


def effective_scale(netlist: Netlist, fault: Fault) -> float | str | None:
    """The scale in force, as written: the record's, else its carrier's own parameter (or that
    parameter's default)."""
    if fault.scale is not None:
        return fault.scale
    name = carrier_prefix(fault) + "scale"
    carrier = next((c for c in netlist.components if c.name == fault.element), None)
    if carrier is None:
        return None
    if name in carrier.params:
        return carrier.params[name]
    from sra_aug.library import registry

    ctype = registry()[carrier.type] if carrier.type in registry() else None
    return ctype.parameter(name).default if ctype is not None and ctype.has_parameter(name) else None


def fault_rows(netlist) -> list[dict]:
    """One plain dict per fault record, in model order (what `sra faults --json` prints); the
    scale is the one in force (the record's, else the carrier's own)."""
    rows = []
    for f in netlist.faults:
        rows.append({
            "name": f.name, "class": f.fault_class, "kind": f.kind, "domain": f.domain, "target": f.target,
            "element": f.element, "parameter": f.parameter, "function": f.function, "scale": effective_scale(netlist, f),
            "intensity": f.intensity, "active": f.active,
            "profile": f.profile.model_dump(exclude_none=True),
        })
    return rows


def carrier_prefix(fault: Fault) -> str:
    """Prefix of the fault's parameters on its carrier: '' for elements, 'R_' or 'open_' otherwise."""
    if fault.fault_class != "component":
        return ""
    if fault.parameter is not None:
        return f"{fault.parameter}_"
    return f"{fault.kind}_"


def carry_faults(netlist: Netlist, experiment: ResolvedExperiment) -> tuple[Netlist, dict[str, Any]]:
    """Map every fault record to its carrier: (netlist with structural choices, runtime overrides).

    ``experiment`` is the netlist's resolved experiment (:func:`sra_aug.netlist.resolve.resolve_experiment`):
    profile times default to its horizon, and drawn tables cover it."""
    from sra_aug.library import registry

    reg = registry()
    t_start, t_end = experiment.t_start, experiment.t_end
    by_name = {c.name: c for c in netlist.components}
    components = {c.name: c.model_copy(update={"params": dict(c.params)}) for c in netlist.components}
    runtime: dict[str, Any] = {}
    for i, fault in enumerate(netlist.faults):
        where = _pos(netlist, ("faults", i))
        carrier = by_name.get(fault.element)
        if carrier is None:
            raise InputError(f"fault '{fault.name}': its element {fault.element!r} is not a component of the model"
                             f"{_hint(fault.element, list(by_name))}", where)
        ctype = reg[carrier.type]
        pre = carrier_prefix(fault)
        structural, params = _fault_params(fault, pre, t_start, t_end, where)
        if fault.kind == "noise":
            try:
                params[f"{pre}noise"] = _noise(fault, carrier, ctype, pre, t_start, t_end)
            except InputError as err:
                raise InputError(err.message, where) from None
        for local in (*structural, *params):
            if not ctype.has_parameter(local):
                raise InputError(f"fault '{fault.name}': component '{carrier.name}' of type {carrier.type} cannot carry "
                                 f"it (no parameter {local!r}; use the counterpart "
                                 f"'faults.{carrier.type}' or a fault element)", where)
        if isinstance(params.get(f"{pre}scale"), str):
            unit = ctype.parameter(f"{pre}scale").unit
            try:
                params[f"{pre}scale"] = _number(params[f"{pre}scale"], unit, f"fault '{fault.name}': scale")
            except InputError as err:
                raise InputError(err.message, where) from None
        for local, value in params.items():
            if not isinstance(value, float):
                continue
            problem = ctype.parameter(local).check_bounds(value)
            if not math.isfinite(value):  # NaN passes every bound
                problem = f"parameter '{local}' must be a finite number, got {value}"
            if problem is not None:
                raise InputError(f"fault '{fault.name}': {problem}", where)
        drive = f"{carrier.name}.u_fault"
        if fault.profile.type == "signal" and not any(drive in c for c in netlist.connections):
            raise InputError(f"fault '{fault.name}': a signal profile needs a signal connected to {drive}"
                             + (f" (e.g. [{fault.profile.signal}, {drive}])" if fault.profile.signal else ""), where)
        components[carrier.name].params.update(structural)
        runtime.update({f"{carrier.name}.{k}": v for k, v in params.items()})
    out = netlist.model_copy(update={"components": [components[c.name] for c in netlist.components]})
    out._source = netlist.source
    return out, runtime


def _fault_params(fault: Fault, pre: str, t_start: float, t_end: float,
                  where: SourcePos | None) -> tuple[dict[str, Any], dict[str, Any]]:
    """(structural, runtime) parameters, by local name on the carrier, of one fault record."""
    structural: dict[str, Any] = {}
    params: dict[str, Any] = {}
    if fault.fault_class == "component" and fault.parameter is not None:
        if fault.function is None:
            raise InputError(f"fault '{fault.name}': a parametric fault needs a function "
                             f"({', '.join(FUNCTIONS)})", where)
        structural[f"{pre}function"] = fault.function
        for c, default in FUNCTIONS[fault.function].coefficients:
            params[f"{pre}{c}"] = float(fault.coefficients.get(c, default))
    if fault.intensity is not None:
        params[f"{pre}intensity"] = float(fault.intensity)
    if fault.active is not None:
        params[f"{pre}active"] = 1.0 if fault.active else 0.0
    if fault.scale is not None:  # None: the carrier's own scale parameter stays
        params[f"{pre}scale"] = fault.scale if isinstance(fault.scale, str) else float(fault.scale)

    p = fault.profile
    structural[f"{pre}profile"] = p.type

    def sec(name: str, default: float | None = None) -> float | None:
        raw = getattr(p, name)
        if raw is None:
            return default
        return _number(raw, "1/s" if name == "rate" else "s", f"fault '{fault.name}': profile {name}")

    kind = PROFILES[p.type]
    lowering = Lowering(sec, sec("t_on", t_start), t_start, t_end, p.seed, p.duty, element=not pre)
    try:
        more_structural, more_params = kind.values(lowering)
    except ValueError as err:
        raise InputError(f"fault '{fault.name}': {err}", where) from None
    structural.update({f"{pre}{k}": v for k, v in more_structural.items()})
    params.update({f"{pre}{k}": v for k, v in more_params.items()})
    return structural, params


def _noise(fault: Fault, carrier, ctype, pre: str, t_start: float, t_end: float) -> list[list[float]]:
    """The noise table of a noise fault, with the sample interval its carrier's T_sample gives."""
    default = ctype.parameter(f"{pre}T_sample").default if ctype.has_parameter(f"{pre}T_sample") else 0.0
    raw = carrier.params.get(f"{pre}T_sample", default)
    t_sample = _number(raw, "s", f"fault '{fault.name}': {carrier.name}.{pre}T_sample")
    if not (math.isfinite(t_sample) and t_sample >= 0.0):
        raise InputError(f"fault '{fault.name}': {carrier.name}.{pre}T_sample must be >= 0, got {raw!r}")
    try:
        samples = noise_samples(t_sample, t_start, t_end)
    except ValueError as err:
        raise InputError(f"fault '{fault.name}': {err}") from None
    return noise_table(fault.profile.seed, t_start, t_end, samples)
