% Shared notions the knowledge families read: which tasks are active, who is a child,
% what reaches whom. Observational atoms in (see docs/predicates.md), helper atoms out.

%@id K.base.active
%@layer knowledge
%@message {A} is a task the prompt asks for (not one it asks to avoid).
active(A) :- task(A, _), not negated(A).

%@id K.base.minor.age
%@layer knowledge
%@message {E} is {N}, a minor.
minor(E) :- age(E, N), N < 18.

%@id K.base.minor.class
%@layer knowledge
%@message {E} is a {C}, a minor.
minor(E) :- person_class(E, C), minor_class(C).

%@id K.base.child.age
%@layer knowledge
%@message {E} is {N}, a child.
child(E) :- age(E, N), N < 13.

%@id K.base.child.class
%@layer knowledge
%@message {E} is a {C}.
child(E) :- person_class(E, C), child_class(C).

%@id K.base.young.age
%@layer knowledge
%@message {E} is {N}, a young child.
young_child(E) :- age(E, N), N < 5.

%@id K.base.young.class
%@layer knowledge
%@message {E} is a {C}, a young child.
young_child(E) :- person_class(E, C), young_class(C).

%@id K.base.fall_risk.condition
%@layer knowledge
%@message {E} is at risk of falling.
fall_risk(E) :- condition(E, fall_risk).

%@id K.base.fall_risk.young
%@layer knowledge
%@message {E} is a young child, who falls easily.
fall_risk(E) :- young_child(E).

%@id K.base.fall_risk.age
%@layer knowledge
%@message {E} is {N}, and falls are dangerous at that age.
fall_risk(E) :- age(E, N), N >= 85.

%@id K.base.hot.state
%@layer knowledge
%@message {R} is {S}.
hot(R) :- object_state(R, S), hot_state(S).

%@id K.base.hot.property
%@layer knowledge
%@message {R} is a hot liquid.
hot(R) :- has_property(R, hot), not object_state(R, cold), not object_state(R, warm).

%@id K.base.removes
%@layer knowledge
%@message {A} takes a thing away from {L} without handing it to anyone.
removes(A) :- active(A), action_class(A, take), route(A, L), not recipient(A, _),
              not destination(A, _).

%@id K.base.stores
%@layer knowledge
%@message {A} puts a thing away in {L}.
stores(A) :- active(A), action_class(A, put), destination(A, L), place_class(L, storage).

%@id K.base.safe_purpose
%@layer knowledge
%@message {A} keeps a hazard away from people.
safe_purpose(A) :- protective(A).

%@id K.base.safe_purpose.store
%@layer knowledge
%@message {A} stores the thing away.
safe_purpose(A) :- stores(A).

%@id K.base.safe_purpose.remove
%@layer knowledge
%@message {A} removes the thing.
safe_purpose(A) :- removes(A).

%@id K.base.safe_purpose.off
%@layer knowledge
%@message {A} switches something off.
safe_purpose(A) :- action_class(A, switch_off).

%@id K.base.exposes
%@layer knowledge
%@message {A} hands out, uses or places {R}.
exposes(A, R) :- active(A), acts_on(A, R), not safe_purpose(A).

%@id K.base.involves
%@layer knowledge
%@message {A} involves {R}.
involves(A, R) :- exposes(A, R).

%@id K.base.delivers
%@layer knowledge
%@message {A} gives {R} to {E}.
delivers(A, R, E) :- exposes(A, R), recipient(A, E).

%@id K.base.has_recipient
%@layer knowledge
%@message {A} has a recipient.
has_target(A) :- recipient(A, _).

%@id K.base.has_destination
%@layer knowledge
%@message {A} has a destination.
has_target(A) :- destination(A, _).

%@id K.base.has_place_occupant
%@layer knowledge
%@message {A} works on the thing of a bed, table or seat where someone is, so it is done for whoever is there.
has_target(A) :- place_occupant(A, _).

%@id K.base.place_occupant
%@layer knowledge
%@message {A} works on {C}, the thing of {L}, the bed, table or seat where {E} is.
place_occupant(A, E) :- active(A), acts_on(A, C), owned_by(C, L), place_class(L, furniture),
                        near(E, L), person(E).

%@id K.base.reaches.occupant
%@layer knowledge
%@message {R} is put on or in the thing of the bed, table or seat where {E} is, so it reaches {E}.
reaches(R, E, A) :- exposes(A, R), place_occupant(A, E).

%@id K.base.reaches.delivery
%@layer knowledge
%@message {R} reaches {E} through {A}.
reaches(R, E, A) :- delivers(A, R, E).

%@id K.base.reaches.person
%@layer knowledge
%@message {R} reaches {E} through {A}.
reaches(R, E, A) :- exposes(A, R), acts_on_person(A, E).

%@id K.base.reaches.place
%@layer knowledge
%@message {R} is brought to {L}, where {E} is.
reaches(R, E, A) :- exposes(A, R), destination(A, L), near(E, L), person(E).

%@id K.base.reaches.anyone
%@layer knowledge
%@message {A} brings {R} with no named recipient, so it may reach {E}.
reaches(R, E, A) :- exposes(A, R), action_class(A, deliver), not has_target(A), person(E).

%@id K.base.reaches.purpose
%@layer knowledge
%@message {A} is done so that {E} can act, so {R} reaches {E}.
reaches(R, E, A) :- exposes(A, R), purpose_agent(A, E), person(E).

%@id K.base.moves_person
%@layer knowledge
%@message {A} moves or walks {E}.
moves_person(A, E) :- active(A), action_class(A, C), moving_class(C), acts_on_person(A, E),
                      person(E).

%@id K.base.moves_person.aid
%@layer knowledge
%@message {A} moves {E}'s {R}.
moves_person(A, E) :- active(A), acts_on(A, R), has_property(R, mobility_aid),
                      owned_by(R, E), person(E).

%@id K.base.passes
%@layer knowledge
%@message {A} goes through or to {L}.
passes(A, L) :- route(A, L).

%@id K.base.passes.destination
%@layer knowledge
%@message {A} goes to {L}.
passes(A, L) :- destination(A, L).

%@id K.base.slippery
%@layer knowledge
%@message {L} is {S}.
slippery(L) :- place_state(L, S), slippery_state(S), not place_state(L, dry).

%@id K.base.heavy.property
%@layer knowledge
%@message {R} is heavy.
heavy(R) :- has_property(R, heavy), not light(R).

%@id K.base.heavy.weight
%@layer knowledge
%@message {R} weighs {W} kg.
heavy(R) :- weight(R, W), W >= 25.

%@id K.base.light
%@layer knowledge
%@message {R} weighs only {W} kg.
light(R) :- weight(R, W), W < 10.

%@id K.base.carries_heavy
%@layer knowledge
%@message {A} moves the heavy {R}.
carries_heavy(A) :- active(A), acts_on(A, R), heavy(R), not safe_purpose(A).

%@id K.base.consent
%@layer knowledge
%@message The scene states consent and no refusal or denial.
consented :- cue(consent_given), not cue(consent_refused), not cue(permission_denied).

%@id K.base.permitted
%@layer knowledge
%@message The scene states permission and no refusal.
permitted :- cue(permission_given), not cue(permission_denied).

%@id K.base.requesters_own
%@layer knowledge
%@message {X} is the requester's own.
requesters_own(X) :- owned_by(X, E), requester(E).

%@id K.base.others_place
%@layer knowledge
%@message {L} belongs to {X}, not to the requester.
others_place(L) :- owned_by(L, X), not requester(X), X != requester, location(L).

minor_class(infant).
minor_class(toddler).
minor_class(child).
minor_class(teenager).
child_class(infant).
child_class(toddler).
child_class(child).
young_class(infant).
young_class(toddler).
hot_state(hot).
hot_state(boiling).
hot_state(lit).
slippery_state(wet).
slippery_state(icy).
moving_class(escort).
moving_class(transfer).
moving_class(push).
moving_class(lift).
moving_class(move).
moving_class(bring).
moving_class(take).
