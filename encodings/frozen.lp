% frozen.lp -- a level past level-off, copied from the level-off level instead of re-derived.
%
% Once level l has levelled off (level_off(l), level_off.lp: its terms and term mutexes equal
% those of level l-1), every later level is the same: level l+1's actions depend only on level
% l's terms and mutexes, which are level l-1's, so they are level l's actions, and so on by
% induction. The driver (gstl/planning/proposer.py) then grounds frozen(t, l) before step(t)
% for every t > l: frozen(t) switches off the rules that derive level t (expand(t), levels.lp),
% and the rules below copy what the other encodings read of a level. The copies are exactly the
% atoms the derivation would give, so plans, refutations and mutex constraints are unchanged;
% only the grounding of mutex.lp (every candidate pair and its supporters, level by level) is
% saved. Loaded for GRAPHPLAN graphs (sequential and forall-parallel), whose step(t) rules
% all carry expand(t); not for exists-step plans.
%
% Opt-in (Proposer(..., _freeze=True); proposer.FREEZE): same graph, same plans, but the ground
% program's order changes clasp's search, and gripper became slower.
% Copies, for level t from level l:
%   term_at/2, action_at/2, effect_at/2, term_mutex/3, action_mutex/3 (parallel plans);
%   level_off(t), which holds at t as it did at l.

#program frozen(t, l).

frozen(t).
term_at(T, t) :- term_at(T, l).
action_at(A, t) :- action_at(A, l).
effect_at(E, t) :- effect_at(E, l).
term_mutex(T1, T2, t) :- term_mutex(T1, T2, l).
action_mutex(A, B, t) :- action_mutex(A, B, l).
level_off(t).
