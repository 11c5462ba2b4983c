% action_landmarks.lp -- sequential plans: LM-cut's action landmarks, at most one hit per step.
%
% Opt-in (Proposer(..., _action_landmarks=True); gstl/planning/proposer.py, ACTION_LANDMARKS):
% it made rovers faster and satellite slower, so it is not loaded by default.
%
% Reads (from the driver, gstl/planning/bounds.py, lm_cut_landmarks), per family F (LM-cut run
% with each tie order of its precondition choice; the families differ in their cuts):
%   cut(F, I, A)     action A is in cut I of family F of LM-cut on the initial state: every plan
%                    holds an action of every cut, and with unit costs the cuts of one family
%                    are pairwise disjoint.
%   cut_count(F, K)  the number of cuts of family F (its LM-cut bound).
% Derives:
%   hit(F, I, t)     an action of cut I of family F is among steps 1..t.
%   fresh(F, t)      step t's action hits a cut of F not hit before it (an action is in one cut
%                    of a family at most, so a step makes at most one of its cuts hit).
% Constraints (horizon h), per family: every cut is hit, and at least K of the h steps are
% fresh. The count
% says the same as the clauses (K distinct cuts, each made hit by one fresh step) in a form clasp
% propagates as a cardinality: a plan of h steps may spend at most h - K of them on actions
% that hit nothing new, so once that slack is used up every remaining step must hit a new cut.
% At h = K (LM-cut exact) no step may be wasted at all. Clause learning alone has to rediscover
% this count, a pigeonhole argument, for every assignment of the steps (rovers task05 and
% satellite task07: refuting a horizon 1-3 steps above LM-cut ran out of 60 s).
% Sound for every valid plan of one action per step (so under relevance and feedback too), and
% it never removes a plan: the fact landmarks of landmarks.lp and this count bound different
% things (terms that must become true, and actions that must be taken).

#program step(t).

hit(F, I, t) :- do(A, t), cut(F, I, A).
hit(F, I, t) :- hit(F, I, t-1).
fresh(F, t) :- do(A, t), cut(F, I, A), not hit(F, I, t-1).

#program check(t).

:- query(t), cut(F, I, _), not hit(F, I, t).
:- query(t), cut_count(F, K), #count{ T : fresh(F, T), T <= t } < K.
