"""The verifier's temporal check (Section 6.2.2, Algorithm 4): an ordered plan → timed schedule.

Three modules, one job each: :mod:`.constraints` (linear expressions, named groups and their
kinds, the predicates of eq. (smt pi), Allen relations as inequalities), :mod:`.encoder` (a
candidate order → constraint groups) and :mod:`.solve` (pySMT: feasibility, minimal makespan,
earliest schedule, unsat cores). The timing model is described in the README ("Timing model").
"""

from gstl.planning.temporal.constraints import Group, Kind, Lin
from gstl.planning.temporal.encoder import (
    EPSILON,
    ORIGIN,
    DeadlineReading,
    TemporalEncoder,
    TermIndex,
)
from gstl.planning.temporal.solve import (
    DEFAULT_SMT,
    TemporalOutcome,
    check_smt_solver,
    solve_temporal,
)

__all__ = ["DEFAULT_SMT", "EPSILON", "ORIGIN", "DeadlineReading", "Group", "Kind", "Lin",
           "TemporalEncoder", "TemporalOutcome", "TermIndex", "check_smt_solver",
           "solve_temporal"]
