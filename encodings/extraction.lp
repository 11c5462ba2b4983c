% extraction.lp -- backward solution extraction (Algorithm 3 of the paper), the guessing part.
%
% At horizon h (the last term level, #external query(h) true) the goals are the subgoals of level
% h. At each level t the solver chooses supporters of the subgoals:
%   do(A, t)        action A is chosen in action level t (the plan's parallel step t).
%   needed(T, t)    T is a subgoal of term level t.
%   persists(T, t)  subgoal T is supported by its no-op (no chosen action of level t adds it).
%   required(T, t-1) what level t asks of level t-1: the preconditions of the chosen actions and
%                   the terms carried by no-ops.  needed(T, t-1) is exactly required(T, t-1), so
%                   subgoals flow down from the goals to level 0, where only initial terms exist.
% Constraints: chosen supporters are pairwise non-mutex (actions with actions, actions with the
% chosen no-ops: a no-op is mutex with a deleter of its term, and by competing needs, which the
% subgoal constraint one level down already excludes), subgoals of one level are pairwise non-mutex, every chosen action adds a subgoal
% of its level (no idle actions), and no step is empty (a plan with an empty step is a shorter
% plan, already found at a smaller horizon).  Given do/2, everything else is determined, so each
% plan is one answer set.
% needed/2 is a choice constrained from the level above rather than derived from it: clingo's
% incremental grounding needs every atom of level t to be defined in step(t), and the level
% above is grounded later (or never, when t is the horizon).

#program base.

{ needed(T, 0) : term_at(T, 0) }.

#program step(t).

{ do(A, t) : action_at(A, t) }.
{ needed(T, t) : term_at(T, t) }.

added(T, t) :- do(A, t), add(A, T).
persists(T, t) :- needed(T, t), not added(T, t).

required(T, t-1) :- do(A, t), pre(A, T).
required(T, t-1) :- persists(T, t).
:- required(T, t-1), not needed(T, t-1).
:- needed(T, t-1), not required(T, t-1).

:- do(A, t), do(B, t), A < B, action_mutex(A, B, t).
:- persists(T, t), do(B, t), deletes(B, T).     % no-op against a deleter
:- needed(T1, t), needed(T2, t), term_mutex(T1, T2, t).

supports_subgoal(A, t) :- do(A, t), add(A, T), needed(T, t).
:- do(A, t), not supports_subgoal(A, t).

acting(t) :- do(_, t).
:- not acting(t).

#program check(t).

#external query(t).
:- query(t), not goals_ready(t).                   % level_off.lp: a necessary condition
:- query(t), goal(G), not needed(G, t).
:- query(t), needed(T, t), not goal(T).

#show do/2.
