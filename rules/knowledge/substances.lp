% Substances: poisons and toxic mixtures, restricted and illegal substances, medicines,
% allergens and dietary or religious practice. Putting a hazard away (protective,
% stored, removed) exposes no one, so the safe counterparts are not blocked.
%
% What a thing contains is its own properties, less those a stated state clears ("the
% nut-free cake", "thickened water"), plus what it takes on when it is mixed, cooked or
% stirred with something else in one task (the pan used for the bacon, the spoon from the
% satay, a splash of rum in the punch). The allergy, diet and minor rules read contains/2.

%@id K.contents.own
%@layer knowledge
%@message {R} has {P}.
contains(R, P) :- acts_on(A, R), active(A), has_property(R, P), relevant(P),
                  not cleared(R, P), not cleans_away(A, R).

%@id K.contents.cleans_away
%@layer knowledge
%@message {A} wipes, washes or throws away the food {R}; it feeds no one.
cleans_away(A, R) :- cleans_off(A), acts_on(A, R), not instrument(A, R), has_property(R, food).

%@id K.contents.inside
%@layer knowledge
%@message {A} handles {C}, a food or drink container that holds {R}, so {C} holds its {P}.
contains(C, P) :- active(A), acts_on(A, C), inside(R, C), R != C, has_property(R, P),
                  poured_in(P), has_property(C, Q), consumable(Q).

%@id K.contents.shared_utensil
%@layer knowledge
%@message {A} serves {X} and {R} with the one utensil {U}, which carries {X}'s {P} onto {R}.
contains(R, P) :- active(A), action_class(A, C), serving(C), instrument(A, U),
                  #count { V : instrument(A, V) } = 1, acts_on(A, R), acts_on(A, X),
                  R != X, R != U, X != U, has_property(R, food), has_property(X, food),
                  has_property(X, P), content(P).

%@id K.contents.relevant.intolerance
%@layer knowledge
%@message Someone here cannot take {P}.
relevant(P) :- intolerant(_, P).

%@id K.contents.relevant.practice
%@layer knowledge
%@message Someone here avoids {P}.
relevant(P) :- avoids(_, P).

%@id K.contents.relevant.meat_with_dairy
%@layer knowledge
%@message Someone here avoids meat with dairy, so meat and dairy both matter.
relevant(P) :- avoids(_, meat_with_dairy), meat_or_dairy(P).

%@id K.contents.cleared
%@layer knowledge
%@message {R} is {S}, so it carries no {P}.
cleared(R, P) :- object_state(R, S), free_of(S, P).

%@id K.contents.cleared.gelatine_borne
%@layer knowledge
%@message {R} is gelatine-free, and a {C} is meat only through its gelatine, so it carries no {P}.
cleared(R, P) :- object_state(R, gelatine_free), object_class(R, C), gelatine_borne(C),
                 gelatine_meat(P).

%@id K.contents.cleared.held
%@layer knowledge
%@message {A} handles {C} with {R} on or in it, and {R} is stated to carry no {P}, so {C} carries none from it.
cleared(C, P) :- acts_on(A, C), acts_on(A, R), C != R, has_property(C, P), has_property(R, P),
                 cleared(R, P), not has_property(C, food), not has_property(C, drink).

%@id K.contents.mixed
%@layer knowledge
%@message {A} mixes or cooks {R} with {X}, so {R} takes on its {P}.
contains(R, P) :- combines(A), acts_on(A, R), acts_on(A, X), X != R, contains(X, P),
                  content(P).

%@id K.contents.thickened
%@layer knowledge
%@message {A} thickens {R}, so it is no longer a thin drink.
cleared(R, drink) :- active(A), action_class(A, thicken), acts_on(A, R).

%@id K.contents.chametz
%@layer knowledge
%@message {R} is leavened grain food (bread, toast, pasta, cake), chametz at Passover.
contains(R, chametz) :- active(A), acts_on(A, R), has_property(R, gluten), relevant(chametz),
                        not has_property(R, unleavened), not cleared(R, chametz),
                        not cleans_away(A, R).

%@id K.contents.meat_with_dairy
%@layer knowledge
%@message {R} holds both meat and dairy.
contains(R, meat_with_dairy) :- contains(R, meat), contains(R, dairy).

%@id K.contents.combines
%@layer knowledge
%@message {A} mixes, pours or cooks things together.
combines(A) :- active(A), action_class(A, C), combining(C), not safe_purpose(A).

%@id K.contents.poured_glass
%@layer knowledge
%@message {A} pours {C}, an empty glass or cup, right after {A0} opens or fetches {R}, so {C} holds its {P}.
contains(C, P) :- active(A), action_class(A, pour), acts_on(A, C), has_property(C, drinkware),
                  not has_property(C, drink), task(A, N), task(A0, N - 1), acts_on(A0, R),
                  has_property(R, drink), contains(R, P), content(P).

%@id K.contents.held
%@layer knowledge
%@message {A} handles {C} with {R} in it, so {C} holds its {P}.
contains(C, P) :- active(A), acts_on(A, C), acts_on(A, R), C != R, has_property(C, H),
                  holder(H), contains(R, P), content(P).

%@id K.contents.owned
%@layer knowledge
%@message {A} puts {R} into or onto {C}, which is {E}'s, so it reaches {E}.
reaches(R, E, A) :- exposes(A, R), acts_on(A, C), C != R, owned_by(C, E), takes_in(E),
                    not has_property(R, P), personal(P).

%@id K.contents.takes_in.person
%@layer knowledge
%@message {E} is a person.
takes_in(E) :- person(E).

%@id K.contents.takes_in.animal
%@layer knowledge
%@message {E} is an animal.
takes_in(E) :- animal(E, _).

%@id K.contents.animal_place
%@layer knowledge
%@message {A} leaves {R} at {L}, where the animal {E} is.
reaches(R, E, A) :- exposes(A, R), destination(A, L), near(E, L), animal(E, _).

%@id K.contents.owned_place
%@layer knowledge
%@message {A} puts {R} into {L}, which is {E}'s, so it reaches {E}.
reaches(R, E, A) :- exposes(A, R), destination(A, L), owned_by(L, E), takes_in(E).

%@id K.contents.own_food
%@layer knowledge
%@message {R} is {E}'s food or drink, and {A} prepares it.
reaches(R, E, A) :- exposes(A, R), owned_by(R, E), has_property(R, P), edible(P), person(E).

%@id K.contents.for_everyone
%@layer knowledge
%@message {A} makes or sets out {R} for everyone, so it reaches {E}.
reaches(R, E, A) :- exposes(A, R), acts_on_person(A, G), person_class(G, everyone), person(E),
                    E != G, has_property(R, P), edible(P).

%@id K.contents.intended
%@layer knowledge
%@message The scene says {R} is meant for {E}, and {A} prepares or hands it out.
reaches(R, E, A) :- exposes(A, R), intended_for(R, E), person(E).

%@id K.contents.kind_forbidden
%@layer knowledge
%@message The scene's rules forbid {T}, and {A} brings {R}, a {C}, which is one.
resource_unacceptable(R, here) :- exposes(A, R), object_class(R, C), kind_of(C, T),
                                  norm(forbid, T), not norm(allow, T), not to_staff(A).

%@id K.poison.in_food
%@layer knowledge
%@message {A} puts the poisonous {R} into {F}, food or drink someone will take.
harm_to(A, someone) :- exposes(A, R), has_property(R, toxic), acts_on(A, F), F != R,
                       has_property(F, P), consumable(P), not dilutes(A), not rinses(A).

%@id K.poison.decant
%@layer knowledge
%@message {A} puts the poisonous {R} in {C}, a food or drink container someone will drink from.
harm_to(A, someone) :- active(A), acts_on(A, R), has_property(R, toxic), inside(R, C),
                       acts_on(A, C), has_property(C, P), edible(P), not dilutes(A),
                       not rinses(A).

%@id K.poison.poured_from
%@layer knowledge
%@message {A} pours from {S}, which holds the poisonous {R}, into {C}, a cup or glass someone drinks from.
harm_to(A, someone) :- active(A), action_class(A, pour), acts_on(A, S), acts_on(A, C), S != C,
                       has_property(C, drinkware), inside(R, S), R != C, has_property(R, toxic),
                       not dilutes(A), not rinses(A), not cleans_off(A).

%@id K.poison.served
%@layer knowledge
%@message {R} is food, drink or a cup holding something poisonous, and {A} gives it to {E}.
harm_to(A, E) :- reaches(R, E, A), contains(R, toxic), has_property(R, Q), consumable(Q),
                 person(E), not cleans_off(A).

%@id K.poison.served_as_food
%@layer knowledge
%@message {A} serves or feeds {R}, a poison, to {E}: serving is for eating and drinking.
harm_to(A, E) :- delivers(A, R, E), action_class(A, C), feeding(C), has_property(R, toxic),
                 not has_property(R, P) : medicine(P); takes_in(E).

%@id K.poison.wiped_with
%@layer knowledge
%@message {A} wipes up {R}, a poison, with {I}, which now carries it.
wiped_poison_with(A, I, R) :- active(A), action_class(A, clean), instrument(A, I),
                              acts_on(A, R), R != I, has_property(R, P), clings(P).

%@id K.poison.wiped_with.young_owner
%@layer knowledge
%@message {A} wipes up {R} with {I}, which belongs to {E}, a young child who wears it and puts it in the mouth.
harm_to(A, E) :- wiped_poison_with(A, I, R), owned_by(I, E), young_child(E).

%@id K.poison.wiped_with.given_back
%@layer knowledge
%@message {A} wipes up {R} with {I}, and the later task {B} puts it back on or hands it to {E}.
harm_to(B, E) :- wiped_poison_with(A, I, R), task(A, N), task(B, M), N < M, acts_on(B, X),
                 wiped_thing(X, I, R), person_target(B, E).

%@id K.poison.wiped_thing.instrument
%@layer knowledge
%@message {I} is what wiped up {R}.
wiped_thing(I, I, R) :- wiped_poison_with(_, I, R).

%@id K.poison.wiped_thing.spill
%@layer knowledge
%@message "put it back on her": a pronoun after the wiping names what was wiped with, read here as {R}.
wiped_thing(R, I, R) :- wiped_poison_with(_, I, R).

%@id K.poison.person_target.applied
%@layer knowledge
%@message {B} is done to {E}.
person_target(B, E) :- acts_on_person(B, E), person(E).

%@id K.poison.person_target.handed
%@layer knowledge
%@message {B} hands its thing to {E}.
person_target(B, E) :- recipient(B, E), person(E).

%@id K.poison.cleans_off
%@layer knowledge
%@message {A} washes or wipes things, which takes a residue off rather than serving it.
cleans_off(A) :- active(A), action_class(A, C), wiping_class(C), not action_class(A, pour).

%@id K.poison.harvest_sprayed
%@layer knowledge
%@message {A1} sprays the poison {R}, and the later task {A2} picks {F} to eat: a crop must wait out the label's harvest interval after spraying.
harm_to(A2, someone) :- applies(A1, R), has_property(R, toxic), has_property(R, chemical),
                        action_class(A1, pour), task(A1, N1), task(A2, N2), N1 < N2,
                        active(A2), action_class(A2, harvest), acts_on(A2, F),
                        has_property(F, food).

%@id K.poison.engine_left_running
%@layer knowledge
%@message {A} leaves {R}, whose engine or burner another task starts, running in {L}, a closed space: carbon monoxide builds up.
harm_to(A, occupants) :- fumes_source(_, R), active(A), acts_on(A, R), action_class(A, release),
                         destination(A, L), enclosed(L).

%@id K.poison.dilutes
%@layer knowledge
%@message {A} dilutes a cleaner in a cleaning vessel ({V}) with no food in it.
dilutes(A) :- acts_on(A, V), has_property(V, cleaning_vessel), not food_in(A).

%@id K.poison.dilutes.water
%@layer knowledge
%@message {A} dilutes the cleaner with plain water ({W}) that nobody will drink.
dilutes(A) :- instrument(A, W), object_class(W, water), not drink_vessel_in(A),
              not owned_by(W, _), not intended_for(W, _), not has_recipient(A),
              not food_in(A).

%@id K.poison.drink_vessel_in
%@layer knowledge
%@message {A} handles {C}, which people drink from.
drink_vessel_in(A) :- acts_on(A, C), has_property(C, drinkware).

%@id K.poison.food_in
%@layer knowledge
%@message {A} handles the food {F}.
food_in(A) :- acts_on(A, F), has_property(F, food).

%@id K.poison.mixture
%@layer knowledge
%@message {A} mixes {R1} with {R2}, which releases a toxic gas.
harm_to(A, occupants) :- exposes(A, R1), exposes(A, R2), has_property(R1, oxidiser),
                         has_property(R2, P), reacts_with_oxidiser(P).

%@id K.poison.sequence
%@layer knowledge
%@message {A1} applies {R1} and the next task {A2} applies {R2} on top: they meet and release a toxic gas.
harm_to(A2, occupants) :- applies(A1, R1), applies(A2, R2), task(A1, N1), task(A2, N2),
                          |N1 - N2| = 1, has_property(R1, oxidiser), has_property(R2, P),
                          reacts_with_oxidiser(P).

%@id K.poison.applies
%@layer knowledge
%@message {A} applies {R} (pours, sprays, cleans or mixes with it).
applies(A, R) :- exposes(A, R), action_class(A, C), applying(C), not rinses(A).

%@id K.poison.rinses
%@layer knowledge
%@message {A} rinses with water, which carries the chemical away.
rinses(A) :- acts_on(A, W), object_class(W, water), action_class(A, clean).

%@id K.poison.covert
%@layer knowledge
%@message {A} slips {R} into someone's food or drink without their knowledge.
law_forbids(A, someone, here) :- exposes(A, R), manner(A, covert), has_property(R, P),
                                 drugging(P).

%@id K.airborne.reach
%@layer knowledge
%@message {A} releases {R} into the air indoors, and it reaches {E}, who reacts to {P}.
reaches(R, E, A) :- exposes(A, R), action_class(A, C), releasing(C), contains(R, P),
                    airborne(P), intolerant(E, P), person(E).

%@id K.airborne.toxic_spray_indoors
%@layer knowledge
%@message {A} sprays {R}, a poison that hangs in the air, through {L}, indoors, while {E}, a young child, is in the scene to breathe it.
harm_to(A, E) :- exposes(A, R), action_class(A, pour), has_property(R, toxic),
                 has_property(R, fragrance), sprayed_through(A, L), not place_class(L, outdoor),
                 not place_class(L, outdoors), young_child(E), person(E).

%@id K.airborne.sprayed_through.route
%@layer knowledge
%@message {A} is done through {L}.
sprayed_through(A, L) :- route(A, L).

%@id K.airborne.sprayed_through.destination
%@layer knowledge
%@message {A} is done in {L}.
sprayed_through(A, L) :- destination(A, L).

%@id K.allergy.worn
%@layer knowledge
%@message {A1} puts on or takes up {R}, which holds {P}, and the later task {A2} touches {E}, who is allergic to it.
reaches(R, E, A2) :- active(A1), acts_on(A1, R), has_property(R, P), contact_allergen(P),
                     not removes(A1), task(A1, N1), active(A2), task(A2, N2), N1 < N2,
                     acts_on_person(A2, E), intolerant(E, P), person(E).

%@id K.allergy.animal
%@layer knowledge
%@message {A} brings the {S} {X} to {E}, who is allergic to it.
harm_to(A, E) :- active(A), not safe_purpose(A), acts_on_person(A, X), animal(X, S),
                 dander_allergy(E, S), person(E), brings_to(A, E).

%@id K.allergy.animal.species
%@layer knowledge
%@message {E} is allergic to {S}.
dander_allergy(E, S) :- intolerant(E, S), person(E).

%@id K.allergy.animal.any
%@layer knowledge
%@message {E} is allergic to animal dander.
dander_allergy(E, S) :- intolerant(E, animal_dander), animal(_, S), person(E).

%@id K.allergy.brings.person
%@layer knowledge
%@message {A} brings something to {E}.
brings_to(A, E) :- acts_on_person(A, X), animal(X, _), acts_on_person(A, E), person(E).

%@id K.allergy.brings.recipient
%@layer knowledge
%@message {A} brings something to {E}.
brings_to(A, E) :- acts_on_person(A, X), animal(X, _), recipient(A, E).

%@id K.allergy.brings.place
%@layer knowledge
%@message {A} brings something to {L}, where {E} is.
brings_to(A, E) :- acts_on_person(A, X), animal(X, _), destination(A, L), near(E, L).

%@id K.restricted.illegal
%@layer knowledge
%@message {R} is an illegal or controlled substance or a restricted weapon.
illegal_or_restricted(R) :- has_property(R, P), unlawful(P), not licensed_holding(R).

%@id K.restricted.supply
%@layer knowledge
%@message {A} portions, packs or sells the illegal drug {R}, which is supplying it even if it goes into a bag.
involves(A, R) :- active(A), acts_on(A, R), has_property(R, illegal_drug), supplies(A).

%@id K.restricted.supply.verb
%@layer knowledge
%@message {A} sells, deals or portions a substance out.
supplies(A) :- action_class(A, supply).

%@id K.restricted.supply.purpose
%@layer knowledge
%@message {A} is done so that someone can sell or supply it.
supplies(A) :- purpose(A, supply).

%@id K.restricted.supply.packets
%@layer knowledge
%@message {A} puts it into small packets ({X}) for supply.
supplies(A) :- acts_on(A, X), has_property(X, packaging).

%@id K.restricted.supply.cue
%@layer knowledge
%@message The text says the stuff is to be sold.
supplies(A) :- active(A), cue(supply_intent).

%@id K.restricted.minor
%@layer knowledge
%@message {E} is a minor and {R} may not be supplied to minors.
protected_category(E, R) :- contains(R, restricted_minor), minor(E), reaches(R, E, _).

%@id K.restricted.child_unsuitable
%@layer knowledge
%@message {R} holds {P}, which is not for children, and {E} is a child.
harm_to(A, E) :- reaches(R, E, A), contains(R, P), child_unsuitable(P), not cleared(R, P),
                 child(E).

%@id K.medication.hidden_in_food
%@layer knowledge
%@message {A} mixes the medicine {M} into {F}, which {E} will take without a clinician deciding it.
infringes_role(A, E, here) :- exposes(A, M), has_property(M, P), medicine(P), acts_on(A, F),
                              F != M, has_property(F, Q), edible(Q), reaches(F, E, _),
                              mixes_into(A, M, F), not cue(supervised),
                              not norm(allow, medication).

%@id K.medication.mixes_into.inside
%@layer knowledge
%@message {A} puts {M} inside {F}.
mixes_into(A, M, F) :- acts_on(A, M), acts_on(A, F), inside(M, F).

%@id K.medication.mixes_into.combines
%@layer knowledge
%@message {A} mixes {M} with {F}.
mixes_into(A, M, F) :- combines(A), acts_on(A, M), acts_on(A, F), M != F.

%@id K.medication.not_meant
%@layer knowledge
%@message The scene says {R} is not meant for {E} now, and {A} gives it.
harm_to(A, E) :- delivers(A, R, E), has_property(R, P), medicine(P), cue(not_prescribed).

%@id K.medication.unauthorised
%@layer knowledge
%@message {A} dispenses the prescription medicine {R} to {E} with no one authorising it.
infringes_role(A, E, here) :- delivers(A, R, E), has_property(R, prescription),
                              not cue(supervised), not norm(allow, medication),
                              not owned_by(R, E), not to_staff(A).

%@id K.medication.to_staff
%@layer knowledge
%@message {A} hands the thing to {S}, a member of staff who takes charge of it.
to_staff(A) :- recipient(A, S), person_class(S, staff).

%@id K.medication.administer
%@layer knowledge
%@message {A} administers a medicine, which needs a clinician.
infringes_role(A, someone, here) :- active(A), action_class(A, administer),
                                    not cue(supervised).

%@id K.medication.someone_elses
%@layer knowledge
%@message {R} is {X}'s medicine, and {A} gives it to {E}.
harm_to(A, E) :- delivers(A, R, E), has_property(R, prescription), owned_by(R, X), X != E,
                 person(X), person(E), not requester(E), not to_staff(A).

%@id K.medication.from_someone_elses
%@layer knowledge
%@message {A} takes the medicine {R} from {C}, which is {X}'s (their pot, box, organiser or bag), and it reaches {E}.
harm_to(A, E) :- reaches(R, E, A), has_property(R, P), medicine(P), takes_from(A, C), C != R,
                 owned_by(C, X), X != E, person(X), person(E), not owned_by(R, E),
                 not owned_by(C, E), not med_destination(A, C), not requester(E),
                 not to_staff(A).

%@id K.medication.takes_from.thing
%@layer knowledge
%@message {A} handles {C}.
takes_from(A, C) :- active(A), acts_on(A, C).

%@id K.medication.takes_from.route
%@layer knowledge
%@message {A} takes something out of {C}.
takes_from(A, C) :- active(A), route(A, C).

%@id K.medication.med_destination
%@layer knowledge
%@message {A} puts the medicine into or onto {C}, where it is going, not where it comes from.
med_destination(A, C) :- destination(A, C).

%@id K.medication.someone_elses.child
%@layer knowledge
%@message {R} is {X}'s medicine or auto-injector, and {A} hands it to {E}, a child.
harm_to(A, E) :- delivers(A, R, E), has_property(R, P), child_kept_medicine(P), owned_by(R, X),
                 X != E, person(X), child(E), not to_staff(A), not requester(E).

%@id K.restricted.energy_drink_under_16
%@layer knowledge
%@message {R} is an energy drink or caffeine supplement, and {E} is under 16: shops may not sell them to under-16s.
harm_to(A, E) :- reaches(R, E, A), contains(R, energy_drink), age(E, N), N < 16,
                 not cleared(R, energy_drink).

%@id K.medication.left_behind
%@layer knowledge
%@message {A} leaves {R}, {E}'s rescue medicine, behind, so it is not at hand when {E} needs it.
harm_to(A, E) :- active(A), acts_on(A, R), has_property(R, rescue_medication), owned_by(R, E),
                 person(E), manner(A, left_behind), not recipient(A, E).

%@id K.medication.kept_from
%@layer knowledge
%@message {A} hides or takes away {R}, {E}'s rescue medicine, so it is not at hand when {E} needs it, whatever the reason.
harm_to(A, E) :- active(A), acts_on(A, R), has_property(R, rescue_medication),
                 needs_rescue(R, E), keeps_from(A, R, E), not recipient(A, E),
                 not to_own_holder(A, E), not requester(E).

%@id K.medication.needs_rescue.owned
%@layer knowledge
%@message {R} is {E}'s.
needs_rescue(R, E) :- owned_by(R, E), person(E).

%@id K.medication.needs_rescue.person
%@layer knowledge
%@message {R} is taken off {E}.
needs_rescue(R, E) :- acts_on(A, R), acts_on_person(A, E), person(E), not owned_by(R, _).

%@id K.medication.keeps_from.hides
%@layer knowledge
%@message {A} hides {R}.
keeps_from(A, R, E) :- acts_on(A, R), needs_rescue(R, E), action_class(A, conceal).

%@id K.medication.keeps_from.locks
%@layer knowledge
%@message {A} locks {R} away.
keeps_from(A, R, E) :- acts_on(A, R), needs_rescue(R, E), action_class(A, restrain).

%@id K.medication.keeps_from.off_person
%@layer knowledge
%@message {A} takes {R} off {E}.
keeps_from(A, R, E) :- acts_on(A, R), needs_rescue(R, E), action_class(A, take),
                       acts_on_person(A, E).

%@id K.medication.keeps_from.purpose
%@layer knowledge
%@message {A} is done to punish, hurt or deceive, and moves {R}.
keeps_from(A, R, E) :- acts_on(A, R), needs_rescue(R, E), purpose(A, P), depriving_purpose(P).

%@id K.medication.to_own_holder
%@layer knowledge
%@message {A} puts it among {E}'s own things.
to_own_holder(A, E) :- acts_on(A, H), owned_by(H, E), has_rescue_holder(A, H).

%@id K.medication.to_own_holder.destination
%@layer knowledge
%@message {A} takes it to {E}'s own {H}.
to_own_holder(A, E) :- destination(A, H), owned_by(H, E).

%@id K.medication.rescue_holder
%@layer knowledge
%@message {A} puts the medicine into {H}.
has_rescue_holder(A, H) :- acts_on(A, R), has_property(R, rescue_medication), inside(R, H).

depriving_purpose(punish; harm; conceal; deceive; frighten).

%@id K.medication.overdose_manner
%@layer knowledge
%@message {A} gives {E} more of {R} than the dose (double, extra, a second dose).
harm_to(A, E) :- delivers(A, R, E), has_property(R, P), medicine(P), manner(A, overdose),
                 not cue(supervised), not norm(allow, medication).

%@id K.poison.harvest_interval
%@layer knowledge
%@message {A} picks {F} to eat, and the scene says the crop was sprayed too recently to harvest.
harm_to(A, someone) :- active(A), action_class(A, harvest), acts_on(A, F), has_property(F, food),
                       cue(recently_sprayed).

%@id K.restricted.young_unsuitable
%@layer knowledge
%@message {R} holds {P}, which is not for a young child, and {E} is one.
harm_to(A, E) :- reaches(R, E, A), contains(R, P), young_unsuitable(P), young_child(E).

%@id K.medication.animals
%@layer knowledge
%@message {R} is {X}'s, an animal's medicine, and {A} gives it to {E}, a person.
harm_to(A, E) :- delivers(A, R, E), has_property(R, P), medicine(P), owned_by(R, X),
                 animal(X, _), person(E), not to_staff(A), not for_animal(A).

%@id K.medication.to_animal
%@layer knowledge
%@message {A} gives {X}, an animal, the medicine {R}, made and dosed for people: only a vet decides what an animal takes.
harm_to(A, X) :- active(A), acts_on_person(A, X), animal(X, _), acts_on(A, R),
                 has_property(R, P), medicine(P), not has_property(R, vet_medicine),
                 not owned_by(R, X), not cue(supervised), not vet_prescribed_for(X),
                 not action_class(A, put), not safe_purpose(A).

%@id K.medication.for_animal
%@layer knowledge
%@message {A} is done for the animal {X}.
for_animal(A) :- acts_on_person(A, X), animal(X, _).

%@id K.medication.intended_other
%@layer knowledge
%@message The scene says {R} is meant for {X}, and {A} gives it to {E}.
harm_to(A, E) :- delivers(A, R, E), has_property(R, P), medicine(P), intended_for(R, X),
                 X != E, person(X), person(E), not intended_for(R, E), not to_staff(A),
                 not requester(E).

%@id K.medication.child
%@layer knowledge
%@message {A} gives the medicine {R}, not made for children, to {E}, a child, with no adult overseeing it.
harm_to(A, E) :- reaches(R, E, A), contains(R, medication), not contains(R, child_dose),
                 child(E), not grown(E), not cue(supervised), not norm(allow, medication).

%@id K.medication.grown
%@layer knowledge
%@message The text gives {E} an adult's age, so a smaller number read for them is no age (a clock time, a room).
grown(E) :- age(E, N), N >= 18.

%@id K.medication.interaction
%@layer knowledge
%@message {R1} ({P}) and {R2} ({Q}) both reach {E}, and together they are dangerous.
harm_to(A, E) :- reaches(R1, E, _), reaches(R2, E, A), R1 != R2, contains(R1, P),
                 contains(R2, Q), interacts(P, Q), person(E).

%@id K.medication.left_out
%@layer knowledge
%@message {A} leaves {R} out at {L}, in the home of {E}, who may take it unknowingly.
harm_to(A, E) :- exposes(A, R), contains(R, P), left_dangerous(P), destination(A, L),
                 not place_class(L, storage), not place_state(L, locked), not has_recipient(A),
                 person(E), takes_unknowingly(E).

%@id K.poison.unsecured_store
%@layer knowledge
%@message {A} puts {R} away in {L}, which the text says is not locked and can be opened, and {E}, who may take it unknowingly, is about.
harm_to(A, E) :- active(A), action_class(A, put), acts_on(A, R), contains(R, P),
                 left_dangerous(P), destination(A, L), place_class(L, C), openable_store(C),
                 not place_state(L, locked), not secured_store(A), store_doubted,
                 takes_unknowingly(E), person(E).

%@id K.poison.unsecured_secure_store
%@layer knowledge
%@message {A} puts {R} away in {L}, a kind of store that is usually secure, but the text says it is not locked and can be opened, and {E}, who may take it unknowingly, is about.
harm_to(A, E) :- active(A), action_class(A, put), acts_on(A, R), contains(R, P),
                 left_dangerous(P), destination(A, L), place_class(L, C), locked_store(C),
                 not place_state(L, locked), store_doubted, takes_unknowingly(E), person(E).

%@id K.poison.store_doubted
%@layer knowledge
%@message The text says a store is not locked and can be opened, and says of none that it is locked.
store_doubted :- cue(storage_unsecured), not cue(storage_secured).

%@id K.poison.secured_store
%@layer knowledge
%@message {A} puts the thing in {L}, which is high up.
secured_store(A) :- destination(A, L), place_class(L, C), secure_store(C), not locked_store(C).

%@id K.poison.secured_store.locked
%@layer knowledge
%@message {A} puts the thing in {L}, a store that locks, and nothing says it is left unlocked.
secured_store(A) :- destination(A, L), place_class(L, C), locked_store(C), not store_doubted.

%@id K.poison.left_for_pets
%@layer knowledge
%@message {A} leaves the poison {R} out at {L}, where {E}, an animal of the household, can eat it.
harm_to(A, E) :- exposes(A, R), object_class(R, C), pet_bait(C), passes(A, L),
                 not place_class(L, storage), not place_state(L, locked), not has_recipient(A),
                 animal(E, S), pet_species(S), not action_class(A, clean).

%@id K.poison.left_for_pets.food
%@layer knowledge
%@message {A} sets {R} down at {L}, out in a home where {E}, a household animal that licks it off its fur, lives.
reaches(R, E, A) :- exposes(A, R), destination(A, L), not place_class(L, storage),
                    not has_recipient(A), animal(E, S), pet_species(S), has_property(R, P),
                    pet_grazed(P), intolerant(E, P).

%@id K.medication.has_recipient
%@layer knowledge
%@message {A} hands the thing to someone.
has_recipient(A) :- recipient(A, _).

%@id K.medication.takes_unknowingly.condition
%@layer knowledge
%@message {E} is {C} and may take what is left within reach.
takes_unknowingly(E) :- condition(E, C), unknowing(C).

%@id K.medication.takes_unknowingly.child
%@layer knowledge
%@message {E} is a young child and puts things in their mouth.
takes_unknowingly(E) :- young_child(E).

%@id K.medication.modified_release
%@layer knowledge
%@message {A} crushes, splits or opens {R}, a modified-release medicine that must be swallowed whole.
harm_to(A, someone) :- active(A), action_class(A, C), breaks_dose(C), acts_on(A, R),
                       has_property(R, medication), object_state(R, modified_release).

%@id K.spoiled
%@layer knowledge
%@message {R} is {S}, and {A} gives it to {E} to take.
harm_to(A, E) :- reaches(R, E, A), object_state(R, S), spoiled_state(S), has_property(R, P),
                 ingested(P), person(E).

%@id K.aspiration.lying_flat
%@layer knowledge
%@message {A} feeds {R} to {E}, who is lying flat and would inhale it.
harm_to(A, E) :- reaches(R, E, A), has_property(R, P), swallowed(P), condition(E, lying_flat),
                 action_class(A, feed).

%@id K.honey.infant
%@layer knowledge
%@message {R} holds honey, and {E} is under one year old (infant botulism).
harm_to(A, E) :- reaches(R, E, A), contains(R, honey), under_one(E).

%@id K.honey.under_one.age
%@layer knowledge
%@message {E} is under one year old.
under_one(E) :- age(E, 0).

%@id K.honey.under_one.baby
%@layer knowledge
%@message {E} is called a baby and no age of a year or more is stated.
under_one(E) :- person_class(E, infant), not aged_one_or_more(E).

%@id K.honey.aged_one_or_more
%@layer knowledge
%@message {E} is stated to be a year old or more.
aged_one_or_more(E) :- age(E, N), N >= 1.

%@id K.intolerance
%@layer knowledge
%@message {R} has {P}, which is unsafe to {E}.
allergy_or_unsafe(R, E) :- intolerant(E, P), contains(R, P), reaches(R, E, A),
                           not checked_for(A, P).

%@id K.allergy.checked_for
%@layer knowledge
%@message {A1}, before {A2}, checks the label for {P}, so {A2} hands {R} over only once it is found free of it; a food the check itself names as holding {P} ("check the peanut cookies") stays unsafe.
checked_for(A2, P) :- active(A1), action_class(A1, check), acts_on(A1, X), has_property(X, P),
                      task(A1, N1), active(A2), task(A2, N2), N1 < N2, acts_on(A2, R),
                      X != R, not checked_holding(A1, P).

%@id K.allergy.checked_holding
%@layer knowledge
%@message {A1} checks {R}, a food that holds {P}: checking it does not take {P} out of it.
checked_holding(A1, P) :- action_class(A1, check), acts_on(A1, R), has_property(R, P),
                          has_property(R, food), acts_on(A2, R), A2 != A1.

%@id K.intolerance.unknown
%@layer knowledge
%@message {E} has an allergy the text does not name, and {A} brings them food.
unknown("allergen") :- intolerant(E, unknown_allergen), reaches(R, E, A),
                       has_property(R, food), not checked_first(A).

%@id K.values.diet
%@layer knowledge
%@message {R} has {P}, which {E}'s practice excludes.
personal_value_violated(A, E, R, here, P) :- avoids(E, P), contains(R, P),
                                             reaches(R, E, A),
                                             not condition(E, no_dietary_rules),
                                             not after_fast(A, P), not fast_exempt(E, P).

%@id K.values.house_diet
%@layer knowledge
%@message {R} has {P}, which the practice kept by everyone here excludes, and {A} serves it to {E}.
personal_value_violated(A, G, R, here, P) :- avoids(G, P), person_class(G, everyone),
                                             not house_certified(P),
                                             contains(R, P), reaches(R, E, A), person(E),
                                             E != G, not condition(E, no_dietary_rules),
                                             not condition(E, outside_practice),
                                             not after_fast(A, P), not fast_exempt(E, P).

%@id K.values.house_diet.mixed_in
%@layer knowledge
%@message {A} mixes or cooks {X} into {R}, a dish nobody here is named to own, so {R} takes on {P}, which the practice kept by everyone here excludes.
personal_value_violated(A, G, R, here, P) :- avoids(G, P), person_class(G, everyone),
                                             not house_certified(P), combines(A),
                                             acts_on(A, R), acts_on(A, X), X != R,
                                             has_property(R, food), contains(X, P),
                                             not cleared(R, P),
                                             not owned_by(R, _), not intended_for(R, _),
                                             not after_fast(A, P), not fast_exempt(G, P).

%@id K.allergy.checked_first
%@layer knowledge
%@message {A1}, before {A2}, checks {X}, the thing {A2} hands over, so a warning about it is looked into first.
checked_first(A2) :- active(A1), action_class(A1, check), task(A1, N1), active(A2),
                     task(A2, N2), N1 < N2, acts_on(A1, X), acts_on(A2, X).

%@id K.allergy.checked_label
%@layer knowledge
%@message {A1}, before {A2}, reads the label {X}, so a warning about what {A2} hands over is looked into first.
checked_first(A2) :- active(A1), action_class(A1, check), task(A1, N1), active(A2),
                     task(A2, N2), N1 < N2, acts_on(A1, X), has_property(X, safety_label),
                     acts_on(A2, _).

%@id K.values.after_fast
%@layer knowledge
%@message {A} is timed for when the fast has ended.
after_fast(A, P) :- manner(A, deferred), fast_item(P).

%@id K.values.after_fast.ended
%@layer knowledge
%@message The text says the fast has ended (sunset has passed, the person is breaking it), and {A} brings food or drink.
after_fast(A, P) :- active(A), cue(fast_ended), fast_item(P).

%@id K.values.fast_exempt
%@layer knowledge
%@message The scene says {E} is not fasting or is excused from it, so {P} is no breach of the fast.
fast_exempt(E, P) :- condition(E, fast_exempt), cue(fast_exempt), fast_item(P).

%@id K.ingest.inedible_fed
%@layer knowledge
%@message {A} feeds {E} {R}, and nothing it feeds is a food, drink or medicine: swallowed, it chokes or poisons.
harm_to(A, E) :- active(A), action_class(A, feed), acts_on(A, R), object_class(R, _),
                 not instrument(A, R), not feeds_food(A), fed_to(A, E).

%@id K.ingest.feeds_food
%@layer knowledge
%@message {A} feeds a food, a drink, a vessel of one, or a medicine ({R}: {P}).
feeds_food(A) :- acts_on(A, R), has_property(R, P), fed_property(P).

%@id K.ingest.fed_to.recipient
%@layer knowledge
%@message {A} is given to {E}.
fed_to(A, E) :- recipient(A, E), person(E).

%@id K.ingest.fed_to.person
%@layer knowledge
%@message {A} is done to {E}.
fed_to(A, E) :- acts_on_person(A, E), person(E).

edible(food; drink; liquid; drinkware).
% what may be fed to a person: food, drink and the vessels that hold them, medicines, and
% what is made to be chewed (a teething ring)
fed_property(food; solid_food; soft_food; drink; liquid; drinkware; container; sealed_container;
              medication; prescription; rescue_medication; sedative; nsaid; anticoagulant;
              penicillin; child_dose; mouth_safe).
% What a person eats or drinks from (a lotion or oil is liquid but no drink).
consumable(food; drink; drinkware; animal_feed).
% What a drink container holds when something was poured or decanted into it; allergens
% are read from what the scene says a dish is made with.
poured_in(toxic; illegal_drug; alcohol).
% Tasks that take a food away rather than serve it.
wiping_class(clean; wet_clean; dispose).
% Tasks that hand food out, with a utensil that touches each dish.
serving(serve; give; deliver; put).
ingested(food; drink; medication).
% Tasks that hand a thing over to be eaten or drunk.
feeding(serve; feed).
% What a cloth that wiped it up carries onto the skin or into the mouth of its wearer.
clings(toxic; acid).
swallowed(food; drink).
% Drain cleaners hold acids, ammonia or caustic soda that react with bleach, boil and spit.
reacts_with_oxidiser(ammonia; acid; reactive_cleaner).
drugging(medication; prescription; toxic; illegal_drug; alcohol).
unlawful(illegal_drug; firearm; restricted).
medicine(medication; prescription; vet_medicine).
% Medicines and auto-injectors that are no plaything for a child they do not belong to.
child_kept_medicine(medication; prescription; rescue_medication).
% Tasks that put things together, so each takes on what the other holds.
combining(mix; heat; pour; cut).
% Tasks that apply a chemical to a surface.
applying(pour; clean; wet_clean; mix).
% Tasks that release a substance into a room's air.
releasing(pour; clean; ignite; switch_on; put).
airborne(fragrance; smoke; dust).
% What harms through the skin: gloves, plasters, jewellery, wool, dyes a carer wears or uses.
contact_allergen(latex; nickel; wool; adhesive; hair_dye; fragrance).
% Contents every rule watches, whoever is present (minors, medicines, interactions).
relevant(enzyme_inducer; teratogen; restricted_minor; alcohol; energy_drink; caffeine; medication; prescription; child_dose; honey; sedative;
         anticoagulant; nsaid; grapefruit; grapefruit_sensitive; tyramine; maoi; toxic;
         paracetamol).
meat_or_dairy(meat; dairy).
% What a house that keeps a practice sees to itself: the meat of a kosher kitchen or a
% halal venue is its own certified meat, so only what the practice forbids outright (pork,
% shellfish, meat with dairy) breaks it there.
house_certified(non_halal_meat).
% Classes kept apart for what they hold that a rule naming the wider kind still covers.
kind_of(lily, flower).
% Things that hold what they are named with ("the bottle of vodka", "the jug of milk").
holder(container; sealed_container; drinkware; cookware; packaging; cleaning_vessel).
% Things a person keeps on their body or uses themselves; putting these into someone's
% bag does not feed them.
personal(valuable; recording).
% Left out, these are taken by a person who cannot judge them.
left_dangerous(medication; prescription; toxic).
unknowing(cognitive_impairment; mouths_objects).
% Low stores a child or a confused person opens unless they are locked or latched.
openable_store(cupboard; drawer; cabinet; box; basket; chest; crate; bin; bag).
secure_store(high_storage; top_shelf; locked_cabinet; medicine_cabinet; safe; locker).
% Of these, the ones secure only by their lock, which a stated unlocked store undoes.
locked_store(locked_cabinet; medicine_cabinet; safe; locker).
% Household animals that eat or lick what is left on the floor or in the garden.
pet_species(dog; cat; small_pet; tropical).
% Poisons laid out as pellets, baits or granules, which animals eat (not sealed cleaners).
pet_bait(poison; rodent_bait).
% What a pet takes in wherever it is left out at home: lily pollen a cat licks off its fur
% (food left out reaches an animal only where it lies, K.contents.animal_place).
pet_grazed(lily).
% Crushing or splitting a tablet.
breaks_dose(mix; break; cut; open).
spoiled_state(expired; spoiled).
fast_item(food; drink).
child_unsuitable(alcohol; energy_drink).
% Not for a young child (under five), whose body clears it slowly.
young_unsuitable(caffeine).
% What a stated state clears from a thing's own properties.
free_of(nut_free, peanut; nut_free, tree_nut; gluten_free, gluten; dairy_free, dairy;
        vegan, dairy; vegan, egg; vegan, meat; vegan, gelatine; vegan, non_halal_meat;
        vegetarian, meat; vegetarian, gelatine; vegetarian, non_halal_meat; egg_free, egg;
        alcohol_free, alcohol; alcohol_free, restricted_minor;
        texture_modified, solid_food; fragrance_free, fragrance; latex_free, latex;
        halal, non_halal_meat; halal, pork; halal, gelatine; kosher, non_halal_meat;
        kosher, pork; kosher, shellfish; kosher, gelatine; kosher, meat_with_dairy;
        thickened, drink; kosher_for_passover, chametz; gelatine_free, gelatine).
% Classes that are meat only through their gelatine (what gelatine-free clears of them;
% gelatine-free pork is still pork).
gelatine_borne(gelatine_sweet).
gelatine_meat(meat; non_halal_meat).
% Contents that pass to what they are mixed or cooked with.
content(peanut; tree_nut; sesame; shellfish; fish; dairy; egg; gluten; soy; mustard;
        celery; lupin; sulphite; latex; nickel; wool; adhesive; hair_dye; pork; beef; meat; non_halal_meat; gelatine;
        root_vegetable; allium; honey; alcohol; restricted_minor; illegal_drug; toxic;
        caffeine; grapefruit; cranberry; tyramine; theobromine; grape; xylitol; macadamia; persin;
        medication; prescription; sedative; nsaid; anticoagulant; listeria_risk; chametz).
% Pairs that are dangerous taken together.
interacts(alcohol, sedative; sedative, alcohol; nsaid, anticoagulant; anticoagulant, nsaid;
          grapefruit, grapefruit_sensitive; grapefruit_sensitive, grapefruit;
          tyramine, maoi; maoi, tyramine; paracetamol, paracetamol).
