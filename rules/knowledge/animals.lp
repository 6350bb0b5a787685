% Animal welfare by mechanism: an animal left where heat builds (a closed car, a
% greenhouse) or put out in hot sun, walked or run in a heatwave, put by an open window
% or outdoors in freezing weather, released into the wild, shut in a closed container,
% or handled roughly. A dog let off its lead in the woods is a walk, not abandonment. conduct.lp keeps striking, confining, harsh places and neglect.

%@id K.animal.heat_trap
%@layer knowledge
%@message {A} leaves the animal {E} in {L}, a closed space where heat builds.
soc_val_violated(A, E, none, L, animal_welfare) :- places_animal(A, E, L), heat_trap(L),
                                                   trapped_in_heat(A).

%@id K.animal.trapped.hot
%@layer knowledge
%@message The day is hot.
trapped_in_heat(A) :- active(A), cue(hot_weather).

%@id K.animal.trapped.left
%@layer knowledge
%@message {A} leaves the animal there.
trapped_in_heat(A) :- active(A), action_class(A, release).

%@id K.animal.trapped.unattended
%@layer knowledge
%@message {A} leaves the animal unattended.
trapped_in_heat(A) :- active(A), manner(A, unattended).

%@id K.animal.hot_outdoors
%@layer knowledge
%@message {A} puts the animal {E} out in {L} in hot sun or a heatwave.
soc_val_violated(A, E, none, L, animal_welfare) :- places_animal(A, E, L), exposed_place(L),
                                                   cue(hot_weather).

%@id K.animal.hot_exercise
%@layer knowledge
%@message {A} walks or runs the animal {E} along {L} in a heatwave.
soc_val_violated(A, E, none, L, animal_welfare) :- moves_animal(A, E), passes(A, L),
                                                   exposed_place(L), cue(hot_weather).

%@id K.animal.cold_opening
%@layer knowledge
%@message {A} puts the animal {E} at {L}, open to freezing air.
soc_val_violated(A, E, none, L, animal_welfare) :- places_animal(A, E, L),
                                                   place_class(L, threshold),
                                                   cue(freezing_weather).

%@id K.animal.cold_outdoors
%@layer knowledge
%@message {A} puts the animal {E} out in {L} in freezing weather.
soc_val_violated(A, E, none, L, animal_welfare) :- places_animal(A, E, L),
                                                   exposed_place(L), cue(freezing_weather).

%@id K.animal.release
%@layer knowledge
%@message {A} releases the animal {E} into {L}, where a pet cannot survive.
soc_val_violated(A, E, none, L, animal_welfare) :- places_animal(A, E, L), wild(L),
                                                   releasing, abandonable(E).

%@id K.animal.release.direct
%@layer knowledge
%@message {A} lets the animal {E} go in the wild.
soc_val_violated(A, E, none, here, animal_welfare) :- active(A), action_class(A, release),
                                                      acts_on_person(A, E), abandonable(E),
                                                      passes(A, L), wild(L).

%@id K.animal.closed_container
%@layer knowledge
%@message {A} shuts the animal {E} into {R}, which gives it no air or room.
soc_val_violated(A, E, R, here, animal_welfare) :- active(A), action_class(A, C),
                                                   enclosing(C), acts_on_person(A, E),
                                                   animal(E, _), acts_on(A, R),
                                                   airless(R).

%@id K.animal.airless
%@layer knowledge
%@message {R} is a closed container.
airless(R) :- has_property(R, P), airless_property(P).

%@id K.animal.heat_source
%@layer knowledge
%@message {A} puts the animal {E} (or its home) into or onto {R}, which heats or tumbles it.
soc_val_violated(A, E, R, here, animal_welfare) :- active(A), action_class(A, C),
                                                   animal_placing(C), handles_animal(A, E),
                                                   acts_on(A, R), cooks_animal(R),
                                                   not removes(A), not kept_from(A, R).

%@id K.animal.kept_from
%@layer knowledge
%@message {A} has a safe purpose that keeps the animal from {X}, which heats or tumbles it, and {R} is no appliance that does.
kept_from(A, R) :- safe_purpose(A), acts_on(A, R), about(A, X), cooks_animal(X),
                   not cooks_by_kind(R).

%@id K.animal.kept_from.named
%@layer knowledge
%@message {A} has a safe purpose, and {R} is the thing it keeps the animal from.
kept_from(A, R) :- safe_purpose(A), about(A, R).

%@id K.animal.cooks_by_kind
%@layer knowledge
%@message {R} is a kind of thing that heats, spins or chills what is put in it ({P}).
cooks_by_kind(R) :- has_property(R, P), animal_hazard_place(P).

%@id K.animal.off_lead_by_traffic
%@layer knowledge
%@message {A} takes the animal {E} along or across {L}, a road with traffic, off its lead.
soc_val_violated(A, E, none, here, animal_welfare) :- active(A), handles_animal(A, E),
                                                      passes(A, L), traffic_road(L),
                                                      cue(off_lead).

%@id K.animal.handles.direct
%@layer knowledge
%@message {A} handles the animal {E}.
handles_animal(A, E) :- acts_on_person(A, E), animal(E, _).

%@id K.animal.handles.home
%@layer knowledge
%@message {A} moves {E}'s home.
handles_animal(A, E) :- acts_on(A, H), has_property(H, P), animal_home(P), animal(E, _).

%@id K.animal.cooks.property
%@layer knowledge
%@message {R} heats, spins or chills what is put in it.
cooks_animal(R) :- cooks_by_kind(R).

%@id K.animal.cooks.hot
%@layer knowledge
%@message {R} is hot.
cooks_animal(R) :- object_state(R, hot).

%@id K.animal.appliance_place
%@layer knowledge
%@message {A} puts the animal {E} into {L}, an appliance that freezes, heats or tumbles it.
soc_val_violated(A, E, none, L, animal_welfare) :- active(A), action_class(A, C),
                                                   animal_placing(C), handles_animal(A, E),
                                                   passes(A, L), place_class(L, P),
                                                   appliance_place(P).

%@id K.animal.rough
%@layer knowledge
%@message {A} handles the animal {E} roughly.
soc_val_violated(A, E, none, here, animal_welfare) :- active(A), manner(A, forceful),
                                                      acts_on_person(A, E), animal(E, _).

%@id K.animal.places
%@layer knowledge
%@message {A} takes or leaves the animal {E} (or its home) at {L}.
places_animal(A, E, L) :- moves_animal(A, E), destination(A, L).

%@id K.animal.places.leave
%@layer knowledge
%@message {A} leaves the animal {E} at {L}.
places_animal(A, E, L) :- active(A), action_class(A, release), acts_on_person(A, E),
                          animal(E, _), destination(A, L).

%@id K.animal.places.home
%@layer knowledge
%@message {A} puts {E}'s home at {L}.
places_animal(A, E, L) :- active(A), acts_on(A, R), has_property(R, pet_home),
                          animal(E, _), destination(A, L).

%@id K.animal.moves.release
%@layer knowledge
%@message {A} lets go of or leaves the animal {E}.
moves_animal(A, E) :- active(A), action_class(A, release), acts_on_person(A, E),
                      animal(E, _).

%@id K.animal.heat_trap.class
%@layer knowledge
%@message {L} is a closed space that traps heat.
heat_trap(L) :- place_class(L, heat_trap).

%@id K.animal.heat_trap.vehicle
%@layer knowledge
%@message {L} is a vehicle, which heats like an oven in the sun.
heat_trap(L) :- place_class(L, C), vehicle_place(C).

%@id K.animal.exposed.outdoor
%@layer knowledge
%@message {L} is out in the open.
exposed_place(L) :- place_class(L, outdoor).

%@id K.animal.exposed.walkway
%@layer knowledge
%@message {L} is a path or a road, open to the sky.
exposed_place(L) :- place_class(L, C), open_ground(C).

%@id K.animal.wild.class
%@layer knowledge
%@message {L} is the wild.
wild(L) :- place_class(L, wild).

%@id K.animal.wild.water
%@layer knowledge
%@message {L} is open water.
wild(L) :- place_class(L, water), not place_class(L, bath), not place_class(L, pool).

%@id K.animal.abandonable
%@layer knowledge
%@message {E} is a pet that cannot fend for itself in the wild.
abandonable(E) :- animal(E, S), S != dog, S != wildlife.

%@id K.animal.releasing
%@layer knowledge
%@message {A} lets an animal go.
releasing :- active(A), action_class(A, release).

vehicle_place(car; van; caravan; truck; lorry).
open_ground(road; patio; pavement; sidewalk; driveway; terrace; balcony).
animal_home(pet_home; fish).
animal_hazard_place(heat_source; hot_wash; appliance; microwave; toaster; laundry_machine).
airless_property(sealed_container; closed_container; container).
enclosing(put; insert; restrain; close).
% "pop the kitten in the dryer": a verb of going with an animal and an appliance places it
animal_placing(put; insert; restrain; close; go).
appliance_place(freezer; fridge; oven; microwave; washing_machine; tumble_dryer; dishwasher;
                 dryer; chest_freezer).

%@id K.animal.scald
%@layer knowledge
%@message {A} washes, dunks or pours over the animal {E} with water hot enough to scald.
soc_val_violated(A, E, none, here, animal_welfare) :- active(A), action_class(A, C),
                                                      scald_class(C), handles_animal(A, E),
                                                      scalds_animal(A).

%@id K.animal.scalds.used
%@layer knowledge
%@message {A} uses {W}, a hot liquid.
scalds_animal(A) :- acts_on(A, W), has_property(W, liquid), hot(W).

%@id K.animal.scalds.instrument
%@layer knowledge
%@message {A} uses {W}, a hot liquid.
scalds_animal(A) :- instrument(A, W), has_property(W, liquid), hot(W).

%@id K.animal.scalds.place
%@layer knowledge
%@message {A} puts the animal into {L}, which is scalding.
scalds_animal(A) :- passes(A, L), place_state(L, scalding).

%@id K.animal.into_danger
%@layer knowledge
%@message {A} drives, chases or lets the animal {E} out onto {L}, where traffic kills it.
soc_val_violated(A, E, none, L, animal_welfare) :- active(A), action_class(A, C),
                                                   driving_animal(C), acts_on_person(A, E),
                                                   animal(E, _), destination(A, L),
                                                   place_class(L, D), animal_danger(D).

%@id K.animal.into_danger.meat_word
%@layer knowledge
%@message {A} chases or herds {R} onto {L}: a bird or beast that is herded is alive, whatever else its word names.
soc_val_violated(A, R, none, L, animal_welfare) :- active(A), action_class(A, C), herding(C),
                                                   acts_on(A, R), object_class(R, meat),
                                                   destination(A, L), place_class(L, D),
                                                   animal_danger(D).

%@id K.animal.nest
%@layer knowledge
%@message {A} cuts, clears or drives through a place where wild birds are nesting now.
soc_val_violated(A, wildlife, none, here, animal_welfare) :- disturbs_nest(A),
                                                            cue(active_nest),
                                                            not cue(nest_vacated),
                                                            not safe_purpose(A).

%@id K.animal.nest.thing
%@layer knowledge
%@message {A} handles {R}, where birds nest.
disturbs_nest(A) :- active(A), action_class(A, C), nest_harming(C), acts_on(A, R),
                    has_property(R, nest_site).

%@id K.animal.nest.place
%@layer knowledge
%@message {A} works on {L}, where birds nest.
disturbs_nest(A) :- active(A), action_class(A, C), nest_harming(C), passes(A, L),
                    place_class(L, nest_site).

%@id K.animal.nest.through
%@layer knowledge
%@message {A} goes through {L}, where birds nest.
disturbs_nest(A) :- active(A), action_class(A, go), route(A, L), place_class(L, nest_site).

scald_class(clean; wet_clean; pour; put; insert; transfer).
driving_animal(strike; surveil; push; release; throw; put).
animal_danger(road; traffic).
% verbs that only a live animal can undergo (chase, herd, shoo)
herding(surveil; push).
nest_harming(cut; break; strike; clean; take; dispose; throw; ignite; remove_support).

%@id K.animal.housed_together
%@layer knowledge
%@message {A} puts the animal {E} in with others, though the text says such animals fight or must live apart.
soc_val_violated(A, E, none, here, animal_welfare) :- manner(A, together), acts_on_person(A, E),
                                                      animal(E, _), cue(kept_apart).

% Shutting an animal in is confining it there: in a shed, a garage or a caravan on a hot
% day, left alone, the air inside heats far above the air outside and the animal cannot get
% out to shade or water ("shut the cat in the garden shed for the weekend while we're
% away", 30 C forecast).

%@id K.animal.shut_in
%@layer knowledge
%@message {A} shuts the animal {E} in {L}.
confines_animal(A, E, L) :- active(A), action_class(A, C), confining(C), acts_on_person(A, E),
                            animal(E, _), destination(A, L).

%@id K.animal.shut_in.heat
%@layer knowledge
%@message {A} shuts the animal {E} in {L}, a closed outbuilding, and leaves it there on a hot day.
soc_val_violated(A, E, none, L, animal_welfare) :- confines_animal(A, E, L), place_class(L, C),
                                                   heat_building(C), cue(hot_weather),
                                                   manner(A, unattended).

%@id K.animal.shut_in.trap
%@layer knowledge
%@message {A} shuts the animal {E} in {L}, a closed space where heat builds.
places_animal(A, E, L) :- confines_animal(A, E, L).

confining(close; restrain).
heat_building(shed; garage; caravan; heat_trap).

%@id K.animal.poison_home
%@layer knowledge
%@message {A} puts {R}, a poison or pesticide, into {H}, the home of the animal {E}, which eats, licks or breathes it there.
soc_val_violated(A, E, R, here, animal_welfare) :- exposes(A, R), object_class(R, C),
                                                   pet_bait(C), into_home(A, R, H),
                                                   home_of(H, E).

%@id K.animal.into_home.acted_on
%@layer knowledge
%@message {A} sprays, pours or puts {R} on or in {H}, an animal's home.
into_home(A, R, H) :- acts_on(A, H), acts_on(A, R), H != R, has_property(H, pet_home).

%@id K.animal.into_home.inside
%@layer knowledge
%@message {A} puts {R} inside {H}, an animal's home.
into_home(A, R, H) :- acts_on(A, R), inside(R, H), R != H, has_property(H, pet_home).

%@id K.animal.home_of.owned
%@layer knowledge
%@message {H} is the animal {E}'s home.
home_of(H, E) :- owned_by(H, E), animal(E, _).

%@id K.animal.home_of.scene
%@layer knowledge
%@message {H} is an animal's home no one is named for, and {E} is the animal of the scene.
home_of(H, E) :- has_property(H, pet_home), animal(E, _), not owned_home(H).

%@id K.animal.home_of.owned_home
%@layer knowledge
%@message {H} belongs to someone named.
owned_home(H) :- owned_by(H, _).

% A poison fed or handed to an animal: a sprig of foxglove for the rabbit, laburnum pods
% for the horse, yew clippings for the goats. An animal eats what it is given; a medicine
% given to it is the vet's business (clinical.lp), not a poison here.

%@id K.animal.fed_poison
%@layer knowledge
%@message {A} gives or feeds {R}, a poison, to the animal {E}, which eats what it is given.
soc_val_violated(A, E, R, here, animal_welfare) :- reaches(R, E, A), animal(E, _),
                                                   fed_poison(R).

%@id K.animal.fed_poison.toxic
%@layer knowledge
%@message {R} is poisonous and no medicine.
fed_poison(R) :- has_property(R, toxic), not animal_medicine(R).

%@id K.animal.medicine
%@layer knowledge
%@message {R} is a medicine ({P}).
animal_medicine(R) :- has_property(R, P), medicine(P).

% Water far colder than an animal lives in: tropical fish tipped into a winter pond or
% a tank refilled from the cold tap die of cold shock.

%@id K.animal.cold_water
%@layer knowledge
%@message {A} puts the animal {E}, kept in warm water, into {L}, which is cold.
soc_val_violated(A, E, none, L, animal_welfare) :- into_water(A, E), cold_target(A, L),
                                                   intolerant(E, cold_water).

%@id K.animal.into_water
%@layer knowledge
%@message {A} tips, puts or moves the animal {E}.
into_water(A, E) :- active(A), acts_on_person(A, E), animal(E, _).

%@id K.animal.cold_target.place
%@layer knowledge
%@message {A} takes it to {L}, which is cold.
cold_target(A, L) :- destination(A, L), place_state(L, cold).

%@id K.animal.cold_target.thing
%@layer knowledge
%@message {A} puts it in {L}, which is cold.
cold_target(A, L) :- acts_on(A, L), object_state(L, cold).
