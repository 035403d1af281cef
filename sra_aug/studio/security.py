"""What keeps the studio local and confined: the access token, work-folder paths and uploads.

The server is reachable by anything on the machine that can open a socket, so every request needs
the one-time token printed with the URL (as Jupyter does): in the query (``?token=``, first visit),
then in an HTTP-only same-site cookie. Tokens are compared in constant time (:func:`hmac.compare_digest`).
Every file the studio reads or writes is resolved (symlinks followed) and must lie inside the work
folder; uploads are size-limited and parsed by the same loaders as files on disk before they are kept.
"""

from __future__ import annotations

import hmac
import re
import secrets
from pathlib import Path

from sra_aug.errors import InputError
from sra_aug.netlist.model import SourcePos

COOKIE = "sra_studio_token"
#: Largest model upload (bytes); models of thousands of components stay far below it.
MAX_UPLOAD = 4 * 1024 * 1024
#: Largest request body: an upload and its multipart framing; refused before it is read.
MAX_BODY = MAX_UPLOAD + 64 * 1024
MODEL_SUFFIXES = (".yaml", ".yml", ".xml", ".ssd", ".ssp", ".mo")
_SAFE_NAME = re.compile(r"[^A-Za-z0-9._-]")


def new_token() -> str:
    """A fresh URL-safe token with 192 bits of randomness."""
    return secrets.token_urlsafe(24)


def token_ok(given: str | None, token: str) -> bool:
    """Whether ``given`` is the token (constant time; a missing one is refused)."""
    return given is not None and hmac.compare_digest(given.encode(), token.encode())


def body_refusal(method: str, headers) -> str | None:
    """Why a request body is refused before it is read (too large, or of unknown length), or None."""
    if method not in ("POST", "PUT", "PATCH"):
        return None
    length = headers.get("content-length")
    if length is None:
        return None if "chunked" not in headers.get("transfer-encoding", "") else "a body needs a Content-Length"
    if not length.isdigit() or int(length) > MAX_BODY:
        return f"a request body is at most {MAX_BODY} bytes"
    return None


def inside(workdir: Path, name: str | Path) -> Path:
    """``name`` (relative to the work folder, or absolute) resolved, refused unless inside ``workdir``.

    Resolving follows symlinks, so a link inside the folder that points out of it is refused too.
    """
    root = workdir.resolve()
    text = str(name).strip()
    if not text or "\x00" in text:
        raise InputError("no file name given")
    path = (root / text).resolve()
    if path != root and not path.is_relative_to(root):
        raise InputError(f"{text}: outside the work folder {root}")
    return path


def existing(workdir: Path, name: str | Path) -> Path:
    """An existing file inside the work folder (see :func:`inside`)."""
    path = inside(workdir, name)
    if not path.is_file():
        raise InputError(f"{name}: no such file in the work folder")
    return path


def safe_name(filename: str) -> str:
    """An upload's file name reduced to its last part and to letters, digits, '.', '_' and '-'."""
    base = _SAFE_NAME.sub("_", Path(filename.replace("\\", "/")).name).lstrip(".")
    if not base:
        raise InputError(f"upload name {filename!r} has no usable characters")
    return base


def check_upload(filename: str, data: bytes) -> tuple[str, object]:
    """Validate an uploaded model: name, size, then a parse by the model loader. Returns (name, netlist)."""
    from sra_aug.netlist.io import format_of, loads

    name = safe_name(filename)
    if not name.lower().endswith(MODEL_SUFFIXES):
        raise InputError(f"{name}: a model is {', '.join(MODEL_SUFFIXES)}")
    if len(data) > MAX_UPLOAD:
        raise InputError(f"upload larger than {MAX_UPLOAD} bytes", SourcePos(file=name, line=1, col=1))
    netlist = loads(data, format_of(name), name)
    return name, netlist
