% exists_step.lp -- exists-step parallel plans (Rintanen, Heljanko, Niemela 2006; Madagascar):
% loaded instead of action_mutex.lp by the parallel mode with semantics "exists".
%
% Reads, beside the fact schema and the normalised conditional effects (levels.lp):
%   step_order(A, N)   a fixed total order of the actions (N distinct integers), written by the
%                      driver (gstl/planning/exists_step.py: the strongly connected components of
%                      the conflict graph below, in an order that puts an action before the
%                      actions that would disturb it whenever the graph allows).
% Derives:
%   exists_conflict(A, B, R)   (static) A run before B in one step could change what B sees or
%       leaves, for reason R:
%         deletes_precondition  A may delete a precondition of B;
%         deletes_add           A may add a term that B may delete (the later writer would win,
%                               the step's state says adding wins);
%         changes_condition     A may add or delete a term of the condition of an effect of B.
%       ("May": conditional effects count whatever their condition, cond_adds/2,
%       cond_deletes/2.) The converse orders are harmless: B deleting A's precondition after A
%       ran, B adding what A deleted, B changing A's conditions after A's effects fired.
%   action_mutex_because(A, B, t, R)   A and B of level t cannot share a step: R is one of the
%       reasons above, with A before B in step_order; or same_agent (one agent does one thing
%       per step, so the capacity bound of level_off.lp and the agents' meaning stay as they are).
%   action_mutex(A, B, t)   the relation, symmetric (what extraction.lp forbids in one step).
%   adds_at(A, T, t)        action A of level t adds T.
%   supporter_pair(A, B, t) A and B (distinct) add the two terms of a candidate pair of mutex.lp.
%   needs_clash(A, B, t)    competing needs, for those pairs of supporters only.
%   compatible(T1, T2, t)   as in action_mutex.lp: two distinct supporters, neither mutex nor
%       with clashing needs.
%
% What a step means. A step is a set S of actions, all of whose preconditions hold in the state s
% before it (extraction.lp); its state after is (s - deleted) | added, with each effect firing as
% its condition holds in s. Run one by one in step_order, S gives that same state, so the plan
% linearises, step by step in step_order, into a valid sequential plan. Why: take x before y in
% S. No conflict of x against y means x deletes no precondition of y (y is still applicable when
% its turn comes, by induction over the actions before it), x changes no term of y's conditions
% (y's effects fire as in s), and x adds nothing y deletes. So for every term, every action that
% may delete it comes before every action that adds it: the term ends true if some action adds
% it, false if some action deletes it and none adds it, as in s otherwise -- the step's state.
% This is the exists-step semantics with a fixed order; GRAPHPLAN's forall-step mutexes
% (action_mutex.lp) forbid both orders, so every forall-step plan is an exists-step plan here
% and the minimal horizon is never larger, usually much smaller.
%
% Why the term mutexes of mutex.lp stay sound: its induction needs only that the two supporters
% of a pair of terms true after a step are both in the step (so they are not mutex here) and that
% their needs held together in the state before it, which the semantics above guarantees.
%
% Who may consume such plans: the steps are not parallel in the simulator's sense (two actions
% of a step may interfere in the other order), so the driver returns the linearisation
% (gstl.planning.exists_step.ExistsStepCandidate.actions) and it is that sequence that is
% checked. The verifier schedules the actions of a step in parallel, so the paper's loop keeps
% action_mutex.lp (the default).
%
% Grounding: the conflicts are static (joins on a shared term, once); each level only joins
% them with the actions present, one ordered pair at a time.

#program base.

exists_conflict(A, B, deletes_precondition) :- deletes(A, T), pre(B, T), A != B.
exists_conflict(A, B, deletes_precondition) :- cond_deletes(A, T), pre(B, T), A != B.
exists_conflict(A, B, deletes_add) :- add(A, T), deletes(B, T), A != B.
exists_conflict(A, B, deletes_add) :- add(A, T), cond_deletes(B, T), A != B.
exists_conflict(A, B, deletes_add) :- cond_adds(A, T), deletes(B, T), A != B.
exists_conflict(A, B, deletes_add) :- cond_adds(A, T), cond_deletes(B, T), A != B.
exists_conflict(A, B, changes_condition) :- changes(A, T), condition(E, T),
                                            cond_effect(E, B, _, _), A != B.
ordered_conflict(A, B, R) :- exists_conflict(A, B, R), step_order(A, N), step_order(B, M),
                             N < M.

changes(A, T) :- condition(_, T), add(A, T).
changes(A, T) :- condition(_, T), deletes(A, T).
changes(A, T) :- condition(_, T), cond_adds(A, T).
changes(A, T) :- condition(_, T), cond_deletes(A, T).

#program step(t).

action_mutex_because(A, B, t, R) :- ordered_conflict(A, B, R), action_at(A, t), action_at(B, t).
action_mutex_because(A, B, t, same_agent) :-
    action_at(A, t), agent(A, G), agent(B, G), action_at(B, t), A != B.

action_mutex(A, B, t) :- action_mutex_because(A, B, t, _).
action_mutex(B, A, t) :- action_mutex_because(A, B, t, _).

% Two distinct actions supporting two terms, as in action_mutex.lp (with this file's relation),
% and competing needs (a precondition of A mutex with one of B at t-1), joined only for the
% pairs the graph asks about (supporter_pair/3: A and B add the two terms of a candidate pair
% of mutex.lp; needs_clash/3 is read nowhere else): extraction does not need it as a
% constraint, since both preconditions would hold at t-1, a state its term mutexes already rule
% out; all pairs of a level would be most of the grounding (transport task03, level 6: 200,000
% atoms; joined over every pair, gripper task09 levels 2-3 took 1.1 and 2.0 s, 0.23 and 0.10 s
% over supporter pairs; satellite task08 levels 1-2 1.2 and 15 s, 0.04 and 1.6 s). adds_at/3
% (the adders of a level) gives the grounder the supporters of a term directly.
adds_at(A, T, t) :- action_at(A, t), add(A, T).
supporter_pair(A, B, t) :- mutex_candidate(T1, T2, t), adds_at(A, T1, t), adds_at(B, T2, t),
                           A != B.
needs_clash(A, B, t) :- supporter_pair(A, B, t), pre(A, P), mutex_with_below(P, Q, t), pre(B, Q).
compatible(T1, T2, t) :- mutex_candidate(T1, T2, t), adds_at(A, T1, t), adds_at(B, T2, t),
                         A != B, not action_mutex(A, B, t), not needs_clash(A, B, t).

#program base.

conditional_task :- cond_effect(_, _, _, _).
supporter_of(act(A), A) :- conditional_task, action(A).
supporter_of(eff(E), A) :- cond_effect(E, A, _, _).
supporter_needs(act(A), P) :- conditional_task, pre(A, P).
supporter_needs(eff(E), P) :- effect_pre(E, P).

#program step(t).

supporter(act(A), T, t) :- conditional_task, add(A, T), action_at(A, t).
supporter(eff(E), T, t) :- cond_effect(E, _, T, add), effect_at(E, t).
effect_pair(eff(E), Y, t) :- mutex_candidate(T1, T2, t), supporter(eff(E), T1, t),
                             supporter(Y, T2, t).
effect_pair(X, eff(F), t) :- mutex_candidate(T1, T2, t), supporter(X, T1, t),
                             supporter(eff(F), T2, t).
supporters_clash(X, Y, t) :- effect_pair(X, Y, t), supporter_needs(X, P),
                             mutex_with_below(P, Q, t), supporter_needs(Y, Q).
compatible(T1, T2, t) :- mutex_candidate(T1, T2, t), supporter(X, T1, t), supporter(Y, T2, t),
                         effect_pair(X, Y, t), supporter_of(X, A), supporter_of(Y, B), A != B,
                         not action_mutex(A, B, t), not supporters_clash(X, Y, t).
