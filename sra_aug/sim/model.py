"""CompiledModel: a cached compiled structure plus one model's runtime values.

Compile once, simulate many times: ``simulate(params={...})`` only rebuilds the parameter vector
(and the affine matrix A(p) from it); the generated code is shared by every model of the same
structure.
"""

from __future__ import annotations

import difflib

import numpy as np

from sra_aug.errors import InputError
from sra_aug.sim.result import Result
from sra_aug.sim.compile import located_variables
from sra_aug.sim.solve import DEFAULT_POINTS, OverSpecified, Settings, simulate_structure

#: Values (output points times signals) one run stores: 2e7 float64 are 160 MB, and their CSV
#: takes about a minute to write; the grid alone is bounded by the horizon check.
MAX_OUTPUT_VALUES = 20_000_000

_METHODS = {"auto": "auto", "BDF": "BDF", "Radau": "Radau", "LSODA": "LSODA", "RK45": "RK45", "DOP853": "DOP853", "CVODE": "CVODE", "cvode": "CVODE"}
#: The solver names an experiment or ``--solver`` may give.
SOLVERS = tuple(_METHODS)


class UnknownOutput(InputError):
    """An output the compiled model does not compute; ``name`` says which (for the caller to
    locate it in the option or file that asked for it)."""

    def __init__(self, name: str, message: str) -> None:
        super().__init__(message)
        self.name = name

class CompiledModel:
    """The generated functions of a model and its default runtime values."""

    def __init__(self, structure, model, values: dict, cache_hit: bool = False) -> None:
        self.structure = structure
        self.model = model
        self.values = values
        self.cache_hit = cache_hit

    @property
    def state_names(self) -> list[str]:
        return list(self.structure.states)

    @property
    def parameter_names(self) -> list[str]:
        """Runtime inputs: component parameters ('R1.R'), tables, start values ('C1.v.start')."""
        return list(self.structure.param_names) + list(self.structure.table_names)

    def parameter_vector(self, params: dict | None = None) -> tuple[np.ndarray, dict]:
        """The ``p`` vector and table dict with ``params`` (name -> SI value) applied."""
        vals = dict(self.values)
        for name, v in (params or {}).items():
            if name not in vals:
                hint = difflib.get_close_matches(name, list(vals), n=1)
                raise InputError(f"unknown parameter '{name}'" + (f" (did you mean '{hint[0]}'?)" if hint else ""))
            vals[name] = np.asarray(v, dtype=float).reshape(-1, 2) if name in self.structure.table_names else float(v)
        p = np.array([vals[n] for n in self.structure.param_names], dtype=float)
        tb = {n: vals[n] for n in self.structure.table_names}
        return p, tb

    def simulate(self, params: dict | None = None, *, t_end: float | None = None, t_start: float | None = None,
                 outputs: list[str] | None = None, solver: str | None = None, rtol: float | None = None,
                 atol: float | None = None, interval: float | None = None, init: str | None = None,
                 max_step: float | None = None) -> Result:
        """Simulate with the model's experiment, each setting overridable; raises SimulationError
        (with the partial result) when the solver fails, and initial values that contradict each
        other as an InputError naming their components where the model file has them."""
        p, tb = self.parameter_vector(params)
        s = self.settings(t_end=t_end, t_start=t_start, solver=solver, rtol=rtol, atol=atol, interval=interval,
                          init=init, max_step=max_step)
        if outputs:
            self.check_outputs(outputs)
        self.check_output_size(s, len(outputs) if outputs else len(self.structure.output_names))
        try:
            return simulate_structure(self.structure, p, tb, s, outputs)
        except OverSpecified as err:
            raise located_variables(err, self.model) from None

    def settings(self, *, t_end: float | None = None, t_start: float | None = None, solver: str | None = None,
                 rtol: float | None = None, atol: float | None = None, interval: float | None = None,
                 init: str | None = None, max_step: float | None = None) -> Settings:
        """The model's experiment with the given settings overridden (shared by batched runs)."""
        e = self.model.experiment
        method = _METHODS.get(solver or e.solver)
        if method is None:
            raise InputError(f"unknown solver '{solver}' (known: {', '.join(_METHODS)})")
        s = Settings(
            t_start=e.t_start if t_start is None else float(t_start),
            t_end=e.t_end if t_end is None else float(t_end),
            method=method, rtol=rtol or e.rtol, atol=atol or e.atol,
            max_step=max_step if max_step is not None else e.max_step,
            interval=interval if interval is not None else e.interval,
            init=init or e.init,
        )
        from sra_aug.netlist.resolve import check_horizon

        check_horizon(s.t_start, s.t_end, s.interval, s.max_step, where="simulation settings")
        return s

    def solver_choice(self, params: dict | None = None, solver: str | None = None) -> dict:
        """Which method a run with ``params`` starts with and why (a probe at the start, no run)."""
        from sra_aug.sim.solve import solver_choice

        p, tb = self.parameter_vector(params)
        return solver_choice(self.structure, p, tb, self.settings(solver=solver)).as_dict()

    def check_outputs(self, outputs: list[str]) -> None:
        """InputError naming the first output that the compiled model does not compute."""
        missing = [n for n in outputs if n not in self.structure.output_names]
        if missing:
            hint = difflib.get_close_matches(missing[0], self.structure.output_names, n=1)
            raise UnknownOutput(missing[0], f"unknown variable '{missing[0]}'" + (f" (did you mean '{hint[0]}'?)" if hint else ""))

    @staticmethod
    def check_output_size(s: Settings, signals: int) -> None:
        """InputError when a run would store more than :data:`MAX_OUTPUT_VALUES` values (refused
        before it starts, not after it has filled the memory)."""
        points = int((s.t_end - s.t_start) / s.interval) + 1 if s.interval else DEFAULT_POINTS
        if points * signals > MAX_OUTPUT_VALUES:
            raise InputError(f"simulation settings: {points} output points of {signals} signals are "
                             f"{points * signals:,} values; at most {MAX_OUTPUT_VALUES:,} are stored "
                             f"(a longer interval, or fewer signals with --vars)")

    def emit(self, stage: str) -> str:
        """The equations after one compiler stage: flat, alias, blt, or the generated code."""
        st = self.structure
        texts = {**st.stages, "code": lambda: st.source}
        if stage not in texts:
            raise InputError(f"unknown stage '{stage}' (known: {', '.join(texts)})")
        return texts[stage]()
