"""SSP commands: `sra ssp export` writes a model as an SSD or .ssp archive of a chosen SSP version.

Reading needs no command of its own: `sra convert`, `sra validate` and every other command read
.ssd and .ssp files by suffix (SSP 1.0 or 2.0, told by the file's version attribute).
"""

from __future__ import annotations

from pathlib import Path

import typer

from sra_aug.cli.common import app, eprint, guarded, located, model_output

ssp_app = typer.Typer(
    help="SSP interchange (System Structure Descriptions).\n\n"
    "Example: sra ssp export examples/models/rc_lowpass.yaml -o rc.ssd --version 2.0",
    no_args_is_help=True,
)
app.add_typer(ssp_app, name="ssp")


@ssp_app.command("export")
@guarded
def export(
    model: Path = typer.Argument(..., help="Model file to read (.yaml, .yml, .xml, .ssd or .ssp)."),
    out: Path = typer.Option(..., "-o", "--output", help="File to write: .ssd, or .ssp for an archive."),
    version: str = typer.Option("1.0", "--version", help="SSP version of the output: 1.0 or 2.0."),
) -> None:
    """Validate a model and write it as an SSD (or .ssp archive) of the given SSP version.

    Example: sra ssp export examples/models/rc_lowpass.yaml -o rc.ssp --version 2.0
    """
    from sra_aug.errors import InputError, file_pos, option_pos
    from sra_aug.atomic import atomic_write_bytes
    from sra_aug.netlist.io import load
    from sra_aug.netlist.resolve import resolve
    from sra_aug.netlist.ssp import dumps_bytes
    from sra_aug.netlist.ssp.mapping import VERSIONS

    fmt = model_output(out)
    if fmt not in ("ssd", "ssp"):
        raise InputError(f"{out}: the output of `sra ssp export` is an .ssd or .ssp file", option_pos("--output"))
    if version not in VERSIONS:
        raise InputError(f"unknown SSP version {version!r} (known: {', '.join(VERSIONS)})", option_pos("--version"))
    netlist = load(model)
    resolve(netlist)
    with located(file_pos(model)):  # what SSP cannot hold is in the model
        data = dumps_bytes(netlist, fmt, version)
    atomic_write_bytes(out, data)
    eprint(f"wrote {out} (SSP {version})")
