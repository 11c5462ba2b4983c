"""z3 from several threads at once (as beside an in-process Dask cluster): no crash, and the
same answers as from one thread, since gstl.smt serialises every use of z3."""

from __future__ import annotations

import gc
from concurrent.futures import ThreadPoolExecutor

from gstl.logic.syntax import parse
from gstl.mining.consistency import satisfiable

SINGLE = {"cup", "plate"}
ON = parse("[]_[0,10] C_E^2 (cup & N_E^top plate)")
BEHIND = parse("[]_[5,20] C_E^2 (cup & N_E^back plate)")
LATER = parse("[]_[11,20] C_E^2 (cup & N_E^back plate)")


def answers(_: int) -> tuple[bool, bool]:
    out = (satisfiable([ON, BEHIND], single=SINGLE), satisfiable([ON, LATER], single=SINGLE))
    gc.collect()  # what a busy thread's collector would do while another one solves
    return out


def test_consistency_checks_from_four_threads_agree():
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(answers, range(40)))
    assert set(results) == {(False, True)}
    assert gc.isenabled()
