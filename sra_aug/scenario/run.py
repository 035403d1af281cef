"""Runs of scenarios: prepared (:mod:`sra_aug.scenario.prepare`), compiled (cached), simulated.

:func:`run` is the single function behind ``sra simulate``, ``sra check`` and every sweep
scenario; :func:`simulate_scenarios` integrates many scenarios of one netlist in batches
(:mod:`sra_aug.sim.batch`), grouped by compiled structure.
"""

from __future__ import annotations

from typing import Any

from sra_aug.netlist.model import Netlist
from sra_aug.scenario.prepare import ScenarioCache, family, intensity_slots, prepare
from sra_aug.sim.compile import compile_model
from sra_aug.sim.result import Result


def run(netlist: Netlist, overrides: dict[str, Any] | None = None, *, t_end: float | None = None,
        outputs: list[str] | None = None, cache: ScenarioCache | None = None, **settings: Any) -> Result:
    """Simulate ``netlist`` with ``overrides``; ``settings`` are those of
    :meth:`~sra_aug.sim.model.CompiledModel.simulate` (solver, rtol, atol, interval, init, ...);
    ``cache`` as for :func:`compiled_scenario` (a sweep keeps one for its netlist).

    Raises InputError for an unknown name or a bad value, SimulationError (with the partial
    result) when the solver fails.
    """
    compiled, params = compiled_scenario(netlist, overrides, cache)
    return compiled.simulate(params, t_end=t_end, outputs=outputs, **settings)


def compiled_scenario(netlist: Netlist, overrides: dict[str, Any] | None = None, cache: ScenarioCache | None = None):
    """(CompiledModel, runtime parameters in SI) of one scenario: what :func:`run` simulates.

    Scenarios whose compiled models share ``.structure`` can be integrated as one batch
    (:mod:`sra_aug.sim.batch`). ``cache`` (kept by the caller for many scenarios of one netlist)
    memoises resolving and compiling per prepared model, so that scenarios differing only in
    runtime values skip both."""
    resolved, params = prepare(netlist, overrides, cache)
    if cache is None:
        return compile_model(resolved), params
    found = cache.compiled.get(id(resolved))
    if found is None:
        found = cache.compiled[id(resolved)] = (resolved, compile_model(resolved))
    return found[1], params


def simulate_scenarios(netlist: Netlist, overrides_list: list[dict | None], *, t_end: float | None = None,
                       outputs: list[str] | None = None, chunk: int | None = None, mode: str = "auto",
                       cache: ScenarioCache | None = None, decisions: dict | None = None) -> list[Result]:
    """Results of many scenarios of one netlist (overrides as for :func:`run`).

    Scenarios are grouped by compiled structure (neutral elision makes a fault at intensity 0 a
    different structure than the same fault switched on) and by experiment settings; each group
    is integrated in batches of ``chunk`` (``mode`` and ``decisions`` as for
    :func:`~sra_aug.sim.batch.simulate_vectors`). ``cache`` as for :func:`compiled_scenario`:
    kept by a caller with many calls (a sweep's chunks) so that they share its models."""
    from sra_aug.sim.batch import simulate_vectors
    from sra_aug.sim.compile import located_variables
    from sra_aug.sim.solve import OverSpecified

    results: list[Result | None] = [None] * len(overrides_list)
    groups: dict[tuple, list[tuple]] = {}
    cache = ScenarioCache() if cache is None else cache
    for compiled, members in _families(netlist, [dict(ov or {}) for ov in overrides_list], cache):
        s = compiled.settings(t_end=t_end)
        if outputs:
            compiled.check_outputs(outputs)
        groups.setdefault((compiled.structure.hash, tuple(sorted(vars(s).items()))), []).extend(
            (i, compiled, s, vector) for i, vector in members)
    for members in groups.values():
        st, s = members[0][1].structure, members[0][2]
        try:
            runs = simulate_vectors(st, [m[3] for m in members], s, outputs, chunk, mode, decisions)
        except OverSpecified as err:  # named with its components' positions, as a single run does
            raise located_variables(err, members[0][1].model) from None
        for (i, *_), res in zip(members, runs):
            results[i] = res
    return results


def _families(netlist: Netlist, overrides_list: list[dict], cache: ScenarioCache):
    """(compiled model, [(index, (p vector, tables))]) of the scenarios: a family of scenarios that
    differ only in live fault intensities (:func:`~sra_aug.scenario.prepare.family`) is prepared
    once, its parameter vectors built as one array with the intensities in their slots; a
    scenario whose value its slot's bounds refuse, and every scenario of a family whose
    intensities are not lowered one to one, is prepared on its own (which reports its error)."""
    import numpy as np

    families: dict[tuple, list[tuple[int, dict]]] = {}
    for i, ov in enumerate(overrides_list):
        key, swept = family(netlist, ov)
        families.setdefault(key, []).append((i, swept))
    for members in families.values():
        first = members[0][0]
        compiled, params = compiled_scenario(netlist, overrides_list[first], cache)
        p0, tb = compiled.parameter_vector(params)
        slots = intensity_slots(netlist, compiled.model, params, members[0][1]) if members[0][1] else {}
        fast, alone = [], []
        for i, swept in members:
            ok = slots is not None and all(slot.parameter.check_bounds(swept[c]) is None for c, slot in slots.items())
            (fast if ok else alone).append((i, swept))
        P = np.repeat(p0[:, None], len(fast), axis=1)
        names = compiled.structure.param_names
        for column, slot in (slots or {}).items():
            P[names.index(slot.name)] = [swept[column] for _, swept in fast]
        yield compiled, [(i, (P[:, k], tb)) for k, (i, _) in enumerate(fast)]
        for i, _ in alone:
            single, params = compiled_scenario(netlist, overrides_list[i], cache)
            yield single, [(i, single.parameter_vector(params))]
