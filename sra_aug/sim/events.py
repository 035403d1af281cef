"""The event iteration: modes made consistent with their relations, for one scenario or many.

After an event (a crossing, a time event, the start) every state relation's mode must agree
with the side of its crossing function, which itself depends on the modes. :class:`EventIteration`
does this on arrays of shape (relations, scenarios): the single run calls it with one scenario,
the batched integrator with a chunk, so both follow the same rules:

- a relation whose crossing function did not change since the modes that triggered the
  iteration were switched keeps its mode (``before``; ``recheck`` re-decides some anyway), so a
  relation resting on its threshold (a brake force at exactly 0 up to rounding) is not flipped
  at every unrelated event, which would make the integration chatter;
- the first SIMULTANEOUS_ROUNDS rounds switch every relation that wants to (the ones that fired,
  ``skip``, are left as the crossing set them); later rounds switch one relation at a time, one
  that fired first: simultaneous switching can cycle where each outer branch of a characteristic
  puts the solution on the other (a massless flange between a compliant connection and a
  regularised brake), and one switch at a time reaches the branch between them;
- where even that cycles, the visited modes with the smallest violation are taken when that
  violation is a rounding (below VIOLATION_TOLERANCE of the largest crossing value seen);
  otherwise the scenario does not settle.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

#: rounds of the event iteration before it gives up, and of them the first ones that switch every
#: relation at once
EVENT_ROUNDS = 50
SIMULTANEOUS_ROUNDS = 2
#: a cycling event iteration may end on modes whose crossing functions are on the wrong side by at
#: most this fraction of the largest crossing value seen (a located crossing a hair past its root)
VIOLATION_TOLERANCE = 1e-6


def wanted_modes(strict: np.ndarray, latch: np.ndarray, g: np.ndarray, held: np.ndarray) -> np.ndarray:
    """The modes relations want where their crossing functions are ``g`` (relations on the first
    axis): true where g > 0 for '>' and for a latch that is false, g >= 0 for '>=' and for a latch
    that is true (it stays true at g = 0); ``held`` the current modes."""
    gt = (strict | (latch & ~held.astype(bool)))
    return np.where(gt, g > 0, g >= 0)


class EventIteration:
    """The event iteration of the state relations ``rows`` (indices into the mode array) with
    operators ``ops`` ('>', '>=', 'latch'), over any number of scenarios."""

    def __init__(self, rows, ops) -> None:
        self.rows = np.asarray(rows, dtype=int)
        ops = np.asarray(list(ops), dtype=object)
        self.strict = (ops == ">").reshape(-1, 1) if ops.size else np.zeros((0, 1), dtype=bool)
        self.latch = (ops == "latch").reshape(-1, 1) if ops.size else np.zeros((0, 1), dtype=bool)

    def wanted(self, g: np.ndarray, held: np.ndarray) -> np.ndarray:
        """(relations, scenarios) modes the relations want at crossing values g, held modes ``held``."""
        return wanted_modes(self.strict, self.latch, g, held)

    def settle(self, m: np.ndarray, crossings: Callable[[np.ndarray], np.ndarray], *,
               skip: np.ndarray | None = None, before: np.ndarray | None = None,
               recheck: np.ndarray | None = None) -> np.ndarray:
        """Settle the modes ``m`` (all relations x B scenarios, changed in place); returns the (B,)
        scenarios that do not settle (their modes are then the last ones tried).

        ``crossings(cols)`` gives the crossing values (rows x len(cols)) of scenarios ``cols`` at
        their event point in the modes now in ``m``. ``skip`` (rows x B): the relations that
        fired; ``before``: the crossing values before the modes that triggered this iteration
        were switched (NaN where unknown); ``recheck``: relations re-decided even if their
        crossing value kept its value (those that crossed in the same step as the one that fired).
        """
        rows, B = self.rows, m.shape[1]
        failed = np.zeros(B, dtype=bool)
        if not rows.size or not B:
            return failed
        shape = (rows.size, B)
        fired = np.zeros(shape, dtype=bool) if skip is None else np.asarray(skip, dtype=bool)
        before = np.full(shape, np.nan) if before is None else np.array(before, dtype=float)
        recheck = np.zeros(shape, dtype=bool) if recheck is None else np.array(recheck, dtype=bool)
        largest = np.zeros(B)
        visited: dict[int, dict[bytes, float]] = {}
        active = np.arange(B)
        for round_ in range(EVENT_ROUNDS):
            if not active.size:
                return failed
            simultaneous = round_ < SIMULTANEOUS_ROUNDS
            g = np.asarray(crossings(active), dtype=float).reshape(rows.size, active.size)
            largest[active] = np.fmax(largest[active], np.max(np.abs(g), axis=0))
            held = m[np.ix_(rows, active)]
            want = self.wanted(g, held)
            differs = want != held
            violation = np.sum(np.where(differs, np.abs(g), 0.0), axis=0)
            unchanged = (g == before[:, active]) & ~recheck[:, active]
            consider = differs & ~unchanged
            if simultaneous:
                consider &= ~fired[:, active]
            moving = consider.any(axis=0)
            active, g, want, held = active[moving], g[:, moving], want[:, moving], held[:, moving]
            consider, violation = consider[:, moving], violation[moving]
            before[:, active] = g
            if simultaneous:
                m[np.ix_(rows, active)] = np.where(consider, want, held)
                recheck[:, active] = False
                continue
            cycling = np.zeros(active.size, dtype=bool)
            for c, b in enumerate(active):
                seen = visited.setdefault(int(b), {})
                key = held[:, c].tobytes()
                if key in seen:
                    cycling[c] = True
                    failed[b] = not self._least_violating(m, b, seen, largest[b])
                else:
                    seen[key] = float(violation[c])
            go = ~cycling
            active, want, consider = active[go], want[:, go], consider[:, go]
            # a relation that fired is reconsidered first: its crossing may have been a touch; the
            # others that wanted to switch are decided again next round even if g did not move
            first_fired = consider & fired[:, active]
            pick = np.where(first_fired.any(axis=0), np.argmax(first_fired, axis=0), np.argmax(consider, axis=0))
            cols = np.arange(active.size)
            m[rows[pick], active] = want[pick, cols]
            chosen = np.zeros_like(consider)
            chosen[pick, cols] = True
            recheck[:, active] = consider & ~chosen
        failed[active] = True
        return failed

    def _least_violating(self, m: np.ndarray, b: int, seen: dict[bytes, float], largest: float) -> bool:
        """Set scenario b's visited modes with the smallest violation; False when none is a rounding."""
        best = min(seen, key=seen.get)
        if seen[best] > VIOLATION_TOLERANCE * largest:
            return False
        m[self.rows, b] = np.frombuffer(best, dtype=bool)
        return True
