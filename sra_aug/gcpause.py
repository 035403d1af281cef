"""Pausing Python's cyclic garbage collector while a pass builds many long-lived objects.

Reading a 10,000-component model or compiling it allocates millions of small containers and
expression nodes that all stay alive: each cyclic collection walks them, finds nothing to free
and costs a third or more of the pass (measured on the YAML reader: 2.4 s against 1.6 s CPU).
Reference counting still frees what is dropped; cycles made inside the pass wait for the
next collection after it.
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
            gc.enable()
