"""z3 from one thread at a time.

pySMT's z3 solvers share z3's main context, and a z3 context is not thread-safe: not even for
freeing objects. z3 releases the GIL while it solves, so another thread (a Dask client's event
loop, an in-process Dask worker) can run the garbage collector meanwhile, free z3 objects of the
same context and crash the process (seen once in CI, in a mining consistency check beside a local
Dask cluster). Every use of z3 therefore runs inside :func:`z3_section`: one thread at a time,
automatic garbage collection off, and -- when other threads exist -- the section's own garbage
collected before it ends, so no z3 object is left for another thread to free later.

That collection need not walk the whole heap (a full collection of a test session's heap takes
a tenth of a second, and a verification runs hundreds of sections): with automatic collection
off, everything the section allocated is still in generation 0, unless some thread collected
explicitly meanwhile, which a ``gc.callbacks`` hook notes. So the outermost section collects
generation 0, or the generation such a collection may have promoted the section's objects to.
"""

from __future__ import annotations

import gc
import threading
from collections.abc import Callable
from typing import TypeVar

T = TypeVar("T")
_LOCK = threading.RLock()
#: sections entered and not left (the lock is re-entrant), and the oldest generation a
#: collection reached while one was open (-1: none)
_STATE = {"depth": 0, "collected": -1}


def _note_collection(phase: str, info: dict) -> None:
    if phase == "start" and _STATE["depth"]:
        _STATE["collected"] = max(_STATE["collected"], info["generation"])


gc.callbacks.append(_note_collection)


def z3_section(work: Callable[..., T], *args, **kwargs) -> T:
    """``work(*args, **kwargs)`` with z3 to itself; its locals are gone before collection."""
    with _LOCK:
        enabled = gc.isenabled()
        gc.disable()
        _STATE["depth"] += 1
        try:
            return work(*args, **kwargs)
        finally:
            _STATE["depth"] -= 1
            if _STATE["depth"] == 0:
                promoted = _STATE["collected"]
                _STATE["collected"] = -1
                if threading.active_count() > 1:
                    # survivors of a generation-g collection moved to g + 1 (at most 2)
                    gc.collect(0 if promoted < 0 else min(promoted + 1, 2))
            if enabled:
                gc.enable()
