% level_off.lp -- when the graph stops changing, and whether the goals can be extracted at all.
%
% Derives:
%   level_off(t)          term level t equals level t-1 and so do its mutexes; every later level
%                         would be the same, so a goal missing or mutex now stays so for ever.
%   goal_missing(G, t)    goal G is not in term level t.
%   goal_mutex(G1, G2, t) goals G1 < G2 are mutex in term level t.
%   goals_nonmutex(t)     all goals are in level t, pairwise non-mutex (the paper's test).
%   short_of_capacity(t)  t levels cannot add all open goals (goals not in init): every action
%                         that adds one has an agent, an agent does one action per level, and
%                         open_goals > t * capacity, where capacity sums over the agents the
%                         most open goals one of its actions adds (conditional effects,
%                         cond_adds/2, count whatever their condition). This counting bound is what
%                         pairwise mutexes cannot see ("one hand, three things to move: three
%                         levels"); without it the solver would have to refute every shorter
%                         horizon by search, a pigeonhole argument that takes exponential time.
%   goals_ready(t)        goals_nonmutex(t) and not short_of_capacity(t): extraction may succeed.
% New terms only appear and mutexes only disappear, so "nothing new and nothing dropped" is the
% whole level-off test.

#program base.

open_goal(G) :- goal(G), not init(G).
open_goals(N) :- N = #count{ G : open_goal(G) }.
goal_gain(A, N) :- action(A), N = #count{ G : add(A, G), open_goal(G); G : cond_adds(A, G), open_goal(G) },
                   N > 0.
unbounded_gain :- goal_gain(A, _), not agent(A, _).
agent_gain(G, M) :- agent(A, G), goal_gain(A, _), M = #max{ N, B : goal_gain(B, N), agent(B, G) }.
capacity(C) :- C = #sum{ M, G : agent_gain(G, M) }.

#program step(t).

grew(t) :- expand(t), new_term(_, t).
mutex_dropped(t) :- expand(t), mutex_below(T1, T2, t), not term_mutex(T1, T2, t).
level_off(t) :- expand(t), not grew(t), not mutex_dropped(t).

#program check(t).

goal_missing(G, t) :- goal(G), not term_at(G, t).
goal_mutex(G1, G2, t) :- goal(G1), goal(G2), term_mutex(G1, G2, t).
goals_nonmutex(t) :- not goal_missing(_, t), not goal_mutex(_, _, t).
short_of_capacity(t) :- not unbounded_gain, capacity(C), open_goals(N), N > C * t.
goals_ready(t) :- goals_nonmutex(t), not short_of_capacity(t).
