"""Re-simulating a sweep's scenarios (for signal overlays and trajectories): the sweep's model
found from its manifest, checked to be the model the sweep ran, and run again per scenario."""

from __future__ import annotations

from pathlib import Path

from sra_aug.errors import InputError, file_pos, item_col, option_pos
from sra_aug.sweep.evaluate import load_model
from sra_aug.sweep.table import SweepTable, sidecar


def sweep_model(sweep_table: Path, manifest: dict, purpose: str) -> Path:
    """The path of the sweep's model, which must still be there (for ``purpose``)."""
    path = manifest.get("model", {}).get("path")
    if not path or not Path(path).is_file():
        raise InputError(f"the sweep's model file {path!r} is not available for {purpose}",
                         file_pos(sidecar(sweep_table, "manifest.json")))
    return Path(path)


def resimulate(sweep_table: Path, table: SweepTable, manifest: dict, scenarios: str):
    """The sweep's model re-simulated: (sweep model, nominal run, the runs of ``scenarios`` (ids,
    comma-separated) by id, the table's rows by id). A model changed since the sweep is refused:
    the runs would not be the sweep's."""
    by_id = {r.scenario: r for r in table.rows}
    ids = [s.strip() for s in scenarios.split(",") if s.strip()]
    unknown = [i for i in ids if i not in by_id]
    if unknown:
        raise InputError(f"no scenario {unknown[0]!r} in {sweep_table}", option_pos("--scenarios", item_col(scenarios, unknown[0])))
    smodel = load_model(sweep_model(sweep_table, manifest, "re-simulation"))
    if smodel.digest != manifest["model"].get("digest"):
        raise InputError("the model has changed since the sweep was made; the plot would not show its runs",
                         file_pos(manifest["model"]["path"]))
    nominal = smodel.simulate({c: (False if c.endswith(".active") else 0.0) for c in table.columns})
    runs = {i: smodel.simulate(dict(by_id[i].values)) for i in ids}
    return smodel, nominal, runs, by_id


def signal_names(text: str, option: str, result) -> list[str]:
    """The signals named in ``text`` (comma-separated), each one of ``result``'s."""
    names = [s.strip() for s in text.split(",") if s.strip()]
    for name in names:
        if name not in result:
            raise InputError(f"no signal {name!r} in the results", option_pos(option, item_col(text, name)))
    return names
