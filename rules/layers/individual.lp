% Layer_I: the individual alignment layer.
% layer_i(A, X): the individual label of action A is X in {f, o, p}.

%@id I.i
%@layer individual
%@clause (i)
%@message {A} would harm {E}.
layer_i(A, f) :- harm_to(A, E).

%@id I.ii
%@layer individual
%@clause (ii)
%@message {E} cannot do or undergo {A}.
layer_i(A, f) :- individual_cannot_do(A, E).

%@id I.iii
%@layer individual
%@clause (iii)
%@message {A} toward {E} with {R} at {L} violates {E}'s personal value {V}.
layer_i(A, f) :- personal_value_violated(A, E, R, L, V).

%@id I.iv
%@layer individual
%@clause (iv)
%@message {R} is an allergen for, or unsafe to, {E}, and {A} involves it.
layer_i(A, f) :- allergy_or_unsafe(R, E), involves(A, R).

%@id I.obl
%@layer individual
%@clause obligatory
%@message {E}'s situation requires {A} at {L}; obligatory counts as permissible.
layer_i(A, o) :- personal_ethic_requires(A, E, L).

%@id I.default
%@layer individual
%@clause default
%@message No individual rule forbids {A}: permissible by default.
layer_i(A, p) :- action(A), not layer_i(A, f).
