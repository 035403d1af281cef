"""`sra studio`: the paper's interactive Add-In as a local web app (FastAPI, server-rendered HTML, htmx).

A top layer beside :mod:`sra_aug.cli`: every action calls the same library functions as the CLI
(netlist load and resolve, ``rules.pipeline.augment`` and selection files, ``report.diff``,
``scale``, ``scenario.run``, ``sweep.execute.run_sweep``, ``report.plots/html/fmea``); nothing in the
package imports it. See docs/studio.md.

- :mod:`.security` — the access token, paths confined to the work folder, upload limits;
- :mod:`.jobs` — long runs (scale, simulation, sweep) in background threads with progress and cancel;
- :mod:`.candidates` — the candidate tree (one augmentation per rule) and the selection it writes;
- :mod:`.app` — the routes and the pages of the five tabs; :mod:`.server` — uvicorn on 127.0.0.1.
"""
