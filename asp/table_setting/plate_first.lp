% A domain rule for the proposer (gstl propose ... --encoding asp/table_setting/plate_first.lp):
% "the cup is never moved before the plate". a1 moves the cup, a4 moves the plate; a plan that
% moves both must move the plate first. Rules about levels go in #program step(t), where t is
% the current level and do(A, K) for K <= t are the choices already made (encodings/README.md).
% In this domain a4 needs s4, which only a1 makes, so the rule removes every plan that uses a4
% and leaves the plans that set the fork with a2.

#program step(t).

:- do(a4, t), do(a1, K), K < t.
