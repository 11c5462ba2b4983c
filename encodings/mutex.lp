% mutex.lp -- term mutexes and no-op mutexes (Algorithm 2 of the paper, second half).
%
% Derives, for level t:
%   noop_mutex(T, B, t)   the no-op of T (pre T, add T) and action B of level t are mutex:
%                         B deletes T (inconsistent effects / interference), or a precondition
%                         of B is mutex with T in term level t-1 (competing needs). (Extraction
%                         needs only the first reason; the second is covered there by the
%                         subgoal mutexes of the level below.)
%   compatible(T1, T2, t) some pair of supporters of T1 and T2 at level t is not mutex
%                         (supporters: the no-op of a term present below, actions adding it).
%   term_mutex(T1, T2, t) with T1 < T2: no such pair; every supporter of T1 is mutex with
%                         every supporter of T2.
%   mutex_below(T1, T2, t+1), mutex_with_below(T1, T2, t+1)   (#program check(t)) the term
%                         mutexes of level t as seen from level t+1, ordered and in both orders.
% Mutexes between two distinct actions come from action_mutex.lp (parallel plans only); with
% sequential plans two distinct actions never share a level, so that file is not loaded and only
% no-ops and one action adding both terms can make two terms compatible.
% Only pairs that can be mutex are examined (mutex_candidate/3): pairs mutex at t-1 (mutexes
% only shrink among persisting terms), a term below whose no-op clashes with an action adding a
% new term (otherwise that no-op and that action support both), and pairs of new terms. The
% grounding follows the mutex relation and the clashes, not all term pairs at every level.

#program step(t).

noop_mutex(T, B, t) :- action_at(B, t), deletes(B, T), term_below(T, t).
noop_mutex(T, B, t) :- action_at(B, t), pre(B, P), mutex_with_below(P, T, t).

% Pairs worth examining (every other pair is compatible by construction):
mutex_candidate(T1, T2, t) :- mutex_below(T1, T2, t).         % mutex below, both persist
pair_candidate(T1, T2, t) :- new_term(T2, t), add(B, T2), action_at(B, t),
                             noop_mutex(T1, B, t).             % T1's no-op clashes with an adder
pair_candidate(T1, T2, t) :- new_term(T1, t), new_term(T2, t), T1 != T2.   % both new
mutex_candidate(T1, T2, t) :- pair_candidate(T1, T2, t), T1 < T2.
mutex_candidate(T2, T1, t) :- pair_candidate(T1, T2, t), T2 < T1.

% two no-ops
compatible(T1, T2, t) :- mutex_candidate(T1, T2, t), term_below(T1, t), term_below(T2, t),
                         not mutex_below(T1, T2, t).
% one action adds both
compatible(T1, T2, t) :- mutex_candidate(T1, T2, t), add(A, T1), add(A, T2), action_at(A, t).
% a no-op and an action
compatible(T1, T2, t) :- mutex_candidate(T1, T2, t), term_below(T1, t),
                         add(B, T2), action_at(B, t), not noop_mutex(T1, B, t).
compatible(T1, T2, t) :- mutex_candidate(T1, T2, t), term_below(T2, t),
                         add(B, T1), action_at(B, t), not noop_mutex(T2, B, t).

term_mutex(T1, T2, t) :- mutex_candidate(T1, T2, t), not compatible(T1, T2, t).

#program check(t).

mutex_below(T1, T2, t+1) :- term_mutex(T1, T2, t).
mutex_with_below(T1, T2, t+1) :- term_mutex(T1, T2, t).
mutex_with_below(T2, T1, t+1) :- term_mutex(T1, T2, t).
