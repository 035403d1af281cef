"""What every fault element shares: its level, scale, activation profile and optional drive input.

A fault element's equations see one expression ``a``: the intensity (or the activity as 0/1)
times its activation profile, so each element's law is written once, in terms of ``a``, and must
vanish or become the intact behaviour at ``a == 0``.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable

from sra_aug import expr as ex
from sra_aug.library.domains import DOMAINS
from sra_aug.library.faults import catalogue
from sra_aug.library.faults.profiles import effective_level, profile_parameters, shape
from sra_aug.library.types import ComponentType, Parameter, Port, Scope, Variable, define, register

#: The optional input that drives a fault with a `signal` profile.
DRIVE_PORT = Port("u_fault", "signal", "drives the fault when its profile is 'signal' (clamped to [0, 1])",
                  causality="input", default=1.0)


def level_parameter(discrete: bool) -> Parameter:
    if discrete:
        return Parameter("active", "", 0.0, "1 when the fault is active, 0 when not (runtime)", min=0.0, max=1.0,
                         faultable=False)
    return Parameter("intensity", "", 0.0, "fault intensity, 0 nominal to 1 maximal effect", min=0.0, max=1.0,
                     faultable=False)


def level(s: Scope, discrete: bool) -> ex.Expr:
    """The effective level ``a`` of an element's fault at the current time."""
    raw = s.active if discrete else s.intensity
    prof = shape(s.param("profile"), lambda n: s[n], s.time, signal=s.u_fault, table=s.table,
                 switches=s.param("switches"))
    return effective_level(raw, discrete, prof)


def domain_partial(domain: str, local: str) -> ComponentType:
    """The partial ``<domain>.<local>`` of the domain's component module, for a fault element to extend."""
    return getattr(importlib.import_module(f"sra_aug.library.components.{domain}"), local)


def across(s: Scope, port: str, domain: str) -> ex.Expr:
    return s[f"{port}.{DOMAINS[domain].across}"]


def through(s: Scope, port: str, domain: str) -> ex.Expr:
    return s[f"{port}.{DOMAINS[domain].through}"]


def fault_element(
    *,
    kind: str,
    fault_class: str,
    domain: str,
    type_name: str,
    doc: str,
    discrete: bool,
    ports: Iterable[Port],
    law: Callable[[Scope, ex.Expr], list],
    scale: tuple[str, float, str],
    prefix: str,
    parameters: Iterable[Parameter] = (),
    variables: Iterable[Variable] = (),
    pins: int = 0,
    extends: Iterable[ComponentType] = (),
    estimator: str = "",
    reference: str = "",
) -> ComponentType:
    """Define and register a fault element ``faults.<domain>.<Type>`` and its catalogue kind.

    ``scale`` is (unit, default, meaning), ``estimator`` the family of its scale estimator
    (``reference``: the parameter a one-pin element conducts to, see FaultKind); ``law(s, a)`` returns the residuals beside those of
    the partials in ``extends`` (the domain's compliant partial for a mechanical element).
    """
    unit, default, meaning = scale
    params = (
        level_parameter(discrete),
        Parameter("scale", unit, default, meaning, min=0.0, min_inclusive=False, faultable=False),
        *profile_parameters(),
        *parameters,
    )
    name = f"faults.{domain}.{type_name}"
    t = register(define(
        name,
        doc,
        extends=tuple(extends),
        ports=(*ports, DRIVE_PORT),
        parameters=params,
        variables=tuple(variables),
        equations=lambda s: law(s, level(s, discrete)),
        tags=("fault", f"fault.{fault_class}"),
    ))
    catalogue.add(catalogue.FaultKind(
        kind=kind, fault_class=fault_class, domain=domain, discrete=discrete, doc=doc,
        scale_doc=meaning, scale_unit=unit, scale_default=default, element=name, pins=pins, prefix=prefix,
        estimator=estimator, reference=reference,
    ))
    return t
