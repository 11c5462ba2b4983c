% inertia.lp -- the satisficing search's decision preference (gstl/planning/satisficing.py),
% with clasp's domain heuristic (--heuristic=Domain, set by the driver).
%
% Derives nothing and constrains nothing: #heuristic only chooses the sign of a decision, so the
% answer sets (the plans) are those of the program without it.
%   holds(T, t-1) is decided true when holds(T, t) is already true: a term true after step t is
%   assumed to have been true before it, so the solver explains each true term by persistence
%   first and by an action only when persistence fails. This is the backward, goal-directed
%   reading of the frame axiom of Rintanen's planning heuristic ("Planning as satisfiability:
%   heuristics", AIJ 2012: goals are supported by the latest action that can support them,
%   everything below persists), stated declaratively as in Potassco's planning experiments
%   with domain heuristics (Gebser et al., "Domain-specific heuristics in answer set
%   programming", AAAI 2013), so it costs clasp nothing per decision (the Python propagator
%   GoalSupport paid milliseconds per decision).
% Reads holds/2 (extraction.lp) and term_at/2 (levels.lp).

#program step(t).

#heuristic holds(T, t-1) : holds(T, t), term_at(T, t-1). [1, true]
