% feedback.lp -- constraints learned between shots (from the verifier or the user).
%
% The driver adds the facts of each piece of feedback in a fresh program part and then grounds
% one of these parts for it:
%   forbid(p, h)   candidate p of horizon h, given as facts forbidden(p, A, K) (action A in step
%                  K), is not proposed again: no answer at horizon h has exactly those steps.
%   nogood(p)      partial nogood p, given as facts nogood_atom(p, A, K): no plan (at any
%                  horizon) contains all of these action-at-step atoms. The driver grounds it once
%                  the horizon reaches its last step, so every do/2 atom it names already exists.
% Both constrain do/2 only, so conditional effects change nothing here.

#program forbid(p, h).

:- query(h), do(A, K) : forbidden(p, A, K);
   not do(B, K) : action_at(B, K), K <= h, not forbidden(p, B, K).

#program nogood(p).

:- do(A, K) : nogood_atom(p, A, K).
