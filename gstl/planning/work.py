"""Units of work that the searches' schedules count instead of seconds (so that the same task
gives the same search on any machine, under any load). One tick is grounding one atom of a
level of the satisficing search's program without term mutexes, about 5 us here; the other
costs are measured against it."""

#: One clasp conflict, per thousand of clasp's variables in the levels up to the horizon solved
#: (20-50 ns a conflict and variable: sokoban02 at horizons 20-120, transport04 at 10, the whole
#: graph of sokoban02 at 36; levels cut above the horizon cost little).
CONFLICT_TICKS = 6
#: The same in sequential mode's program (one action per step, the whole graph's mutexes), much
#: cheaper a conflict and variable: 3-20 ns, median about 6 (clasp's solves of satellite task06,
#: rovers task05, transport task04, gripper task04, zenotravel task07, 500 conflicts or more).
SEQUENTIAL_CONFLICT_TICKS = 1.2
#: One unit of the A* bound's work (gstl/planning/search_bound.py: LM-cut's h^max rounds and
#: the applicability scans): 0.27-0.32 us a unit on zenotravel task07, transport task07,
#: sokoban task04 and satellite task07 (0.06 ticks). The units stayed, LM-cut got faster
#: (bounds.py ``_Explorer``): in one run of tests/benchmarks/profile_search_bound.py --limit 20
#: on those four tasks, loaded machine, a unit took 0.55, 0.91, 0.61 and 0.38 times as long as
#: before (0.250/0.454, 0.423/0.467, 0.334/0.549, 0.167/0.440 us), median 0.58: 0.06 * 0.58.
SEARCH_UNIT_TICKS = 0.035


def conflict_ticks(conflicts: float, variables: float, per: float = CONFLICT_TICKS) -> float:
    """The work of ``conflicts`` clasp conflicts on ``variables`` variables, ``per`` ticks
    each per thousand variables."""
    return per * conflicts * variables / 1000
