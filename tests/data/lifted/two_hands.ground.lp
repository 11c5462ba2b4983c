% Ground facts of asp/table_setting/two_hands.lp (gstl ground).

% spatial terms
term(a1p).
gstl(a1p, "C_E^2 (hand & N_E^<*,*,*> cup)").
term(a2p).
gstl(a2p, "C_E^2 (hand & N_E^<*,*,*> fork)").
term(a3p).
gstl(a3p, "C_E^2 (hand & N_E^<*,*,*> spoon)").
term(a4p).
gstl(a4p, "C_E^2 (hand & N_E^<*,*,*> plate)").
term(s1).
gstl(s1, "C_E^2 (cup & N_E^back plate)").
term(s1star).
gstl(s1star, "C_E^2 (cup & N_E^top plate)").
term(s2).
gstl(s2, "C_E^2 (fork & N_E^left cup)").
term(s2star).
gstl(s2star, "C_E^2 (fork & N_E^left plate)").
term(s3).
gstl(s3, "C_E^2 (spoon & N_E^left fork)").
term(s3star).
gstl(s3star, "C_E^2 (spoon & N_E^right plate)").
term(s4).
gstl(s4, "C_E^2 (fork & N_E^left empty)").

% action a1_left
action(a1_left).
agent(a1_left, left).
hand_term(a1_left, a1p).
pre(a1_left, s1).
add(a1_left, s1star).
del(a1_left, s1).
del(a1_left, s2).
add_if(a1_left, s4, s2).
duration(a1_left, 5, 5).
formula(a1_left, "[]_[t1,t2] C_E^2 (cup & N_E^back plate) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top plate)").

% action a1_right
action(a1_right).
agent(a1_right, right).
hand_term(a1_right, a1p).
pre(a1_right, s1).
add(a1_right, s1star).
del(a1_right, s1).
del(a1_right, s2).
add_if(a1_right, s4, s2).
duration(a1_right, 5, 5).
formula(a1_right, "[]_[t1,t2] C_E^2 (cup & N_E^back plate) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top plate)").

% action a2_left
action(a2_left).
agent(a2_left, left).
hand_term(a2_left, a2p).
pre(a2_left, s2).
add(a2_left, s2star).
del(a2_left, s2).
del(a2_left, s3).
duration(a2_left, 5, 5).
formula(a2_left, "[]_[t1,t2] C_E^2 (fork & N_E^left cup) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> fork) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^left plate)").

% action a2_right
action(a2_right).
agent(a2_right, right).
hand_term(a2_right, a2p).
pre(a2_right, s2).
add(a2_right, s2star).
del(a2_right, s2).
del(a2_right, s3).
duration(a2_right, 5, 5).
formula(a2_right, "[]_[t1,t2] C_E^2 (fork & N_E^left cup) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> fork) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^left plate)").

% action a3_left
action(a3_left).
agent(a3_left, left).
hand_term(a3_left, a3p).
pre(a3_left, s3).
add(a3_left, s3star).
del(a3_left, s3).
duration(a3_left, 5, 5).
formula(a3_left, "[]_[t1,t2] C_E^2 (spoon & N_E^left fork) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> spoon) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (spoon & N_E^right plate)").

% action a3_right
action(a3_right).
agent(a3_right, right).
hand_term(a3_right, a3p).
pre(a3_right, s3).
add(a3_right, s3star).
del(a3_right, s3).
duration(a3_right, 5, 5).
formula(a3_right, "[]_[t1,t2] C_E^2 (spoon & N_E^left fork) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> spoon) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (spoon & N_E^right plate)").

% action a4_left
action(a4_left).
agent(a4_left, left).
hand_term(a4_left, a4p).
pre(a4_left, s4).
add(a4_left, s2star).
del(a4_left, s4).
duration(a4_left, 5, 5).
formula(a4_left, "[]_[t1,t2] C_E^2 (fork & N_E^left empty) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> plate) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^left plate)").

% action a4_right
action(a4_right).
agent(a4_right, right).
hand_term(a4_right, a4p).
pre(a4_right, s4).
add(a4_right, s2star).
del(a4_right, s4).
duration(a4_right, 5, 5).
formula(a4_right, "[]_[t1,t2] C_E^2 (fork & N_E^left empty) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> plate) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^left plate)").
