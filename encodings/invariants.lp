% invariants.lp -- at-most-one invariants as state constraints, for the satisficing search's
% program without term mutexes (gstl/planning/satisficing.py).
%
% invariant_member(G, T) (written by the driver, gstl/planning/invariants.py): no state reachable
% by any sequence of actions holds two terms of set G (proved by induction over the actions, so
% it holds whatever the steps a plan is cut into: relaxed exists-steps too, unlike mutex.lp's
% level mutexes). Redundant for valid plans (the state is tracked exactly by extraction.lp or
% relaxed_step.lp), it prunes the search as the term mutexes do on the whole graph.
% Reads holds/2; derives nothing.

#program step(t).

:- invariant_member(G, _), #count{ T : invariant_member(G, T), holds(T, t) } > 1.
