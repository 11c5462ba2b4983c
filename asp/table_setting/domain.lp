% The paper's table-setting domain theory (Section 6.1, eq. "knowledge base"), written by hand.
% Terms s1..s4 describe the unset table, s1star..s3star the set one; a1p..a4p are the hand terms.
% Side effects follow Section 7.2.1: moving the cup (a1) also ends "fork left of cup" (s2) and
% starts "fork left of empty" (s4); moving the fork (a2) ends "spoon left of fork" (s3).
%
% s4 is only true in one context: the fork stood next to the cup alone (s2), as in approach B
% (a1 first). In a3,a2,a1 the fork already stands left of the plate (s2star) when a1 runs, and
% "fork left of plate" and "fork left of empty" have no common layout. So a1 adds s4 only where
% s2 held just before it: the conditional effect add_if(a1, s4, s2).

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

% a1: the hand puts the cup on the plate.
action(a1).  agent(a1, hand).  hand_term(a1, a1p).
pre(a1, s1).  add(a1, s1star).  add_if(a1, s4, s2).  del(a1, s1).  del(a1, s2).
duration(a1, 5, 5).
formula(a1, "[]_[t1,t2] C_E^2 (cup & N_E^back plate) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top plate)").

% a2: the hand moves the fork to the left of the plate.
action(a2).  agent(a2, hand).  hand_term(a2, a2p).
pre(a2, s2).  add(a2, s2star).  del(a2, s2).  del(a2, s3).
duration(a2, 5, 5).
formula(a2, "[]_[t1,t2] C_E^2 (fork & N_E^left cup) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> fork) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^left plate)").

% a3: the hand moves the spoon to the right of the plate.
action(a3).  agent(a3, hand).  hand_term(a3, a3p).
pre(a3, s3).  add(a3, s3star).  del(a3, s3).
duration(a3, 5, 5).
formula(a3, "[]_[t1,t2] C_E^2 (spoon & N_E^left fork) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> spoon) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (spoon & N_E^right plate)").

% a4: the hand moves the plate (with what is on it) so that the fork ends up left of it.
action(a4).  agent(a4, hand).  hand_term(a4, a4p).
pre(a4, s4).  add(a4, s2star).  del(a4, s4).
duration(a4, 5, 5).
formula(a4, "[]_[t1,t2] C_E^2 (fork & N_E^left empty) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> plate) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^left plate)").
