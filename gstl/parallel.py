"""Run one function over many inputs: serially, on local processes (``--jobs N``), or on a Dask
cluster (``--scheduler ADDRESS``, the optional ``gstl[dask]`` extra).

Results come back in input order whatever the backend, so a parallel run is identical to the
serial one. Errors raised by the function (a :class:`~gstl.errors.GstlError` naming a file or
frame) reach the caller unchanged.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import TypeVar

from gstl.errors import GstlError

T = TypeVar("T")
R = TypeVar("R")


def run_all(func: Callable[[T], R], items: Iterable[T], *, jobs: int = 1,
            scheduler: str | None = None, connect_timeout: float = 10.0) -> list[R]:
    """``[func(x) for x in items]``, possibly in parallel; ``func`` must be picklable."""
    work: Sequence[T] = list(items)
    if scheduler:
        return _on_dask(func, work, scheduler, connect_timeout)
    if jobs < 1:
        raise GstlError(f"--jobs must be at least 1, found {jobs}")
    jobs = min(jobs, len(work), os.cpu_count() or 1)
    if jobs <= 1:
        return [func(item) for item in work]
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        return list(pool.map(func, work))


def _on_dask(func: Callable[[T], R], work: Sequence[T], scheduler: str,
             connect_timeout: float) -> list[R]:
    try:
        from distributed import Client
    except ImportError:
        raise GstlError("--scheduler needs Dask: pip install 'gstl[dask]'") from None
    try:
        client = Client(scheduler, timeout=f"{connect_timeout}s", set_as_default=False)
    except (OSError, TimeoutError) as error:
        raise GstlError(f"cannot reach the Dask scheduler at {scheduler} ({error})") from None
    with client:
        futures = client.map(func, work, pure=False)
        return client.gather(futures)
