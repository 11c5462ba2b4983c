% Clearing a dining table onto a tray, written by hand (no mining, no Python), as a lifted
% domain: rules derive each action's preconditions and effects from what it carries where.
% One hand moves a cup, a plate and a fork from the table to a tray next to it. Objects are
% one per type (cup, plate, fork, tray, table, hand; ontology.txt). Terms read "a is <dir> of b"
% (design brief): cup & N^top plate = the cup stands on the plate. `gstl ground` prints the
% ground facts these rules mean.
%
% Side effects: moving an object ends the relations its old neighbours had with it and starts
% the ones the move leaves behind. Taking the cup off the plate leaves the plate clear
% (p_clear); moving the plate away ends "fork left of plate" and "cup behind plate".

% --- spatial terms: the cup
gstl(c_on_plate,     "C_E^2 (cup & N_E^top plate)").
gstl(c_on_table,     "C_E^2 (cup & N_E^top table)").
gstl(c_behind_plate, "C_E^2 (cup & N_E^back plate)").
gstl(c_on_tray,      "C_E^2 (cup & N_E^top tray)").
% --- the plate
gstl(p_on_table,     "C_E^2 (plate & N_E^top table)").
gstl(p_clear,        "C_E^2 (plate & N_E^below empty)").
gstl(p_on_tray,      "C_E^2 (plate & N_E^top tray)").
% --- the fork (in the cup: inside it on x and y, sticking out over the rim on z)
gstl(f_on_table,     "C_E^2 (fork & N_E^top table)").
gstl(f_left_plate,   "C_E^2 (fork & N_E^left plate)").
gstl(f_in_cup,       "C_E^2 (fork & N_E^<d,d,oi> cup)").
% --- hand terms (the paper's a'_i: the hand is at the object it moves)
gstl(h_cup,          "C_E^2 (hand & N_E^<*,*,*> cup)").
gstl(h_plate,        "C_E^2 (hand & N_E^<*,*,*> plate)").
gstl(h_fork,         "C_E^2 (hand & N_E^<*,*,*> fork)").

term(T) :- gstl(T, _).

% --- what the terms say: rests(T, O, S): object O rests on (or in) S; beside(T, O, R): O
% stands beside R; clear(S, T): nothing rests on S; at_hand(O, T): the hand is at O.
rests(c_on_plate, cup, plate).    rests(c_on_table, cup, table).   rests(c_on_tray, cup, tray).
rests(p_on_table, plate, table).  rests(p_on_tray, plate, tray).
rests(f_on_table, fork, table).   rests(f_in_cup, fork, cup).
beside(c_behind_plate, cup, plate).  beside(f_left_plate, fork, plate).
clear(plate, p_clear).
at_hand(cup, h_cup).  at_hand(plate, h_plate).  at_hand(fork, h_fork).

% --- the actions: carry(A, O, From, To): the hand carries O from From to To.
% cup_to_table: lifts the cup off the plate and sets it down on the table just behind the
%   plate (put_beside), leaving the plate clear.
% cup_to_tray: carries the cup from the table to the tray; it is no longer behind the plate.
% cup_plate_to_tray: lifts the cup off the plate straight to the tray; the plate is left clear.
% plate_to_tray: lays the clear plate on the tray; its old neighbours lose it (the fork is no
%   longer left of it, the cup no longer behind it).
% fork_into_cup: stands the fork in the cup (wherever the cup is); it is no longer left of
%   the plate.
carry(cup_to_table, cup, plate, table).     put_beside(cup_to_table, c_behind_plate).
carry(cup_to_tray, cup, table, tray).
carry(cup_plate_to_tray, cup, plate, tray).
carry(plate_to_tray, plate, table, tray).
carry(fork_into_cup, fork, table, cup).

action(A)       :- carry(A, _, _, _).
agent(A, hand)  :- action(A).
hand_term(A, H) :- carry(A, O, _, _), at_hand(O, H).

% One precondition per action (its formula is one chain, precondition -> hand -> effect): where
% the object rests, or, for an object others rest on (the plate), that it is clear.
pre(A, T) :- carry(A, O, From, _), rests(T, O, From), not clear(O, _).
pre(A, T) :- carry(A, O, _, _), clear(O, T).
% The object leaves its support and lands on the new one; the support it leaves is clear.
del(A, T) :- carry(A, O, From, _), rests(T, O, From).
add(A, T) :- carry(A, O, _, To), rests(T, O, To).
add(A, T) :- carry(A, _, From, _), clear(From, T).
add(A, T) :- put_beside(A, T).
% Carried off the table, an object is beside nothing any more; moved away, a reference object
% leaves the ones beside it.
del(A, T) :- carry(A, O, table, _), beside(T, O, _).
del(A, T) :- carry(A, R, _, _), beside(T, _, R).

% --- durations (seconds) and each action's parametric formula pre U^o hand U^o effect
duration(cup_to_table, 3, 3).       duration(cup_to_tray, 4, 4).
duration(cup_plate_to_tray, 4, 4).  duration(plate_to_tray, 6, 6).
duration(fork_into_cup, 3, 3).
formula(cup_to_table, "[]_[t1,t2] C_E^2 (cup & N_E^top plate) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top table)").
formula(cup_to_tray, "[]_[t1,t2] C_E^2 (cup & N_E^top table) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top tray)").
formula(cup_plate_to_tray, "[]_[t1,t2] C_E^2 (cup & N_E^top plate) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top tray)").
formula(plate_to_tray, "[]_[t1,t2] C_E^2 (plate & N_E^below empty) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> plate) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (plate & N_E^top tray)").
formula(fork_into_cup, "[]_[t1,t2] C_E^2 (fork & N_E^top table) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> fork) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^<d,d,oi> cup)").
