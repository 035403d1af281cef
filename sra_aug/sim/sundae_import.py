"""scikit-sundae's CVODE imported without loading :mod:`scipy.optimize` and :mod:`scipy.sparse`.

scikit-sundae's extension modules (``_cy_cvode``, and ``_cy_ida``, which its package imports
first) run ``from scipy import sparse as sp`` and ``from scipy.optimize._numdiff import
group_columns`` when they load. They use them only when a solver is built with a ``sparsity``
pattern (to convert it, and to group the columns of their own sparse difference quotients), yet
importing any submodule of ``scipy.optimize`` runs its package ``__init__`` (linprog, shgo,
scipy.linalg, scipy.special, scipy.fft, ...): 0.3 s of CPU time of every process that runs
CVODE, and ``scipy.sparse`` loads scipy's array-API layer (numpy.f2py, numpy.testing, numpy.ma,
...): another 0.1-0.2 s. A band or dense CVODE run needs neither.

:func:`cvode` imports ``sksundae.cvode`` with a stand-in registered as each of those modules
that is not loaded yet, for the duration of that import only. The ``_numdiff`` stand-in's
``group_columns`` calls the real one (importing it at its first call); any other name asked of a
stand-in imports the real module and answers from it. A stand-in leaves ``sys.modules`` as soon
as scikit-sundae is loaded (or on its first forwarded use, if sooner), so every later import
gets the real, complete package. Where ``scipy.optimize`` is already loaded, or anything about
the import fails, scikit-sundae is imported plainly.
"""

from __future__ import annotations

import importlib
import sys
import types

#: the module scikit-sundae takes ``group_columns`` from
NUMDIFF = "scipy.optimize._numdiff"
#: the module scikit-sundae binds as ``sp``
SPARSE = "scipy.sparse"


class _StandIn(types.ModuleType):
    """A module of scipy while scikit-sundae loads: for any (non-dunder) name not set on it, the
    real module's attribute."""

    def __getattr__(self, name: str):
        if name.startswith("__"):  # the import system probes __path__, __spec__, ...: a plain module has none
            raise AttributeError(name)
        return getattr(_real(self.__name__), name)


def _real(module: str) -> types.ModuleType:
    """The real module (its stand-in, if still registered, removed first)."""
    if isinstance(sys.modules.get(module), _StandIn):
        _withdraw(module, sys.modules[module])
    return importlib.import_module(module)


def _withdraw(module: str, stand_in: _StandIn) -> None:
    """Remove ``stand_in`` from ``sys.modules`` and from its parent package's attributes."""
    if sys.modules.get(module) is stand_in:
        del sys.modules[module]
    parent, _, name = module.rpartition(".")
    package = sys.modules.get(parent)
    # vars(), not getattr: scipy's module __getattr__ would import the real submodule
    if package is not None and vars(package).get(name) is stand_in:
        delattr(package, name)


def group_columns(*args, **kwargs):
    """scipy's ``group_columns``, imported at the first call (scikit-sundae's sparse difference
    quotients)."""
    return _real(NUMDIFF).group_columns(*args, **kwargs)


def cvode() -> types.ModuleType:
    """The ``sksundae.cvode`` module (ImportError where scikit-sundae is not installed)."""
    if "sksundae.cvode" in sys.modules or "scipy.optimize" in sys.modules or NUMDIFF in sys.modules:
        return importlib.import_module("sksundae.cvode")
    stand_ins = {NUMDIFF: _StandIn(NUMDIFF, "Stand-in for scipy.optimize._numdiff while scikit-sundae loads "
                                            "(sra_aug.sim.sundae_import).")}
    stand_ins[NUMDIFF].group_columns = group_columns
    if SPARSE not in sys.modules:
        stand_ins[SPARSE] = _StandIn(SPARSE, "Stand-in for scipy.sparse while scikit-sundae loads "
                                             "(sra_aug.sim.sundae_import).")
    sys.modules.update(stand_ins)
    try:
        return importlib.import_module("sksundae.cvode")
    except Exception:  # noqa: BLE001 - whatever went wrong, the plain import below decides
        pass
    finally:
        for module, stand_in in stand_ins.items():
            _withdraw(module, stand_in)
    return importlib.import_module("sksundae.cvode")
