"""Third-party packages imported with stand-ins for modules they name but sra's use never calls.

Some packages import a heavy module at load and use it only on a path sra does not take:
scikit-sundae's extension modules take ``scipy.sparse`` and ``scipy.optimize._numdiff`` (for
sparse patterns; :mod:`sra_aug.sim.sundae_import`), pydantic's plugin loader takes
``importlib.metadata`` (to scan entry points, which ``PYDANTIC_DISABLE_PLUGINS`` skips:
:func:`pydantic_plugin_loader`). :func:`imported_with_stand_ins` imports such a package with a
:class:`StandIn` registered in ``sys.modules`` for each named module not loaded yet, for the
duration of that one import. A stand-in answers every (non-dunder) name the real module has by
importing the real module at that first use, or by an attribute set on it (a function that
imports the real one when called); it leaves ``sys.modules`` and its package's attributes as
soon as the import returns (or at its first forwarded use), so every later import gets the real,
complete module. Nothing ever receives a wrong object: anything that imports the module inside
the window gets the real attributes through the forwarding. Where anything about the import
fails, it is done again plainly.
"""

from __future__ import annotations

import importlib
import sys
import types


class StandIn(types.ModuleType):
    """A module while a package loads: for any (non-dunder) name not set on it, the real
    module's attribute."""

    def __getattr__(self, name: str):
        if name.startswith("__"):  # the import system probes __path__, __spec__, ...: a plain module has none
            raise AttributeError(name)
        return getattr(real(self.__name__), name)


def real(module: str) -> types.ModuleType:
    """The real module (its stand-in, if still registered, removed first)."""
    found = sys.modules.get(module)
    if isinstance(found, StandIn):
        _withdraw(module, found)
    return importlib.import_module(module)


def _withdraw(module: str, stand_in: StandIn) -> None:
    """Remove ``stand_in`` from ``sys.modules`` and from its parent package's attributes."""
    if sys.modules.get(module) is stand_in:
        del sys.modules[module]
    parent, _, name = module.rpartition(".")
    package = sys.modules.get(parent)
    # vars(), not getattr: a package's module __getattr__ (scipy's) would import the real submodule
    if package is not None and vars(package).get(name) is stand_in:
        delattr(package, name)


def imported_with_stand_ins(target: str, stand_ins: dict[str, StandIn]) -> types.ModuleType:
    """Module ``target`` imported with ``stand_ins`` (module name -> stand-in) registered for
    those of the modules not loaded yet."""
    placed = {m: s for m, s in stand_ins.items() if m not in sys.modules}
    sys.modules.update(placed)
    try:
        return importlib.import_module(target)
    except Exception:  # noqa: BLE001 - whatever went wrong, the plain import below decides
        pass
    finally:
        for module, stand_in in placed.items():
            _withdraw(module, stand_in)
    return importlib.import_module(target)


METADATA = "importlib.metadata"
PLUGIN_LOADER = "pydantic.plugin._loader"


def entry_points(*args, **kwargs):
    """``importlib.metadata.entry_points``, imported at the first call (pydantic's plugin scan
    where plugins are not disabled)."""
    return real(METADATA).entry_points(*args, **kwargs)


def pydantic_plugin_loader() -> None:
    """Load pydantic's plugin loader without ``importlib.metadata`` (16 ms of CPU time, and
    ``email``, ``zipfile``, ``csv`` with it), before pydantic builds its first validator: the
    ``sra`` command disables plugins, so the loader never scans entry points."""
    if PLUGIN_LOADER in sys.modules or METADATA in sys.modules:
        return
    stand_in = StandIn(METADATA, "Stand-in for importlib.metadata while pydantic's plugin loader loads "
                                 "(sra_aug.import_window).")
    stand_in.entry_points = entry_points
    imported_with_stand_ins(PLUGIN_LOADER, {METADATA: stand_in})
