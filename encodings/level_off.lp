% level_off.lp -- when the graph stops changing, and whether the goals can be extracted at all.
%
% Derives:
%   level_off(t)          term level t equals level t-1 and so do its mutexes; every later level
%                         would be the same, so a goal missing or mutex now stays so for ever.
%   goal_missing(G, t)    goal G is not in term level t.
%   goal_mutex(G1, G2, t) goals G1 < G2 are mutex in term level t.
%   goals_ready(t)        all goals are in level t, pairwise non-mutex: extraction may succeed.
% New terms only appear and mutexes only disappear, so "nothing new and nothing dropped" is the
% whole test.

#program step(t).

grew(t) :- new_term(_, t).
mutex_dropped(t) :- mutex_below(T1, T2, t), not term_mutex(T1, T2, t).
level_off(t) :- not grew(t), not mutex_dropped(t).

#program check(t).

goal_missing(G, t) :- goal(G), not term_at(G, t).
goal_mutex(G1, G2, t) :- goal(G1), goal(G2), term_mutex(G1, G2, t).
goals_ready(t) :- not goal_missing(_, t), not goal_mutex(_, _, t).
