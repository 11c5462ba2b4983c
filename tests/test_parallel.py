"""Scale-out: local processes and a local Dask cluster give the serial results, in order."""

from __future__ import annotations

import pytest

from gstl.errors import GstlError
from gstl.parallel import run_all


def square(x: int) -> int:
    return x * x


def fail_on_three(x: int) -> int:
    if x == 3:
        raise GstlError("bad item", frame=x)
    return x


def test_processes_match_serial():
    items = list(range(20))
    assert run_all(square, items, jobs=2) == run_all(square, items) == [x * x for x in items]


def test_errors_reach_the_caller():
    with pytest.raises(GstlError) as info:
        run_all(fail_on_three, range(5), jobs=2)
    assert info.value.frame == 3
    with pytest.raises(GstlError, match="at least 1"):
        run_all(square, [1], jobs=0)


@pytest.mark.slow
def test_local_dask_cluster_matches_serial():
    distributed = pytest.importorskip("distributed", reason="needs gstl[dask]")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        assert run_all(square, range(10), scheduler=cluster.scheduler_address) == \
            [x * x for x in range(10)]


def test_unreachable_scheduler():
    pytest.importorskip("distributed", reason="needs gstl[dask]")
    with pytest.raises(GstlError, match="cannot reach"):
        run_all(square, [1], scheduler="tcp://127.0.0.1:1", connect_timeout=1)
