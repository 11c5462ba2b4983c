% levels.lp -- forward expansion of the planning graph (Algorithm 2 of the paper, first half).
%
% Reads the fact schema: term/1, action/1, pre/2, add/2, del/2, init/1, and the conditional
% effects as the driver normalises them (gstl/planning/proposer.py, conditional_facts): the
% schema's add_if(A, T, C) / del_if(A, T, C), C a term or a tuple of terms, become
%   cond_effect(E, A, T, add|del)   effect E of action A adds (deletes) T when its condition holds
%   condition(E, C)                 C is one of the terms of E's condition (none: always fires)
% (a tuple's members cannot be listed by a rule without knowing its length, hence the driver).
% Derives, for every level t = 1, 2, ... (one #program step(t) per level):
%   term_at(T, 0)        T is in the initial term level (init/1).
%   action_at(A, t)      action A is in action level t: all its preconditions are in term level
%                        t-1 (else lacks_pre(A, t)) and no two of them are mutex there (else
%                        needs_mutex(A, t)).
%   term_at(T, t)        T is in term level t: it persists from level t-1 by its no-op, or an
%                        action of level t adds it, or a conditional effect of level t does.
%   new_term(T, t)       T appears for the first time in term level t.
%   deletes(A, T)        A really removes T: del(A, T) without add(A, T) (adding wins, as in the
%                        simulator: the next state is (state - del) + add).
%   cond_adds(A, T), cond_deletes(A, T)   a conditional effect of A adds (really removes) T.
%                        What A may add is add/2 or cond_adds/2, what it may remove deletes/2 or
%                        cond_deletes/2 (gstl.theory.Action.may_add/may_delete); kept apart so
%                        that a task without conditional effects grounds as before.
%   effect_pre(E, P)     P must hold for effect E to fire: a precondition of its action or a term
%                        of its condition. cond_term(C): C is the condition of some effect.
%   effect_at(E, t)      conditional effect E can fire at level t: its action is in level t, its
%                        condition terms are in term level t-1, and no two of effect_pre(E, _)
%                        are mutex there (no reachable state lets it fire otherwise).
%   term_below(T, t+1)   (#program check(t)) T is in term level t, as seen from level t+1.
%
% Why term_below/2: step(t) reads the level below only through predicates that step(t) never
% derives. The grounder analyses a program part before its parameter is known, so a literal
% "not term_at(P, t-1)" next to the head term_at(T, t) looks like a negative loop, and the
% whole graph would be left to the solver instead of being computed as facts. check(t) hands
% level t over (it must be grounded in its own call, after step(t)); check(0) hands over the
% initial level.
%   expand(t)            level t is derived here (every rule of step(t) in levels.lp, mutex.lp,
%                        level_off.lp and action_mutex.lp needs it); false when the driver has
%                        copied level t from the level where the graph levelled off
%                        (frozen(t), encodings/frozen.lp), so nothing of it is derived twice.
% Levels only grow (a term once present stays present by its no-op); everything here is
% stratified and computed by the grounder; nothing is guessed.

#program base.

deletes(A, T) :- del(A, T), not add(A, T).
cond_adds(A, T) :- cond_effect(_, A, T, add).
cond_deletes(A, T) :- cond_effect(_, A, T, del), not add(A, T).
effect_pre(E, P) :- cond_effect(E, A, _, _), pre(A, P).
effect_pre(E, C) :- condition(E, C).
cond_term(C) :- condition(_, C).
term_at(T, 0) :- init(T).

#program step(t).

expand(t) :- not frozen(t).
lacks_pre(A, t) :- expand(t), pre(A, P), not term_below(P, t).
needs_mutex(A, t) :- expand(t), pre(A, P), pre(A, Q), P < Q, mutex_below(P, Q, t).
action_at(A, t) :- expand(t), action(A), not lacks_pre(A, t), not needs_mutex(A, t).

term_at(T, t) :- expand(t), term_below(T, t).                 % no-op persistence
term_at(T, t) :- expand(t), action_at(A, t), add(A, T).

effect_lacks(E, t) :- expand(t), cond_effect(E, A, _, _), action_at(A, t), condition(E, C),
                      not term_below(C, t).
effect_needs_mutex(E, t) :- expand(t), cond_effect(E, A, _, _), action_at(A, t),
                            effect_pre(E, P), effect_pre(E, Q), P < Q, mutex_below(P, Q, t).
effect_at(E, t) :- expand(t), cond_effect(E, A, _, _), action_at(A, t),
                   not effect_lacks(E, t), not effect_needs_mutex(E, t).
term_at(T, t) :- expand(t), effect_at(E, t), cond_effect(E, _, T, add).
new_term(T, t) :- expand(t), term_at(T, t), not term_below(T, t).

#program check(t).

term_below(T, t+1) :- term_at(T, t).
