% levels.lp -- forward expansion of the planning graph (Algorithm 2 of the paper, first half).
%
% Reads the fact schema: term/1, action/1, pre/2, add/2, del/2, init/1.
% Derives, for every level t = 1, 2, ... (one #program step(t) per level):
%   term_at(T, 0)        T is in the initial term level (init/1).
%   action_at(A, t)      action A is in action level t: all its preconditions are in term level
%                        t-1 (else lacks_pre(A, t)) and no two of them are mutex there (else
%                        needs_mutex(A, t)).
%   term_at(T, t)        T is in term level t: it persists from level t-1 by its no-op, or an
%                        action of level t adds it.
%   new_term(T, t)       T appears for the first time in term level t.
%   deletes(A, T)        A really removes T: del(A, T) without add(A, T) (adding wins, as in the
%                        simulator: the next state is (state - del) + add).
%   term_below(T, t+1)   (#program check(t)) T is in term level t, as seen from level t+1.
%
% Why term_below/2: step(t) reads the level below only through predicates that step(t) never
% derives. The grounder analyses a program part before its parameter is known, so a literal
% "not term_at(P, t-1)" next to the head term_at(T, t) looks like a negative loop, and the
% whole graph would be left to the solver instead of being computed as facts. check(t) hands
% level t over (it must be grounded in its own call, after step(t)); check(0) hands over the
% initial level.
% Levels only grow (a term once present stays present by its no-op); everything here is
% stratified and computed by the grounder; nothing is guessed.

#program base.

deletes(A, T) :- del(A, T), not add(A, T).
term_at(T, 0) :- init(T).

#program step(t).

lacks_pre(A, t) :- pre(A, P), not term_below(P, t).
needs_mutex(A, t) :- pre(A, P), pre(A, Q), P < Q, mutex_below(P, Q, t).
action_at(A, t) :- action(A), not lacks_pre(A, t), not needs_mutex(A, t).

term_at(T, t) :- term_below(T, t).                 % no-op persistence
term_at(T, t) :- action_at(A, t), add(A, T).
new_term(T, t) :- term_at(T, t), not term_below(T, t).

#program check(t).

term_below(T, t+1) :- term_at(T, t).
