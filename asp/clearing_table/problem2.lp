% Clear the whole place onto the tray: the plate, the cup (with the fork standing in it).
% The cup stands on the plate, the fork lies left of the plate. psi = <>_[0,45] (goals).
% This problem needs the domain rule rules.lp: without it every shortest plan carries the cup
% straight from the plate to the tray and then lays the plate on the tray after it.
init(c_on_plate).
init(p_on_table).
init(f_on_table).  init(f_left_plate).
goal(p_on_tray).  goal(c_on_tray).  goal(f_in_cup).
deadline(45).
