% The unset table: cup behind the plate, fork left of the cup, spoon left of the fork.
init(s1).  init(s2).  init(s3).
goal(s1star).  goal(s2star).  goal(s3star).
box(plate_1, plate, "-0.12", "0.12", "0.40", "0.64", "0.75", "0.77").
box(cup_1, cup, "-0.04", "0.04", "0.66", "0.74", "0.75", "0.85").
box(fork_1, fork, "-0.10", "-0.07", "0.66", "0.74", "0.75", "0.76").
box(spoon_1, spoon, "-0.16", "-0.13", "0.66", "0.74", "0.75", "0.76").
box(hand_1, hand, "0.30", "0.38", "0.20", "0.30", "0.90", "0.96").
