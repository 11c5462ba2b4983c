% The two-hand table-setting domain (asp/table_setting/two_hands.lp) with compound action
% names: move(a1, left) is a1 done by the left hand. Test data of tests/test_fact_reader.py.

term(T) :- gstl(T, _).
gstl(s1,     "C_E^2 (cup & N_E^back plate)").
gstl(s2,     "C_E^2 (fork & N_E^left cup)").
gstl(s3,     "C_E^2 (spoon & N_E^left fork)").
gstl(s4,     "C_E^2 (fork & N_E^left empty)").
gstl(s1star, "C_E^2 (cup & N_E^top plate)").
gstl(s2star, "C_E^2 (fork & N_E^left plate)").
gstl(s3star, "C_E^2 (spoon & N_E^right plate)").
gstl(a1p,    "C_E^2 (hand & N_E^<*,*,*> cup)").
gstl(a2p,    "C_E^2 (hand & N_E^<*,*,*> fork)").
gstl(a3p,    "C_E^2 (hand & N_E^<*,*,*> spoon)").
gstl(a4p,    "C_E^2 (hand & N_E^<*,*,*> plate)").

hand(left).  hand(right).
needs(a1, s1).  makes(a1, s1star).  makes(a1, s4).  ends(a1, s1).  ends(a1, s2).  at_hand(a1, a1p).
needs(a2, s2).  makes(a2, s2star).  ends(a2, s2).  ends(a2, s3).  at_hand(a2, a2p).
needs(a3, s3).  makes(a3, s3star).  ends(a3, s3).  at_hand(a3, a3p).
needs(a4, s4).  makes(a4, s2star).  ends(a4, s4).  at_hand(a4, a4p).
one_hand(A) :- needs(A, _).

action(move(A, H))        :- one_hand(A), hand(H).
agent(move(A, H), H)      :- one_hand(A), hand(H).
hand_term(move(A, H), T)  :- at_hand(A, T), hand(H).
pre(move(A, H), T)        :- needs(A, T), hand(H).
add(move(A, H), T)        :- makes(A, T), hand(H).
del(move(A, H), T)        :- ends(A, T), hand(H).
duration(move(A, H), 5, 5) :- one_hand(A), hand(H).
