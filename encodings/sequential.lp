% sequential.lp -- one action per step (loaded instead of action_mutex.lp for sequential plans).
%
% Derives nothing; constrains extraction: at most one do(A, t) per level t. Every two distinct
% actions are thereby mutex, which mutex.lp already assumes when action_mutex.lp is absent.

#program step(t).

:- 2 { do(A, t) : action_at(A, t) }.
