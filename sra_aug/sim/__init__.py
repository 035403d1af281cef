"""The equation compiler and simulator: flatten, aliases, index reduction, BLT, code, solver.

``compile_model(model)`` returns a :class:`~sra_aug.sim.model.CompiledModel` (cached by
structure); ``CompiledModel.simulate(params)`` returns a :class:`~sra_aug.sim.result.Result`.
Imported lazily so that reading results does not load the compiler. The models are resolved
ones; preparing a scenario (overrides, fault values) is :mod:`sra_aug.scenario`'s job, above.
"""

from sra_aug.sim.result import Result, read_result

__all__ = ["Result", "read_result", "compile_model"]


def __getattr__(name: str):
    if name == "compile_model":
        from sra_aug.sim.compile import compile_model

        return compile_model
    raise AttributeError(name)
