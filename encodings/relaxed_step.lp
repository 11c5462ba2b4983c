% relaxed_step.lp -- relaxed exists-step plans (Wehrle and Rintanen, "Planning as satisfiability
% with relaxed exists-step plans", 2007) for the satisficing search's program without term
% mutexes (gstl/planning/satisficing.py, semantics="relaxed"), loaded instead of exists_chain.lp.
%
% A step's actions run in the driver's fixed order (gstl.planning.exists_step.relaxed_order:
% enablers first), and each one's preconditions must hold in the state the actions before it IN
% THE STEP produced, not only at the step's start: a walk of several moves, each enabling the
% next, is one step. The state is the sequence's, so the plan is consumed as its linearisation
% (the driver re-checks it by a sequential simulation). Linear size, no pair of actions: for each
% term T the actions that need, may add or may delete it form a chain in that order
% (chain_first(T, X), chain_next(T, X, Y), chain_last(T, X), written by the driver), and
%   before(T, X, t)  T holds just before X's place in step t (first: holds(T, t-1));
%   after(T, X, t)   T holds just after it: X (chosen) adds T, or T held before and X does not
%                    remove it (deletes/2 is del without add: adding wins, as in the simulator);
%   holds(T, t)      after the chain's last action; a term no action touches persists.
% A chosen action needs before(T, A, t) for each precondition T.
%
% relaxed_steps. (a fact here) switches off extraction.lp's frame axiom, holds/2 from added/2,
% and its "preconditions hold at t-1" constraint, which this file replaces: the gate comes with
% the replacement, so neither can be loaded without the other. The rest of extraction.lp (the
% choice, empty steps, the goals, the relevance part, inactive while the driver sets any_plan)
% stays. The levels (levels.lp) stay the standard graph: an action of step t is still one of
% action level t, a restriction only, so every plan found is valid (the state above is exact).
% Term mutexes (mutex.lp) do not hold for relaxed steps and must never be loaded with this file;
% neither do conditional effects (the driver keeps exists_chain.lp for tasks with them).
% same_agent stays (one agent, one action per step: what level_off.lp's counting bound assumes).
% Reads chain_first/2, chain_next/3, chain_last/2, pre/2, add/2, deletes/2 (levels.lp), agent/2,
% action_at/2, do/2 and holds/2 (extraction.lp). Derives action_mutex/3 only for same_agent.

#program base.

relaxed_steps.
touched(T) :- chain_first(T, _).

#program step(t).

before(T, X, t) :- chain_first(T, X), holds(T, t-1).
before(T, Y, t) :- chain_next(T, X, Y), after(T, X, t).
after(T, X, t) :- before(T, X, t), not deletes(X, T).
after(T, X, t) :- before(T, X, t), deletes(X, T), not do(X, t).
after(T, X, t) :- do(X, t), add(X, T).
holds(T, t) :- chain_last(T, X), after(T, X, t).
holds(T, t) :- holds(T, t-1), term_at(T, t), not touched(T).
:- do(A, t), pre(A, T), not before(T, A, t).

action_mutex_because(A, B, t, same_agent) :-
    action_at(A, t), agent(A, G), agent(B, G), action_at(B, t), A != B.
action_mutex(A, B, t) :- action_mutex_because(A, B, t, _).
action_mutex(B, A, t) :- action_mutex_because(A, B, t, _).
