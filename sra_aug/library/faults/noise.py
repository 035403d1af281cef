"""Noise tables: the seeded standard normal samples a noise fault follows over a run.

The carriers (the Noise element, a sensor's noise behaviour) declare :data:`NOISE_INTERVAL`; the
scenario stage draws the table of each run with :func:`noise_table` over the number of samples
:func:`noise_samples` gives.
"""

from __future__ import annotations

import math

from sra_aug.library.types import Parameter

#: noise samples over the run when the carrier's T_sample is 0 (its default)
NOISE_SAMPLES = 101
#: more samples than this per run is a typo in T_sample, not a noise model (and memory per scenario)
NOISE_SAMPLES_MAX = 1_000_000
#: the parameter of every noise carrier (the Noise element, a sensor's noise behaviour) that sets
#: the noise's bandwidth: fixed samples per run would tie it to the arbitrary run length
NOISE_INTERVAL = Parameter("T_sample", "s", 0.0,
                           f"interval between noise samples (the noise's correlation time); 0: {NOISE_SAMPLES} "
                           f"samples over the run", min=0.0, faultable=False)


def noise_samples(t_sample: float, t_start: float, t_end: float) -> int:
    """Samples of a noise table over [t_start, t_end] for a sample interval ``t_sample`` (0: the
    default count): the run is divided evenly into the fewest intervals no longer than t_sample."""
    if t_sample == 0.0:
        return NOISE_SAMPLES
    count = int(math.ceil((t_end - t_start) / t_sample - 1e-9)) + 1
    if count > NOISE_SAMPLES_MAX:
        raise ValueError(f"T_sample = {t_sample:g} s gives {count} noise samples over the run "
                         f"(at most {NOISE_SAMPLES_MAX})")
    return max(count, 2)


def noise_table(seed: int | None, t_start: float, t_end: float, samples: int = NOISE_SAMPLES) -> list[list[float]]:
    """Standard normal samples on an even grid over the run, drawn from the seed."""
    import numpy as np  # here, not at import: the CLI's start-up must not pay for numpy

    rng = np.random.default_rng(seed)
    times = np.linspace(t_start, t_end, samples)
    return [[float(t), float(v)] for t, v in zip(times, rng.standard_normal(samples))]
