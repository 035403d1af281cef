"""Checks over the whole nominal library: every type's equations are well formed, balanced,
dimensionally consistent, and its records (units, defaults, bounds, faultable) are sane."""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import pytest

from sra_aug import expr as ex
from sra_aug import units
from sra_aug.library import registry
from sra_aug.library.domains import DOMAINS
from sra_aug.library.reference import library_markdown, structural_cases

NOMINAL = [n for n in registry().names() if n.split(".", 1)[0] in DOMAINS]


def cases():
    for n in NOMINAL:
        for case in structural_cases(registry()[n]):
            yield pytest.param(n, case, id=n + "".join(f"-{k}={v}" for k, v in case.items()))


def test_catalogue_of_issue_3_is_complete():
    wanted = {
        "electrical": "Resistor Capacitor Inductor Ground ConstantVoltage StepVoltage SineVoltage SignalVoltage "
                      "ConstantCurrent SignalCurrent Switch Diode VoltageSensor CurrentSensor EMF",
        "translational": "Mass Spring Damper SpringDamper Fixed Force ConstantForce StepForce Friction ElastoGap "
                         "PositionSensor SpeedSensor ForceSensor",
        "rotational": "Inertia Spring Damper SpringDamper Fixed Torque ConstantTorque StepTorque IdealGear Brake "
                      "IdealRollingWheel SpeedSensor TorqueSensor",
        "hydraulic": "Volume LaminarResistance Orifice PipeInertance PressureSource SignalPressureSource FlowSource "
                     "Tank Cylinder CheckValve PressureSensor FlowSensor",
        "thermal": "HeatCapacitor ThermalConductor ConvectiveConductor Convection FixedTemperature FixedHeatFlow "
                   "PrescribedHeatFlow TemperatureSensor",
        "signal": "Constant Step Ramp Sine Pulse TimeTable Gain Add Feedback Product Integrator FirstOrder PI PID "
                  "Limiter DeadZone Table1D Hysteresis Switch",
    }
    missing = [f"{d}.{n}" for d, names in wanted.items() for n in names.split() if f"{d}.{n}" not in registry()]
    assert not missing


@pytest.mark.parametrize("name,case", list(cases()))
def test_equations_use_only_own_symbols(name, case):
    t = registry()[name]
    own = {f"X.{n}" for n in t.symbol_names()}
    params = {f"X.{p.name}" for p in t.parameters if p.kind == "real"}
    tables = {f"X.{p.name}" for p in t.parameters if p.kind == "table"}
    eqs = t.equations("X", case)
    assert eqs, "a type without equations"
    for e in eqs:
        assert e.kind not in ("const", "bool"), f"trivial equation {ex.to_str(e)}"
        for s in ex.free_symbols(ex.add(*e.args[1][:2]) if ex.is_halt(e) else e):  # not a halt's message
            sname, order = s.args
            if s is ex.TIME:
                continue
            assert sname in own, f"{sname} in {ex.to_str(e)}"
            assert not (order and sname in params | tables), f"derivative of a parameter in {ex.to_str(e)}"
        for node in ex.topological([e]):
            if node.kind == "table":
                assert node.args[0] in tables


@pytest.mark.parametrize("name,case", list(cases()))
def test_balanced(name, case):
    """Modelica balance: a node of k physical ports has k equations (k-1 across equalities and a
    through sum; an open port gives through = 0), so each physical port supplies one equation of
    its two variables; a signal input is fixed by the output it is connected to. The component
    supplies the rest: internal variables + port variables - physical ports - signal inputs."""
    t = registry()[name]
    n_vars = len(t.variables) + sum(len(p.variables()) for p in t.ports)
    physical = sum(1 for p in t.ports if not DOMAINS[p.domain].is_signal)
    inputs = sum(1 for p in t.ports if p.causality == "input")
    residuals = [e for e in t.equations("X", case) if not ex.is_event_action(e)]  # reinit, halt: event actions
    assert len(residuals) == n_vars - physical - inputs


def _dim_of_unit(unit: str):
    return tuple(Fraction(x) for x in units.dimension_of(unit))


def _dims(t):
    """Dimension of each local symbol; signal ports are None (they carry no unit)."""
    out = {}
    for p in t.parameters:
        if p.kind == "real":
            out[p.name] = _dim_of_unit(p.unit)
    for v in t.variables:
        out[v.name] = _dim_of_unit(v.unit)
    for port in t.ports:
        d = DOMAINS[port.domain]
        if d.is_signal:
            out[port.name] = None
        else:
            out[f"{port.name}.{d.across}"] = _dim_of_unit(d.across_unit)
            out[f"{port.name}.{d.through}"] = _dim_of_unit(d.through_unit)
    return out


class DimensionError(AssertionError):
    pass


def _same(*ds):
    known = [d for d in ds if d is not None]
    for d in known[1:]:
        if d != known[0]:
            raise DimensionError(f"{d} != {known[0]}")
    return known[0] if known else None


ONE = (Fraction(0),) * 7
SECOND = (0, 0, 1, 0, 0, 0, 0)


def dimension(e, dims):
    """Dimension of e; None where unknown (constants, signals); raises on an inconsistent sum."""
    memo = {}
    for node in ex.topological([e]):
        k, a = node.kind, node.args
        if k == "sym":
            if node is ex.TIME:
                d = tuple(Fraction(x) for x in SECOND)
            else:
                base = dims[a[0].split(".", 1)[1]]
                d = None if base is None else tuple(x - a[1] * s for x, s in zip(base, SECOND))
        elif k in ("const", "bool", "table", "tableslope"):
            d = None
        elif k == "add":
            d = _same(*(memo[t] for _, t in a[1]))
            if a[0] != 0.0 and d is not None and d != ONE:
                raise DimensionError(f"constant added to a {d} quantity in {ex.to_str(node)}")
        elif k == "mul":
            fs = [memo[f] for f in a]
            d = None if any(f is None for f in fs) else tuple(map(sum, zip(*fs)))
        elif k == "pow":
            b, n = a
            if n.kind != "const":
                _same(memo[n], ONE)
                _same(memo[b], ONE)
                d = ONE
            else:
                d = None if memo[b] is None else tuple(x * Fraction(n.args[0]) for x in memo[b])
        elif k == "fn":
            args = [memo[x] for x in a[1]]
            if a[0] in ("latch", "any", "all"):  # a latch's conditions: alternatives may differ in unit
                d = None
            elif a[0] == "reinit":  # an event action: the new value has the target's unit
                d = _same(args[1], args[2])
            elif a[0] in ("abs", "min", "max"):
                d = _same(*args)
            elif a[0] == "sign":
                d = ONE
            else:
                for x in args:
                    _same(x, ONE)
                d = ONE
        elif k == "rel":
            memo[a[1]]
            d = ONE
        elif k in ("and", "or", "not"):
            d = ONE
        elif k == "if":
            d = _same(memo[a[1]], memo[a[2]])
        else:
            raise TypeError(k)
        memo[node] = d
    return memo[e]


#: laws whose units hold only for a parameter value, as in MSL: ElastoGap's Hertzian c*|s|^n is in
#: metres (c in N/m^n); its dimensions are checked at n = 1
SI_LAWS = {"translational.ElastoGap": {"n": 1.0}}


def _mode_residuals(e):
    """The residuals of ``0 = if c then r1 else r2``: each branch is an equation of its own mode
    (a friction element's a_rel = 0 while stuck, sa = 0 while sliding), so each must be
    consistent by itself, not the two alike."""
    if e.kind != "if":
        return [e]
    return _mode_residuals(e.args[1]) + _mode_residuals(e.args[2])


@pytest.mark.parametrize("name,case", list(cases()))
def test_dimensionally_consistent(name, case):
    t = registry()[name]
    dims = _dims(t)
    for e in t.equations("X", case):
        e = ex.subs(e, {ex.sym(f"X.{k}"): ex.const(v) for k, v in SI_LAWS.get(name, {}).items()})
        try:
            for r in [x for part in (e.args[1][:2] if ex.is_halt(e) else [e]) for x in _mode_residuals(part)]:
                dimension(r, dims)  # a halt: its relation and its guard (not its message)
        except DimensionError as err:
            pytest.fail(f"{ex.to_str(e)}: {err}")


def test_dimension_checker_catches_a_wrong_law():
    dims = {"v": _dim_of_unit("V"), "i": _dim_of_unit("A"), "C": _dim_of_unit("F")}
    v, i, c = (ex.sym(f"X.{n}") for n in ("v", "i", "C"))
    dimension(i - c * ex.der(v), dims)
    with pytest.raises(DimensionError):
        dimension(i - c * v, dims)


@pytest.mark.parametrize("name", NOMINAL)
def test_records(name):
    t = registry()[name]
    assert t.doc and all(p.doc for p in t.parameters) and all(v.doc for v in t.variables)
    for p in t.parameters:
        units.dimension_of(p.unit)
        if p.kind != "real":
            assert not p.faultable, f"{p.name}: structural and table parameters are not faultable"
        if p.name in ("t_start", "start_time") or p.name.endswith("_eps") or p.name == "dp_tr":
            assert not p.faultable, f"{p.name} is numerical or timing, not a physical parameter"
        if p.kind in ("real", "integer") and p.default is not None:
            assert p.check_bounds(float(p.default)) is None
    for v in t.variables:
        units.dimension_of(v.unit)
    faultable = [p.name for p in t.parameters if p.faultable]
    laws = {"Resistor": "R", "Capacitor": "C", "Inductor": "L", "Mass": "m", "Inertia": "J", "Volume": "V",
            "HeatCapacitor": "C", "ThermalConductor": "G", "Orifice": "A", "RegularisedBrake": "mu",
             "Brake": "cgeo", "Clutch": "cgeo"}
    if t.name.split(".")[1] in laws:
        assert laws[t.name.split(".")[1]] in faultable
    if "sensor" in t.tags:  # one measured signal is y; MultiSensor keeps MSL's names of its several
        outs = [p.name for p in t.ports if p.causality == "output"]
        assert outs == ["y"] or len(outs) > 1


def test_reference_is_current():
    doc = Path(__file__).resolve().parents[1] / "docs" / "library.md"
    assert doc.read_text() == library_markdown(registry()), \
        "docs/library.md is stale: run `python -m sra_aug.library.reference > docs/library.md`"


def test_sources_and_sensors_are_tagged():
    """Tools (fault catalogue, reference) find sources and sensors by tag, not by name."""
    for name in NOMINAL:
        t = registry()[name]
        bare = name.split(".", 1)[1]
        if bare.endswith("Sensor"):
            assert "sensor" in t.tags, name
        if bare.startswith(("Constant", "Step", "Sine", "Signal", "Fixed", "Prescribed")) and t.physical_domains:
            assert "source" in t.tags or bare == "Fixed", name
