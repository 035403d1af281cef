"""`sra augment` (fault augmentation), `sra rules` (rules and fault kinds), `sra diff` (model diff)."""

from __future__ import annotations

from pathlib import Path

import typer

from sra_aug.cli.common import MODEL_CLASS, app, eprint, guarded, located, model_output, print_json
from sra_aug.errors import InputError, item_col, option_pos


def _check_items(option: str, text: str | None, check) -> None:
    """Run ``check`` on each comma-separated item of an option's value; an error in one is
    located at that item (``<option --kinds>:1:COL``)."""
    from sra_aug.rules.selection import split_list

    for item in split_list(text) or ():
        with located(option_pos(option, item_col(text, item))):
            check(item)


@app.command()
@guarded
def augment(
    model: Path = typer.Argument(..., help="Nominal (or already augmented) model, .yaml or .xml."),
    output: Path = typer.Option(..., "-o", "--output", help="Where to write the augmented model."),
    domains: str = typer.Option(None, "--domains", help="Domains: elec, mech (= trans + rot), trans, rot, hydr, "
                                "therm, signal; comma-separated. Default: all."),
    classes: str = typer.Option(None, "--classes", help="Fault classes: component, connector, bridge, signal."),
    kinds: str = typer.Option(None, "--kinds", help="Fault kinds, e.g. sticking,leakage (see `sra rules`). "
                              "Default: every kind of the chosen classes."),
    include: list[str] = typer.Option(None, "--include", help="Glob on component names or types; repeatable."),
    exclude: list[str] = typer.Option(None, "--exclude", help="Glob on component names or types; repeatable."),
    rules: str = typer.Option(None, "--rules", help="Rules to run, in order (default: those of the classes)."),
    select: Path = typer.Option(None, "--select", help="Selection file (YAML); the options above override it."),
    bridge_hops: int = typer.Option(None, "--bridge-hops", help="Proposed bridges: nodes at most this many "
                                    "components apart (default 1)."),
    trace: bool = typer.Option(False, "--trace", help="Print the model to stderr after each rule."),
    as_json: bool = typer.Option(False, "--json", help="Print the summary as JSON."),
    model_class: str = MODEL_CLASS,
) -> None:
    """Augment a model with faults by domain, class, kind and component, and write it.

    Already placed faults are not added twice. Selectors that match nothing are warned about.

    Example: sra augment examples/models/drivetrain_brake.yaml --domains mech,hydr
    --kinds sticking,leakage --include 'brake*' -o augmented.yaml
    """
    from sra_aug.netlist.expand import rebase_files
    from sra_aug.netlist.io import dumps, load, save
    from sra_aug.netlist.resolve import resolve
    from sra_aug.rules.kinds import check_kinds
    from sra_aug.rules.pipeline import augment as run_augment
    from sra_aug.rules.pipeline import rule_names
    from sra_aug.rules.selection import Selection, load_selection, parse_domains, split_list

    model_output(output)
    _check_items("--domains", domains, parse_domains)
    _check_items("--classes", classes, lambda c: Selection(classes=(c,)))
    _check_items("--kinds", kinds, lambda k: check_kinds((k,)))
    _check_items("--rules", rules, lambda r: rule_names(Selection(rules=(r,))))
    if bridge_hops is not None and bridge_hops < 1:
        raise InputError(f"bridge hops must be at least 1, got {bridge_hops}", option_pos("--bridge-hops"))
    selection = load_selection(select) if select is not None else Selection()
    selection = selection.with_options(
        domains=parse_domains(domains) if domains is not None else None,
        classes=split_list(classes),
        kinds=split_list(kinds),
        include=tuple(include) if include else None,
        exclude=tuple(exclude) if exclude else None,
        rules=split_list(rules),
        bridge_hops=bridge_hops,
    )
    nominal = load(model, model_class)
    resolve(nominal)

    def show(rule: str, netlist) -> None:
        eprint(f"--- after {rule}")
        eprint(dumps(netlist, "yaml"))

    result = run_augment(nominal, selection, trace=show if trace else None)
    # kept subsystems' files are named from where the model is written
    augmented = rebase_files(result.netlist, model, output) if result.netlist.subsystems else result.netlist
    resolve(augmented)
    save(augmented, output)
    for w in result.warnings:
        eprint(f"warning: {w}")
    summary = result.summary()
    if as_json:
        print_json({"output": str(output), "added": len(result.added), **summary, "warnings": result.warnings})
        return
    by_class = ", ".join(f"{n} {k}" for k, n in summary["class"].items()) or "none"
    by_domain = ", ".join(f"{n} {k}" for k, n in summary["domain"].items()) or "none"
    print(f"{output}: {len(result.added)} faults added (by class: {by_class}; by domain: {by_domain})")


@app.command("rules")
@guarded
def rules_cmd(as_json: bool = typer.Option(False, "--json", help="Print rules and kinds as JSON.")) -> None:
    """List the augmentation rules and the fault kinds they place, with their docs.

    Example: sra rules --json
    """
    from sra_aug.library.faults import catalogue
    from sra_aug.rules.base import RULES
    from sra_aug.rules.pipeline import CLASS_RULES

    rules = [
        {"name": name, "class": cls, "doc": (RULES[name].__doc__ or "").strip()}
        for cls, names in CLASS_RULES.items() for name in names
    ]
    kinds = [
        {"kind": k.kind, "class": k.fault_class, "domain": k.domain, "element": k.element,
         "value": k.value_field, "scale": k.scale_default, "scale_unit": k.scale_unit,
         "scale_doc": k.scale_doc, "doc": k.doc}
        for k in catalogue.kinds()
    ]
    if as_json:
        print_json({"rules": rules, "kinds": kinds})
        return
    print("Rules (run in this order):")
    for r in rules:
        print(f"  {r['name']:<22} {r['doc']}")
    print("\nFault kinds:")
    for k in kinds:
        unit = f" {k['scale_unit']}" if k["scale_unit"] else ""
        print(f"  {k['kind']:<18} {k['class']:<9} {k['domain']:<13} {k['doc']}")
        print(f"  {'':<18} {'':<9} {'':<13} scale {k['scale']:g}{unit}: {k['scale_doc']}")


@app.command()
@guarded
def diff(
    nominal: Path = typer.Argument(..., help="The nominal model."),
    augmented: Path = typer.Argument(..., help="The augmented model made from it."),
    fmt: str = typer.Option("text", "--format", help="text, md, html or json."),
    output: Path = typer.Option(None, "-o", "--output", help="Write the report here instead of stdout."),
) -> None:
    """Report what an augmentation changed: components replaced, connections split, faults
    attached, bridges and signal faults added (read from the change log and fault records).

    Example: sra diff examples/models/circuit_fig2.yaml augmented.yaml --format html -o diff.html
    """
    from sra_aug.atomic import atomic_write_text
    from sra_aug.netlist.io import load
    from sra_aug.report.diff import FORMATS, build_diff, render

    if fmt not in FORMATS:
        raise InputError(f"unknown format {fmt!r} (known: {', '.join(FORMATS)})", option_pos("--format"))
    before, after = load(nominal), load(augmented)
    text = render(build_diff(before, after), fmt, before, after)
    if output is None:
        print(text, end="")
    else:
        atomic_write_text(output, text)
        eprint(f"wrote {output}")
