"""Model commands: validate, show, convert, and the library browser (library list|show)."""

from __future__ import annotations

from pathlib import Path
import typer

from sra_aug.cli.common import MODEL_CLASS, app, eprint, guarded, in_place_target, located, model_output, print_json
from sra_aug.errors import InputError, file_pos, option_pos

library_app = typer.Typer(
    help="Browse the component library.\n\nExample: sra library list --domain hydr",
    no_args_is_help=True,
)
app.add_typer(library_app, name="library")


def _load_resolved(model: Path, model_class: str | None = None):
    from sra_aug.netlist.io import load
    from sra_aug.netlist.resolve import resolve

    netlist = load(model, model_class)
    return netlist, resolve(netlist)


@app.command()
@guarded
def validate(
    model: Path = typer.Argument(..., help="Model file (.yaml, .yml, .xml, .ssd, .ssp or .mo)."),
    model_class: str = MODEL_CLASS,
) -> None:
    """Check a model: syntax, types, parameters and units, connections. Exit 0 if it is valid.

    Example: sra validate examples/models/rc_lowpass.yaml
    """
    from sra_aug.netlist.summary import domains_of

    netlist, resolved = _load_resolved(model, model_class)
    if netlist.faults:
        from sra_aug.netlist.fault_values import carry_faults

        carry_faults(netlist, resolved.experiment)  # every fault record must map onto its carrier, with valid values
    print(f"{model}: ok: {resolved.name}: {len(resolved.components)} components, {len(resolved.nodes)} nodes, "
          f"domains: {', '.join(domains_of(resolved)) or 'none'}")


@app.command()
@guarded
def show(
    model: Path = typer.Argument(..., help="Model file (.yaml, .yml or .xml)."),
    as_json: bool = typer.Option(False, "--json", help="Print the resolved model as JSON."),
    model_class: str = MODEL_CLASS,
) -> None:
    """Print a model's components with SI parameter values, its nodes and outputs.

    Example: sra show examples/models/rc_lowpass.yaml --json
    """
    netlist, resolved = _load_resolved(model, model_class)
    from sra_aug.netlist.summary import model_summary

    data = model_summary(resolved)
    if as_json:
        print_json(data)
        return
    print(f"model {resolved.name}" + (f": {netlist.description}" if netlist.description else ""))
    print("components:")
    for c in data["components"]:
        values = ", ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                           for k, v in {**c["params"], **c["structural"]}.items())
        init = ", ".join(f"{k}={v:g}" for k, v in c["init"].items())
        print(f"  {c['name']:<14} {c['type']:<32} {values}" + (f"  init: {init}" if init else ""))
    print("nodes:")
    for i, node in enumerate(data["nodes"], 1):
        print(f"  n{i:<4} {node['domain']:<14} {' '.join(node['ports'])}")
    if data["outputs"]:
        print("outputs: " + ", ".join(data["outputs"]))
    e = resolved.experiment
    print(f"experiment: t = {e.t_start:g} .. {e.t_end:g} s, solver {e.solver}, rtol {e.rtol:g}, atol {e.atol:g}")


@app.command()
@guarded
def convert(
    model: Path = typer.Argument(..., help="Model file to read (.yaml, .yml or .xml)."),
    out: Path = typer.Option(None, "-o", "--output", help="File to write; the format follows its suffix (.yaml, .xml, .mo)."),
    in_place: bool = typer.Option(False, "--in-place", help="Rewrite MODEL itself in canonical form."),
    model_class: str = MODEL_CLASS,
) -> None:
    """Validate a model and write it in canonical form as YAML or XML (lossless both ways), or as
    Modelica source (.mo: MSL classes, generated models for fault elements and counterparts).

    The output is never one of the inputs unless --in-place says so.

    Example: sra convert examples/models/rc_lowpass.yaml -o rc_lowpass.xml
    """
    from sra_aug.netlist.io import load, save
    from sra_aug.netlist.resolve import resolve

    target = in_place_target(model, out, in_place)
    model_output(target)
    netlist = load(model, model_class)
    resolve(netlist)
    with located(file_pos(model)):  # what the target format cannot hold is in the model
        save(netlist, target)
    eprint(f"wrote {target}")


@library_app.command("list")
@guarded
def library_list(
    domain: str = typer.Option(None, "--domain", "-d", help="Only types with a port of these domains (elec, mech, hydr, ...)."),
    as_json: bool = typer.Option(False, "--json", help="Print JSON."),
) -> None:
    """List the registered component types, optionally of some domains.

    Example: sra library list --domain mech
    """
    from sra_aug.library import registry
    from sra_aug.library.domains import resolve_domains

    try:
        wanted = set(resolve_domains(domain)) if domain is not None else None
    except ValueError as err:
        raise InputError(str(err), option_pos("--domain")) from None
    if wanted == set():
        raise InputError(f"{domain!r} names no domain (e.g. --domain elec,mech)", option_pos("--domain"))
    types = [t for t in registry().by_domain() if wanted is None or wanted & set(t.domains)]
    if as_json:
        print_json([{"name": t.name, "domains": list(t.domains), "doc": t.doc} for t in types])
        return
    for t in types:
        print(f"{t.name:<40} {','.join(t.domains):<24} {t.doc.splitlines()[0] if t.doc else ''}")


@library_app.command("show")
@guarded
def library_show(
    name: str = typer.Argument(..., help="Qualified type name, e.g. electrical.Resistor."),
    as_json: bool = typer.Option(False, "--json", help="Print JSON."),
    case: str = typer.Option(None, "--case", help="Equations for these boolean/choice parameters, e.g. R_function=exponential,R_profile=ramp (the others at their defaults)."),
    model: Path = typer.Option(None, "--in", help="A model whose own types (types: section, Modelica component "
                               "models) are shown too."),
    model_class: str = MODEL_CLASS,
) -> None:
    """Show one component type: doc, ports, parameters (unit, default, bounds), variables, equations.

    Example: sra library show electrical.Resistor; sra library show CubicSpring --in model.yaml

    Example: sra library show faults.electrical.Resistor --case R_function=exponential
    """
    from sra_aug.library import registry
    from sra_aug.library.reference import parse_case, type_markdown, type_record
    from sra_aug.library.types import UnknownTypeError

    if model is not None:
        from sra_aug.netlist.io import load

        load(model, model_class)  # registers the model's types
    elif model_class is not None:
        raise InputError("--model picks a class of the model given with --in", option_pos("--model"))
    try:
        t = registry()[name]
    except UnknownTypeError as err:
        raise InputError(str(err), option_pos("NAME")) from None
    with located(option_pos("--case")):
        chosen = parse_case(t, case) if case else None
    if as_json:
        print_json(type_record(t, chosen or {}))
    else:
        print(type_markdown(t, chosen))
