% satisficing.lp -- the anytime satisficing search (gstl/planning/satisficing.py) only.
%
% That search solves several horizons on one grounding, in any order (Madagascar's schedule:
% horizons growing geometrically, the small ones given more tries), with empty steps allowed
% (#external empty_steps of extraction.lp), so a plan of h steps is a plan of every longer
% horizon and the largest horizon grounded is the most permissive one.
% Derives nothing; constrains:
%   cut(t)          (#external, per level) no action in step t: the driver sets cut(k) for every
%                   grounded level k above the horizon it solves, so those steps stay empty and
%                   the state of the horizon persists to the top (term mutexes only shrink
%                   among persisting terms, so no invariant of a higher level is violated).
%   bound(i, n)     (program part, grounded once per improvement i) at most n actions in the
%                   whole plan: every plan the search returns after one of n+1 actions is
%                   shorter. Only tightened, never loosened, so earlier parts stay valid; each
%                   is grounded over the levels that exist then, and the driver grounds the
%                   current bound again after adding levels.

#program step(t).

#external cut(t).
:- cut(t), do(_, t).

#program bound(i, n).

:- #count{ A, T : do(A, T) } > n.
