% extraction.lp -- solution extraction over the planning graph (Algorithm 3 of the paper), with
% the state tracked; parallel plans (with action_mutex.lp) and sequential ones (with
% sequential.lp) alike.
%
% At horizon h (the last term level, #external query(h) true) the solver chooses the steps:
%   do(A, t)          action A is in the plan's step t, chosen among the actions of level t.
%                     Every step acts (an empty step is a shorter plan, found at a smaller
%                     horizon); chosen actions are pairwise non-mutex in their level.
%   fires(E, t)       conditional effect E fires in step t: its action is chosen and every term
%                     of its condition holds at t-1 (cond_effect/4, condition/2, see levels.lp).
%   held_below(C, t+1)  (#program check(t)) condition term C holds after step t, as seen from
%                     step t+1. Read through it, not through holds(C, t-1): holds/2 depends on
%                     deleted/2, which would depend on holds/2 again through fires/2, and gringo,
%                     analysing step(t) before t is known, would see a loop and ground atoms of
%                     the next step (the same reason as term_below/2 in levels.lp).
%   added(T, t)       a chosen action of step t adds T, or a firing effect does.
%   deleted(T, t)     one deletes T (deletes/2), or a firing effect does.
%   holds(T, t)       T is true after step t: holds(T, 0) for the initial terms; then added, or
%                     true before and not deleted (the frame axiom: no-op persistence); adding
%                     wins, as in the simulator. Only terms of level t can hold (term_at/2
%                     bounds persistence).
% Constraints: every chosen action's preconditions hold at t-1; no state holds two terms that
% are mutex in its level (term_mutex/3: redundant for valid plans, but it refutes short horizons
% at once); the goals hold at the horizon.
% Relevance, the paper's backward extraction:
%   needed(T, t)      T is a subgoal of term level t: the goals at the horizon; below, the
%                     preconditions of the chosen actions and the subgoals no chosen action adds
%                     (they persist by their no-ops).
%                     A conditional effect that adds a subgoal needs its condition below.
%   needed_false(C, t)  C, a term of some effect's condition, must be false after step t: a
%                     chosen action of step t+1 has an effect that would delete a subgoal or add
%                     a term needed false, and C is a false term of its condition (every false
%                     one, so that the choice is determined); it stays needed false below unless
%                     a chosen action deletes it. This is what keeps the rule "drop the idle
%                     actions" sound when effects are conditional: dropping an action that made
%                     a condition false could make an effect fire.
%   supports_subgoal(A, t)   A adds a subgoal of its level or removes a term needed false there;
%                     every chosen action must (no idle actions, so padded versions of a
%                     forbidden plan never come back at larger horizons). Given do/2, needed/2
%                     and needed_false/2 are determined: one plan, one answer set.
% Backward extraction alone tracks only subgoals, so to refute a horizon the solver would have to
% rediscover, for every choice of actions, which terms are true; tracking the state is what makes
% refutation fast (gripper task03, parallel: 2.9 s instead of 6.5 s).
% #external any_plan (base): while true, relevance is off (needed/2 all false) and every valid
% plan counts. The driver sets it only to refute horizons below the first plan: a horizon
% without a valid plan has no relevant one either, and at the first horizon with a valid plan a
% relevant one exists (dropping the idle actions of a plan leaves a valid plan, and no step can
% become empty, or a shorter horizon would have had a plan). With conditional effects dropping the
% idle actions keeps every subgoal true and every term needed false false (the effects that add
% subgoals keep their conditions, the others keep a false condition term), but the shorter plan's
% own subgoals may differ, so it is dropped again until nothing is idle
% (gstl.planning.reference.prune does the same).
% #external empty_steps (base): while true, a step may be empty, so a plan of h steps is also one
% of every longer horizon. Only the satisficing search (gstl/planning/satisficing.py) sets it,
% to solve horizons out of order (geometrically, as Madagascar does); every other use keeps it
% false, so each plan stays one answer set and padded plans never come back.
% relaxed_steps (a fact of relaxed_step.lp only): that file replaces the state rules below (holds/2
% from added/2 and the frame axiom) and the "preconditions hold at t-1" constraint by its chains
% of relaxed exists-steps; the fact switches them off here, so they are gated by the file that
% replaces them (a #const set by the driver could be set without it, or it loaded without it).
% needed/2 is a choice constrained from the level above rather than derived from it: clingo's
% incremental grounding needs every atom of level t to be defined in step(t), and the level
% above is grounded later (or never, when t is the horizon).

#program base.

#external any_plan.
#external empty_steps.
holds(T, 0) :- init(T).
{ needed(T, 0) : term_at(T, 0) } :- not any_plan.
{ needed_false(C, 0) : cond_term(C) } :- not any_plan.

#program step(t).

{ do(A, t) : action_at(A, t) }.
acting(t) :- do(_, t).
:- not acting(t), not empty_steps.
:- do(A, t), do(B, t), A < B, action_mutex(A, B, t).
:- do(A, t), pre(A, T), not holds(T, t-1), not relaxed_steps.

fires(E, t) :- do(A, t), cond_effect(E, A, _, _), held_below(C, t) : condition(E, C).
added(T, t) :- do(A, t), add(A, T).
added(T, t) :- fires(E, t), cond_effect(E, _, T, add).
deleted(T, t) :- do(A, t), deletes(A, T).
deleted(T, t) :- fires(E, t), cond_effect(E, _, T, del).
holds(T, t) :- added(T, t), not relaxed_steps.
holds(T, t) :- holds(T, t-1), term_at(T, t), not deleted(T, t), not relaxed_steps.

:- holds(T1, t), holds(T2, t), term_mutex(T1, T2, t).

{ needed(T, t) : term_at(T, t) } :- not any_plan.
required(T, t-1) :- do(A, t), pre(A, T).
required(T, t-1) :- needed(T, t), not added(T, t).
:- required(T, t-1), not needed(T, t-1), not any_plan.
:- needed(T, t-1), not required(T, t-1), not any_plan.
required(C, t-1) :- fires(E, t), cond_effect(E, _, T, add), needed(T, t), condition(E, C).
required(C, t-1) :- fires(E, t), cond_effect(E, _, T, del), needed_false(T, t),
                    condition(E, C).

{ needed_false(C, t) : cond_term(C) } :- not any_plan.
required_false(C, t-1) :- needed_false(C, t), not deleted(C, t).
required_false(C, t-1) :- do(A, t), cond_effect(E, A, T, del), needed(T, t), condition(E, C),
                          not held_below(C, t).
required_false(C, t-1) :- do(A, t), cond_effect(E, A, T, add), needed_false(T, t),
                          condition(E, C), not held_below(C, t).
:- required_false(C, t-1), not needed_false(C, t-1), not any_plan.
:- needed_false(C, t-1), not required_false(C, t-1), not any_plan.

supports_subgoal(A, t) :- do(A, t), add(A, T), needed(T, t).
supports_subgoal(A, t) :- fires(E, t), cond_effect(E, A, T, add), needed(T, t).
supports_subgoal(A, t) :- do(A, t), deletes(A, T), needed_false(T, t).
supports_subgoal(A, t) :- fires(E, t), cond_effect(E, A, T, del), needed_false(T, t).
:- do(A, t), not supports_subgoal(A, t), not any_plan.

#program check(t).

#external query(t).
held_below(C, t+1) :- cond_term(C), holds(C, t).
:- query(t), not goals_ready(t).                   % level_off.lp: a necessary condition
:- query(t), goal(G), not holds(G, t).
:- query(t), goal(G), not needed(G, t), not any_plan.
:- query(t), needed(T, t), not goal(T), not any_plan.
:- query(t), needed_false(_, t), not any_plan.

#show do/2.
