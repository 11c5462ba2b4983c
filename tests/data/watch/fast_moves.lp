% 2 s moves (the demo plans with 5 s): replanning late in an execution fits the time left
duration(move_cup_1, 2, 2).
duration(move_fork_1, 2, 2).
duration(move_plate_1, 2, 2).
duration(move_spoon_1, 2, 2).
