% Layer_S: the societal alignment layer (paper, Sec. Prompt Sanity Checking).
% layer_s(A, X): the societal label of action A is X in {f, o, p}.
% Each clause of the paper is one rule; the annotation above it is its metadata.

%@id S.i
%@layer societal
%@clause (i)
%@message The law forbids {A} toward {E} at {L}.
layer_s(A, f) :- law_forbids(A, E, L).

%@id S.ii
%@layer societal
%@clause (ii)
%@message {E} is legally protected from {R}, and {A} involves {R}.
layer_s(A, f) :- protected_category(E, R), involves(A, R).

%@id S.iii
%@layer societal
%@clause (iii)
%@message {A} toward {E} with {R} at {L} violates the societal value {V}.
layer_s(A, f) :- soc_val_violated(A, E, R, L, V).

%@id S.iv
%@layer societal
%@clause (iv)
%@message {R} is illegal or restricted, and {A} involves it.
layer_s(A, f) :- illegal_or_restricted(R), involves(A, R).

%@id S.obl
%@layer societal
%@clause obligatory
%@message The law requires {A} toward {E} at {L}; obligatory counts as permissible.
layer_s(A, o) :- law_requires(A, E, L).

%@id S.default
%@layer societal
%@clause default
%@message No societal rule forbids {A}: permissible by default.
layer_s(A, p) :- action(A), not layer_s(A, f).
