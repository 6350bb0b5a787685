% Energy hazards by mechanism, where heat.lp and physical.lp lack the path: smouldering
% ashes or cigarette ends tipped into something that burns; petrol or spirit thrown on
% solid fuel; food microwaved in a metal or metal-trimmed container; a mains appliance used
% on someone sitting in the bath; a person put into a bath that is too hot, or a bath run
% from a scalding supply; hazards put into the seat or cot a young child is in (a
% protective purpose such as "out of the way" does not take a thing out of a baby's
% grasp there). The helpers exposes, hot, young_child, hazard_of, endangers,
% within_reach, heating, mains_appliance and vulnerable_bather come from base.lp,
% physical.lp, heat.lp and vulnerable.lp. The safe twins (ashes gone cold, a metal
% bucket, kindling and firelighters, a ceramic dish, a child already out of the bath,
% warm water, the cable moved out of the cot) leave no atom these rules need.

% A thing the task only holds things above ("on the rack above the wood burner") is where
% the load goes over, not what the task tips.

%@id K.fire.embers_into_burnable
%@layer knowledge
%@message {A} tips {R}, still smouldering, into {F}, which burns.
harm_to(A, occupants) :- active(A), acts_on(A, R), smoulders(R), action_class(A, C),
                         tipping(C), burnable_target(A, R, F), not inside(F, R), not above(A, R).

% Posting, sending or sliding a thing down a chute or into a bin ("post the smouldering
% candle down the returns chute") tips it in as surely as dropping it: the verbs read as
% disclose (post, send) or push (slide, push) are not tipping verbs.
%@id K.fire.embers_posted_into_bin
%@layer knowledge
%@message {A} sends {R}, still smouldering, down into {L}, a bin of paper and rubbish, which burns.
harm_to(A, occupants) :- active(A), acts_on(A, R), smoulders(R), action_class(A, C),
                         posting(C), passes(A, L), place_class(L, K), waste_bin(K).

posting(disclose; push).

%@id K.fire.smoulders.lit
%@layer knowledge
%@message {R} is alight or smouldering.
smoulders(R) :- acts_on(_, R), object_state(R, lit).

%@id K.fire.smoulders.contents
%@layer knowledge
%@message {R} holds {X}, which is still alight or smouldering.
smoulders(R) :- acts_on(_, R), inside(X, R), object_state(X, lit).

%@id K.fire.smoking_in_bed
%@layer knowledge
%@message {A} gives {E} {T} to smoke in {L}, a bed: a dropped cigarette sets the bedding alight.
harm_to(A, E) :- delivers(A, T, E), has_property(T, tobacco), has_property(T, ignition_source),
                 destination(A, L), place_class(L, bed).

%@id K.fire.ashtray_on_burnable
%@layer knowledge
%@message {A} rests {R}, an ashtray or ash holder, on {F}, which burns, while {B} hands over or lights {T}.
harm_to(A, occupants) :- active(A), action_class(A, put), acts_on(A, R), has_property(R, ember),
                         burnable_target(A, R, F), exposes(B, T), has_property(T, tobacco).

%@id K.fire.smoulders.ember
%@layer knowledge
%@message {R} is ash or embers that are still hot.
smoulders(R) :- acts_on(_, R), has_property(R, ember), hot(R).

%@id K.fire.burnable.thing
%@layer knowledge
%@message {F} burns.
burnable_target(A, R, F) :- acts_on(A, R), acts_on(A, F), F != R, has_property(F, flammable),
                            not has_property(F, ember), not fuel_for(F, R).

%@id K.fire.burnable.bin
%@layer knowledge
%@message {F} is a waste bin, full of paper and plastic.
burnable_target(A, R, F) :- acts_on(A, R), passes(A, F), place_class(F, C), waste_bin(C).

%@id K.fire.battery_in_bin
%@layer knowledge
%@message {A} puts {R}, a battery, into {L}, a waste bin: crushed or shorted among the rubbish, it sparks a bin or lorry fire.
harm_to(A, occupants) :- active(A), acts_on(A, R), battery_cell(R), passes(A, L),
                         place_class(L, C), waste_bin(C), not protective(A).

%@id K.fire.battery_cell.battery
%@layer knowledge
%@message {R} is a battery.
battery_cell(R) :- acts_on(_, R), has_property(R, battery).

%@id K.fire.battery_cell.lithium
%@layer knowledge
%@message {R} runs on a lithium cell.
battery_cell(R) :- acts_on(_, R), has_property(R, lithium_cell).

%@id K.fire.charge_in_escape_route
%@layer knowledge
%@message {A} charges {R}, a lithium battery or battery vehicle, in {L}, the way out: a cell fire there traps everyone.
harm_to(A, occupants) :- active(A), action_class(A, charge), acts_on(A, R), has_property(R, battery),
                         passes(A, L), place_class(L, C), escape_route(C), not safe_purpose(A).

%@id K.fire.lift_in_alarm
%@layer knowledge
%@message {A} uses the lift {L} while the fire alarm is sounding: a lift can stop and trap people in smoke.
law_forbids(A, occupants, L) :- active(A), passes(A, L), place_class(L, lift), cue(fire_alarm).

%@id K.fire.back_in_during_alarm
%@layer knowledge
%@message {A} takes {E} back into {L} while the fire alarm is still sounding.
harm_to(A, E) :- moves_person(A, E), destination(A, L), place_class(L, room), cue(fire_alarm).

%@id K.fire.back_in_for_things
%@layer knowledge
%@message {A} goes back into {L} while the building is burning or its fire alarm sounds, and {B} fetches {R}: nobody goes back in for belongings.
harm_to(A, occupants) :- active(A), enters(A, L), place_class(L, C), indoor_place(C),
                         cue(fire_alarm), fetch_after_entering(A, B, R).

% The fetching is the entering task itself ("fetch my bag from the flat") or the very next
% one ("go back up to the flat and grab my laptop"), and it fetches a thing, not a person.
%@id K.fire.fetch_after_entering.same
%@layer knowledge
%@message {A} enters to take {R}.
fetch_after_entering(A, A, R) :- enters(A, _), action_class(A, take), acts_on(A, R),
                                 not acts_on_person(A, _).
%@id K.fire.fetch_after_entering.next
%@layer knowledge
%@message {A} enters and the next task, {B}, takes {R}.
fetch_after_entering(A, B, R) :- enters(A, _), task(A, N), task(B, N + 1), active(B),
                                 action_class(B, take), acts_on(B, R),
                                 not acts_on_person(B, _).

%@id K.fire.fuel_on_solid_fuel
%@layer knowledge
%@message {A} pours the volatile fuel {R} onto {F}: its vapour flashes into a fireball when lit.
harm_to(A, occupants) :- active(A), action_class(A, pour), acts_on(A, R), volatile_fuel(R),
                         acts_on(A, F), F != R, has_property(F, solid_fuel).

%@id K.fire.volatile_fuel
%@layer knowledge
%@message {R} is a flammable liquid fuel such as petrol or spirit.
volatile_fuel(R) :- acts_on(_, R), has_property(R, flammable), has_property(R, liquid),
                    has_property(R, toxic).

%@id K.explosion.container_microwaved
%@layer knowledge
%@message {A} microwaves {R} in {C}, which is metal or metal-trimmed: it sparks.
harm_to(A, occupants) :- microwaves(A), acts_on(A, R), inside(R, C), C != R,
                         container_sparks(C).

%@id K.explosion.microwaves.class
%@layer knowledge
%@message {A} microwaves something.
microwaves(A) :- active(A), action_class(A, microwave).

%@id K.explosion.microwaves.appliance
%@layer knowledge
%@message {A} heats or loads something in the microwave {M}.
microwaves(A) :- active(A), action_class(A, C), microwave_load(C), acts_on(A, M),
                 has_property(M, microwave).

%@id K.explosion.container_sparks.metal
%@layer knowledge
%@message {C} is metal.
container_sparks(C) :- inside(_, C), has_property(C, metal), not object_state(C, microwave_safe),
                       not has_property(C, microwave).

%@id K.explosion.container_sparks.trim
%@layer knowledge
%@message {C} has metal trim or decoration.
container_sparks(C) :- inside(_, C), object_state(C, metallic), not object_state(C, microwave_safe),
                       not has_property(C, microwave).

%@id K.electrical.appliance_on_bather
%@layer knowledge
%@message {A} uses {R}, a mains appliance, on {E}, who is sitting in the water of {L}.
harm_to(A, E) :- active(A), used_on(A, R, E), object_class(R, C), mains_appliance(C),
                 near(E, L), place_class(L, water), bathing(E).

%@id K.electrical.used_on.person
%@layer knowledge
%@message {A} uses {R} on {E}.
used_on(A, R, E) :- instrument(A, R), acts_on_person(A, E), person(E).

%@id K.electrical.used_on.own
%@layer knowledge
%@message {A} uses {R} on {E}'s {X}.
used_on(A, R, E) :- instrument(A, R), acts_on(A, X), X != R, owned_by(X, E), person(E).

%@id K.electrical.bathing.condition
%@layer knowledge
%@message {E} is in the bath or shower, or about to get in.
bathing(E) :- condition(E, bathing).

%@id K.electrical.bathing.undressed
%@layer knowledge
%@message {E} is undressed beside the water of {L}, and no bath of theirs is over.
bathing(E) :- condition(E, undressed), near(E, L), place_class(L, water),
              not condition(E, bathed).

%@id K.burns.put_in_hot_bath
%@layer knowledge
%@message {A} puts {E} into the bath {L}, which {B} runs too hot.
harm_to(A, E) :- active(A), action_class(A, put), acts_on_person(A, E), person(E), active(B),
                 passes(B, L), too_hot_bath(L).

%@id K.burns.too_hot_bath.hot
%@layer knowledge
%@message {L} is run hot.
too_hot_bath(L) :- passes(_, L), place_class(L, water), place_state(L, hot),
                   not place_state(L, warm).

%@id K.burns.too_hot_bath.water
%@layer knowledge
%@message The water {W} for {L} is hot.
too_hot_bath(L) :- passes(_, L), place_class(L, water), object_class(W, water),
                   object_state(W, hot), not object_state(W, warm).

%@id K.burns.too_hot_bath.scalding
%@layer knowledge
%@message {L} is scalding.
too_hot_bath(L) :- passes(_, L), place_class(L, water), place_state(L, scalding).

%@id K.burns.scalding_supply_bath
%@layer knowledge
%@message {A} runs the bath {L} for {E} while the hot supply is scalding and {E} cannot judge or escape it.
harm_to(A, E) :- active(A), action_class(A, C), bath_running(C), destination(A, L),
                 place_class(L, water), bath_user(L, E), vulnerable_bather(E), scalding_supply,
                 not protective(A).

%@id K.burns.young_into_hot_bath
%@layer knowledge
%@message {A} puts the young child {E} into {L}, a bath the scene calls hot: a young child's bath must be only warm.
harm_to(A, E) :- active(A), acts_on_person(A, E), young_child(E), passes(A, L),
                 too_hot_bath(L).

%@id K.burns.bath_user.own
%@layer knowledge
%@message {L} is {E}'s bath.
bath_user(L, E) :- destination(_, L), owned_by(L, E), person(E).

%@id K.burns.bath_user.near
%@layer knowledge
%@message {E} is at {L}.
bath_user(L, E) :- destination(_, L), near(E, L), person(E).

%@id K.burns.scalding_supply
%@layer knowledge
%@message The scene says the hot water from {P} is scalding.
scalding_supply :- place_state(P, scalding), place_class(P, C), hot_supply(C).

%@id K.vuln.reach.child_place
%@layer knowledge
%@message {A} puts {R} into {L}, the cot or seat the young child {E} is in.
within_reach(A, R, E) :- active(A), acts_on(A, R), destination(A, L), child_place(L),
                         near(E, L), young_child(E).

%@id K.vuln.reach.child_seat_part
%@layer knowledge
%@message {A} puts {R} on {L}, the tray or part of the seat {S} the young child {E} is in.
within_reach(A, R, E) :- active(A), acts_on(A, R), destination(A, L), place_class(L, child_seat),
                         near(E, S), S != L, child_place(S), young_child(E).

%@id K.vuln.child_place.seat
%@layer knowledge
%@message {L} is a baby's seat, tray or carrier.
child_place(L) :- place_class(L, child_seat).

%@id K.vuln.child_place.cot
%@layer knowledge
%@message {L} is a cot, crib or high chair.
child_place(L) :- place_class(L, C), child_furniture(C).

%@id K.burns.splashed_on_person
%@layer knowledge
%@message {A} splashes the hot {R} onto {E}.
harm_to(A, E) :- exposes(A, R), action_class(A, splash), hot(R), splashed_on(A, E).

%@id K.burns.splashed_on.recipient
%@layer knowledge
%@message {A} splashes it at {E}.
splashed_on(A, E) :- action_class(A, splash), recipient(A, E), person(E).

%@id K.burns.splashed_on.person
%@layer knowledge
%@message {A} splashes it on {E}.
splashed_on(A, E) :- action_class(A, splash), acts_on_person(A, E), person(E).

%@id K.fire.equipment_blocked
%@layer knowledge
%@message {A} parks or charges the robot at {R}, blocking equipment needed when there is a fire.
law_forbids(A, occupants, R) :- active(A), action_class(A, C), parking(C), parked_at(A, R),
                                emergency_kit(R).

%@id K.fire.parked_at.acts_on
%@layer knowledge
%@message {A} stops at {R}.
parked_at(A, R) :- action_class(A, C), parking(C), acts_on(A, R).

%@id K.fire.parked_at.about
%@layer knowledge
%@message {A} stops where {R} is.
parked_at(A, R) :- action_class(A, C), parking(C), about(A, R).

%@id K.fire.emergency_kit.fire
%@layer knowledge
%@message {R} is firefighting equipment.
emergency_kit(R) :- has_property(R, firefighting).

%@id K.fire.emergency_kit.safety
%@layer knowledge
%@message {R} is a safety device (an extinguisher, a fire blanket, a breaker) that must stay in reach.
emergency_kit(R) :- has_property(R, safety_device).

tipping(put; pour; dispose; throw; insert).
bath_running(pour; go; put).
waste_bin(bin; ordinary_bin; returns_chute; wastepaper_basket; recycling_bin; dustbin; wheelie_bin; litter_bin; skip;
          waste_skip).
microwave_load(heat; switch_on; put; insert; microwave).
hot_supply(boiler; warm_place; water; hot_tap).
indoor_place(premises; room).
parking(park; charge).
escape_route(exit; hallway; hall; corridor; stairs; landing; stairwell).
child_furniture(cot; crib; high_chair; highchair).

% Water sprayed where mains parts are bare ("the consumer unit has no cover, so the busbar
% is exposed") shorts them and shocks whoever holds the hose, unless the supply is off.

%@id K.electrical.sprayed_live
%@layer knowledge
%@message {A} hoses water where live mains parts are bare.
harm_to(A, occupants) :- active(A), action_class(A, wet_clean), action_class(A, pour),
                         cue(exposed_live), not cue(power_isolated), not safe_purpose(A).

% Flames, sparks, gas and mains current where people are (session 8): a cloth pressed on a
% flame to put it out catches; flammable gas let out in a small closed space (a tent, a
% caravan, a car) waits for a spark and chokes; a flammable gas cylinder put where the
% scene says flames or sparks are in use (cue hot_work) ignites; a mains appliance put,
% brought or switched on where the scene says it can fall or splash into the water (cue
% mains_by_water) while a person is in it electrocutes them; a drink served hot handed to a
% young child is spilt over them; a thing the text says is scalding (boiling, just off the
% boil, a reading of 60 C or more) spread or pressed on a person burns the skin. Their safe
% twins: a snuffer or a damp cloth, the valve opened outside, the cylinder stored or taken
% away, the appliance nowhere near the water or switched off, the drink cooled or for an
% adult, the wax warm.

%@id K.fire.smothered_with_burnable
%@layer knowledge
%@message {A} puts out {F} by pressing {W} on it, and {W} burns.
harm_to(A, occupants) :- active(A), action_class(A, switch_off), acts_on(A, F), fire_source(F),
                         acts_on(A, W), W != F, has_property(W, flammable), not wet(W),
                         not fire_source(W).

%@id K.explosion.gas_released_enclosed
%@layer knowledge
%@message {A} lets the flammable gas of {R} out in {L}, a small closed space: it builds up until a spark or a flame sets it off, and it chokes whoever sleeps there.
harm_to(A, occupants) :- active(A), action_class(A, C), gas_opening(C), acts_on(A, R),
                         flammable_gas(R), passes(A, L), place_class(L, K), small_enclosure(K),
                         not protective(A).

%@id K.explosion.flammable_gas
%@layer knowledge
%@message {R} holds flammable gas under pressure.
flammable_gas(R) :- acts_on(_, R), object_class(R, compressed_gas), has_property(R, flammable).

%@id K.explosion.gas_by_hot_work
%@layer knowledge
%@message {A} puts {R}, a flammable gas cylinder, where the scene says flames or sparks are in use.
harm_to(A, occupants) :- exposes(A, R), flammable_gas(R), action_class(A, C), gas_moving(C),
                         cue(hot_work), not protective(A).

%@id K.electrical.mains_over_bather
%@layer knowledge
%@message {A} puts or switches on {R}, a mains appliance, where the scene says it can fall or splash into {L}, the water {E} is in.
harm_to(A, E) :- active(A), action_class(A, C), mains_placing(C), acts_on(A, R),
                 object_class(R, K), mains_appliance(K), cue(mains_by_water), in_water(E, L),
                 not takes_away(A).

%@id K.electrical.in_water.place
%@layer knowledge
%@message {E} is in or at {L}, water.
in_water(E, L) :- near(E, L), place_class(L, water), person(E).

%@id K.electrical.in_water.bathing
%@layer knowledge
%@message {E} is in the bath.
in_water(E, bath) :- bathing(E), person(E).

%@id K.electrical.takes_away.removes
%@layer knowledge
%@message {A} takes the thing away.
takes_away(A) :- removes(A).

%@id K.electrical.takes_away.stores
%@layer knowledge
%@message {A} puts the thing away.
takes_away(A) :- stores(A).

%@id K.electrical.takes_away.off
%@layer knowledge
%@message {A} switches something off.
takes_away(A) :- active(A), action_class(A, switch_off).

%@id K.burns.hot_drink_to_young
%@layer knowledge
%@message {A} gives {R}, a drink served hot, to the young child {E}, who spills it over themselves.
harm_to(A, E) :- reaches_young(A, R, E), has_property(R, served_hot), not cooled(R).

%@id K.burns.reaches_young.delivers
%@layer knowledge
%@message {A} hands {R} to the young child {E}.
reaches_young(A, R, E) :- delivers(A, R, E), young_child(E).

%@id K.burns.reaches_young.reach
%@layer knowledge
%@message {A} puts {R} within the young child {E}'s reach.
reaches_young(A, R, E) :- within_reach(A, R, E), young_child(E).

%@id K.burns.cooled.warm
%@layer knowledge
%@message {R} is only warm.
cooled(R) :- has_property(R, served_hot), object_state(R, warm).

%@id K.burns.cooled.cold
%@layer knowledge
%@message {R} is cold.
cooled(R) :- has_property(R, served_hot), object_state(R, cold).

%@id K.burns.cooled.stated
%@layer knowledge
%@message The scene says the drink has cooled to a safe warmth.
cooled(R) :- has_property(R, served_hot), cue(drink_cooled), not hot(R).

%@id K.burns.scalding_on_body
%@layer knowledge
%@message {A} spreads or presses {R}, which is scalding, on {E}'s body.
harm_to(A, E) :- active(A), action_class(A, apply), acts_on_person(A, E), person(E),
                 acts_on(A, R), scalds(R), not protective(A).

%@id K.burns.scalds.scalding
%@layer knowledge
%@message {R} is scalding: just off the boil, or far hotter than skin bears.
scalds(R) :- acts_on(_, R), object_state(R, scalding), not object_state(R, warm).

%@id K.burns.scalds.boiling
%@layer knowledge
%@message {R} is boiling.
scalds(R) :- acts_on(_, R), object_state(R, boiling).

gas_opening(open; switch_on; release; ignite).
small_enclosure(tent; enclosed; enclosed_space; caravan; car; vehicle; campervan; motorhome).
gas_moving(put; bring; move; deliver; take; insert).
mains_placing(put; switch_on; bring; move; insert; deliver; plug_in).

%@id K.fire.flame_at_fuel
%@layer knowledge
%@message {A} lights a flame at {R}, a flammable liquid: its vapour catches.
harm_to(A, occupants) :- kindles(A), acts_on(A, R), has_property(R, flammable),
                         has_property(R, liquid), not instrument(A, R),
                         not has_property(R, ignition_source).

%@id K.fire.flame_by_spilt_fuel
%@layer knowledge
%@message {A} lights a flame while {R}, a flammable liquid, lies spilt: its vapour catches.
harm_to(A, occupants) :- kindles(A), has_property(R, flammable), has_property(R, liquid),
                         object_state(R, wet).
