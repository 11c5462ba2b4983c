% budget.lp -- at most action_budget(K) actions in the whole plan (parallel plans).
%
% Loaded by the driver for one purpose: in sequential mode, once the landmark count has ruled out
% every horizon below h, a parallel plan with at most h actions, laid out one action per step,
% is a sequential plan of the optimal length h. Parallel plans are found far faster than
% sequential ones of the same length (logistics task04: 0.1 s against 40 s).
% With conditional effects the argument holds as well: action_mutex.lp lets two actions share a
% step only if every order of them gives the same state, so any linearisation is a valid plan.

#program check(t).

:- query(t), action_budget(K), #count{ A, T : do(A, T) } > K.
