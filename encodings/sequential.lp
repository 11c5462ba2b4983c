% sequential.lp -- extraction of sequential plans (one action per step), a state-transition
% encoding over the planning graph; loaded instead of action_mutex.lp and extraction.lp.
%
% Backward extraction (extraction.lp) only tracks subgoals, so to refute a horizon the solver
% must rediscover, for every interleaving of the actions, which terms are true; with one action
% per step that is where the time goes. Here the whole state is tracked, plasp-style, and the
% planning graph serves as a static filter and as a source of invariants:
%   do(A, t)          the one action of step t, chosen among the actions of level t.
%   added(T, t)       the action of step t adds T.  deleted(T, t)  it deletes T (deletes/2).
%   holds(T, t)       T is true after step t: holds(T, 0) for the initial terms; then added, or
%                     true before and not deleted (the frame axiom: no-op persistence).
%                     Only terms of level t can hold (term_at/2 bounds added and persisting).
% Constraints: the action's preconditions hold at t-1; no state holds two terms that are mutex in
% its level (term_mutex/3 of mutex.lp, computed for one action per level, so every two actions
% are mutex: redundant for valid plans, but it lets the solver refute short horizons at once);
% the goals hold at the horizon.
% Relevance, the paper's extraction condition (as in extraction.lp):
%   needed(T, t)      T is a subgoal of level t: the goals at the horizon; below, the
%                     preconditions of the chosen action and the subgoals it does not add.
%   every chosen action adds a subgoal of its level (no idle actions, so padded versions of a
%   forbidden plan never come back at larger horizons).
% #external any_plan (base): while true, relevance is off (needed/2 all false) and every valid
% plan counts. The driver sets it only to refute horizons below the first plan: a horizon
% without a valid plan has no extraction either, and every plan of the minimal horizon is
% relevant anyway (dropping an idle action would give a shorter plan). Relevance makes
% refutation about 1.5 times slower.
% needed/2 is a choice constrained from the level above, for the reason given in extraction.lp.

#program base.

#external any_plan.
holds(T, 0) :- init(T).
{ needed(T, 0) : term_at(T, 0) } :- not any_plan.

#program step(t).

1 { do(A, t) : action_at(A, t) } 1.
:- do(A, t), pre(A, T), not holds(T, t-1).

added(T, t) :- do(A, t), add(A, T).
deleted(T, t) :- do(A, t), deletes(A, T).
holds(T, t) :- added(T, t).
holds(T, t) :- holds(T, t-1), term_at(T, t), not deleted(T, t).

:- holds(T1, t), holds(T2, t), term_mutex(T1, T2, t).

{ needed(T, t) : term_at(T, t) } :- not any_plan.
required(T, t-1) :- do(A, t), pre(A, T).
required(T, t-1) :- needed(T, t), not added(T, t).
:- required(T, t-1), not needed(T, t-1), not any_plan.
:- needed(T, t-1), not required(T, t-1), not any_plan.
supports_subgoal(t) :- do(A, t), add(A, T), needed(T, t).
:- not supports_subgoal(t), not any_plan.

#program check(t).

#external query(t).
:- query(t), not goals_ready(t).                   % level_off.lp: a necessary condition
:- query(t), goal(G), not holds(G, t).
:- query(t), goal(G), not needed(G, t), not any_plan.
:- query(t), needed(T, t), not goal(T), not any_plan.

#show do/2.
