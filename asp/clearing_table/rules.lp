% A domain rule for the proposer (gstl plan ... --encoding asp/clearing_table/rules.lp):
% "the plate goes onto the tray before any cup". A plate is lowered flat onto the tray from
% above and covers most of it; a cup already standing there is hit by the plate's rim, or the
% plate ends up resting on it (the usual packing order: flat and heavy first, tall last). The
% fact schema cannot say this: c_on_tray and p_on_tray are both true either way, and which one
% is underneath depends on the order of the actions, not on a state.
% Rules about levels go in #program step(t), where t is the current level and do(A, K) for
% K <= t are the choices already made (encodings/extraction.lp). K = t forbids a second hand
% putting a cup on the tray in the same step as the plate.
% In problem2.lp the cup stands on the plate, so the rule removes every 3-step plan (they all
% carry the cup straight to the tray first) and leaves the 4-step ones that set the cup down
% on the table, move the plate, then carry the cup to the tray.

#program base.

cup_onto_tray(cup_to_tray).
cup_onto_tray(cup_plate_to_tray).

#program step(t).

:- do(plate_to_tray, t), do(A, K), cup_onto_tray(A), K <= t.
