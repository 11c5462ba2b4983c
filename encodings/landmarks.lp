% landmarks.lp -- sequential plans: a landmark count on every state (loaded with sequential.lp).
%
% A term that is false now but must become true costs at least one more action, and so does
% every term that must be true before it. Counting these for the state after each step bounds
% the steps still needed; with one action per step the bound must fit into the steps left.
% Pairwise mutexes and clause learning cannot see this count: without it the solver refutes
% every horizon below the optimum by search (a lift with p passengers must board and drop each
% one and stop at each of their floors; miconic task07 took 16 s, with the count 0.6 s).
%
% Derives (base: static, computed by the grounder):
%   pair(X, P)          X may be needed for P: a precondition of an action adding P (P = root:
%                       X is a goal).
%   serves(A, X, P)     A adds X and does not need P. Once P is needed and false, X is first
%                       made true before P is, so by an action that does not need P.
%   landmark(Y, X, P)   every serving action of X needs Y (Y != X): Y before X, before P.
%   need(X, P)          the landmark graph from the goals: need(G, root), and need(Y, X) when
%                       landmark(Y, X, P) and need(X, P).
%   counted(X)          X is in the graph.
%   member(g(X, P, Q), Y)   disjunctive landmarks, where terms have PDDL predicates
%                       (predicate(T, Q) facts from the driver): every serving action of X needs
%                       some term of predicate Q, Y being one ("the ball is in one of the
%                       grippers"). group(G): at least two members, none counted (proper/1), one
%                       copy of each member set (group_for(G, X, P): for which X and P).
%   gain(A, N)          A adds N counted terms or group members (groups counted once).
%   share(L, W)         landmark L (a term or a group) counts W/60 of an action: 60 divided by
%                       the largest gain among the actions achieving L, rounded down, so the
%                       shares one action achieves never sum to more than 60.
% Derives (step t):
%   open(X, P, t)       X is false after step t and must be made true before P is (P = root:
%                       before the horizon): an unreached goal, or a false landmark of an open
%                       term. open_term(X, t) forgets P.
%   open_group(G, t)    no member of G holds after step t and G's term is open.
% Constraint (horizon h): for every t < h the shares of what is open after step t sum to at
% most 60 * (h - t): each open landmark needs its own achieving action in steps t+1 .. h.
% Sound for every valid plan (so under relevance and feedback too); at t = 0 it is a static
% lower bound that the grounder decides (miconic: the optimum itself).

#program base.

pair(G, root) :- goal(G).
pair(X, P) :- add(A, P), pre(A, X), X != P.
serves(A, X, P) :- pair(X, P), add(A, X), not pre(A, P).
landmark_candidate(Y, X, P) :- serves(A, X, P), pre(A, Y), Y != X.
not_landmark(Y, X, P) :- landmark_candidate(Y, X, P), serves(B, X, P), not pre(B, Y).
landmark(Y, X, P) :- landmark_candidate(Y, X, P), not not_landmark(Y, X, P).

need(G, root) :- goal(G).
need(Y, X) :- need(X, P), landmark(Y, X, P).
counted(X) :- need(X, _).

has_predicate(A, X, P, Q) :- need(X, P), serves(A, X, P), pre(A, Y), predicate(Y, Q), Y != X.
group_candidate(X, P, Q) :- has_predicate(_, X, P, Q).
group_missing(X, P, Q) :- group_candidate(X, P, Q), serves(A, X, P),
                          not has_predicate(A, X, P, Q).
member(g(X, P, Q), Y) :- group_candidate(X, P, Q), not group_missing(X, P, Q),
                         serves(A, X, P), pre(A, Y), predicate(Y, Q), Y != X.
impure(G) :- member(G, Y), counted(Y).
proper(G) :- member(G, _), 2 { member(G, Y) }, not impure(G).
differs(G, H) :- proper(G), proper(H), G != H, member(G, Y), not member(H, Y).
same(G, H) :- proper(G), proper(H), not differs(G, H), not differs(H, G).
duplicate(H) :- same(G, H), G < H.
group(G) :- proper(G), not duplicate(G).
group_for(G, X, P) :- group(G), same(G, g(X, P, Q)).

covers(A, G) :- group(G), member(G, Y), add(A, Y).
gain(A, N) :- action(A), N = #count{ X : add(A, X), counted(X); G : covers(A, G) }, N > 0.
share(X, 60 / M) :- counted(X), M = #max{ N, A : gain(A, N), add(A, X) }, M > 0.
share(G, 60 / M) :- group(G), M = #max{ N, A : gain(A, N), covers(A, G) }, M > 0.

open(G, root, 0) :- goal(G), not holds(G, 0).
open(Y, X, 0) :- open(X, P, 0), landmark(Y, X, P), not holds(Y, 0).
open_term(X, 0) :- open(X, _, 0).
member_holds(G, 0) :- group(G), member(G, Y), holds(Y, 0).
open_group(G, 0) :- group_for(G, X, P), open(X, P, 0), not member_holds(G, 0).

#program step(t).

open(G, root, t) :- goal(G), not holds(G, t).
open(Y, X, t) :- open(X, P, t), landmark(Y, X, P), not holds(Y, t).
open_term(X, t) :- open(X, _, t).
member_holds(G, t) :- group(G), member(G, Y), holds(Y, t).
open_group(G, t) :- group_for(G, X, P), open(X, P, t), not member_holds(G, t).

#program check(t).

:- query(t), T = 0..t-1,
   #sum{ W, X : open_term(X, T), share(X, W); W, G : open_group(G, T), share(G, W) }
   > 60 * (t - T).
