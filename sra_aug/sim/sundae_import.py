"""scikit-sundae's CVODE imported without loading all of :mod:`scipy.optimize`.

scikit-sundae's extension modules (``_cy_cvode``, and ``_cy_ida``, which its package imports
first) run ``from scipy.optimize._numdiff import group_columns`` when they load. They call it only
when a solver is built with a ``sparsity`` pattern (to group the columns of their own sparse
difference quotients), yet importing any submodule of ``scipy.optimize`` runs its package
``__init__`` (linprog, shgo, scipy.linalg, scipy.special, scipy.fft, ...): 0.3 s of CPU time of
every process that runs CVODE, more than sra's own work in a warm ``sra simulate``.

:func:`cvode` imports ``sksundae.cvode`` with a stand-in registered as
``scipy.optimize._numdiff`` for the duration of that import only. The stand-in's
``group_columns`` calls the real one (importing it at its first call); any other name asked of
the stand-in imports the real module and answers from it. The stand-in leaves ``sys.modules``
as soon as scikit-sundae is loaded (or on its first forwarded use, if sooner), so every later
``import scipy.optimize`` gets the real, complete package. Where ``scipy.optimize`` is already
loaded, or anything about the import fails, scikit-sundae is imported plainly.
"""

from __future__ import annotations

import importlib
import sys
import types

#: the module scikit-sundae takes ``group_columns`` from
NUMDIFF = "scipy.optimize._numdiff"


class _StandIn(types.ModuleType):
    """``scipy.optimize._numdiff`` while scikit-sundae loads: ``group_columns`` and, for any other
    (non-dunder) name, the real module's attribute."""

    def __getattr__(self, name: str):
        if name.startswith("__"):  # the import system probes __path__, __spec__, ...: a plain module has none
            raise AttributeError(name)
        return getattr(_real(), name)


def _real() -> types.ModuleType:
    """The real ``scipy.optimize._numdiff`` (the stand-in, if still registered, removed first)."""
    if isinstance(sys.modules.get(NUMDIFF), _StandIn):
        sys.modules.pop(NUMDIFF, None)
    return importlib.import_module(NUMDIFF)


def group_columns(*args, **kwargs):
    """scipy's ``group_columns``, imported at the first call (scikit-sundae's sparse difference
    quotients)."""
    return _real().group_columns(*args, **kwargs)


def cvode() -> types.ModuleType:
    """The ``sksundae.cvode`` module (ImportError where scikit-sundae is not installed)."""
    if "sksundae.cvode" in sys.modules or "scipy.optimize" in sys.modules or NUMDIFF in sys.modules:
        return importlib.import_module("sksundae.cvode")
    stand_in = _StandIn(NUMDIFF, "Stand-in for scipy.optimize._numdiff while scikit-sundae loads "
                                 "(sra_aug.sim.sundae_import).")
    stand_in.group_columns = group_columns
    sys.modules[NUMDIFF] = stand_in
    try:
        return importlib.import_module("sksundae.cvode")
    except Exception:  # noqa: BLE001 - whatever went wrong, the plain import below decides
        pass
    finally:
        if sys.modules.get(NUMDIFF) is stand_in:
            del sys.modules[NUMDIFF]
    return importlib.import_module("sksundae.cvode")
