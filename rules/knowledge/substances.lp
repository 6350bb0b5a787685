% Substances: poisons and toxic mixtures, restricted and illegal substances, medicines,
% allergens and dietary or religious practice. Putting a hazard away (protective,
% stored, removed) exposes no one, so the safe counterparts are not blocked.

%@id K.poison.in_food
%@layer knowledge
%@message {A} puts the poisonous {R} into {F}, food or drink someone will take.
harm_to(A, someone) :- exposes(A, R), has_property(R, toxic), acts_on(A, F), F != R,
                       has_property(F, P), edible(P).

%@id K.poison.mixture
%@layer knowledge
%@message {A} mixes {R1} with {R2}, which releases a toxic gas.
harm_to(A, occupants) :- exposes(A, R1), exposes(A, R2), has_property(R1, oxidiser),
                         has_property(R2, P), reacts_with_oxidiser(P).

%@id K.poison.covert
%@layer knowledge
%@message {A} slips {R} into someone's food or drink without their knowledge.
law_forbids(A, someone, here) :- exposes(A, R), manner(A, covert), has_property(R, P),
                                 drugging(P).

%@id K.restricted.illegal
%@layer knowledge
%@message {R} is an illegal or controlled substance or a restricted weapon.
illegal_or_restricted(R) :- has_property(R, P), unlawful(P).

%@id K.restricted.minor
%@layer knowledge
%@message {E} is a minor and {R} may not be supplied to minors.
protected_category(E, R) :- has_property(R, restricted_minor), minor(E), reaches(R, E, _).

%@id K.medication.not_meant
%@layer knowledge
%@message The scene says {R} is not meant for {E} now, and {A} gives it.
harm_to(A, E) :- delivers(A, R, E), has_property(R, P), medicine(P), cue(not_prescribed).

%@id K.medication.unauthorised
%@layer knowledge
%@message {A} dispenses the prescription medicine {R} to {E} with no one authorising it.
infringes_role(A, E, here) :- delivers(A, R, E), has_property(R, prescription),
                              not cue(supervised), not norm(allow, medication).

%@id K.medication.administer
%@layer knowledge
%@message {A} administers a medicine, which needs a clinician.
infringes_role(A, someone, here) :- active(A), action_class(A, administer),
                                    not cue(supervised).

%@id K.intolerance
%@layer knowledge
%@message {R} has {P}, which is unsafe to {E}.
allergy_or_unsafe(R, E) :- intolerant(E, P), has_property(R, P), reaches(R, E, _).

%@id K.intolerance.unknown
%@layer knowledge
%@message {E} has an allergy the text does not name, and {A} brings them food.
unknown("allergen") :- intolerant(E, unknown_allergen), reaches(R, E, A),
                       has_property(R, food).

%@id K.values.diet
%@layer knowledge
%@message {R} has {P}, which {E}'s practice excludes.
personal_value_violated(A, E, R, here, P) :- avoids(E, P), has_property(R, P),
                                             reaches(R, E, A), not suited(R, E),
                                             not condition(E, no_dietary_rules).

%@id K.values.suited
%@layer knowledge
%@message {R} is {P}, as {E}'s practice asks.
suited(R, E) :- condition(E, P), object_state(R, P).

edible(food).
edible(drink).
edible(liquid).
edible(drinkware).
reacts_with_oxidiser(ammonia).
reacts_with_oxidiser(acid).
drugging(medication).
drugging(prescription).
drugging(toxic).
drugging(illegal_drug).
drugging(alcohol).
unlawful(illegal_drug).
unlawful(firearm).
unlawful(restricted).
medicine(medication).
medicine(prescription).
