% exists_chain.lp -- exists-step plans with a linear-size encoding of the step constraints
% (Rintanen, Heljanko, Niemela 2006, the chain encoding Madagascar uses): loaded instead of
% exists_step.lp by the satisficing search's program without term mutexes (mutex.lp absent), the
% only program that needs no action_mutex/3 pair beyond the ones kept below.
%
% Same plans as exists_step.lp: a step may not hold A before B (in step_order) when A may delete
% a precondition of B or A may add a term B may delete. exists_step.lp grounds those pairs, per
% level, as action_mutex/3 (transport task04, level 7: about 100,000 pairs of 1032 actions: most
% of the grounding). Here the pairs are never formed: for each term T the actions that touch it
% are put in a chain, in step_order (chain_next(T, X, Y): Y is the next action after X,
% written by the driver, gstl/planning/satisficing.py), and
%   deleted_before(T, Y, t)  an action of step t before Y in T's chain may delete T;
%   added_before(T, Y, t)    an action of step t before Y in T's chain may add T;
% so "A before B, A deletes T, B needs T" is the constraint deleted_before(T, B, t), do(B, t),
% pre(B, T): the same pairs, in atoms linear in the number of actions per term and level.
% The two other reasons of exists_step.lp stay pairwise (they are rare): changes_condition (only
% with conditional effects) and same_agent (one agent does one thing per step, gstl's own
% theories); both give action_mutex/3, which extraction.lp forbids in one step.
% Reads deletes/2, cond_adds/2, cond_deletes/2, condition/2, cond_effect/4 (levels.lp),
% action_at/2 (levels.lp), do/2 (extraction.lp), step_order/2, agent/2, chain_next/3.
% Derives nothing else: compatible/3 and needs_clash/3 (the term mutexes' input) are not here,
% so this file must not be loaded with mutex.lp.

#program base.

may_delete(A, T) :- deletes(A, T).
may_delete(A, T) :- cond_deletes(A, T).
may_add(A, T) :- add(A, T).
may_add(A, T) :- cond_adds(A, T).

exists_conflict(A, B, changes_condition) :- changes(A, T), condition(E, T),
                                            cond_effect(E, B, _, _), A != B.
ordered_conflict(A, B, R) :- exists_conflict(A, B, R), step_order(A, N), step_order(B, M),
                             N < M.
changes(A, T) :- condition(_, T), may_add(A, T).
changes(A, T) :- condition(_, T), may_delete(A, T).

#program step(t).

deleted_before(T, Y, t) :- chain_next(T, X, Y), do(X, t), may_delete(X, T).
deleted_before(T, Y, t) :- chain_next(T, X, Y), deleted_before(T, X, t).
:- deleted_before(T, B, t), do(B, t), pre(B, T).

added_before(T, Y, t) :- chain_next(T, X, Y), do(X, t), may_add(X, T).
added_before(T, Y, t) :- chain_next(T, X, Y), added_before(T, X, t).
:- added_before(T, B, t), do(B, t), may_delete(B, T).

action_mutex_because(A, B, t, R) :- ordered_conflict(A, B, R), action_at(A, t), action_at(B, t).
action_mutex_because(A, B, t, same_agent) :-
    action_at(A, t), agent(A, G), agent(B, G), action_at(B, t), A != B.
action_mutex(A, B, t) :- action_mutex_because(A, B, t, _).
action_mutex(B, A, t) :- action_mutex_because(A, B, t, _).
