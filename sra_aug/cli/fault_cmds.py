"""`sra faults` (list the faults of an augmented model) and `sra set` (edit fault values)."""

from __future__ import annotations

from pathlib import Path

import typer

from sra_aug.cli.common import app, eprint, guarded, in_place_target, model_output, print_json
from sra_aug.errors import InputError, option_pos


def _profile_text(profile: dict) -> str:
    kind = profile.get("type", "constant")
    fields = ", ".join(f"{k}={v}" for k, v in profile.items() if k != "type" and v is not None)
    return f"{kind}({fields})" if fields else kind


@app.command("faults")
@guarded
def faults_cmd(
    model: Path = typer.Argument(..., help="augmented model (.yaml or .xml)"),
    as_json: bool = typer.Option(False, "--json", help="print the faults as JSON"),
) -> None:
    """List every fault of an augmented model: name, class, kind, domain, target, parameter,
    function, scale, intensity/active and profile.

    Example: sra faults augmented.yaml --json
    """
    from sra_aug.netlist.fault_values import fault_rows
    from sra_aug.netlist.io import load

    rows = fault_rows(load(model))
    if as_json:
        print_json(rows)
        return
    if not rows:
        eprint(f"{model}: no faults (augment the model first: sra augment)")
        return
    header = ("name", "class", "kind", "domain", "target", "parameter", "function", "scale", "value", "profile")
    table = [header]
    for r in rows:
        value = f"intensity={r['intensity']:g}" if r["intensity"] is not None else f"active={str(r['active']).lower()}"
        table.append((r["name"], r["class"], r["kind"], r["domain"], r["target"], r["parameter"] or "-",
                      r["function"] or "-", str(r["scale"]), value, _profile_text(r["profile"])))
    widths = [max(len(str(row[i])) for row in table) for i in range(len(header))]
    for row in table:
        print("  ".join(str(v).ljust(w) for v, w in zip(row, widths)).rstrip())


def parse_assignments(items: list[str]) -> dict[str, str]:
    """``["a.intensity=0.4", ...]`` as a dict; a malformed item is an InputError."""
    out: dict[str, str] = {}
    col = 1  # where the item starts in the arguments joined by spaces
    for item in items:
        key, eq, value = item.partition("=")
        if not eq or not key.strip() or "." not in key or not value.strip():
            raise InputError(f"cannot read {item!r}: expected FAULT.FIELD=VALUE, e.g. sticking1.intensity=0.4",
                             option_pos("ASSIGNMENTS", col))
        if key.strip() in out:
            raise InputError(f"{key.strip()!r} is assigned twice", option_pos("ASSIGNMENTS", col))
        col += len(item) + 1
        out[key.strip()] = value.strip()
    return out


@app.command("set")
@guarded
def set_cmd(
    model: Path = typer.Argument(..., help="augmented model (.yaml or .xml)"),
    assignments: list[str] = typer.Argument(..., help="FAULT.FIELD=VALUE, e.g. sticking1.intensity=0.4"),
    out: Path = typer.Option(None, "-o", "--out", help="write the edited model here"),
    in_place: bool = typer.Option(False, "--in-place", help="edit MODEL itself (instead of -o)"),
) -> None:
    """Edit fault values (intensity, active, scale, function, coefficients, profile fields) of a
    model and write it to -o, or over MODEL with --in-place; the file is written atomically, and
    nothing is written on any error.

    Example: sra set augmented.yaml sticking1.intensity=0.4 open1.active=true -o scenario.yaml
    """
    from sra_aug.netlist.fault_values import carry_faults, edit_faults
    from sra_aug.netlist.io import load, save
    from sra_aug.netlist.resolve import resolve_experiment

    target = in_place_target(model, out, in_place, option="--out")
    model_output(target, "--out")
    edited = edit_faults(load(model), parse_assignments(assignments))
    carry_faults(edited, resolve_experiment(edited))  # every record must still map onto its carrier
    save(edited, target)
    eprint(f"set {len(assignments)} value(s); wrote {target}")
