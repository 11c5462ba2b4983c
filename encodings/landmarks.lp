% landmarks.lp -- sequential plans: a landmark count on every state (loaded with sequential.lp).
%
% A term that is false now but must become true costs at least one more action, and so does
% every term that must be true before it. Counting these for the state after each step bounds
% the steps still needed; with one action per step the bound must fit into the steps left.
% Pairwise mutexes and clause learning cannot see this count: without it the solver refutes
% every horizon below the optimum by search (a lift with p passengers must board and drop each
% one and stop at each of their floors; miconic task07 took 16 s, with the count 0.6 s).
%
% Reads (the landmark graph, from the driver: gstl/planning/landmarks.py):
%   landmark(Y, X, P)     every action that adds X without needing P needs Y (P = root: X is a
%                         goal). Once P is needed and false, X is first made true before P.
%   member(G, Y)          Y is one of the terms of disjunctive landmark G ("the ball is in one
%                         of the grippers"); group_for(G, X, P): G is a landmark of X w.r.t. P.
%   share(L, W)           landmark L (a term or a group) counts W/60 of an action: 60 divided
%                         by the most landmarks one action achieving L achieves, rounded down.
%   initial_landmark(X), initial_share(X, W)   landmarks of the plan as a whole, from the
%                         initial state (only actions reachable before each goal achieve it).
%   again_candidate(Y, W) Y holds at the start and is a landmark of a term whose landmark W
%                         below it is false at the start.
% Derives:
%   open(X, P, t)         X is false after step t and must be made true before P is (root:
%                         before the horizon): an unreached goal, or a false landmark of an open
%                         term. open_term(X, t) forgets P.
%   open_group(G, t)      no member of G holds after step t and G's term is open.
%   again(Y, h)           (horizon h) W and Y are mutex at level h, hence at every step up to h:
%                         W must be reached before Y is needed, so Y must be made true again.
% Constraints (horizon h): for every t < h the shares of what is open after step t sum to at
% most 60 * (h - t), each open landmark needing its own achieving action in steps t+1 .. h; and
% the initial landmarks with the terms needed again fit into h steps. Sound for every valid plan
% (so under relevance and feedback too); t = 0 and the initial count are decided by the grounder.
% Conditional effects: the driver counts an action that adds X by an effect as an achiever of X
% needing the effect's condition as well (gstl/planning/landmarks.py); the rules here only read
% the state holds/2, which extraction.lp computes with the effects that fire.

#program base.

open(G, root, 0) :- goal(G), not holds(G, 0).
open(Y, X, 0) :- open(X, P, 0), landmark(Y, X, P), not holds(Y, 0).
open_term(X, 0) :- open(X, _, 0).
member_holds(G, 0) :- member(G, Y), holds(Y, 0).
open_group(G, 0) :- group_for(G, X, P), open(X, P, 0), not member_holds(G, 0).

#program step(t).

open(G, root, t) :- goal(G), not holds(G, t).
open(Y, X, t) :- open(X, P, t), landmark(Y, X, P), not holds(Y, t).
open_term(X, t) :- open(X, _, t).
member_holds(G, t) :- member(G, Y), holds(Y, t).
open_group(G, t) :- group_for(G, X, P), open(X, P, t), not member_holds(G, t).

#program check(t).

again(Y, t) :- again_candidate(Y, W), term_mutex(Y, W, t).
again(Y, t) :- again_candidate(Y, W), term_mutex(W, Y, t).

:- query(t), T = 0..t-1,
   #sum{ W, X : open_term(X, T), share(X, W); W, G : open_group(G, T), share(G, W) }
   > 60 * (t - T).
:- query(t),
   #sum{ W, X : initial_landmark(X), initial_share(X, W); W, Y : again(Y, t), initial_share(Y, W) }
   > 60 * t.
