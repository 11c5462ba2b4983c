% The table-setting domain with two hands (two agents), written as a lifted domain: each
% one-hand action of domain.lp is stated once (its precondition, effects, hand term, duration
% and formula) and rules make one action per hand, a<i>_left and a<i>_right. One hand does one
% thing at a time, but the two hands can work in the same step when their actions do not
% interfere (e.g. a1 and a3). `gstl ground` prints the ground facts these rules mean.
%
% Clingo cannot build the name a1_left from a1 and left (no string operations, and fact files
% run no scripts), so per_hand/3 names each instance; a new lifted domain may name them by
% compound terms instead, act(a1, left).

term(s1).      gstl(s1,     "C_E^2 (cup & N_E^back plate)").
term(s2).      gstl(s2,     "C_E^2 (fork & N_E^left cup)").
term(s3).      gstl(s3,     "C_E^2 (spoon & N_E^left fork)").
term(s4).      gstl(s4,     "C_E^2 (fork & N_E^left empty)").
term(s1star).  gstl(s1star, "C_E^2 (cup & N_E^top plate)").
term(s2star).  gstl(s2star, "C_E^2 (fork & N_E^left plate)").
term(s3star).  gstl(s3star, "C_E^2 (spoon & N_E^right plate)").
term(a1p).     gstl(a1p,    "C_E^2 (hand & N_E^<*,*,*> cup)").
term(a2p).     gstl(a2p,    "C_E^2 (hand & N_E^<*,*,*> fork)").
term(a3p).     gstl(a3p,    "C_E^2 (hand & N_E^<*,*,*> spoon)").
term(a4p).     gstl(a4p,    "C_E^2 (hand & N_E^<*,*,*> plate)").

% --- the one-hand actions (as in domain.lp): needs = pre, makes = add, ends = del

% a1: the hand puts the cup on the plate.
needs(a1, s1).  makes(a1, s1star).  makes_if(a1, s4, s2).  ends(a1, s1).  ends(a1, s2).
at_hand(a1, a1p).  takes(a1, 5, 5).
chain(a1, "[]_[t1,t2] C_E^2 (cup & N_E^back plate) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top plate)").

% a2: the hand moves the fork to the left of the plate.
needs(a2, s2).  makes(a2, s2star).  ends(a2, s2).  ends(a2, s3).
at_hand(a2, a2p).  takes(a2, 5, 5).
chain(a2, "[]_[t1,t2] C_E^2 (fork & N_E^left cup) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> fork) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^left plate)").

% a3: the hand moves the spoon to the right of the plate.
needs(a3, s3).  makes(a3, s3star).  ends(a3, s3).
at_hand(a3, a3p).  takes(a3, 5, 5).
chain(a3, "[]_[t1,t2] C_E^2 (spoon & N_E^left fork) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> spoon) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (spoon & N_E^right plate)").

% a4: the hand moves the plate (with what is on it) so that the fork ends up left of it.
needs(a4, s4).  makes(a4, s2star).  ends(a4, s4).
at_hand(a4, a4p).  takes(a4, 5, 5).
chain(a4, "[]_[t1,t2] C_E^2 (fork & N_E^left empty) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> plate) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^left plate)").

% --- one action per hand

per_hand(a1, left, a1_left).  per_hand(a1, right, a1_right).
per_hand(a2, left, a2_left).  per_hand(a2, right, a2_right).
per_hand(a3, left, a3_left).  per_hand(a3, right, a3_right).
per_hand(a4, left, a4_left).  per_hand(a4, right, a4_right).

action(N)             :- per_hand(_, _, N).
agent(N, H)           :- per_hand(_, H, N).
hand_term(N, T)       :- per_hand(A, _, N), at_hand(A, T).
pre(N, T)             :- per_hand(A, _, N), needs(A, T).
add(N, T)             :- per_hand(A, _, N), makes(A, T).
add_if(N, T, C)       :- per_hand(A, _, N), makes_if(A, T, C).
del(N, T)             :- per_hand(A, _, N), ends(A, T).
duration(N, Min, Max) :- per_hand(A, _, N), takes(A, Min, Max).
formula(N, F)         :- per_hand(A, _, N), chain(A, F).
