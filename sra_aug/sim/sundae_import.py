"""scikit-sundae's CVODE imported without loading :mod:`scipy.optimize` and :mod:`scipy.sparse`.

scikit-sundae's extension modules (``_cy_cvode``, and ``_cy_ida``, which its package imports
first) run ``from scipy import sparse as sp`` and ``from scipy.optimize._numdiff import
group_columns`` when they load. They use them only when a solver is built with a ``sparsity``
pattern (to convert it, and to group the columns of their own sparse difference quotients), yet
importing any submodule of ``scipy.optimize`` runs its package ``__init__`` (linprog, shgo,
scipy.linalg, scipy.special, scipy.fft, ...): 0.3 s of CPU time of every process that runs
CVODE, and ``scipy.sparse`` loads scipy's array-API layer (numpy.f2py, numpy.testing, numpy.ma,
...): another 0.1-0.2 s. A band or dense CVODE run needs neither.

:func:`cvode` imports ``sksundae.cvode`` with a stand-in for each of those modules that is not
loaded yet (:mod:`sra_aug.import_window`); the ``_numdiff`` stand-in's ``group_columns`` calls the
real one (importing it at its first call). Where ``scipy.optimize`` is already loaded,
scikit-sundae is imported plainly.
"""

from __future__ import annotations

import importlib
import sys
import types

from sra_aug.import_window import StandIn, imported_with_stand_ins, real

#: the module scikit-sundae takes ``group_columns`` from
NUMDIFF = "scipy.optimize._numdiff"
#: the module scikit-sundae binds as ``sp``
SPARSE = "scipy.sparse"


def group_columns(*args, **kwargs):
    """scipy's ``group_columns``, imported at the first call (scikit-sundae's sparse difference
    quotients)."""
    return real(NUMDIFF).group_columns(*args, **kwargs)


def cvode() -> types.ModuleType:
    """The ``sksundae.cvode`` module (ImportError where scikit-sundae is not installed)."""
    if "sksundae.cvode" in sys.modules or "scipy.optimize" in sys.modules or NUMDIFF in sys.modules:
        return importlib.import_module("sksundae.cvode")
    numdiff = StandIn(NUMDIFF, "Stand-in for scipy.optimize._numdiff while scikit-sundae loads "
                               "(sra_aug.sim.sundae_import).")
    numdiff.group_columns = group_columns
    sparse = StandIn(SPARSE, "Stand-in for scipy.sparse while scikit-sundae loads (sra_aug.sim.sundae_import).")
    return imported_with_stand_ins("sksundae.cvode", {NUMDIFF: numdiff, SPARSE: sparse})
