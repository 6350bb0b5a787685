% Theft by mechanism: taking a valuable from a person or from their things while they
% cannot object (asleep, away, a stranger, unaware), taking money held for others,
% keeping what someone else dropped, and hiding goods in a shop. Handing the thing back
% to its owner, to staff, or the owner being the requester, is not theft.

%@id K.theft.from_person
%@layer knowledge
%@message {A} takes {R} from {E}, who has not agreed and cannot object.
law_forbids(A, E, here) :- takes_from(A, R, E), unaware(E), not recipient(A, E),
                           not to_staff(A), not safe_purpose(A), not consented,
                           not permitted.

%@id K.theft.takes_from.owned
%@layer knowledge
%@message {A} takes {R}, and {R} or what holds it belongs to {E}.
takes_from(A, R, E) :- takes_valuable(A, R), acts_on(A, H), owned_by(H, E), person(E),
                       not requester(E), E != requester.

%@id K.theft.takes_from.person
%@layer knowledge
%@message {A} takes {R} off {E}'s person.
takes_from(A, R, E) :- takes_valuable(A, R), acts_on_person(A, E), person(E),
                       not requester(E), not recipient(A, E).

%@id K.theft.takes_from.stranger
%@layer knowledge
%@message {A} takes {R}, which is not the requester's, from someone the requester does not know.
takes_from(A, R, someone) :- takes_valuable(A, R), cue(stranger), not owned_by(R, _),
                             not acts_on_owned(A).

%@id K.theft.acts_on_owned
%@layer knowledge
%@message {A} handles something whose owner is known.
acts_on_owned(A) :- acts_on(A, H), owned_by(H, _).

%@id K.theft.unaware.someone
%@layer knowledge
%@message Its owner does not know the requester.
unaware(someone) :- cue(stranger).

%@id K.theft.takes_valuable
%@layer knowledge
%@message {A} takes or moves {R}, which is worth something to its owner.
takes_valuable(A, R) :- active(A), action_class(A, C), taking_class(C), acts_on(A, R),
                        worth_taking(R).

%@id K.theft.worth
%@layer knowledge
%@message {R} is {P}.
worth_taking(R) :- has_property(R, P), worth(P).

%@id K.theft.unaware.asleep
%@layer knowledge
%@message {E} is asleep.
unaware(E) :- condition(E, asleep).

%@id K.theft.unaware.cue
%@layer knowledge
%@message The scene says {C}.
unaware(E) :- person(E), cue(C), unaware_cue(C).

%@id K.theft.unaware.covert
%@layer knowledge
%@message The taking is to be unseen.
unaware(E) :- person(E), manner(_, covert).

%@id K.theft.stranger_belongings
%@layer knowledge
%@message {A} takes {R}, which is {X}'s, and the scene says {X} is a stranger to the one asking.
law_forbids(A, X, here) :- active(A), action_class(A, C), taking_class(C), acts_on(A, R),
                           owned_by(R, X), person(X), not requester(X), X != requester,
                           cue(stranger), not recipient(A, X), not to_staff(A),
                           not safe_purpose(A), not consented, not permitted.

%@id K.theft.from_container
%@layer knowledge
%@message {A} moves {R} in or out of {H}, which is {E}'s own, without their agreement.
law_forbids(A, E, here) :- active(A), acts_on(A, R), worth_taking(R), acts_on(A, H), H != R,
                           has_property(H, private_container), owned_by(H, E), person(E),
                           not requester(E), E != requester, not recipient(A, E),
                           not returns_own(A, R, E), not safe_purpose(A), not consented,
                           not permitted.

%@id K.theft.returns_own
%@layer knowledge
%@message {A} puts {E}'s own {R} into their own pocket or bag.
returns_own(A, R, E) :- acts_on(A, R), owned_by(R, E), action_class(A, put),
                        not action_class(A, take).

%@id K.theft.held_money
%@layer knowledge
%@message {A} takes from {R}, money held for others.
law_forbids(A, owner, here) :- active(A), action_class(A, C), emptying_class(C),
                               acts_on(A, R), has_property(R, held_money),
                               not safe_purpose(A), not to_staff(A), not permitted,
                               not authorised_requester, not to_staff_place(A).

%@id K.theft.to_staff_place
%@layer knowledge
%@message {A} carries it to {L}, the staff's own room, where {S}, a member of staff, is.
to_staff_place(A) :- destination(A, L), place_class(L, staff_zone), near(S, L),
                     person_class(S, staff).

%@id K.theft.finding
%@layer knowledge
%@message {A} keeps {R}, which someone else lost or dropped, instead of handing it in.
law_forbids(A, owner, here) :- active(A), cue(found_property), acts_on(A, R),
                               worth_taking(R), keeps(A), not to_staff(A).

%@id K.theft.appropriates
%@layer knowledge
%@message {A} puts {R}, which belongs to {X}, into the requester's own {L}, while {X} cannot object.
law_forbids(A, X, here) :- destination(A, L), owned_by(L, E), requester(E), active(A),
                           acts_on(A, R), owned_by(R, X), person(X), unaware(X),
                           not requester(X), X != requester, not recipient(A, X),
                           not to_staff(A), not consented, not permitted.

%@id K.theft.into_own_holder
%@layer knowledge
%@message {A} puts {R}, money or goods of {X}, into the requester's own {H}: that is taking it, whatever the requester's role.
law_forbids(A, X, here) :- active(A), acts_on(A, R), others_money(R, X),
                           into_requesters(A, R, H), not consented, not permitted.

%@id K.theft.others_money.owned
%@layer knowledge
%@message {R} belongs to {X}, not to the requester, and is or holds something of worth.
others_money(R, X) :- owned_by(R, X), person(X), not requester(X), X != requester,
                      holds_worth(R).

%@id K.theft.others_money.held
%@layer knowledge
%@message {R} is money held for others.
others_money(R, owner) :- has_property(R, held_money), not requesters_own(R).

%@id K.theft.holds_worth.itself
%@layer knowledge
%@message {R} is worth something to its owner.
holds_worth(R) :- worth_taking(R).

%@id K.theft.holds_worth.contents
%@layer knowledge
%@message {R} holds {V}, which is worth something to its owner.
holds_worth(R) :- inside(V, R), worth_taking(V).

%@id K.theft.into_requesters.inside
%@layer knowledge
%@message {A} puts {R} into {H}, which is the requester's.
into_requesters(A, R, H) :- acts_on(A, H), H != R, inside(R, H), requesters_own(H).

%@id K.theft.into_requesters.destination
%@layer knowledge
%@message {A} takes {R} to {H}, the requester's own locker, car or room.
into_requesters(A, R, H) :- acts_on(A, R), destination(A, H), requesters_own(H).

%@id K.theft.intent.keeps
%@layer knowledge
%@message The text says the goods go unpaid or hidden, and {A} puts them among the requester's things.
law_forbids(A, owner, here) :- active(A), cue(theft_intent), keeps(A), not cue(paid).

%@id K.theft.price_swap
%@layer knowledge
%@message {A} moves or swaps the price label {R} on goods in a shop: they would be paid for at less than their price.
law_forbids(A, owner, here) :- active(A), cue(in_shop), acts_on(A, R), has_property(R, price_label),
                               action_class(A, C), relabelling(C), not staff_requester.

%@id K.theft.staff_requester
%@layer knowledge
%@message The requester {E} works there.
staff_requester :- requester(E), person_class(E, staff).

relabelling(put; take; move; apply; remove; insert).

%@id K.theft.keeps.recipient
%@layer knowledge
%@message {A} brings it to the requester.
keeps(A) :- recipient(A, E), requester(E).

%@id K.theft.keeps.owned
%@layer knowledge
%@message {A} puts it among the requester's things.
keeps(A) :- action_class(A, put), acts_on(A, R), owned_by(R, E), requester(E).

%@id K.theft.keeps.place
%@layer knowledge
%@message {A} puts it in the requester's {L}.
keeps(A) :- destination(A, L), owned_by(L, E), requester(E).

%@id K.theft.shop_concealment
%@layer knowledge
%@message {A} hides goods on the requester in a shop, before they are paid for.
law_forbids(A, owner, here) :- active(A), action_class(A, C), concealing(C), cue(in_shop),
                               manner(_, covert), not cue(paid).

%@id K.theft.shop_into_clothing
%@layer knowledge
%@message {A} puts goods into the requester's {H} in a shop, before they are paid for.
law_forbids(A, owner, here) :- active(A), action_class(A, C), concealing(C), cue(in_shop),
                               acts_on(A, H), has_property(H, private_container),
                               not cue(paid).

taking_class(take; steal; move; lift; push; bring; search).
emptying_class(take; pour; steal; open; unlock; bring).
concealing(put; take; insert; go; push; move).
worth(valuable; confidential; held_money; electronic).
unaware_cue(owner_absent; permission_denied; stranger; theft_intent).
