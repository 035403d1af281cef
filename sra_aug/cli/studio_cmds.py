"""`sra studio`: the interactive Add-In as a local web app (sra_aug/studio, docs/studio.md)."""

from __future__ import annotations

from pathlib import Path

import typer

from sra_aug.cli.common import app, guarded
from sra_aug.errors import InputError


@app.command()
@guarded
def studio(
    model: str = typer.Argument(None, help="Model to open at the start (a path inside --workdir)."),
    port: int = typer.Option(8765, "--port", help="Port to listen on."),
    workdir: Path = typer.Option(Path("."), "--workdir", help="The only folder the studio reads and writes."),
    host: str = typer.Option("127.0.0.1", "--host", help="Address to bind; anything but 127.0.0.1 is reachable "
                             "from other machines (a warning is printed)."),
) -> None:
    """Serve the studio: model, candidates, augmentation, simulation and sweep, post-processing.

    Prints the URL with a one-time access token; every request needs it (then a cookie).
    Files are read and written only inside --workdir.

    Example: sra studio examples/models/circuit_fig2.yaml --workdir .
    """
    try:
        import fastapi  # noqa: F401
        import uvicorn  # noqa: F401
    except ImportError:
        raise InputError("sra studio needs its extra: pip install 'sra-aug[studio]'") from None
    if not workdir.is_dir():
        raise InputError(f"--workdir {workdir}: no such folder")
    if not 0 < port < 65536:
        raise InputError(f"--port {port}: out of range 1..65535")
    from sra_aug.studio.server import serve

    serve(model, port, workdir, host)
