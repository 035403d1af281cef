"""Pausing Python's cyclic garbage collector while a pass builds many long-lived objects.

Reading a 10,000-component model or compiling it allocates millions of small containers and
expression nodes that all stay alive: each cyclic collection walks them, finds nothing to free
and costs a third or more of the pass (measured on the YAML reader: 2.4 s against 1.6 s CPU).
Reference counting still frees what is dropped; cycles made inside the pass wait for the
next full collection after it.

At the end of the pause the objects it made go straight to the oldest generation
(``gc.freeze`` then ``gc.unfreeze``, both O(1); not where the program froze objects of its
own): left in the youngest, the first allocation after the pause would start a collection
that walks every one of them (0.3 s after compiling the 2,000-mass chain), and a later one
would walk them again in the middle generation, only to keep them all.
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def paused_gc() -> Iterator[None]:
    """The cyclic collector off inside the block (as it was before, after it; nesting is safe)."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            if not gc.get_freeze_count():  # a program's own frozen objects stay frozen
                gc.freeze()
                gc.unfreeze()
            gc.enable()
