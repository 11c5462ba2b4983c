% heuristic.lp -- sequential plans: decision preferences for clasp's domain heuristic.
%
% Loaded with sequential.lp. Nothing here changes which plans exist: #heuristic only tells the
% solver which atom to decide first and with which sign, and only when clasp runs with
% --heuristic=Domain (gstl/planning/heuristics.py sets the options; otherwise these directives
% are ignored). Which variant is on is the constant seq_heuristic, chosen by measurement across
% the shared domains (tests/benchmarks/bench_clasp.py), never on one:
%   1  actions false first: decide do(A, t) false unless propagation forces it (SAT planners'
%      negative default phase: few actions, so few effects to reconcile);
%   2  goals first, latest step first: decide holds(G, t) true for the goals, at larger t
%      before smaller (a backward-chaining order, as in Rintanen's planning heuristics);
%   3  relaxed-plan preference: decide do(A, t) true first for the actions of a relaxed plan
%      (relaxed_plan(A), written by the driver), at their relaxed level or later.
% Reads action_at/2 (levels.lp), do/2 and holds/2 (extraction.lp), goal/1, relaxed_plan/1,
% relaxed_level/2.

#const seq_heuristic = 0.

#program step(t).

#heuristic do(A, t) : action_at(A, t), seq_heuristic = 1. [1, false]
#heuristic holds(G, t) : goal(G), term_at(G, t), seq_heuristic = 2. [t, true]
#heuristic do(A, t) : action_at(A, t), relaxed_plan(A), relaxed_level(A, K), K <= t,
                      seq_heuristic = 3. [1, true]
