"""A hand-computable model for the sweep tests: a pressure node fed through a resistance.

Supply pressure P_S feeds a node through R_s·(1 + 4·clog); the node drains through a load
(R_s·G_load = 0.25) and a leak of conductance leak·scale (R_s·scale = 1), so the steady node
pressure is p = P_S / (1 + (1 + 4·clog)·(0.25 + leak)). Requirement ``pressure``: p > 60 bar (margin 0 violates, as in sra_aug.analysis);
``supply``: p > 50 bar, undecided (validity < 0) while the valve is stuck (``stuck.active``).
Critical leak alone: pressure 5/12, supply 3/4; clog alone: pressure 5/12, supply 3/4.
``sleep``, ``fail_above``, ``die_at`` and ``gate`` make runs slow, raise, kill their worker
process, or wait (leak > 0.5) until the file ``gate`` exists.
"""

from __future__ import annotations

import os
import time

P_S = 100e5


def pressure(leak: float, clog: float) -> float:
    return P_S / (1.0 + (1.0 + 4.0 * clog) * (0.25 + leak))


def toy(values, sleep=0.0, fail_above=None, die_at=None, die_marker=None, gate=None):
    leak = float(values.get("leak.intensity", 0.0))
    while gate is not None and leak > 0.5 and not os.path.exists(gate):
        time.sleep(0.01)  # hold the sweep half-way until the test opens the gate
    clog = float(values.get("clog.intensity", 0.0))
    stuck = bool(values.get("stuck.active", False))
    if sleep:
        time.sleep(sleep)
    if die_at is not None and abs(leak - die_at) < 1e-12:
        # kill the worker once: the marker file makes the retry succeed
        if die_marker is None or not os.path.exists(die_marker):
            if die_marker is not None:
                open(die_marker, "w").close()
            os._exit(9)
    if fail_above is not None and leak > fail_above:
        raise FloatingPointError(f"solver diverged at leak {leak}")
    p = pressure(leak, clog)
    out = [("pressure", 1 if p > 60e5 else 0, (p - 60e5) / 60e5)]
    if stuck:
        out.append(("supply", -1, None, "valve stuck: supply not applicable"))
    else:
        out.append(("supply", 1 if p > 50e5 else 0, (p - 50e5) / 50e5))
    return out


def bad_input(values):
    from sra_aug.errors import InputError

    raise InputError("fault 'leak': a parametric fault needs a function")
