"""Start the studio: a token, the app, uvicorn on 127.0.0.1 (or a given host, with a warning)."""

from __future__ import annotations

import sys
from pathlib import Path


def serve(model: str | None, port: int, workdir: Path, host: str = "127.0.0.1") -> None:
    """Serve the studio until interrupted; prints the URL with its one-time token."""
    import uvicorn

    from sra_aug.studio.app import create_app
    from sra_aug.studio.security import new_token

    token = new_token()
    app = create_app(workdir, token, model)
    if host not in ("127.0.0.1", "localhost", "::1"):
        print(f"warning: the studio listens on {host}: anyone who can reach it and has the token can read and "
              f"write files in {workdir}", file=sys.stderr)
    shown = "127.0.0.1" if host in ("0.0.0.0", "::") else host
    print(f"sra studio: work folder {workdir.resolve()}", file=sys.stderr)
    print(f"open  http://{shown}:{port}/?token={token}", flush=True)
    uvicorn.run(app, host=host, port=port, log_level="warning")
