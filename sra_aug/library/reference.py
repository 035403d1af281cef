"""The library reference (docs/library.md), generated from the registry so it cannot drift.

``python -m sra_aug.library.reference > docs/library.md`` writes it; a test checks that the
checked-in file is current. It covers the nominal library (types named ``<domain>.<Name>``);
equations are printed with local names, once per value of each boolean or choice parameter.
"""

from __future__ import annotations

import itertools
import math
import sys
from typing import Any

from sra_aug import expr as ex
from sra_aug.errors import InputError, SraError
from sra_aug.library.domains import DOMAINS
from sra_aug.library.types import ComponentType, Parameter, Registry


def plain_value(value: Any) -> Any:
    """A parameter value as plain JSON data (a table's rows as nested lists)."""
    if isinstance(value, tuple):
        return [plain_value(v) for v in value]
    return value.tolist() if hasattr(value, "tolist") else value


def type_record(t, case: dict[str, Any] | None = None) -> dict[str, Any]:
    """A component type as JSON-ready data: the same record that `library show` prints, with the
    equations of ``case`` (structural parameters not in it at their defaults); ``equations`` is
    None and ``equations_unavailable`` says why where that case cannot stand alone."""
    try:
        equations, why = [ex.to_str(e) for e in t.equations("", case or {})], None
    except (ValueError, SraError) as err:
        equations, why = None, str(err)

    return {
        "name": t.name,
        "doc": t.doc,
        "extends": list(t.extends),
        "ports": [{"name": p.name, "domain": p.domain, "causality": p.causality, "required": p.required,
                   "default": p.default, "doc": p.doc} for p in t.ports],
        "parameters": [{"name": p.name, "unit": p.unit, "default": plain_value(p.default), "min": p.min, "max": p.max,
                        "kind": p.kind, "faultable": p.faultable, "doc": p.doc} for p in t.parameters],
        "variables": [{"name": v.name, "unit": v.unit, "start": v.start, "doc": v.doc} for v in t.variables],
        "equations": equations,
        **({"equations_unavailable": why} if why else {}),
    }


def _bounds(p: Parameter) -> str:
    parts = []
    if p.min is not None:
        parts.append(f"{'>=' if p.min_inclusive else '>'} {p.min:g}")
    if p.max is not None:
        parts.append(f"{'<=' if p.max_inclusive else '<'} {p.max:g}")
    return ", ".join(parts)


def _cell(text: object) -> str:
    return str(text).replace("|", "\\|")


#: Types with more structural combinations than this show the equations of their defaults and
#: the structural parameters to choose others from (``sra library show T --case k=v``): a fault
#: counterpart with a function and a profile choice per parameter has up to 1e21 combinations
#: (listing them took 23 GB).
MAX_CASES = 16


def _structural_axes(t: ComponentType) -> list[list[tuple[str, object]]]:
    axes = []
    for p in t.parameters:
        if p.kind == "bool":
            axes.append([(p.name, False), (p.name, True)])
        elif p.kind == "choice":
            axes.append([(p.name, c) for c in p.choices])
    return axes


def structural_cases(t: ComponentType) -> list[dict[str, object]]:
    """Every combination of the boolean and choice parameters (integers stay at their default)."""
    return [dict(combo) for combo in itertools.product(*_structural_axes(t))]


def combination_count(t: ComponentType) -> int:
    """How many structural combinations a type has, counted without listing them."""
    return math.prod(len(axis) for axis in _structural_axes(t))


def parse_case(t: ComponentType, text: str) -> dict[str, object]:
    """``k=v,k2=v2`` into a structural case of ``t`` (booleans true/false, choices by name)."""
    axes = {axis[0][0]: [v for _, v in axis] for axis in _structural_axes(t)}
    case: dict[str, object] = {}
    for item in (part.strip() for part in text.split(",") if part.strip()):
        name, _, raw = (x.strip() for x in item.partition("="))
        if name not in axes:
            known = ", ".join(axes) or "none"
            raise InputError(f"--case: {name!r} is no boolean or choice parameter of {t.name} (those are: {known})")
        value = {"true": True, "false": False}.get(raw.lower(), raw) if isinstance(axes[name][0], bool) else raw
        if value not in axes[name]:
            raise InputError(f"--case: {name} takes {', '.join(str(v) for v in axes[name])}, not {raw!r}")
        case[name] = value
    return case


def _equations(t: ComponentType, case: dict[str, object]) -> list[str] | str:
    """The case's residuals as text, or why the case cannot stand alone (e.g. a signal profile
    without the ``u_fault`` input it reads)."""
    try:
        return [ex.to_str(e) for e in t.equations("", case)]
    except (ValueError, SraError) as err:
        return str(err)


def _section(title: str, eqs: list[str] | str) -> list[str]:
    if isinstance(eqs, str):
        return [f"{title}: not available alone ({eqs})", ""]
    return [title + ":", "", "```", *eqs, "```", ""]


def _equation_sections(t: ComponentType, case: dict[str, object] | None) -> list[str]:
    if case is None and combination_count(t) <= MAX_CASES:
        out: list[str] = []
        for c in structural_cases(t):
            out += _section("Equations for " + ", ".join(f"`{k} = {v}`" for k, v in c.items()) if c else "Equations (residuals, `= 0`)",
                            _equations(t, c))
        return out
    shown = {p.name: p.default for p in t.parameters if p.kind in ("bool", "choice")} | (case or {})
    title = "Equations for " + ", ".join(f"`{k} = {v}`" for k, v in shown.items())
    out = _section(title, _equations(t, shown))
    if case is None:
        axes = _structural_axes(t)
        out += [f"{combination_count(t)} combinations of structural parameters; show another with "
                f"`sra library show {t.name} --case NAME=VALUE,...`:", ""]
        out += [f"- `{axis[0][0]}`: " + ", ".join(str(v) for _, v in axis) for axis in axes] + [""]
    return out


def type_markdown(t: ComponentType, case: dict[str, object] | None = None) -> str:
    """One type's section: doc, ports, parameters, variables and equations (of every structural
    case, or of ``case`` and the defaults, or of the defaults where the cases are too many)."""
    out = [f"### `{t.name}`", "", t.doc, ""]
    if t.extends:
        out += ["Extends " + ", ".join(f"`{b}`" for b in t.extends) + ".", ""]
    if t.ports:
        out += ["| port | domain | causality | doc |", "|---|---|---|---|"]
        out += [f"| `{p.name}` | {p.domain} | {p.causality or ''} | {_cell(p.doc)} |" for p in t.ports]
        out.append("")
    if t.parameters:
        out += ["| parameter | unit | default | bounds | faultable | doc |", "|---|---|---|---|---|---|"]
        for p in t.parameters:
            kind = "" if p.kind == "real" else f" ({p.kind})"
            out.append(f"| `{p.name}`{kind} | {p.unit} | {_cell(p.default)} | {_bounds(p)} | "
                       f"{'yes' if p.faultable else 'no'} | {_cell(p.doc)} |")
        out.append("")
    if t.variables:
        out += ["| variable | unit | start | doc |", "|---|---|---|---|"]
        out += [f"| `{v.name}` | {v.unit} | {v.start:g} | {_cell(v.doc)} |" for v in t.variables]
        out.append("")
    out += _equation_sections(t, case)
    return "\n".join(out)


def library_markdown(registry: Registry) -> str:
    """The whole nominal-library reference, grouped by domain in the domain table's order."""
    out = [
        "# Component library reference",
        "",
        "Generated by `python -m sra_aug.library.reference > docs/library.md` from the registry; do not edit.",
        "Through variables are positive into the component's port. Equations are residuals in local names.",
        "Every type is balanced: equations = internal variables + port variables - physical ports - signal inputs.",
        "",
    ]
    for domain in DOMAINS:
        types = [registry[n] for n in registry.names() if n.split(".", 1)[0] == domain]
        if not types:
            continue
        out += [f"## {domain}", ""]
        out += [type_markdown(t) for t in types]
    return "\n".join(out).rstrip("\n") + "\n"


def main() -> None:
    from sra_aug.library import registry

    sys.stdout.write(library_markdown(registry()))


if __name__ == "__main__":
    main()
