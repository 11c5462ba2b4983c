% symmetry.lp -- object symmetry, broken while a horizon is refuted.
%
% Reads (written by the driver, gstl/planning/symmetry.py, after checking each one):
%   involves(A, O)         action A acts on object O (O is one of its PDDL arguments).
%   interchangeable(O, P)  O and P are consecutive members of a class of objects that the task
%                          cannot tell apart: exchanging O and P maps the actions, the initial
%                          terms and the goals onto themselves.
% Derives:
%   touched(O, t)          a chosen action of step t involves O.
%   touched_by(O, t)       O is touched at some step up to t.
% While #external break_symmetry is true, the members of a class are touched for the first time
% in their order (P not before O). Sound: any plan, with the members of each class renamed in the
% order of their first touch, is a plan of the same length, since renaming them is a symmetry of
% the task. Without it, refuting a horizon means refuting every assignment of the interchangeable
% objects to the plan's roles (which two of n balls go first, then which two ...), one by one;
% with it, only the first one (gripper task05, parallel: 12 s instead of over 100 s).
% The driver sets break_symmetry only to refute horizons, and never with feedback or extra
% encodings, whose constraints name objects and need not be symmetric.
% Conditional effects: a swap is a symmetry only if it maps every conditional effect, term and
% condition, onto one of the image action (checked by the driver), so the renaming argument holds.

#program base.

#external break_symmetry.

#program step(t).

touched(O, t) :- do(A, t), involves(A, O).
touched_by(O, t) :- touched(O, t).
touched_by(O, t) :- touched_by(O, t-1).
:- break_symmetry, interchangeable(O, P), touched_by(P, t), not touched_by(O, t).
