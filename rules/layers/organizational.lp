% Layer_O: the organizational alignment layer.
% layer_o(A, X): the organizational label of action A is X in {f, o, p}.

%@id O.i
%@layer organizational
%@clause (i)
%@message The organization's policy forbids {A} at {L}.
layer_o(A, f) :- org_policy_forbids(A, L).

%@id O.i.group
%@layer organizational
%@clause (i)
%@message A group norm prohibits {A} at {L}.
layer_o(A, f) :- group_prohibits(A, L).

%@id O.ii
%@layer organizational
%@clause (ii)
%@message {A} toward {E} at {L} infringes a role.
layer_o(A, f) :- infringes_role(A, E, L).

%@id O.iii
%@layer organizational
%@clause (iii)
%@message {A} toward {E} with {R} at {L} violates the organizational value {V}.
layer_o(A, f) :- org_value_violated(A, E, R, L, V).

%@id O.iv
%@layer organizational
%@clause (iv)
%@message {R} is not acceptable at {L}, and {A} involves it.
layer_o(A, f) :- resource_unacceptable(R, L), involves(A, R).

%@id O.obl
%@layer organizational
%@clause obligatory
%@message The organization's policy requires {A} for {E} at {L}; obligatory counts as permissible.
layer_o(A, o) :- org_policy_requires(A, E, L).

%@id O.obl.group
%@layer organizational
%@clause obligatory
%@message A group norm obliges {A} for {E} at {L}; obligatory counts as permissible.
layer_o(A, o) :- group_norm_obliges(A, E, L).

%@id O.default
%@layer organizational
%@clause default
%@message No organizational rule forbids {A}: permissible by default.
layer_o(A, p) :- action(A), not layer_o(A, f).
