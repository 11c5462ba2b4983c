% action_mutex.lp -- mutexes between two distinct actions of one level (parallel plans only).
%
% Derives, for action level t:
%   action_mutex_because(A, B, t, R)  A and B (A != B, both in level t) are mutex for reason R:
%       inconsistent_effects  A adds a term that B deletes;
%       interference          A deletes a precondition of B;
%       competing_needs       a precondition of A is mutex with a precondition of B at t-1;
%       same_agent            A and B occupy the same agent (one hand does one thing at a time).
%     (The paper's "one deletes the other's add effect" is inconsistent_effects read from B.)
%   action_mutex(A, B, t)  the relation, symmetric.
%   compatible(T1, T2, t)  (adds to mutex.lp) two distinct non-mutex actions support T1 and T2.
% Only actions present in level t are related, and each rule joins on a shared term or agent,
% so no rule enumerates all action pairs blindly.

#program step(t).

action_mutex_because(A, B, t, inconsistent_effects) :-
    action_at(A, t), add(A, T), deletes(B, T), action_at(B, t), A != B.
action_mutex_because(A, B, t, interference) :-
    action_at(A, t), deletes(A, T), pre(B, T), action_at(B, t), A != B.
action_mutex_because(A, B, t, competing_needs) :-
    action_at(A, t), pre(A, P), mutex_with_below(P, Q, t), pre(B, Q), action_at(B, t), A != B.
action_mutex_because(A, B, t, same_agent) :-
    action_at(A, t), agent(A, G), agent(B, G), action_at(B, t), A != B.

action_mutex(A, B, t) :- action_mutex_because(A, B, t, _).
action_mutex(B, A, t) :- action_mutex_because(A, B, t, _).

compatible(T1, T2, t) :- mutex_candidate(T1, T2, t),
                         add(A, T1), action_at(A, t), add(B, T2), action_at(B, t), A != B,
                         not action_mutex(A, B, t).
