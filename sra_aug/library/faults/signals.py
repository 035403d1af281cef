"""Signal faults: accuracy loss inserted between a signal output and its inputs (u -> y).

Each is exact at a == 0 (y = u). The paper's ``accuracyLoss`` between driver and vehicle is one
of these per effect: gain error, offset, noise (seeded), stuck-at, delay and quantisation.
"""

from __future__ import annotations

import math

from sra_aug import expr as ex
from sra_aug.library.faults.base import fault_element
from sra_aug.library.faults.noise import NOISE_INTERVAL
from sra_aug.library.types import Parameter, Port, Variable

_PORTS = (Port("u", "signal", "the original signal", causality="input"),
          Port("y", "signal", "the signal as received", causality="output"))


def _signal(kind, type_name, prefix, doc, law, scale, estimator, discrete=False, parameters=(), variables=()):
    fault_element(kind=kind, fault_class="signal", domain="signal", type_name=type_name, doc=doc,
                  discrete=discrete, ports=_PORTS, law=law, scale=scale, prefix=prefix,
                  parameters=parameters, variables=variables, estimator=estimator)


_signal("gain_error", "GainError", "gainError", "Gain error: y = u*(1 + a*scale).",
        lambda s, a: [s.y - s.u * (1 + a * s.scale)], ("", 0.1, "relative gain error at intensity 1"), "gain_error")
_signal("offset", "Offset", "offset", "Offset: y = u + a*scale.",
        lambda s, a: [s.y - (s.u + a * s.scale)], ("", 1.0, "offset at intensity 1, in the signal's unit"), "signal_range")
_signal("noise", "Noise", "noise",
        "Additive noise: y = u + a*scale*n(t), n standard normal samples drawn from the profile's seed "
        "at most T_sample apart, evenly over the run (default: 101 samples), linearly interpolated.",
        lambda s, a: [s.y - (s.u + a * s.scale * s.table("noise", s.time))],
        ("", 0.1, "standard deviation of the noise at intensity 1, in the signal's unit"), "signal_range",
        parameters=(Parameter("noise", "", ((0.0, 0.0), (1.0, 0.0)), "noise samples (time, value), drawn per scenario",
                              kind="table", faultable=False), NOISE_INTERVAL))
_signal("stuck_at", "StuckAt", "stuckAt", "Stuck-at: y = y_stuck while active, else u.",
        lambda s, a: [s.y - ex.ifelse(ex.rel(">", a, 0.5), s.y_stuck, s.u)],
        ("", 1.0, "unused (the stuck value is y_stuck)"), "", discrete=True,
        parameters=(Parameter("y_stuck", "", 0.0, "value the signal is stuck at", faultable=False),))
_signal("delay", "Delay", "delay",
        "Delay: y = u + a*(d - u), d the first-order Pade approximation of u delayed by scale "
        "(so y = u exactly at a = 0 and the delayed signal at a = 1).",
        lambda s, a: [0.5 * s.scale * ex.der(s.x) - (s.u - s.x), s.y - (s.u + a * (2 * s.x - 2 * s.u))],
        ("s", 0.1, "delay time at intensity 1"), "delay",
        variables=(Variable("x", "", "state of the Pade delay"),))
_signal("quantisation", "Quantisation", "quantisation",
        "Quantisation: y = u - a*(u - scale*round(u/scale)), written as u - a*(scale/pi)*atan(tan(pi*u/scale)).",
        lambda s, a: [s.y - (s.u - a * (s.scale / math.pi) * ex.atan(ex.tan(math.pi * s.u / s.scale)))],
        ("", 0.1, "quantisation step at intensity 1, in the signal's unit"), "signal_range")
