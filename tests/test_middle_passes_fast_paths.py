"""The middle passes' shortcuts give what their general paths give (issue 18, branch shapes5).

- ``structure._without_reduction``: a system whose highest derivatives match every equation, with
  as many variables as equations, analysed by one matching instead of the regularity check,
  Pantelides' matching and the final one; compared with the general path (the shortcut off) on
  every example, the MSL test models (five of which need index reduction: the shortcut declines
  them) and a chain.
"""

from __future__ import annotations

import glob
import sys
from pathlib import Path

import pytest

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.sim import structure
from sra_aug.sim.build import analyse_model

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
from bench_chain import chain_model  # noqa: E402

MODELS = sorted(glob.glob(str(ROOT / "examples/models/*.yaml")) + glob.glob(str(ROOT / "tests/data/msl/*.yaml"))
                + glob.glob(str(ROOT / "tests/data/msl/mechanics/*.yaml")))


@pytest.fixture(scope="module")
def analyses():
    out = {Path(p).name: analyse_model(resolve(load(p)), None) for p in MODELS}
    out["chain"] = analyse_model(chain_model(40), None)
    return out


def _fields(s: structure.IndexOneSystem) -> tuple:
    return (s.equations, s.origins, s.unknowns, s.match, s.states, s.dummies, s.differentiated)


def test_a_system_without_index_reduction_is_analysed_as_the_general_path_does(analyses, monkeypatch):
    cases = [(a.aliases.equations, a.aliases.origins, a.flat.is_parameter) for a in analyses.values()]
    fast = [structure.analyse(e, o, p, repr) for e, o, p in cases]
    direct = [structure._without_reduction(list(e), list(o), *_incidence(e, p)) is not None for e, o, p in cases]
    monkeypatch.setattr(structure, "_without_reduction", lambda *args: None)
    general = [structure.analyse(e, o, p, repr) for e, o, p in cases]
    for name, f, g in zip(analyses, fast, general):
        # the very nodes (hash-consed: identity), in the same order
        assert len(f.equations) == len(g.equations) and all(x is y for x, y in zip(f.equations, g.equations)), name
        assert _fields(f) == _fields(g), name
    assert sum(direct) >= 15 and direct[-1]
    # a model needing index reduction goes the general way
    reduced = [ok for ok, g in zip(direct, general) if g.differentiated]
    assert len(reduced) >= 4 and not any(reduced)


def _incidence(equations, is_parameter) -> tuple:
    """analyse's incidence lists and highest derivatives, computed here the plain way."""
    incid, hmax = [], {}
    for e in equations:
        vs = sorted((s for s in ex.free_symbols(e) if s is not ex.TIME and not is_parameter(s)), key=lambda s: s.args)
        incid.append(vs)
        for s in vs:
            hmax[s.args[0]] = max(hmax.get(s.args[0], 0), s.args[1])
    return incid, hmax


def test_a_singular_system_keeps_its_error():
    """Fewer equations than variables: the shortcut declines and the regularity check reports."""
    x, y = ex.sym("x"), ex.sym("y")
    with pytest.raises(ModelStructureError, match="under-determined"):
        structure.analyse([ex.add(x, y)], ["eq1"], lambda s: False, repr)
    assert structure._without_reduction([ex.add(x, y)], ["eq1"], [[x, y]], {"x": 0, "y": 0}) is None
