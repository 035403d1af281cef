"""On-disk compile cache: a second process compiling the same structure skips the compiler.

An entry is one JSON file named by a key made of the structure hash
(:func:`~sra_aug.sim.flatten.structure_hash`), the package version and a fingerprint of the code
that decides the compiled result (size and modification time of every module of the package and
of the files defining the model's component equations), so an edited compiler or library never
reads an old entry. The file holds a header (format, version, key), the compile-time data of a
:class:`~sra_aug.sim.compile.Structure`, the generated source text and its code object
(:mod:`marshal`, as in a ``.pyc`` file: the key holds the interpreter's version), each with its
SHA-256; the functions are made by running that code object (compiling the source again would
cost a warm ``sra simulate`` of the vehicle 40 ms). No pickle: a file that is not valid JSON, has
another header, lacks a field or fails a checksum is ignored (and replaced after compiling).
Entries are written to a temporary file in the same directory and renamed into place, so
concurrent writers never leave a partial file (the last rename wins; both wrote the same).

Where: ``$SRA_CACHE_DIR``, else ``$XDG_CACHE_HOME/sra``, else ``~/.cache/sra``. The cache is
used where ``$SRA_CACHE`` is ``on`` (the ``sra`` command sets it unless it is set, so its
worker processes use it too; ``SRA_CACHE=off sra ...`` disables it); a program that calls the
library compiles in memory only unless it sets the variable. The compiler stages for
``--emit`` are not stored (a loaded structure rebuilds them on demand).

:func:`read_entry` and :func:`write_entry` are the file handling of every kind of entry (the
band order of :mod:`sra_aug.sim.band_order` is the other one): a header of format, version and
key checked on reading, an atomic write, a failure to write ignored.
"""

from __future__ import annotations

import base64
import dataclasses
import hashlib
import json
import marshal
import os
import sys
from functools import lru_cache
from pathlib import Path

import numpy as np

FORMAT = "sra-compile-cache"
FORMAT_VERSION = 2
_INT_ARRAYS = ("affine_rows", "affine_cols", "rest_rows", "jac_rows", "jac_cols")
#: Structure fields that are not stored as they are: rebuilt (functions, stages) or converted
_NOT_PLAIN = ("fns", "stages", "sparsity", "code") + _INT_ARRAYS


def directory() -> Path | None:
    """The cache directory, or None where the cache is not in use."""
    if os.environ.get("SRA_CACHE", "").lower() not in ("1", "on", "yes", "true"):
        return None
    given = os.environ.get("SRA_CACHE_DIR")
    if given:
        return Path(given)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "sra"


def key(structure_hash: str, model) -> str:
    """The entry's key: structure hash, package version, code fingerprint."""
    from sra_aug import __version__

    files = sorted({f.__code__.co_filename for c in model.components.values() for f in c.type.equation_fns})
    h = hashlib.sha256()
    h.update(f"{FORMAT_VERSION}\x1f{__version__}\x1f{sys.version}\x1f{structure_hash}\x1f{_package_print()}".encode())
    for name in files:
        h.update(_stat_print(name).encode())
    return h.hexdigest()[:40]


@lru_cache(maxsize=1)
def _package_print() -> str:
    """Size and modification time of every module of the package (os.walk: a third of the
    time of pathlib's rglob, which is part of every warm run)."""
    root = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    names = [os.path.join(d, f) for d, _, files in os.walk(root) for f in files if f.endswith(".py")]
    return "\x1e".join(_stat_print(name) for name in sorted(names))


def _stat_print(name: str) -> str:
    try:
        s = os.stat(name)
    except OSError:
        return f"{name}:missing"
    return f"{name}:{s.st_size}:{s.st_mtime_ns}"


def _plain_fields(cls) -> list[str]:
    return [f.name for f in dataclasses.fields(cls) if f.name not in _NOT_PLAIN]


def load(k: str, cls) -> dict | None:
    """The stored fields of entry ``k`` for the dataclass ``cls`` (arrays restored), or None
    (missing, corrupt, another format, a field missing)."""
    plain = _plain_fields(cls)
    data = read_entry(k, FORMAT, FORMAT_VERSION)
    if data is None:
        return None
    try:
        fields = data["fields"]
        code = base64.b64decode(fields["code"], validate=True)
        if (hashlib.sha256(fields["source"].encode()).hexdigest() != data["source_sha256"]
                or hashlib.sha256(code).hexdigest() != data["code_sha256"]):
            return None
        out = {n: fields[n] for n in plain}
        for n in _INT_ARRAYS:
            out[n] = np.asarray(fields[n], dtype=int).reshape(-1)
        out["sparsity"] = _sparse(fields["sparsity"])
        out["code"] = marshal.loads(code)
        return out
    except (ValueError, KeyError, TypeError, AttributeError, EOFError):  # any damage: not an entry
        return None


def store(k: str, st) -> None:
    """Write the structure ``st`` as entry ``k`` (atomically; a failure to write is no error)."""
    if directory() is None:
        return
    fields = {n: getattr(st, n) for n in _plain_fields(type(st))}
    for n in _INT_ARRAYS:
        fields[n] = np.asarray(getattr(st, n)).tolist()
    sp = st.sparsity
    fields["sparsity"] = None if sp is None else {"shape": list(sp.shape), "indptr": sp.indptr.tolist(),
                                                   "indices": sp.indices.tolist()}
    code = marshal.dumps(st.code)
    fields["code"] = base64.b64encode(code).decode("ascii")
    write_entry(k, FORMAT, FORMAT_VERSION, {"source_sha256": hashlib.sha256(st.source.encode()).hexdigest(),
                                            "code_sha256": hashlib.sha256(code).hexdigest(), "fields": fields})


def read_entry(k: str, fmt: str, version: int) -> dict | None:
    """The JSON object of entry ``k`` in the cache directory where its header names format
    ``fmt``, ``version`` and key ``k``; None where the cache is off, the file is missing,
    unreadable or not such an object."""
    d = directory()
    if d is None:
        return None
    try:
        data = json.loads((d / f"{k}.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if isinstance(data, dict) and data.get("format") == fmt and data.get("version") == version and data.get("key") == k:
        return data
    return None


def write_entry(k: str, fmt: str, version: int, body: dict) -> None:
    """Write entry ``k`` (its header and ``body``) atomically; where the cache is off, or the file
    cannot be written (a folder that cannot be made or written to, a file in its place), nothing."""
    from sra_aug.atomic import atomic_write_text
    from sra_aug.errors import SraError

    d = directory()
    if d is None:
        return
    try:
        atomic_write_text(d / f"{k}.json", json.dumps({"format": fmt, "version": version, "key": k, **body},
                                                      separators=(",", ":")))
    except (OSError, SraError):  # atomic_write_text reports an OS error as a located InputError
        pass


def _sparse(spec):
    if spec is None:
        return None
    from scipy.sparse import csr_matrix

    indices = np.asarray(spec["indices"], dtype=int)
    return csr_matrix((np.ones(indices.size, dtype=bool), indices, np.asarray(spec["indptr"], dtype=int)),
                      shape=tuple(spec["shape"]))
