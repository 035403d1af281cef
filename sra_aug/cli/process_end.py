"""Ending the `sra` process without the interpreter's teardown.

After a command has done its work, a normal exit frees every object one by one and runs a last
full garbage collection: after compiling a model of 10,000 components that is about 7 s (2.4 s
of it the collection) of a process whose work took 15 s, and 10-20 ms of every small command.
Nothing of it is needed: the operating system takes the memory back at once. So the process
ends by ``os._exit`` once what a normal exit would still do has been done: the ``atexit``
handlers (logging, multiprocessing pools, Dask clients) and flushing the standard streams.
Where another non-daemon thread still runs, the normal exit (which waits for it) is kept.
"""

from __future__ import annotations

import atexit
import os
import sys
import threading
from typing import NoReturn


def exit_status(code: object) -> int:
    """The status ``sys.exit(code)`` gives the process (None: 0; an int: itself; anything else
    printed to stderr: 1)."""
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    print(code, file=sys.stderr)
    return 1


def end_process(status: int) -> NoReturn:
    """Leave the process with ``status``: atexit handlers run and the streams flushed, the
    objects left to the operating system."""
    if any(t.is_alive() and not t.daemon for t in threading.enumerate() if t is not threading.main_thread()):
        sys.exit(status)  # a thread still at work: the normal exit waits for it
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed pipe (`sra ... | head`) or stream: nothing left to write
            pass
    os._exit(status)
