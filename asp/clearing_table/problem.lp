% The guest has finished the drink but not the meal: take the cup to the tray with the fork
% standing in it, and leave the plate where it is. The cup stands on the table behind the
% plate, the fork lies left of the plate. psi = <>_[0,25] (c_on_tray & f_in_cup).
init(c_on_table).  init(c_behind_plate).
init(p_on_table).  init(p_clear).
init(f_on_table).  init(f_left_plate).
goal(c_on_tray).  goal(f_in_cup).
deadline(25).
