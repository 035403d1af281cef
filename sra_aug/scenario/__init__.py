"""The scenario stage, between the rules and the simulator: netlist + overrides of one run ->
(ResolvedModel, runtime parameters), and the runs themselves.

- :mod:`~sra_aug.scenario.prepare`: fault values applied, neutral faults elided, fault records
  lowered onto their carriers, the model resolved once (``prepare``, ``lower``, ``ScenarioCache``);
- :mod:`~sra_aug.scenario.neutral`: neutral elision through the rules' graph editor;
- :mod:`~sra_aug.scenario.run`: ``run`` (one scenario), ``compiled_scenario``,
  ``simulate_scenarios`` (many, batched).

``sim`` compiles and simulates resolved models and imports nothing of this package.
"""

from sra_aug.scenario.run import compiled_scenario, run, simulate_scenarios

__all__ = ["compiled_scenario", "run", "simulate_scenarios"]
