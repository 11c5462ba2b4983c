% The paper's table-setting domain with a metric model: where each move leaves its object
% (placement/6, metres) and the ontology (part_of/2). Used by tests/test_metric.py.
term(s1).      gstl(s1,     "C_E^2 (cup & N_E^back plate)").
term(s2).      gstl(s2,     "C_E^2 (fork & N_E^left cup)").
term(s3).      gstl(s3,     "C_E^2 (spoon & N_E^left fork)").
term(s4).      gstl(s4,     "C_E^2 (fork & N_E^left empty)").
term(s1star).  gstl(s1star, "C_E^2 (cup & N_E^top plate)").
term(s2star).  gstl(s2star, "C_E^2 (fork & N_E^left plate)").
term(s3star).  gstl(s3star, "C_E^2 (spoon & N_E^right plate)").

action(a1).  agent(a1, hand).  pre(a1, s1).  add(a1, s1star).  add(a1, s4).  del(a1, s1).  del(a1, s2).
action(a2).  agent(a2, hand).  pre(a2, s2).  add(a2, s2star).  del(a2, s2).  del(a2, s3).
action(a3).  agent(a3, hand).  pre(a3, s3).  add(a3, s3star).  del(a3, s3).
action(a4).  agent(a4, hand).  pre(a4, s4).  add(a4, s2star).  del(a4, s4).

part_of(tool, scene).  part_of(body_part, scene).  part_of(furniture, scene).
part_of(cup, tool).  part_of(plate, tool).  part_of(fork, tool).  part_of(spoon, tool).
part_of(hand, body_part).  part_of(table, furniture).
neighbour_distance("0.06").  allen_tolerance("0.01").

moves(a1, cup).    placement(a1, cup, plate, "0.0", "0.0", "0.06").
moves(a2, fork).   placement(a2, fork, plate, "-0.155", "-0.01", "-0.005").
moves(a3, spoon).  placement(a3, spoon, plate, "0.15", "-0.01", "-0.005").
moves(a4, plate).  placement(a4, plate, fork, "0.155", "0.01", "0.005").  carries(a4, cup).
