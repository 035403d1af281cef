"""compile_model: resolved model -> CompiledModel, through the caches of compiled structures.

The compiled structure depends only on the model's structure (types, structural parameters,
connections), so it is cached by :func:`~sra_aug.sim.flatten.structure_hash` (in the process
and on disk); parameter and start values are runtime inputs (the ``p`` vector) of the generated
functions. The compiler itself (flatten, aliases, index reduction, BLT, code:
:mod:`sra_aug.sim.build`) is imported on a miss of both caches only: a run whose structure is
on disk loads none of its passes (about 10 ms of every warm process).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from types import CodeType

import numpy as np

from sra_aug.errors import ModelStructureError, SourcePos
from sra_aug.gcpause import paused_gc
from sra_aug.netlist.resolved import ResolvedModel
from sra_aug.sim import cache as disk
from sra_aug.sim import runtime
from sra_aug.sim.flatten import RuntimeValues, runtime_values, structure_hash
from sra_aug.sim.solve import OverSpecified



@dataclass
class Structure:
    """Everything compile-time about a model: names, stages for --emit, generated functions."""

    hash: str
    states: list[str]
    param_names: list[str]
    start_params: dict[str, str]
    table_names: list[str]
    output_names: list[str]
    relations: list[str]
    rel_ops: list[str]
    time_relations: list[int]
    state_relations: list[int]
    stages: dict  # stage name -> callable returning its text (built on demand: --emit only)
    source: str
    code: CodeType  # the source compiled once: the disk cache keeps it
    fns: dict  # the generated functions by name
    n_newton: int
    newton_info: list[str]
    newton_start_params: list[list[str]]
    affine_rows: np.ndarray
    affine_cols: np.ndarray
    rest_rows: np.ndarray
    jac_rows: np.ndarray
    jac_cols: np.ndarray
    analytic_jac: bool
    sparsity: object
    state_owner: list[str]
    stats: dict = field(default_factory=dict)
    init_names: list[str] = field(default_factory=list)  # given inits that are initial equations
    init_free: list[int] = field(default_factory=list)  # states without a given init of their own
    reinit_relations: list[int] = field(default_factory=list)  # reinit j acts where relation k turns true
    reinit_states: list[int] = field(default_factory=list)  # ... on state x[i], to the value fns["reinits"][j]
    reinit_messages: list[str] = field(default_factory=list)  # a halt's (state -1: stop where its value > 0)
    linear_sizes: list[int] = field(default_factory=list)  # constant linear blocks, inverted per parameter set
    linear_info: list[str] = field(default_factory=list)  # their unknowns | equations (for messages)
    source_params: list[int] = field(default_factory=list)  # magnitudes that homotopy steps from 0 (solve.py)


_CACHE: dict[str, Structure] = {}


def cache_info() -> dict:
    return {"entries": len(_CACHE)}


def clear_cache() -> None:
    _CACHE.clear()


def compile_model(model, outputs: list[str] | None = None):
    """Compile a ResolvedModel (a netlist is resolved first, by its caller: :func:`sra_aug.netlist.resolve.resolve`
    or, for a scenario, :func:`sra_aug.scenario.prepare.prepare`); the structure is cached."""
    from sra_aug.sim.model import CompiledModel

    if not isinstance(model, ResolvedModel):
        raise TypeError(f"compile_model takes a ResolvedModel, not a {type(model).__name__}: resolve it first")
    h = structure_hash(model, outputs)
    values = runtime_values(model, strict=False)  # also the compiler's, where it runs
    st = _CACHE.get(h)
    hit = st is not None
    if st is None:
        k = disk.key(h, model)
        st = _from_disk(k, model, outputs, h)
        hit = st is not None
        if st is None:
            st = _build(model, outputs, h, values)
            disk.store(k, st)
        _CACHE[h] = st
    flat_values = _values(values)
    return CompiledModel(st, model, flat_values, cache_hit=hit)


def _build(model, outputs, h: str, values=None) -> Structure:
    from sra_aug.sim.build import build_structure

    # the compiler allocates many small long-lived nodes: cyclic GC passes over them are pure cost
    try:
        with paused_gc():
            return build_structure(model, outputs, h, values)
    except ModelStructureError as err:
        raise located(err, model) from None


def _from_disk(k: str, model, outputs, h: str) -> Structure | None:
    """The structure stored under key k, its functions rebuilt from the stored source; its
    compiler stages (for --emit) are rebuilt from the model when first asked for."""
    fields = disk.load(k, Structure)
    if fields is None:
        return None
    try:
        fns = generated_functions(fields["code"])
    except (KeyError, ValueError, TypeError):
        return None
    built: list[Structure] = []

    def stage(name: str):
        def text() -> str:
            if not built:
                built.append(_build(model, outputs, h))
            return built[0].stages[name]()
        return text

    fields["stats"] = {**fields["stats"], "disk_cache": 1}
    return Structure(**fields, fns=fns, stages={n: stage(n) for n in ("flat", "alias", "blt")})


_FUNCTIONS = ("outputs", "crossings", "init_residuals", "reinits", "time_events", "initial", "guesses",
              "linear_matrices", "affine", "rest", "jac_rest", "hoisted")


def generated_functions(code: CodeType) -> dict:
    """The generated functions of ``code`` by name (our own generated source compiled, never
    model text)."""
    ns = runtime.namespace()
    exec(code, ns)
    return {k: ns[k] for k in _FUNCTIONS}


_NAMED = re.compile(r"component '([^']+)'")
#: port references in "node A.p, B.n" and "port C1.n": their components are involved too
_REFS = re.compile(r"\b(?:node|port) ((?:[\w.\[\]]+\.\w+)(?:, [\w.\[\]]+\.\w+)*)")


def located(err: ModelStructureError, model: ResolvedModel) -> ModelStructureError:
    """The error with the components it names and their file positions, positioned at the first.

    The compiler's messages name components as ``component 'X'`` (followed here by ``at
    file:line:col``) and nodes and ports by port references (their components are listed with
    their positions at the end). Positions are looked up here, at the error, not for every model."""
    named = _NAMED.findall(err.message)
    refs = [ref.rsplit(".", 1)[0] for m in _REFS.findall(err.message) for ref in m.split(", ")]
    where = {n: model.position(n) for n in dict.fromkeys(named + refs)}
    where = {n: pos for n, pos in where.items() if pos is not None}
    if not where:
        return err
    text = _NAMED.sub(lambda m: f"{m.group(0)} at {where[m.group(1)]}" if m.group(1) in where else m.group(0), err.message)
    return ModelStructureError(_involved(text, {n: pos for n, pos in where.items() if n not in named}),
                               err.pos or next(iter(where.values())))


def located_variables(err: OverSpecified, model: ResolvedModel) -> OverSpecified:
    """``err`` (about model variables such as ``vehicle.v``, not positioned) with their
    components and file positions listed, positioned at the first: what :func:`located` does
    for a structural error, for an error found at run time."""
    where: dict[str, SourcePos] = {}
    for name in err.variables:
        parts = name.split(".")
        # the component is the longest prefix with a position (a variable may be a port's: hub.flange_a.phi)
        found = next(((c, pos) for k in range(len(parts) - 1, 0, -1)
                      if (pos := model.position(c := ".".join(parts[:k]))) is not None), None)
        if found is not None:
            where.setdefault(*found)
    if err.pos is not None or not where:
        return err
    return OverSpecified(_involved(err.message, where), err.variables, next(iter(where.values())))


def _involved(text: str, where: dict[str, SourcePos]) -> str:
    """``text`` followed by the components in ``where`` with their positions."""
    return text + ("; components involved: " + ", ".join(f"'{n}' at {pos}" for n, pos in where.items()) if where else "")


def _values(v: RuntimeValues) -> dict[str, object]:
    """Runtime values by name: parameters, tables and '<var>.start' start values (those flatten collects)."""
    values = {**v.params, **v.tables}
    values.update(zip([name + ".start" for name in v.starts], v.starts.values()))  # no dict in between
    return values


