"""Derived fault-augmented counterparts: ``faults.<nominal type>`` for every nominal type.

A counterpart has the nominal ports and parameters, kept exactly, and for each faultable real
parameter ``p`` a parametric fault: the structural choice ``p_function`` (``none`` or one of the
functions (1)-(4)) and the runtime parameters ``p_intensity``/``p_active``, ``p_scale``, the
function's coefficients ``p_c0``, ``p_n``, ``p_d0``, ``p_p1`` and the activation profile
``p_profile``, ``p_t_on`` ... . Its equations are the nominal equations run with ``p`` replaced by
the fault function of the nominal symbol (:meth:`Scope.with_override`), so with every function
``none`` they are the nominal equations themselves, and at intensity 0 they are equal in value.

The behavioural faults of :mod:`sra_aug.library.faults.behavioural` that apply to the type are
added the same way, with parameters ``<kind>_active``/``<kind>_intensity``, ``<kind>_scale``,
``<kind>_t_on`` ... .
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.faults import catalogue
from sra_aug.library.faults.behavioural import Behaviour, behaviours_for
from sra_aug.library.faults.functions import FUNCTIONS, fault_function
from sra_aug.library.faults.profiles import effective_level, profile_parameters, shape
from sra_aug.library.types import ComponentType, Parameter, Registry, Scope, Variable

PREFIX = "faults."
FUNCTION_CHOICES = ("none", *FUNCTIONS)


def counterpart_name(nominal_name: str) -> str:
    return PREFIX + nominal_name


def faultable_parameters(t: ComponentType) -> list[Parameter]:
    """The parameters of ``t`` that can carry a parametric fault (faultable real parameters)."""
    return [p for p in t.parameters if p.faultable and p.kind == "real"]


def _fault_parameters(prefix: str, unit: str, discrete: bool | None, scale: tuple[str, float, str],
                      coefficients: bool) -> list[Parameter]:
    out = []
    if discrete in (None, False):
        out.append(Parameter(f"{prefix}intensity", "", 0.0, "fault intensity, 0 nominal to 1 maximal effect",
                             min=0.0, max=1.0, faultable=False))
    if discrete in (None, True):
        out.append(Parameter(f"{prefix}active", "", 0.0, "1 when the fault is active, 0 when not",
                             min=0.0, max=1.0, faultable=False))
    out.append(Parameter(f"{prefix}scale", scale[0], scale[1], scale[2], min=0.0, min_inclusive=False,
                         faultable=False))
    if coefficients:
        out += [
            Parameter(f"{prefix}c0", "", 1.0, "coefficient c0 of the multiplicative/exponential function",
                      faultable=False),
            Parameter(f"{prefix}n", "", 1.0, "exponent n of the multiplicative/exponential function",
                      min=0.0, min_inclusive=False, faultable=False),
            Parameter(f"{prefix}d0", "", 1.0, "prefactor d0 of the proportional function", faultable=False),
            Parameter(f"{prefix}p1", unit, 1.0, "alternative value p1 (times scale) of the alternative function",
                      faultable=False),
        ]
    out += profile_parameters(prefix)
    return out


def fault_level(s: Scope, prefix: str, discrete: bool) -> ex.Expr:
    """The level a fault with parameters ``<prefix>intensity``/``<prefix>active`` acts with: its
    value shaped by its activation profile (used by the laws here and by the Modelica writer)."""
    raw = s[f"{prefix}active" if discrete else f"{prefix}intensity"]
    prof = shape(s.param(f"{prefix}profile"), lambda n: s[prefix + n], s.time,
                 table=lambda n, x: s.table(prefix + n, x), switches=s.param(f"{prefix}switches"))
    return effective_level(raw, discrete, prof)


def _getter(s: Scope, prefix: str):
    def get(name: str) -> ex.Expr:
        if name.endswith("_table"):
            return s.table(prefix + name[: -len("_table")], s.time)
        return s[prefix + name]
    return get


def _flow_partial(t: ComponentType):
    """(partial type, flow variable, drop variable) for types whose flow a behaviour can wrap."""
    from sra_aug.library.components import electrical, hydraulic

    for partial, flow, drop in ((electrical.OnePort, "i", "v"), (hydraulic.PartialTwoPort, "q", "dp")):
        if partial.name in t.extends:
            return partial, flow, drop
    raise ValueError(f"{t.name}: a flow behaviour needs a type extending OnePort or PartialTwoPort")


def counterpart(nominal: ComponentType) -> ComponentType:
    """The fault-augmented counterpart of a concrete nominal type (not registered here)."""
    faultable = faultable_parameters(nominal)
    behaviours = behaviours_for(nominal)
    params: list[Parameter] = list(nominal.parameters)
    for p in faultable:
        params.append(Parameter(f"{p.name}_function", "", "none", f"fault function on {p.name}", kind="choice",
                                choices=FUNCTION_CHOICES, faultable=False))
        params += _fault_parameters(f"{p.name}_", p.unit, None, ("", 1.0, "typical magnitude of the fault"), True)
    for b in behaviours:
        params += _fault_parameters(f"{b.kind}_", "", b.discrete, b.scale, False)
        params += [Parameter(f"{b.kind}_{q.name}", q.unit, q.default, q.doc, kind=q.kind, faultable=False)
                   for q in b.parameters]
    names = [q.name for q in params]
    clash = {n for n in names if names.count(n) > 1}
    if clash:
        raise ValueError(f"counterpart of {nominal.name}: parameter names clash: {sorted(clash)}")

    flows = [b for b in behaviours if b.mechanism == "flow"]
    outputs = [b for b in behaviours if b.mechanism == "output"]
    variables = list(nominal.variables)
    partial = flow = drop = None
    if flows:
        partial, flow, drop = _flow_partial(nominal)
        unit = next(v.unit for v in nominal.variables if v.name == flow)
        variables.append(Variable(f"{flow}_law", unit, f"{flow} of the intact law"))
    if outputs:
        variables.append(Variable("y_true", "", "the measured value before the sensor fault"))

    def equations(s: Scope) -> list:
        over: dict[str, ex.Expr] = {}
        for p in faultable:
            fname = s.param(f"{p.name}_function")
            if fname == "none":
                continue
            f = FUNCTIONS[fname]
            pre = f"{p.name}_"
            coeffs = {c: s[pre + c] for c, _ in f.coefficients}
            over[p.name] = fault_function(fname, s[p.name], fault_level(s, pre, f.discrete), s[pre + "scale"], coeffs)
        for b in behaviours:
            if b.mechanism in ("parameter", "input"):
                pre = f"{b.kind}_"
                over[b.target] = b.apply(s, over.get(b.target, s[b.target]), fault_level(s, pre, b.discrete),
                                         _getter(s, pre))
        inner = s.with_override(over)
        out: list = []
        law_scope = inner
        if outputs:
            law_scope = law_scope.with_override({"y": s.y_true})
        if flows:
            # the law is the leaf's own equations: not the partial's topology, nor a heat port's
            # loss power (which the actual flow, faulty or not, dissipates)
            from sra_aug.library.components.electrical import HEAT_PORT_FNS

            law_fns = [fn for fn in nominal.equation_fns if fn not in partial.equation_fns and fn not in HEAT_PORT_FNS]
            flow_scope = law_scope.with_override({flow: s[f"{flow}_law"]})
            for fn in nominal.equation_fns:
                out.extend(fn(flow_scope if fn in law_fns else law_scope))
            value = s[f"{flow}_law"]
            for b in flows:
                value = _apply(b, inner, value)
            out.append(s[flow] - value)
        else:
            for fn in nominal.equation_fns:
                out.extend(fn(law_scope))
        if outputs:
            value = s.y_true
            for b in outputs:
                value = _apply(b, inner, value)
            out.append(s.y - value)
        return out

    def _apply(b: Behaviour, scope: Scope, value: ex.Expr) -> ex.Expr:
        pre = f"{b.kind}_"
        return b.apply(scope, value, fault_level(scope, pre, b.discrete), _getter(scope, pre))

    return ComponentType(
        name=counterpart_name(nominal.name),
        doc=f"Fault-augmented {nominal.name}: {nominal.doc}",
        ports=nominal.ports,
        parameters=tuple(params),
        variables=tuple(variables),
        equation_fns=(equations,),
        extends=(nominal.name,),
        tags=nominal.tags | {"fault", "fault.component"},
        start_links=nominal.start_links,
    )


def register_counterparts(registry: Registry) -> None:
    """Register the counterpart of every nominal type not yet derived, and its component kinds."""
    for name in registry.names():
        if name.startswith(PREFIX) or counterpart_name(name) in registry:
            continue
        register_counterpart(registry[name], registry.register)
    if ("component", "any", "parametric") not in catalogue.KINDS:
        catalogue.add(catalogue.FaultKind(
            kind="parametric", fault_class="component", domain="any", discrete=False,
            doc="a fault function (1)-(4) on a faultable parameter of any component",
            scale_doc="typical magnitude of the fault (see the function)", scale_unit="", scale_default=1.0,
            estimator="parametric",
        ))


def register_counterpart(t: ComponentType, register) -> ComponentType:
    """Derive and register (by ``register``) the counterpart of ``t``; add ``t`` to the kinds
    of the behavioural faults that apply to it. Returns the counterpart."""
    derived = register(counterpart(t))
    for b in behaviours_for(t):
        key = ("component", b.domain, b.kind)
        if key not in catalogue.KINDS:
            catalogue.add(catalogue.FaultKind(
                kind=b.kind, fault_class="component", domain=b.domain, discrete=b.discrete, doc=b.doc,
                scale_doc=b.scale[2], scale_unit=b.scale[0], scale_default=b.scale[1], estimator=b.estimator,
            ))
        known = catalogue.KINDS[key]
        if t.name not in known.applies_to:
            catalogue.KINDS[key] = catalogue.FaultKind(**{**known.__dict__, "applies_to": (*known.applies_to, t.name)})
    return derived
