"""z3 from one thread at a time.

pySMT's z3 solvers share z3's main context, and a z3 context is not thread-safe: not even for
freeing objects. z3 releases the GIL while it solves, so another thread (a Dask client's event
loop, an in-process Dask worker) can run the garbage collector meanwhile, free z3 objects of the
same context and crash the process (seen once in CI, in a mining consistency check beside a local
Dask cluster). Every use of z3 therefore runs inside :func:`z3_section`: one thread at a time,
automatic garbage collection off, and -- when other threads exist -- the section's own garbage
collected before it ends, so no z3 object is left for another thread to free later.
"""

from __future__ import annotations

import gc
import threading
from collections.abc import Callable
from typing import TypeVar

T = TypeVar("T")
_LOCK = threading.RLock()


def z3_section(work: Callable[..., T], *args, **kwargs) -> T:
    """``work(*args, **kwargs)`` with z3 to itself; its locals are gone before collection."""
    with _LOCK:
        enabled = gc.isenabled()
        gc.disable()
        try:
            return work(*args, **kwargs)
        finally:
            if threading.active_count() > 1:
                gc.collect()
            if enabled:
                gc.enable()
