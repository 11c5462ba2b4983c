% mutex.lp -- term mutexes and no-op mutexes (Algorithm 2 of the paper, second half).
%
% Derives, for level t:
%   noop_mutex(T, B, t)   the no-op of T (pre T, add T) and action B of level t are mutex:
%                         B deletes T (inconsistent effects / interference), or a precondition
%                         of B is mutex with T in term level t-1 (competing needs). (Extraction
%                         needs only the first reason; the second is covered there by the
%                         subgoal mutexes of the level below.)
%   noop_mutex_effect(T, E, t)   the same for the no-op of T and conditional effect E firing:
%                         E's action surely deletes T, or a term of effect_pre(E, _) is mutex
%                         with T in term level t-1.
%   compatible(T1, T2, t) some pair of supporters of T1 and T2 at level t is not mutex
%                         (supporters: the no-op of a term present below, actions adding it, and
%                         conditional effects of level t adding it, effect_at/2).
%   term_mutex(T1, T2, t) with T1 < T2: no such pair; every supporter of T1 is mutex with
%                         every supporter of T2.
%   mutex_below(T1, T2, t+1), mutex_with_below(T1, T2, t+1)   (#program check(t)) the term
%                         mutexes of level t as seen from level t+1, ordered and in both orders.
% Mutexes between two distinct actions come from action_mutex.lp (parallel plans only); with
% sequential plans two distinct actions never share a level, so that file is not loaded and only
% no-ops and one action adding both terms can make two terms compatible.
%
% Soundness (no state reached by a valid plan holds two terms mutex at its level), by induction
% over the steps: each term true after step t has a supporter that was active in the step -- the
% action or fired effect that added it, or, when nothing added it, its no-op (it held before and
% nothing deleted it). Two active supporters are never called mutex here:
% - competing needs: all their needs (preconditions, effect_pre/2) held together at t-1, and no
%   two terms of that state are mutex at t-1 (the induction);
% - the no-op of T1 against B: only B's unconditional deletes count (deletes/2). A conditional
%   delete counts for parallelism (action_mutex.lp), never here: T1 may persist past B when the
%   delete's condition is false, so it says nothing about the states reached.
% - two distinct actions (action_mutex.lp): a valid step never holds a mutex pair; one action
%   with two of its effects: only their needs can clash.
% Fewer mutexes than possible is sound (extraction tracks the state exactly; mutexes only
% filter); an extra one would not be.
% Only pairs that can be mutex are examined (mutex_candidate/3): pairs mutex at t-1 (mutexes
% only shrink among persisting terms), a term below whose no-op clashes with an action adding a
% new term (otherwise that no-op and that action support both), and pairs of new terms. The
% grounding follows the mutex relation and the clashes, not all term pairs at every level.

#program step(t).

noop_mutex(T, B, t) :- expand(t), action_at(B, t), deletes(B, T), term_below(T, t).
noop_mutex(T, B, t) :- expand(t), action_at(B, t), pre(B, P), mutex_with_below(P, T, t).
noop_mutex_effect(T, E, t) :- expand(t),
                              effect_at(E, t), cond_effect(E, B, _, add), noop_mutex(T, B, t).
noop_mutex_effect(T, E, t) :- expand(t),
                              effect_at(E, t), cond_effect(E, _, _, add), condition(E, C),
                              mutex_with_below(C, T, t).

% Pairs worth examining (every other pair is compatible by construction):
mutex_candidate(T1, T2, t) :- expand(t), mutex_below(T1, T2, t).         % mutex below, both persist
pair_candidate(T1, T2, t) :- expand(t), new_term(T2, t), add(B, T2), action_at(B, t),
                             noop_mutex(T1, B, t).             % T1's no-op clashes with an adder
pair_candidate(T1, T2, t) :- expand(t),
                             new_term(T2, t), cond_effect(E, _, T2, add), effect_at(E, t),
                             noop_mutex_effect(T1, E, t).      % ... or with an effect adding it
pair_candidate(T1, T2, t) :- expand(t), new_term(T1, t), new_term(T2, t), T1 != T2.   % both new
mutex_candidate(T1, T2, t) :- expand(t), pair_candidate(T1, T2, t), T1 < T2.
mutex_candidate(T2, T1, t) :- expand(t), pair_candidate(T1, T2, t), T2 < T1.

% two no-ops
compatible(T1, T2, t) :- expand(t),
                         mutex_candidate(T1, T2, t), term_below(T1, t), term_below(T2, t),
                         not mutex_below(T1, T2, t).
% one action adds both
compatible(T1, T2, t) :- expand(t),
                         mutex_candidate(T1, T2, t), add(A, T1), add(A, T2), action_at(A, t).
% a no-op and an action
compatible(T1, T2, t) :- expand(t), mutex_candidate(T1, T2, t), term_below(T1, t),
                         add(B, T2), action_at(B, t), not noop_mutex(T1, B, t).
compatible(T1, T2, t) :- expand(t), mutex_candidate(T1, T2, t), term_below(T2, t),
                         add(B, T1), action_at(B, t), not noop_mutex(T2, B, t).

% one action: an unconditional add and a conditional one (the effect's needs are non-mutex,
% effect_at/2), or two conditional ones whose needs are pairwise non-mutex at t-1
compatible(T1, T2, t) :- expand(t), mutex_candidate(T1, T2, t), add(A, T1), action_at(A, t),
                         cond_effect(E, A, T2, add), effect_at(E, t).
compatible(T1, T2, t) :- expand(t), mutex_candidate(T1, T2, t), add(A, T2), action_at(A, t),
                         cond_effect(E, A, T1, add), effect_at(E, t).
compatible(T1, T2, t) :- expand(t), mutex_candidate(T1, T2, t),
                         cond_effect(E, A, T1, add), effect_at(E, t),
                         cond_effect(F, A, T2, add), effect_at(F, t), not effects_clash(E, F, t).
effects_clash(E, F, t) :- expand(t), effect_at(E, t), cond_effect(E, A, _, add), effect_pre(E, P),
                          mutex_with_below(P, Q, t), effect_pre(F, Q),
                          cond_effect(F, A, _, add), effect_at(F, t).
% a no-op and a conditional effect
compatible(T1, T2, t) :- expand(t), mutex_candidate(T1, T2, t), term_below(T1, t),
                         cond_effect(E, _, T2, add), effect_at(E, t),
                         not noop_mutex_effect(T1, E, t).
compatible(T1, T2, t) :- expand(t), mutex_candidate(T1, T2, t), term_below(T2, t),
                         cond_effect(E, _, T1, add), effect_at(E, t),
                         not noop_mutex_effect(T2, E, t).

term_mutex(T1, T2, t) :- expand(t), mutex_candidate(T1, T2, t), not compatible(T1, T2, t).

#program check(t).

mutex_below(T1, T2, t+1) :- term_mutex(T1, T2, t).
mutex_with_below(T1, T2, t+1) :- term_mutex(T1, T2, t).
mutex_with_below(T2, T1, t+1) :- term_mutex(T1, T2, t).
