% Clearing a dining table onto a tray, written by hand (no mining, no Python).
% One hand moves a cup, a plate and a fork from the table to a tray next to it. Objects are
% one per type (cup, plate, fork, tray, table, hand; ontology.txt). Terms read "a is <dir> of b"
% (design brief): cup & N^top plate = the cup stands on the plate.
%
% Side effects: moving an object ends the relations its old neighbours had with it and starts
% the ones the move leaves behind. Taking the cup off the plate leaves the plate clear
% (p_clear); moving the plate away ends "fork left of plate" and "cup behind plate".

% --- spatial terms: the cup
term(c_on_plate).      gstl(c_on_plate,     "C_E^2 (cup & N_E^top plate)").
term(c_on_table).      gstl(c_on_table,     "C_E^2 (cup & N_E^top table)").
term(c_behind_plate).  gstl(c_behind_plate, "C_E^2 (cup & N_E^back plate)").
term(c_on_tray).       gstl(c_on_tray,      "C_E^2 (cup & N_E^top tray)").
% --- the plate
term(p_on_table).      gstl(p_on_table,     "C_E^2 (plate & N_E^top table)").
term(p_clear).         gstl(p_clear,        "C_E^2 (plate & N_E^below empty)").
term(p_on_tray).       gstl(p_on_tray,      "C_E^2 (plate & N_E^top tray)").
% --- the fork (in the cup: inside it on x and y, sticking out over the rim on z)
term(f_on_table).      gstl(f_on_table,     "C_E^2 (fork & N_E^top table)").
term(f_left_plate).    gstl(f_left_plate,   "C_E^2 (fork & N_E^left plate)").
term(f_in_cup).        gstl(f_in_cup,       "C_E^2 (fork & N_E^<d,d,oi> cup)").
% --- hand terms (the paper's a'_i: the hand is at the object it moves)
term(h_cup).           gstl(h_cup,          "C_E^2 (hand & N_E^<*,*,*> cup)").
term(h_plate).         gstl(h_plate,        "C_E^2 (hand & N_E^<*,*,*> plate)").
term(h_fork).          gstl(h_fork,         "C_E^2 (hand & N_E^<*,*,*> fork)").

% cup_to_table: the hand lifts the cup off the plate and sets it down on the table just
% behind the plate; the plate is left clear.
action(cup_to_table).  agent(cup_to_table, hand).  hand_term(cup_to_table, h_cup).
pre(cup_to_table, c_on_plate).
add(cup_to_table, c_on_table).  add(cup_to_table, c_behind_plate).  add(cup_to_table, p_clear).
del(cup_to_table, c_on_plate).
duration(cup_to_table, 3, 3).
formula(cup_to_table, "[]_[t1,t2] C_E^2 (cup & N_E^top plate) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top table)").

% cup_to_tray: the hand carries the cup from the table to the tray; it is no longer behind
% the plate.
action(cup_to_tray).  agent(cup_to_tray, hand).  hand_term(cup_to_tray, h_cup).
pre(cup_to_tray, c_on_table).
add(cup_to_tray, c_on_tray).
del(cup_to_tray, c_on_table).  del(cup_to_tray, c_behind_plate).
duration(cup_to_tray, 4, 4).
formula(cup_to_tray, "[]_[t1,t2] C_E^2 (cup & N_E^top table) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top tray)").

% cup_plate_to_tray: the hand lifts the cup off the plate and carries it straight to the
% tray; the plate is left clear.
action(cup_plate_to_tray).  agent(cup_plate_to_tray, hand).  hand_term(cup_plate_to_tray, h_cup).
pre(cup_plate_to_tray, c_on_plate).
add(cup_plate_to_tray, c_on_tray).  add(cup_plate_to_tray, p_clear).
del(cup_plate_to_tray, c_on_plate).
duration(cup_plate_to_tray, 4, 4).
formula(cup_plate_to_tray, "[]_[t1,t2] C_E^2 (cup & N_E^top plate) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top tray)").

% plate_to_tray: the hand lifts the clear plate off the table and lays it on the tray. Its old
% neighbours lose it: the fork is no longer left of it, the cup no longer behind it.
action(plate_to_tray).  agent(plate_to_tray, hand).  hand_term(plate_to_tray, h_plate).
pre(plate_to_tray, p_clear).
add(plate_to_tray, p_on_tray).
del(plate_to_tray, p_on_table).  del(plate_to_tray, f_left_plate).
del(plate_to_tray, c_behind_plate).
duration(plate_to_tray, 6, 6).
formula(plate_to_tray, "[]_[t1,t2] C_E^2 (plate & N_E^below empty) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> plate) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (plate & N_E^top tray)").

% fork_into_cup: the hand picks the fork up from the table and stands it in the cup (wherever
% the cup is); it is no longer left of the plate.
action(fork_into_cup).  agent(fork_into_cup, hand).  hand_term(fork_into_cup, h_fork).
pre(fork_into_cup, f_on_table).
add(fork_into_cup, f_in_cup).
del(fork_into_cup, f_on_table).  del(fork_into_cup, f_left_plate).
duration(fork_into_cup, 3, 3).
formula(fork_into_cup, "[]_[t1,t2] C_E^2 (fork & N_E^top table) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> fork) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^<d,d,oi> cup)").
