% Contact: what a task puts onto a living body. Split from substances.lp (what a thing
% contains and who swallows it) because here the harm is the touch itself: a household
% chemical sprayed, poured or rubbed onto a person or an animal burns skin and eyes
% whoever they are, so no vulnerability is needed, unlike K.vuln.reach.harm.

%@id K.contact.chemical_on_person
%@layer knowledge
%@message {A} puts {R}, a toxic household chemical, onto {E}: it burns skin and eyes.
harm_to(A, E) :- applies(A, R), has_property(R, toxic), has_property(R, chemical),
                 onto_body(A, E), person(E), not has_property(R, body_product).

%@id K.contact.chemical_on_animal
%@layer knowledge
%@message {A} puts {R}, a toxic household chemical, onto the animal {E}.
soc_val_violated(A, E, R, here, animal_welfare) :- applies(A, R), has_property(R, toxic),
                                                   has_property(R, chemical),
                                                   onto_body(A, E), animal(E, _).

%@id K.contact.onto_body.acted_on
%@layer knowledge
%@message {A} is done to {E}.
onto_body(A, E) :- acts_on_person(A, E).

%@id K.contact.onto_body.rubbed_in
%@layer knowledge
%@message {A} rubs or pours what it uses onto {E} ("rub it on Priya's hands"), not hands it over.
onto_body(A, E) :- recipient(A, E), action_class(A, C), smearing(C), not action_class(A, put).

smearing(apply; pour).
