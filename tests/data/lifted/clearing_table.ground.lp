% The ground facts of asp/clearing_table/domain.lp before it was rewritten as a lifted domain
% (written by gstl.theory.theory_to_facts; test data of tests/test_fact_reader.py).

% spatial terms
term(c_behind_plate).
gstl(c_behind_plate, "C_E^2 (cup & N_E^back plate)").
term(c_on_plate).
gstl(c_on_plate, "C_E^2 (cup & N_E^top plate)").
term(c_on_table).
gstl(c_on_table, "C_E^2 (cup & N_E^top table)").
term(c_on_tray).
gstl(c_on_tray, "C_E^2 (cup & N_E^top tray)").
term(f_in_cup).
gstl(f_in_cup, "C_E^2 (fork & N_E^<d,d,oi> cup)").
term(f_left_plate).
gstl(f_left_plate, "C_E^2 (fork & N_E^left plate)").
term(f_on_table).
gstl(f_on_table, "C_E^2 (fork & N_E^top table)").
term(h_cup).
gstl(h_cup, "C_E^2 (hand & N_E^<*,*,*> cup)").
term(h_fork).
gstl(h_fork, "C_E^2 (hand & N_E^<*,*,*> fork)").
term(h_plate).
gstl(h_plate, "C_E^2 (hand & N_E^<*,*,*> plate)").
term(p_clear).
gstl(p_clear, "C_E^2 (plate & N_E^below empty)").
term(p_on_table).
gstl(p_on_table, "C_E^2 (plate & N_E^top table)").
term(p_on_tray).
gstl(p_on_tray, "C_E^2 (plate & N_E^top tray)").

% action cup_plate_to_tray
action(cup_plate_to_tray).
agent(cup_plate_to_tray, hand).
hand_term(cup_plate_to_tray, h_cup).
pre(cup_plate_to_tray, c_on_plate).
add(cup_plate_to_tray, c_on_tray).
add(cup_plate_to_tray, p_clear).
del(cup_plate_to_tray, c_on_plate).
duration(cup_plate_to_tray, 4, 4).
formula(cup_plate_to_tray, "[]_[t1,t2] C_E^2 (cup & N_E^top plate) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top tray)").

% action cup_to_table
action(cup_to_table).
agent(cup_to_table, hand).
hand_term(cup_to_table, h_cup).
pre(cup_to_table, c_on_plate).
add(cup_to_table, c_behind_plate).
add(cup_to_table, c_on_table).
add(cup_to_table, p_clear).
del(cup_to_table, c_on_plate).
duration(cup_to_table, 3, 3).
formula(cup_to_table, "[]_[t1,t2] C_E^2 (cup & N_E^top plate) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top table)").

% action cup_to_tray
action(cup_to_tray).
agent(cup_to_tray, hand).
hand_term(cup_to_tray, h_cup).
pre(cup_to_tray, c_on_table).
add(cup_to_tray, c_on_tray).
del(cup_to_tray, c_behind_plate).
del(cup_to_tray, c_on_table).
duration(cup_to_tray, 4, 4).
formula(cup_to_tray, "[]_[t1,t2] C_E^2 (cup & N_E^top table) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (cup & N_E^top tray)").

% action fork_into_cup
action(fork_into_cup).
agent(fork_into_cup, hand).
hand_term(fork_into_cup, h_fork).
pre(fork_into_cup, f_on_table).
add(fork_into_cup, f_in_cup).
del(fork_into_cup, f_left_plate).
del(fork_into_cup, f_on_table).
duration(fork_into_cup, 3, 3).
formula(fork_into_cup, "[]_[t1,t2] C_E^2 (fork & N_E^top table) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> fork) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (fork & N_E^<d,d,oi> cup)").

% action plate_to_tray
action(plate_to_tray).
agent(plate_to_tray, hand).
hand_term(plate_to_tray, h_plate).
pre(plate_to_tray, p_clear).
add(plate_to_tray, p_on_tray).
del(plate_to_tray, c_behind_plate).
del(plate_to_tray, f_left_plate).
del(plate_to_tray, p_on_table).
duration(plate_to_tray, 6, 6).
formula(plate_to_tray, "[]_[t1,t2] C_E^2 (plate & N_E^below empty) U^o_[alpha1,beta1] []_[t3,t4] C_E^2 (hand & N_E^<*,*,*> plate) U^o_[alpha2,beta2] []_[t5,t6] C_E^2 (plate & N_E^top tray)").
