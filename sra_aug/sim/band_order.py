"""Reverse Cuthill-McKee orders of Jacobian patterns, kept in the compile cache.

CVODE's states are renumbered by reverse Cuthill-McKee (:mod:`sra_aug.sim.sundials`) to make the
Jacobian a narrow band. scipy's :func:`scipy.sparse.csgraph.reverse_cuthill_mckee` computes it,
but importing ``scipy.sparse.csgraph`` loads ``scipy.sparse.linalg`` and ``scipy.linalg``:
about 0.1 s of CPU time in a warm ``sra simulate`` of the vehicle, where nothing else needs
them. The order is a function of the pattern's canonical CSR arrays alone (and of scipy's and
numpy's code), given here as numpy arrays (no scipy matrix is made unless it is computed), so where the compile cache is on (:func:`sra_aug.sim.cache.directory`) it is kept as an
entry keyed by the SHA-256 of those arrays and the two versions; a later run of the same
pattern reads it instead of importing csgraph. An entry is used only where it holds a
permutation of the pattern's rows; anything else is recomputed and rewritten.
"""

from __future__ import annotations

import hashlib

import numpy as np

from sra_aug.sim import cache

FORMAT = "sra-band-order"
FORMAT_VERSION = 1


def reverse_cuthill_mckee(indptr: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """scipy's reverse Cuthill-McKee permutation (``symmetric_mode=True``) of the symmetric
    pattern whose canonical CSR arrays are ``indptr`` and ``indices`` (each row's columns once,
    ascending), read from the cache where it holds this pattern's."""
    n = len(indptr) - 1
    k = _key(indptr, indices)
    entry = cache.read_entry(k, FORMAT, FORMAT_VERSION)
    if entry is not None:
        try:
            perm = np.asarray(entry["perm"], dtype=np.int64)
        except (KeyError, TypeError, ValueError):
            perm = None
        if perm is not None and perm.shape == (n,) and np.array_equal(np.sort(perm), np.arange(n)):
            return perm
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import reverse_cuthill_mckee as computed

    graph = csr_matrix((np.ones(len(indices)), indices, indptr), shape=(n, n))
    perm = np.asarray(computed(graph, symmetric_mode=True), dtype=np.int64)
    cache.write_entry(k, FORMAT, FORMAT_VERSION, {"perm": perm.tolist()})
    return perm


def _key(indptr: np.ndarray, indices: np.ndarray) -> str:
    """The entry's key: the pattern's CSR arrays, scipy's and numpy's versions (numpy's argsort
    orders nodes of equal degree)."""
    import scipy

    n = len(indptr) - 1
    h = hashlib.sha256()
    h.update(f"{FORMAT_VERSION}\x1f{scipy.__version__}\x1f{np.__version__}\x1fcsr\x1f{(n, n)}\x1fTrue\x1f".encode())
    for a in (indptr, indices):
        h.update(np.ascontiguousarray(a, dtype=np.int64).tobytes())
        h.update(b"\x1f")
    return "rcm-" + h.hexdigest()[:40]
