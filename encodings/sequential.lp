% sequential.lp -- sequential plans (--sequential): one action per step.
%
% Loaded with extraction.lp instead of action_mutex.lp. Extraction already asks every step to
% act; this file allows at most one action, so the minimal horizon is the optimal plan length.
% The planning graph is then the sequential one: with action_mutex.lp absent every two distinct
% actions are mutex, only a no-op or one action adding both makes two terms compatible (mutex.lp),
% and the term mutexes that extraction uses as state invariants are much stronger than the
% parallel graph's.
% Conditional effects need nothing here: with one action per step no two actions share a step,
% so their effects fire as extraction.lp computes them from the state before the step.

#program step(t).

:- 2 { do(A, t) : action_at(A, t) }.
