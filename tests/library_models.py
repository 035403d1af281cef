"""Test helpers for the component library: build resolved models from Python dicts, and
evaluate expressions numerically, independently of the compiler's code generator."""

from __future__ import annotations

import math

import numpy as np

from sra_aug import expr as ex
from sra_aug.library import registry
from sra_aug.netlist.resolved import ResolvedComponent, ResolvedExperiment, ResolvedModel


def build(components: dict, connections: list, t_end: float = 1.0, outputs=(), **experiment) -> ResolvedModel:
    """A ResolvedModel from ``{"R1": ("electrical.Resistor", {"R": 2.0}, {"v": 0.0}), ...}`` and
    connections as lists of ``"R1.p"`` strings (each list is one node).

    The params dict may hold structural values too; they are split off by the type's record.
    """
    reg = registry()
    comps = {}
    for name, spec in components.items():
        type_name, params, init = (tuple(spec) + ({}, {}))[:3]
        t = reg[type_name]
        values, structural = {}, {}
        for p in t.parameters:
            v = params.get(p.name, p.default)
            if p.structural:
                structural[p.name] = v
            elif p.kind == "table":
                values[p.name] = np.asarray(v, dtype=float)
            else:
                values[p.name] = float(v)
        unknown = set(params) - {p.name for p in t.parameters}
        assert not unknown, f"{name}: unknown parameters {unknown}"
        comps[name] = ResolvedComponent(name, t, values, structural, dict(init), frozenset(init))
    nodes = [[tuple(ref.split(".", 1)) for ref in node] for node in connections]
    exp = ResolvedExperiment(t_end=t_end, **experiment)
    return ResolvedModel("test", comps, nodes, list(outputs), exp)


def evaluate(e: ex.Expr, values: dict[str, float], tables: dict[str, np.ndarray] | None = None) -> float:
    """Value of e with symbols (and der symbols, as ``der(x)`` keys) taken from values."""
    tables = tables or {}
    memo: dict[ex.Expr, object] = {}
    for node in ex.topological([e]):
        k, a = node.kind, node.args
        if k == "const":
            v = a[0]
        elif k == "sym":
            v = values[ex.to_str(node)]
        elif k == "add":
            v = a[0] + sum(c * memo[t] for c, t in a[1])
        elif k == "mul":
            v = math.prod(memo[f] for f in a)
        elif k == "pow":
            v = memo[a[0]] ** memo[a[1]]
        elif k == "fn":
            try:  # both branches of an ifelse are evaluated, as in vectorised code
                v = {**ex._FN1, **ex._FN2}[a[0]](*(memo[x] for x in a[1]))
            except OverflowError:
                v = math.inf
        elif k == "rel":
            g = memo[a[1]]
            v = g > 0 or (a[0] == ">=" and g == 0)
        elif k == "bool":
            v = a[0]
        elif k == "and":
            v = memo[a[0]] and memo[a[1]]
        elif k == "or":
            v = memo[a[0]] or memo[a[1]]
        elif k == "not":
            v = not memo[a[0]]
        elif k == "if":
            v = memo[a[1]] if memo[a[0]] else memo[a[2]]
        elif k == "table":
            tab = tables[a[0]]
            v = float(np.interp(memo[a[1]], tab[:, 0], tab[:, 1]))
        else:
            raise TypeError(k)
        memo[node] = v
    return memo[e]


def _local(name: str) -> str:
    """The printed symbol of a local name of instance X: 'v' -> 'X.v', 'der(s)' -> 'der(X.s)'."""
    if name == "time":
        return name
    return "der(X." + name[4:] if name.startswith("der(") else "X." + name


def solve_local(type_name: str, known: dict[str, float], structural: dict | None = None,
                guess: dict[str, float] | None = None) -> dict[str, float]:
    """Solve one component's own equations for the symbols not in ``known`` (local names,
    derivatives as ``der(x)``); parameters take their defaults unless given in known."""
    from scipy.optimize import fsolve

    t = registry()[type_name]
    eqs = t.equations("X", structural)
    values = {f"X.{p.name}": float(p.default) for p in t.parameters if p.kind == "real"}
    values.update({_local(k): v for k, v in known.items()})
    names = sorted({ex.to_str(s) for e in eqs for s in ex.free_symbols(e) if s is not ex.TIME} - set(values))
    assert len(names) == len(eqs), f"{len(names)} unknowns {names} for {len(eqs)} equations"
    guess = guess or {}
    x0 = np.array([guess.get(n.replace("X.", ""), 0.0) for n in names], dtype=float)

    def residuals(x):
        vals = {**values, **dict(zip(names, x))}
        return [evaluate(e, vals) for e in eqs]

    x, _, _, msg = fsolve(residuals, x0, full_output=True, xtol=1e-13)
    # the residual decides: at rounding level fsolve may report "not making good progress"
    assert max(abs(r) for r in residuals(x)) < 1e-9 * (1 + max(abs(v) for v in x)), msg
    return {n.replace("X.", ""): float(v) for n, v in zip(names, x)}


def solve_for(type_name: str, unknown: str, known: dict[str, float], structural: dict | None = None) -> float:
    """The value of ``unknown`` from the one equation of the type that is linear in it and whose
    other symbols are all known (parameters default unless given)."""
    t = registry()[type_name]
    values = {f"X.{p.name}": float(p.default) for p in t.parameters if p.kind == "real"}
    values.update({_local(k): v for k, v in known.items()})
    target = ex.sym("X." + unknown[4:-1], 1) if unknown.startswith("der(") else ex.sym("X." + unknown)
    for e in t.equations("X", structural):
        others = {ex.to_str(s) for s in ex.free_symbols(e) if s is not ex.TIME and s is not target}
        if target in ex.free_symbols(e) and others <= set(values):
            ab = ex.linear_coefficient(e, target)
            if ab is not None:
                return -evaluate(ab[1], values) / evaluate(ab[0], values)
    raise AssertionError(f"no equation of {type_name} gives {unknown} from {sorted(known)}")


def simulate(model: ResolvedModel, params: dict | None = None):
    """Compile and run a model with the project's compiler, and check the node balances of
    the result."""
    from sra_aug.sim import compile_model

    result = compile_model(model).simulate(params=params)
    assert result.ok, result.message
    check_nodes(model, result)
    return result


def max_error(signal: np.ndarray, reference: np.ndarray) -> float:
    """Largest deviation relative to the reference's range (the issue's error measure)."""
    span = float(np.ptp(reference)) or 1.0
    return float(np.max(np.abs(np.asarray(signal) - reference))) / span


def check_nodes(model: ResolvedModel, result, rtol: float = 1e-8) -> None:
    """Across variables equal and through variables summing to zero at every node of a result."""
    from sra_aug.library.domains import DOMAINS

    for node in model.nodes:
        domain = DOMAINS[model.components[node[0][0]].type.port(node[0][1]).domain]
        if domain.is_signal:
            continue
        across = [result[f"{c}.{p}.{domain.across}"] for c, p in node]
        through = [result[f"{c}.{p}.{domain.through}"] for c, p in node]
        scale = max(float(np.max(np.abs(x))) for x in through) or 1.0
        assert np.max(np.abs(np.sum(through, axis=0))) <= rtol * scale, f"through sum at {node}"
        a_scale = max(float(np.max(np.abs(x))) for x in across) or 1.0
        for a in across[1:]:
            assert np.max(np.abs(a - across[0])) <= rtol * a_scale, f"across at {node}"
