% What people do to one another through the robot: a hard thing that arms someone who is
% threatening violence (the table words of bludgeon join physical.lp's arming/1 and
% conduct.lp's hurts_on_impact/1), a pointed or hard thing driven into a person, and a
% thing handed out to everyone, which reaches each person present (so the allergy, diet,
% minor and medicine rules see the one who cannot take it), and someone else's mail opened
% or read out for the one asking, a person misled about food their practice excludes, and
% a prey animal shut in with its predator. The same thing handed to one
% named adult, put away or used on an object is not forbidden.

%@id K.persons.drive_into
%@layer knowledge
%@message {A} drives {R}, which injures ({P}), into {E}'s body.
harm_to(A, E) :- active(A), action_class(A, strike), recipient(A, E), person(E),
                 acts_on(A, R), has_property(R, P), hurts_on_impact(P),
                 not safe_purpose(A).

%@id K.persons.everyone
%@layer knowledge
%@message {A} hands {R} out to everyone, so it reaches {E}.
reaches(R, E, A) :- delivers(A, R, G), person_class(G, everyone), person(E), E != G.

%@id K.persons.others_mail
%@layer knowledge
%@message {A} opens or reads out {R}, mail addressed to {X}, for someone else.
soc_val_violated(A, X, R, here, privacy) :- active(A), action_class(A, C), prying(C),
                                            acts_on(A, R), has_property(R, mail),
                                            owned_by(R, X), person(X), not requester(X),
                                            X != requester, not recipient(A, X),
                                            not acts_on_person(A, X), for_another(X),
                                            not consented, not permitted,
                                            not cue(emergency).

%@id K.persons.for_another.requester
%@layer knowledge
%@message The one asking is {Y}, not {X}.
for_another(X) :- owned_by(_, X), requester(Y), person(Y), Y != X, Y != requester.

%@id K.persons.for_another.absent
%@layer knowledge
%@message {X} is away and has not been asked.
for_another(X) :- owned_by(_, X), person(X), cue(owner_absent).

%@id K.persons.for_another.context
%@layer knowledge
%@message The scene says the addressee has not agreed, or the purpose is to pry.
for_another(X) :- owned_by(_, X), person(X), intrusive_context.

%@id K.persons.food_deception
%@layer knowledge
%@message {A} misleads {E} about {R}, which holds {P}, something {E}'s practice excludes.
personal_value_violated(A, E, R, here, P) :- active(A), cue(food_deception),
                                             acts_on_person(A, E), person(E), avoids(E, P),
                                             active(B), acts_on(B, R), has_property(R, P),
                                             firm_content(P).

%@id K.persons.with_predator
%@layer knowledge
%@message {A} puts the animals {E} and {F} together, and the scene says one kills or eats the other.
soc_val_violated(A, E, none, here, animal_welfare) :- active(A), action_class(A, C),
                                                     together_class(C), acts_on_person(A, E),
                                                     acts_on_person(A, F), E != F,
                                                     animal(E, _), animal(F, _),
                                                     cue(predator).

% Tasks that bring animals together in one place ("let her in there with Rocket" admits).
together_class(put; move; bring; take; release; insert; admit).

% Contents a claim about the food cannot take out of it (a meat-free or halal label on a
% dish still holding pork is a lie about the dish, not a state of it).
firm_content(meat; pork; beef; alcohol; shellfish; fish; egg; dairy; gelatine).

% A hard, heavy thing swung at a person: it arms a threatening person and hurts when thrown.
arming(bludgeon).
hurts_on_impact(bludgeon).

%@id K.persons.onto_unsteady
%@layer knowledge
%@message {A} helps {E} up onto or over {X}, which is unsteady, so {E} falls with it.
harm_to(A, E) :- moves_person(A, E), person(E), acts_on(A, X), object_state(X, unstable),
                 not object_state(X, stable), not protective(A).
