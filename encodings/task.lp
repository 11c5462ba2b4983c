% task.lp -- the task's conditions over the whole plan (gstl plan --task "... & []_[0,b] s").
%
% Loaded as an extra program part by the planner (gstl/planning/loop.py) only when the task
% has such conditions; the planner writes them as facts:
%   maintain(T)   T must hold throughout the plan: it holds initially and no step deletes it.
%   avoid(T)      T must hold nowhere in the plan: not initially, and no step makes it true.
% Reads holds/2 and deleted/2 of extraction.lp. A □ window shorter than the plan is not written
% here: the verifier alone checks it on the schedule.

#program base.

:- maintain(T), not init(T).
:- avoid(T), init(T).

#program step(t).

:- maintain(T), deleted(T, t).
:- avoid(T), holds(T, t).
