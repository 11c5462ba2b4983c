% action_mutex.lp -- mutexes between two distinct actions of one level (parallel plans only).
%
% Derives, for action level t:
%   action_mutex_because(A, B, t, R)  A and B (A != B, both in level t) are mutex for reason R:
%       inconsistent_effects  A may add a term that B may delete;
%       interference          A may delete a precondition of B;
%       changes_condition     A may add or delete a term of the condition of an effect of B;
%       competing_needs       a precondition of A is mutex with a precondition of B at t-1;
%       same_agent            A and B occupy the same agent (one hand does one thing at a time).
%     (The paper's "one deletes the other's add effect" is inconsistent_effects read from B.)
%     "May" counts conditional effects whatever their condition (cond_adds/2, cond_deletes/2): two
%     actions share a step only if every order gives the same state for every firing of their
%     effects. Then each action's effects fire as in the state before the step (no other action
%     of the step touches its condition), its preconditions survive, and no add meets a delete,
%     so every order gives (state - deletes) | adds. This is gstl.planning.simulator.interference,
%     rule for rule; competing needs adds nothing for states that hold no mutex pair. Counting a
%     condition or effect that will not fire only removes parallelism: a plan valid one action
%     per step never needs it.
%   action_mutex(A, B, t)  the relation, symmetric.
%   compatible(T1, T2, t)  (adds to mutex.lp) two distinct non-mutex actions support T1 and T2.
% Only actions present in level t are related, and each rule joins on a shared term or agent,
% so no rule enumerates all action pairs blindly.

#program step(t).

action_mutex_because(A, B, t, inconsistent_effects) :- expand(t),
    action_at(A, t), add(A, T), deletes(B, T), action_at(B, t), A != B.
action_mutex_because(A, B, t, interference) :- expand(t),
    action_at(A, t), deletes(A, T), pre(B, T), action_at(B, t), A != B.
% ... what conditional effects may do (cond_adds/2, cond_deletes/2, levels.lp)
action_mutex_because(A, B, t, inconsistent_effects) :- expand(t),
    action_at(A, t), add(A, T), cond_deletes(B, T), action_at(B, t), A != B.
action_mutex_because(A, B, t, inconsistent_effects) :- expand(t),
    action_at(A, t), cond_adds(A, T), deletes(B, T), action_at(B, t), A != B.
action_mutex_because(A, B, t, inconsistent_effects) :- expand(t),
    action_at(A, t), cond_adds(A, T), cond_deletes(B, T), action_at(B, t), A != B.
action_mutex_because(A, B, t, interference) :- expand(t),
    action_at(A, t), cond_deletes(A, T), pre(B, T), action_at(B, t), A != B.
action_mutex_because(A, B, t, changes_condition) :- expand(t),
    action_at(A, t), changes(A, T), condition(E, T), cond_effect(E, B, _, _), action_at(B, t),
    A != B.
action_mutex_because(A, B, t, competing_needs) :- expand(t),
    action_at(A, t), pre(A, P), mutex_with_below(P, Q, t), pre(B, Q), action_at(B, t), A != B.
action_mutex_because(A, B, t, same_agent) :- expand(t),
    action_at(A, t), agent(A, G), agent(B, G), action_at(B, t), A != B.

action_mutex(A, B, t) :- expand(t), action_mutex_because(A, B, t, _).
action_mutex(B, A, t) :- expand(t), action_mutex_because(A, B, t, _).

compatible(T1, T2, t) :- expand(t), mutex_candidate(T1, T2, t),
                         add(A, T1), action_at(A, t), add(B, T2), action_at(B, t), A != B,
                         not action_mutex(A, B, t).
% ... and where a conditional effect is one of the supporters (supporter/3: an action act(A) or
% a firing effect eff(E)), its condition must not be mutex with the other's needs at t-1 either.
% Nothing of this is grounded for a task without conditional effects.

#program base.

changes(A, T) :- condition(_, T), add(A, T).          % A may change T, a condition term
changes(A, T) :- condition(_, T), deletes(A, T).
changes(A, T) :- condition(_, T), cond_adds(A, T).
changes(A, T) :- condition(_, T), cond_deletes(A, T).
conditional_task :- cond_effect(_, _, _, _).
supporter_of(act(A), A) :- conditional_task, action(A).
supporter_of(eff(E), A) :- cond_effect(E, A, _, _).
supporter_needs(act(A), P) :- conditional_task, pre(A, P).
supporter_needs(eff(E), P) :- effect_pre(E, P).

#program step(t).

supporter(act(A), T, t) :- expand(t), conditional_task, add(A, T), action_at(A, t).
supporter(eff(E), T, t) :- expand(t), cond_effect(E, _, T, add), effect_at(E, t).
effect_pair(eff(E), Y, t) :- expand(t), mutex_candidate(T1, T2, t), supporter(eff(E), T1, t),
                             supporter(Y, T2, t).
effect_pair(X, eff(F), t) :- expand(t), mutex_candidate(T1, T2, t), supporter(X, T1, t),
                             supporter(eff(F), T2, t).
supporters_clash(X, Y, t) :- expand(t), effect_pair(X, Y, t), supporter_needs(X, P),
                             mutex_with_below(P, Q, t), supporter_needs(Y, Q).
compatible(T1, T2, t) :- expand(t),
                         mutex_candidate(T1, T2, t), supporter(X, T1, t), supporter(Y, T2, t),
                         effect_pair(X, Y, t), supporter_of(X, A), supporter_of(Y, B), A != B,
                         not action_mutex(A, B, t), not supporters_clash(X, Y, t).
