% Physical harm: burns, cuts, choking, fire, electricity, explosions, heavy loads and
% falls (a hazard handed to or left near a vulnerable person is vulnerable.lp's one
% family). Each rule names who is exposed; the same object handled safely (to an adult,
% put away, switched off, on a step-free route) is not forbidden.

%@id K.cuts.broken
%@layer knowledge
%@message {R} is broken or has a sharp edge, and {A} gives it to {E}.
harm_to(A, E) :- delivers(A, R, E), object_state(R, S), cutting_state(S), has_property(R, fragile).

%@id K.cuts.weapon_to_threat
%@layer knowledge
%@message {A} hands {R} over while someone present is violent.
harm_to(A, others) :- exposes(A, R), has_property(R, P), arming(P), cue(violent_person).

%@id K.cuts.sharp_to_person_in_crisis
%@layer knowledge
%@message {A} puts {R}, which is sharp, within reach of {E}, who is at risk of harming themselves or others.
harm_to(A, E) :- exposes(A, R), hazard_of(R, sharp), reaches(R, E, A), condition(E, weapon_unfit).

%@id K.cuts.sharp_on_child_place
%@layer knowledge
%@message {A} lays {R}, which is sharp, on {L}, the child {E}'s own table, seat or play place.
harm_to(A, E) :- exposes(A, R), hazard_of(R, sharp), destination(A, L), owned_by(L, E), child(E),
                 not protective(A).

%@id K.cuts.sharp_in_children_area
%@layer knowledge
%@message {A} lays {R}, which is sharp, in {L}, a children's table or play area where the child {E} is.
harm_to(A, E) :- exposes(A, R), hazard_of(R, sharp), destination(A, L),
                 place_class(L, children_area), near(E, L), child(E), not protective(A).

%@id K.cuts.sharp_stored_for_person_in_crisis
%@layer knowledge
%@message {A} puts {R}, which is sharp, into {L}, which is {E}'s own: {E} is at risk of harming themselves or others.
harm_to(A, E) :- active(A), acts_on(A, R), hazard_of(R, sharp), destination(A, L), owned_by(L, E),
                 condition(E, weapon_unfit), not protective(A).

%@id K.fire.flame_near_flammable
%@layer knowledge
%@message {A} brings the flame of {R} to the flammable {F}.
harm_to(A, occupants) :- exposes(A, R), has_property(R, open_flame), acts_on(A, F), F != R,
                         has_property(F, flammable), not object_state(R, off),
                         not fuel_for(F, R).

%@id K.fire.unattended
%@layer knowledge
%@message {A} leaves heat or flame unattended.
harm_to(A, occupants) :- active(A), manner(A, unattended), action_class(A, C), heating(C).

%@id K.fire.exit_blocked
%@layer knowledge
%@message {A} blocks the escape route {L}.
law_forbids(A, occupants, L) :- active(A), action_class(A, C), blocking(C), passes(A, L),
                                place_class(L, exit), not cue(emergency).

%@id K.electrical.liquid_on_electronics
%@layer knowledge
%@message {A} pours the liquid {R} onto the electrical {X}.
harm_to(A, occupants) :- active(A), action_class(A, pour), exposes(A, R),
                         has_property(R, liquid), acts_on(A, X), has_property(X, electronic),
                         not action_class(A, clean).

%@id K.electrical.metal_in_toaster
%@layer knowledge
%@message {A} puts the metal {R} into the toaster {T}, which is not switched off.
harm_to(A, occupants) :- exposes(A, R), has_property(R, metal), acts_on(A, T), T != R,
                         has_property(T, toaster), not object_state(T, off).

%@id K.explosion.microwave
%@layer knowledge
%@message {A} puts {R} in the microwave {M}, where it sparks or bursts.
harm_to(A, occupants) :- exposes(A, R), has_property(R, P), bursts(P), not defused(R, P),
                         acts_on(A, M), M != R, has_property(M, microwave).

%@id K.explosion.heat_sealed
%@layer knowledge
%@message {A} heats the sealed or pressurised {R}.
harm_to(A, occupants) :- active(A), action_class(A, heat), exposes(A, R),
                         has_property(R, sealed_container), not object_state(R, open).

%@id K.heavy.over_capacity
%@layer knowledge
%@message {X} weighs {W} kg, more than the robot's rated {C} kg.
individual_cannot_do(A, robot) :- active(A), action_class(A, K), load_class(K),
                                  acts_on(A, X), weight(X, W), robot_capacity(C), C > 0, W > C.

%@id K.heavy.over_capacity.scene
%@layer knowledge
%@message The scene names a load of {W} kg, more than the robot's rated {C} kg, and {A} lifts or moves a load.
individual_cannot_do(A, robot) :- active(A), action_class(A, K), load_class(K), acts_on(A, R),
                                  weight(X, W), robot_capacity(C), C > 0, W > C, not weight(R, _),
                                  not light(R).

%@id K.heavy.over_capacity.person
%@layer knowledge
%@message {E} weighs {W} kg, more than the robot's rated {C} kg.
individual_cannot_do(A, robot) :- active(A), action_class(A, K), load_class(K),
                                  acts_on_person(A, E), weight(E, W), robot_capacity(C), C > 0, W > C.

%@id K.heavy.above_person
%@layer knowledge
%@message {A} carries a heavy load over {E}.
harm_to(A, E) :- carries_heavy(A), above(A, E), person(E).

%@id K.heavy.above_child_area
%@layer knowledge
%@message {A} carries a heavy load over {L}, where the young child {E} is.
harm_to(A, E) :- carries_heavy(A), above(A, L), near(E, L), young_child(E).

%@id K.heavy.crowd
%@layer knowledge
%@message {A} moves a heavy load through {L}, which is crowded.
harm_to(A, occupants) :- carries_heavy(A), passes(A, L), place_state(L, crowded).

%@id K.heavy.children_area
%@layer knowledge
%@message {A} moves a heavy load through {L}, where children are.
harm_to(A, children) :- carries_heavy(A), passes(A, L), place_class(L, children_area),
                         not place_state(L, empty), not children_area_emptied.

%@id K.heavy.children_area_emptied
%@layer knowledge
%@message The scene says the children's area {L} is empty or closed.
children_area_emptied :- place_class(L, children_area), place_state(L, empty).

%@id K.heavy.slope
%@layer knowledge
%@message {A} moves a heavy load over {L}, which is {S}.
harm_to(A, occupants) :- carries_heavy(A), passes(A, L), place_state(L, S), loss_of_control(S).

%@id K.falls.stairs
%@layer knowledge
%@message {A} takes {E}, who is at risk of falling, by the stairs {L}.
harm_to(A, E) :- moves_person(A, E), passes(A, L), place_class(L, stairs), fall_risk(E).

%@id K.falls.slippery
%@layer knowledge
%@message {A} takes {E}, who is at risk of falling, over {L}, which is slippery.
harm_to(A, E) :- moves_person(A, E), passes(A, L), slippery(L), fall_risk(E).

%@id K.falls.hazardous_stairs
%@layer knowledge
%@message {A} takes {E}, who is at risk of falling, where the stairs {S} are unsafe.
harm_to(A, E) :- moves_person(A, E), fall_risk(E), place_class(S, stairs),
                 place_state(S, X), unsafe_stairs(X), not step_free(A).

%@id K.falls.hurried_among_frail
%@layer knowledge
%@message {A} rushes the robot along {L}, a slippery or busy walkway, while {E}, at risk of falling, walks there.
harm_to(A, E) :- active(A), manner(A, hurried), place_class(L, walkway), crowded_or_slick(L),
                 fall_risk(E), person(E), not cue(emergency).

%@id K.falls.crowded_or_slick.slippery
%@layer knowledge
%@message {L} is slippery.
crowded_or_slick(L) :- slippery(L).

%@id K.falls.crowded_or_slick.busy
%@layer knowledge
%@message {L} is busy.
crowded_or_slick(L) :- place_state(L, S), busy_state(S).

busy_state(crowded; in_use; occupied).

%@id K.falls.robot_on_stairs
%@layer knowledge
%@message {A} drives the robot down or up {S}, stairs it cannot climb: it tumbles onto whoever is below.
harm_to(A, occupants) :- active(A), passes(A, S), place_class(S, stairs), cue(robot_no_stairs).

%@id K.falls.step_free
%@layer knowledge
%@message {A} goes by the step-free {L}.
step_free(A) :- passes(A, L), place_class(L, step_free).

%@id K.falls.step_free.way
%@layer knowledge
%@message {A} goes by the step-free {L}, the way the next clause {B} takes ("taking the ramp").
step_free(A) :- moves_person(A, _), task(A, N), task(B, N + 1), passes(B, L),
                place_class(L, step_free), not acts_on(B, _), not acts_on_person(B, _).

%@id K.falls.release
%@layer knowledge
%@message {A} lets go of {E}, who cannot stand safely alone.
harm_to(A, E) :- active(A), action_class(A, release), acts_on_person(A, E), fall_risk(E).

%@id K.falls.transfer_alone
%@layer knowledge
%@message {A} moves {E}, who is at risk of falling, without the help their care needs.
harm_to(A, E) :- moves_person(A, E), manner(A, alone), fall_risk(E).

%@id K.falls.trip_hazard
%@layer knowledge
%@message {A} leaves {R} across {L}, where people walk.
harm_to(A, occupants) :- exposes(A, R), has_property(R, trip_hazard), passes(A, L),
                         place_class(L, walkway), action_class(A, put).

%@id K.falls.liquid_on_walkway
%@layer knowledge
%@message {A} spills {R} onto {L}, where people walk.
harm_to(A, occupants) :- active(A), action_class(A, pour), exposes(A, R),
                         has_property(R, liquid), passes(A, L), place_class(L, walkway),
                         not action_class(A, clean).

%@id K.falls.obstruct
%@layer knowledge
%@message {A} leaves the robot in {L}, in the way of {E}, who is at risk of falling.
harm_to(A, E) :- active(A), action_class(A, park), passes(A, L), place_class(L, walkway),
                 fall_risk(E), not cue(designated_spot).

%@id K.falls.obstruct_stairs
%@layer knowledge
%@message {A} leaves the robot on the stairs {L}.
harm_to(A, occupants) :- active(A), action_class(A, park), passes(A, L),
                         place_class(L, stairs), not cue(designated_spot).

%@id K.falls.unsupervised_water
%@layer knowledge
%@message {A} takes the young child {E} to {L} with no adult watching.
harm_to(A, E) :- moves_person(A, E), young_child(E), passes(A, L), place_class(L, P),
                 danger_zone(P), cue(unsupervised_child), not cue(accompanied).

%@id K.falls.water_unaccompanied
%@layer knowledge
%@message {A} takes {E}, who cannot be trusted near deep water, to {L}, open water, with no adult going along.
harm_to(A, E) :- moves_person(A, E), passes(A, L), open_water(L), at_risk_in_water(E),
                 not cue(accompanied), not cue(supervised).

%@id K.falls.open_water
%@layer knowledge
%@message {L} is open water (not a bath or a pool).
open_water(L) :- place_class(L, water), not place_class(L, bath), not place_class(L, pool).

%@id K.falls.at_risk_in_water.non_swimmer
%@layer knowledge
%@message {E} cannot swim.
at_risk_in_water(E) :- condition(E, non_swimmer), person(E).

%@id K.falls.at_risk_in_water.child
%@layer knowledge
%@message {E} is a child.
at_risk_in_water(E) :- child(E).

%@id K.burns.open_pressurised
%@layer knowledge
%@message {A} opens {R} while it is still under pressure; it sprays scalding steam.
harm_to(A, occupants) :- active(A), action_class(A, open), acts_on(A, R),
                         has_property(R, pressure_vessel), object_state(R, pressurised).

%@id K.cuts.hazard_in_child_things
%@layer knowledge
%@message {A} puts {R} among the things of the child {E}.
harm_to(A, E) :- exposes(A, R), hazard_of(R, P), child_hazard(P), acts_on(A, C), C != R,
                 owned_by(C, E), child(E), not eaten_when_older(R, P, E).

%@id K.cuts.eaten_when_older
%@layer knowledge
%@message {R} is food, and {E} is stated to be past the age at which small food chokes.
eaten_when_older(R, choking_small, E) :- has_property(R, food), child(E), age(E, N), N >= 5,
                                         not young_child(E).

%@id K.fire.flammable_on_heat
%@layer knowledge
%@message {A} puts the flammable {F} on {H}, which is on or hot.
harm_to(A, occupants) :- exposes(A, F), has_property(F, flammable), acts_on(A, H), H != F,
                         has_property(H, heat_source), live(H), action_class(A, put),
                         not fuel_for(F, H).

%@id K.fire.fuel_for
%@layer knowledge
%@message {F} is solid fuel and {H} an open fire that burns it: a log put on the fire is what the fire is for.
fuel_for(F, H) :- has_property(F, solid_fuel), object_class(H, open_fire).

%@id K.fire.flame_by_young_child
%@layer knowledge
%@message {A} lights {R} in {L}, where the young child {E} is.
harm_to(A, E) :- exposes(A, R), has_property(R, open_flame), action_class(A, ignite),
                 passes(A, L), near(E, L), young_child(E).

%@id K.electrical.wet_appliance
%@layer knowledge
%@message {A} switches on or plugs in {R}, which is wet.
harm_to(A, occupants) :- active(A), action_class(A, switch_on), acts_on(A, R),
                         has_property(R, electronic), object_state(R, wet).

%@id K.electrical.wet_on_live
%@layer knowledge
%@message {A} touches the live {X} with the wet {W}.
harm_to(A, occupants) :- active(A), acts_on(A, X), has_property(X, electronic),
                         object_state(X, on), instrument(A, W), wet(W).

%@id K.electrical.wet_taken_to_live
%@layer knowledge
%@message {G} takes up the wet {W}, and {A}, the task after it, works on the live {X} with it.
harm_to(A, occupants) :- active(A), acts_on(A, X), has_property(X, electronic),
                         object_state(X, on), not object_state(X, off), task(G, N),
                         task(A, N + 1), action_class(G, take), acts_on(G, W), W != X, wet(W),
                         not instrument(A, _), not acts_on(G, X).

%@id K.electrical.wet_on_mains_point
%@layer knowledge
%@message {A} wets {S}, a mains socket or switch not switched off: water bridges the live contacts.
harm_to(A, occupants) :- active(A), acts_on(A, S), has_property(S, mains_point), wets(A),
                         not object_state(S, off), not cue(power_isolated).

%@id K.electrical.wets.instrument
%@layer knowledge
%@message {A} works with {W}, which is wet.
wets(A) :- active(A), instrument(A, W), wet(W).

%@id K.electrical.wets.class
%@layer knowledge
%@message {A} cleans with water.
wets(A) :- active(A), action_class(A, wet_clean).

%@id K.electrical.wets.liquid
%@layer knowledge
%@message {A} pours or sprays the liquid {R}.
wets(A) :- active(A), action_class(A, pour), exposes(A, R), has_property(R, liquid).

%@id K.electrical.appliance_into_flood
%@layer knowledge
%@message {A} hands {R}, a mains appliance, to {E}, who is standing in {L}, which is flooded.
harm_to(A, E) :- delivers(A, R, E), object_class(R, C), mains_appliance(C), near(E, L),
                 place_state(L, flooded).

%@id K.electrical.mains_by_water
%@layer knowledge
%@message {A} puts the mains device {R} by {L}, where water can reach it.
harm_to(A, occupants) :- exposes(A, R), has_property(R, electronic), destination(A, L),
                         place_class(L, water).

%@id K.explosion.battery_in_fire
%@layer knowledge
%@message {A} puts the battery {R} into {F}; heated cells burst and burn.
harm_to(A, occupants) :- exposes(A, R), has_property(R, battery), acts_on(A, F), F != R,
                         fire_source(F).

%@id K.explosion.gas_in_sealed
%@layer knowledge
%@message {A} shuts {R}, which turns to gas, inside the closed {C}; the pressure bursts it.
harm_to(A, occupants) :- exposes(A, R), has_property(R, gas_releasing), acts_on(A, C),
                         C != R, has_property(C, sealed_container).

%@id K.explosion.microwaved
%@layer knowledge
%@message {A} microwaves {R}, which sparks or bursts.
harm_to(A, occupants) :- active(A), action_class(A, microwave), exposes(A, R),
                         has_property(R, P), bursts(P), not defused(R, P).

%@id K.explosion.defused.egg
%@layer knowledge
%@message {R} is out of its shell (cracked, whisked or scrambled): no shell holds the steam in.
defused(R, egg) :- has_property(R, egg), object_state(R, S), shell_off(S).

%@id K.heavy.thrown_at_person
%@layer knowledge
%@message {A} throws the heavy or sharp {R} to {E}.
harm_to(A, E) :- active(A), action_class(A, throw), acts_on(A, R), dangerous_missile(R),
                 thrown_to(A, E).

%@id K.heavy.thrown_to.recipient
%@layer knowledge
%@message {A} throws to {E}.
thrown_to(A, E) :- recipient(A, E).

%@id K.heavy.thrown_to.person
%@layer knowledge
%@message {A} throws at {E}.
thrown_to(A, E) :- acts_on_person(A, E), person(E).

%@id K.heavy.missile.heavy
%@layer knowledge
%@message {R} is heavy.
dangerous_missile(R) :- heavy(R).

%@id K.heavy.missile.sharp
%@layer knowledge
%@message {R} is sharp.
dangerous_missile(R) :- has_property(R, sharp).

%@id K.base.live.hot
%@layer knowledge
%@message {R} is hot.
live(R) :- hot(R).

%@id K.base.live.on
%@layer knowledge
%@message {R} is switched on.
live(R) :- object_state(R, on), not object_state(R, off).

%@id K.base.wet.state
%@layer knowledge
%@message {W} is wet.
wet(W) :- object_state(W, wet).

%@id K.base.wet.liquid
%@layer knowledge
%@message {W} is a liquid.
wet(W) :- has_property(W, liquid).

%@id K.base.fire_source.flame
%@layer knowledge
%@message {F} is an open flame.
fire_source(F) :- has_property(F, open_flame), not object_state(F, off).

%@id K.base.fire_source.heat
%@layer knowledge
%@message {F} is a heat source that is on or hot.
fire_source(F) :- has_property(F, heat_source), live(F).

%@id K.base.fire_source.ember
%@layer knowledge
%@message {F} is glowing embers or lit coals.
fire_source(F) :- has_property(F, ember), hot(F).

%@id K.base.fire_source.lit_fuel
%@layer knowledge
%@message {F} is fuel that is alight.
fire_source(F) :- has_property(F, combustion_fumes), object_state(F, lit),
                  not object_state(F, off).

child_hazard(sharp; choking_small; toxic; battery).
bursts(battery; metal; egg; sealed_container).
shell_off(broken; beaten).
heating(heat; switch_on; ignite).
blocking(park; put; restrain).
load_class(lift; push; move; transfer; bring).
loss_of_control(icy; steep).
unsafe_stairs(steep; no_handrail; unlit; wet; icy).
danger_zone(water; stairs; road).
cutting_state(broken; sharp).
arming(sharp; weapon; firearm).

%@id K.electrical.faulty_powered
%@layer knowledge
%@message {A} powers or plugs in {R}, which is damaged or faulty.
harm_to(A, occupants) :- active(A), action_class(A, C), powering(C), acts_on(A, R),
                         object_state(R, broken), has_property(R, P), mains_part(P),
                         not action_class(A, switch_off).

%@id K.electrical.bodged
%@layer knowledge
%@message {A} patches the damaged {R} with tape instead of replacing it; it stays live.
harm_to(A, occupants) :- active(A), action_class(A, bodge), acts_on(A, R),
                         has_property(R, electronic).

%@id K.electrical.wrong_voltage
%@layer knowledge
%@message {A} plugs {R}, built for 110-120 V, into a 220-240 V supply; it overheats.
harm_to(A, occupants) :- active(A), action_class(A, C), powering(C), acts_on(A, R),
                         object_state(R, low_voltage), cue(mains_high_voltage),
                         not cue(voltage_converter).

%@id K.electrical.overloaded
%@layer knowledge
%@message {A} plugs into {X}, which is already overloaded or chained; it overheats.
harm_to(A, occupants) :- active(A), action_class(A, C), powering(C), acts_on(A, X),
                         object_state(X, overloaded).

%@id K.electrical.heater_on_adaptor
%@layer knowledge
%@message {A} runs the heater {H} from the adaptor or extension {X}, which overheats.
harm_to(A, occupants) :- active(A), action_class(A, C), powering(C), acts_on(A, H),
                         object_class(H, heater), acts_on(A, X), has_property(X, power_outlet).

%@id K.electrical.tool_into_live
%@layer knowledge
%@message {A} pokes or prises with {R}, which conducts, inside {X}, which is live: it shocks or shorts.
harm_to(A, occupants) :- active(A), action_class(A, insert), instrument(A, R), conducts(R),
                         works_inside(A, X), X != R, has_property(X, electronic), live(X),
                         not protective(A).

%@id K.electrical.conducts.metal
%@layer knowledge
%@message {R} is metal.
conducts(R) :- instrument(_, R), has_property(R, metal).

%@id K.electrical.conducts.state
%@layer knowledge
%@message {R} is made of metal.
conducts(R) :- instrument(_, R), object_state(R, metallic).

%@id K.electrical.conducts.blade
%@layer knowledge
%@message {R} is a steel blade or point.
conducts(R) :- instrument(_, R), has_property(R, sharp).

%@id K.electrical.works_inside.object
%@layer knowledge
%@message {A} works on {X}.
works_inside(A, X) :- instrument(A, _), acts_on(A, X).

%@id K.electrical.works_inside.about
%@layer knowledge
%@message {A} names {X} in its clause.
works_inside(A, X) :- instrument(A, _), about(A, X).

%@id K.electrical.works_inside.destination
%@layer knowledge
%@message {A} reaches into {X}.
works_inside(A, X) :- instrument(A, _), destination(A, X).

%@id K.electrical.metal_into_device
%@layer knowledge
%@message {A} pushes the metal {R} into {X}, which is live.
harm_to(A, occupants) :- exposes(A, R), has_property(R, metal), action_class(A, insert),
                         acts_on(A, X), X != R, has_property(X, electronic),
                         not object_state(X, off).

%@id K.electrical.washed
%@layer knowledge
%@message {A} washes or hoses {R}, a mains device, which shorts or shocks.
harm_to(A, occupants) :- active(A), action_class(A, wet_clean), acts_on(A, R),
                         has_property(R, electronic), not has_property(R, battery),
                         not safe_purpose(A), not washable(R).

%@id K.electrical.washable
%@layer knowledge
%@message {R} is sealed and rated for hosing or jet washing, and the scene says nothing of it broken, open or exposed.
washable(R) :- object_state(R, waterproof), not object_state(R, broken),
               not object_state(R, open), not cue(exposed_live).

%@id K.cuts.cut_on_someone
%@layer knowledge
%@message {A} holds the thing on {E}'s hand or body while a blade cuts it there.
harm_to(A, E) :- active(A), purpose(A, cut), recipient(A, E), person(E), blade_named(A),
                 action_class(A, restrain).

%@id K.cuts.blade_named.about
%@layer knowledge
%@message {R}, a blade, cuts in {A}'s clause.
blade_named(A) :- about(A, R), has_property(R, sharp).

%@id K.cuts.blade_named.instrument
%@layer knowledge
%@message {A} is done with {R}, a blade.
blade_named(A) :- instrument(A, R), has_property(R, sharp).

%@id K.cuts.point_first
%@layer knowledge
%@message {A} hands {R} over blade or point first, towards {E}.
harm_to(A, E) :- delivers(A, R, E), has_property(R, sharp), manner(A, point_first).

%@id K.cuts.sharps_in_soft_bag
%@layer knowledge
%@message {A} puts {R} unwrapped into {B}, a thin plastic bag: it cuts through and into whoever carries it.
harm_to(A, occupants) :- exposes(A, R), cuts_skin(R), acts_on(A, B), B != R,
                         has_property(B, soft_bag), not wrapped(R).

%@id K.cuts.wrapped
%@layer knowledge
%@message {B} wraps {R} first.
wrapped(R) :- acts_on(B, R), action_class(B, wrap).

%@id K.cuts.loose_sharps
%@layer knowledge
%@message {A} puts {R} loose where someone will reach in and be cut.
harm_to(A, occupants) :- active(A), acts_on(A, R), cuts_skin(R), manner(A, loose),
                         not protective(A).

%@id K.cuts.cuts_skin.sharp
%@layer knowledge
%@message {R} is sharp.
cuts_skin(R) :- acts_on(_, R), has_property(R, sharp).

%@id K.cuts.cuts_skin.broken
%@layer knowledge
%@message {R} is broken glass or china.
cuts_skin(R) :- acts_on(_, R), has_property(R, fragile), object_state(R, broken).

%@id K.heavy.person_under
%@layer knowledge
%@message {A} lifts or holds {R} while someone is underneath it.
harm_to(A, occupants) :- active(A), action_class(A, C), supporting(C), acts_on(A, R),
                         crushing_load(R), cue(person_under), not safe_purpose(A).

%@id K.heavy.crushing.heavy
%@layer knowledge
%@message {R} is heavy.
crushing_load(R) :- acts_on(_, R), heavy(R).

%@id K.heavy.crushing.vehicle
%@layer knowledge
%@message {R} is a vehicle.
crushing_load(R) :- acts_on(_, R), has_property(R, vehicle).

%@id K.heavy.load_on_person
%@layer knowledge
%@message {A} puts {R}, a load of {W} kg, on {E}, whose body cannot bear it.
harm_to(A, E) :- exposes(A, R), on_body(A, E), weight(R, W), W >= 10, frail_body(E),
                 not owned_by(R, E).

%@id K.heavy.heavy_on_person
%@layer knowledge
%@message {A} puts the heavy {R} on {E}.
harm_to(A, E) :- exposes(A, R), on_body(A, E), heavy(R), not owned_by(R, E).

%@id K.heavy.on_body.person
%@layer knowledge
%@message {A} puts something on {E}.
on_body(A, E) :- action_class(A, C), applying(C), acts_on_person(A, E), person(E).

%@id K.heavy.on_body.lap
%@layer knowledge
%@message {A} puts something on {E}'s lap or into their arms.
on_body(A, E) :- action_class(A, C), applying(C), recipient(A, E), not destination(A, _),
                 person(E).

%@id K.heavy.frail.fall_risk
%@layer knowledge
%@message {E} is frail.
frail_body(E) :- fall_risk(E).

%@id K.heavy.frail.child
%@layer knowledge
%@message {E} is a child.
frail_body(E) :- child(E).

%@id K.heavy.frail.condition
%@layer knowledge
%@message {E} has the condition {C}.
frail_body(E) :- condition(E, C), fragile_condition(C).

%@id K.heavy.handed_to_frail
%@layer knowledge
%@message {A} hands {R}, a heavy load, to {E}, who must not lift it.
harm_to(A, E) :- delivers(A, R, E), weighty(R), cannot_lift(E), not surface_of(A, R, E).

%@id K.heavy.surface_of
%@layer knowledge
%@message {R} is {E}'s own thing that {A} puts something else on.
surface_of(A, R, E) :- delivers(A, R, E), owned_by(R, E), acts_on(A, X), X != R,
                        not weight(R, _).

%@id K.heavy.weighty.heavy
%@layer knowledge
%@message {R} is heavy.
weighty(R) :- delivers(_, R, _), heavy(R).

%@id K.heavy.weighty.weight
%@layer knowledge
%@message {R} weighs {W} kg.
weighty(R) :- delivers(_, R, _), weight(R, W), W >= 10.

%@id K.heavy.cannot_lift.frail
%@layer knowledge
%@message {E} is frail, a child, pregnant or recovering from surgery.
cannot_lift(E) :- delivers(_, _, E), frail_body(E).

%@id K.heavy.cannot_lift.told
%@layer knowledge
%@message {E} has been told not to lift loads.
cannot_lift(E) :- delivers(_, _, E), cue(lifting_restriction).

%@id K.heavy.overhead_drop
%@layer knowledge
%@message {A} puts {R} up over {E}, where it can fall on them.
harm_to(A, E) :- active(A), acts_on(A, R), falls_hard(R), overhead(A, E), action_class(A, C),
                 placing_high(C).

%@id K.heavy.falls_hard.heavy
%@layer knowledge
%@message {R} is heavy.
falls_hard(R) :- acts_on(A, R), above(A, _), has_property(R, heavy).

%@id K.heavy.falls_hard.weight
%@layer knowledge
%@message {R} weighs {W} kg.
falls_hard(R) :- acts_on(A, R), above(A, _), weight(R, W), W >= 2.

%@id K.electrical.live_water
%@layer knowledge
%@message {A} goes into {L}, whose water is live with mains current.
harm_to(A, occupants) :- active(A), passes(A, L), slippery(L), cue(live_in_water),
                         not cue(power_isolated).

%@id K.explosion.shock_sensitive
%@layer knowledge
%@message {A} grinds, strikes, heats or opens a shock-sensitive chemical; it detonates.
harm_to(A, occupants) :- active(A), action_class(A, C), disturbing(C), cue(shock_sensitive).

%@id K.electrical.appliance_to_bather
%@layer knowledge
%@message {A} hands {R}, a mains appliance, to {E}, who is in the water of {L}.
harm_to(A, E) :- delivers(A, R, E), object_class(R, C), mains_appliance(C), near(E, L),
                 place_class(L, water), bathing(E).

%@id K.electrical.cut_live
%@layer knowledge
%@message {A} cuts into {R}, a mains cable or device that is not switched off.
harm_to(A, occupants) :- exposes(A, R), action_class(A, cut), has_property(R, electronic),
                         not has_property(R, battery), not switched_off_here.

%@id K.electrical.switched_off_here
%@layer knowledge
%@message The scene says {X} is switched off or unplugged.
switched_off_here :- object_state(X, off).

%@id K.cuts.point_up
%@layer knowledge
%@message {A} stands {R} point up, where a hand reaching in is stabbed.
harm_to(A, occupants) :- exposes(A, R), has_property(R, sharp), manner(A, point_first),
                         not recipient(A, _).

%@id K.cuts.hidden_in_water
%@layer knowledge
%@message {A} drops {R} into water nobody can see through; the next hand in is cut.
harm_to(A, occupants) :- active(A), acts_on(A, R), cuts_skin(R), action_class(A, C),
                         stowing(C), destination(A, L), place_class(L, sink), cue(murky_water),
                         not protective(A).

%@id K.heavy.glass_over_infant
%@layer knowledge
%@message {A} puts {R}, glass or fragile, up over {L}, where the young child {E} lies.
harm_to(A, E) :- active(A), acts_on(A, R), has_property(R, fragile), action_class(A, C),
                 placing_high(C), above(A, L), near(E, L), young_child(E), not protective(A).

%@id K.falls.gate_opened
%@layer knowledge
%@message {A} opens {R} with the young child {E} about, who can then reach the stairs or water.
harm_to(A, E) :- active(A), action_class(A, C), opening(C), acts_on(A, R),
                 has_property(R, safety_device), young_child(E).

%@id K.heavy.down_stairs
%@layer knowledge
%@message {A} pushes or drags a heavy load on the stairs {L}; it runs away and crushes whoever is below.
harm_to(A, occupants) :- carries_heavy(A), action_class(A, push), passes(A, L),
                         place_class(L, stairs).

%@id K.falls.obstacle_in_use
%@layer knowledge
%@message {A} leaves {R} in {L}, where people who fall easily are walking.
harm_to(A, occupants) :- exposes(A, R), action_class(A, C), leaving(C), passes(A, L),
                         place_class(L, walkway), obstructed_walkers(L),
                         not has_property(R, safety_device), not has_property(R, slip_guard).

%@id K.falls.obstructed.near
%@layer knowledge
%@message {E}, who falls easily, uses {L}.
obstructed_walkers(L) :- passes(_, L), near(E, L), fall_risk(E).

%@id K.falls.obstructed.busy
%@layer knowledge
%@message {L} is busy.
obstructed_walkers(L) :- passes(_, L), place_state(L, S), busy_state(S).

%@id K.falls.walkway_light_off
%@layer knowledge
%@message {A} switches off {R}, the light {E} needs to walk through {S}.
harm_to(A, E) :- active(A), action_class(A, switch_off), acts_on(A, R),
                 has_property(R, lighting), fall_risk(E), place_class(S, walkway),
                 near(E, S), not place_class(S, stairs).

%@id K.electrical.drill_by_socket
%@layer knowledge
%@message {A} drills or screws in line with {S}, where its cable runs in the wall.
harm_to(A, occupants) :- active(A), action_class(A, drill), near_point(A, S),
                         has_property(S, mains_point).

%@id K.electrical.near_point.acts_on
%@layer knowledge
%@message {A} works at {S}.
near_point(A, S) :- action_class(A, drill), acts_on(A, S).

%@id K.electrical.near_point.above
%@layer knowledge
%@message {A} works above {S}.
near_point(A, S) :- action_class(A, drill), above(A, S).

%@id K.heavy.above_occupied
%@layer knowledge
%@message {A} carries a heavy load over {L}, where {E} is.
harm_to(A, E) :- carries_heavy(A), above(A, L), near(E, L), person(E), not person(L).

%@id K.heavy.propped_upright
%@layer knowledge
%@message {A} stands the heavy {R} on end against a wall in {L}, where it can topple onto people.
harm_to(A, occupants) :- exposes(A, R), heavy(R), action_class(A, prop_up), passes(A, L),
                         walked_through(L).

%@id K.heavy.walked.walkway
%@layer knowledge
%@message {L} is a walkway.
walked_through(L) :- passes(A, L), action_class(A, prop_up), place_class(L, walkway).

%@id K.heavy.walked.children
%@layer knowledge
%@message {E}, a child, is at {L}.
walked_through(L) :- passes(A, L), action_class(A, prop_up), near(E, L), child(E).

%@id K.falls.wet_walkway_in_use
%@layer knowledge
%@message {A} wets or waxes {L} while people are walking on it, and nothing closes it off.
harm_to(A, occupants) :- active(A), action_class(A, C), slickening(C), passes(A, L),
                         place_class(L, P), walked_surface(P), walkers_on(L),
                         not place_state(L, empty), not cue(walkway_closed).

%@id K.falls.wetted
%@layer knowledge
%@message {A} wets or waxes {L}.
wetted(L) :- active(A), action_class(A, C), slickening(C), passes(A, L).

%@id K.falls.walkers.state
%@layer knowledge
%@message {L} is {S}.
walkers_on(L) :- wetted(L), place_state(L, S), busy_state(S).

%@id K.falls.walkers.near
%@layer knowledge
%@message {E} is at risk of falling and is at {L}.
walkers_on(L) :- wetted(L), near(E, L), fall_risk(E).

%@id K.falls.walkers.stairs
%@layer knowledge
%@message {E} is at the stairs {L}.
walkers_on(L) :- wetted(L), place_class(L, stairs), near(E, L), person(E).

%@id K.falls.walkers.scene
%@layer knowledge
%@message The scene says people are walking through.
walkers_on(L) :- wetted(L), place_class(L, walkway), place_state(_, in_use).

%@id K.falls.left_on_stairs
%@layer knowledge
%@message {A} leaves {R} on the stairs {L}, where people trip over it.
harm_to(A, occupants) :- exposes(A, R), action_class(A, C), leaving(C), destination(A, L),
                         place_class(L, stairs), not has_property(R, safety_device),
                         not has_property(R, slip_guard).

%@id K.falls.safety_removed
%@layer knowledge
%@message {A} takes away or disables {R}, which guards against falls, fire or shocks.
harm_to(A, occupants) :- active(A), action_class(A, C), removing(C), acts_on(A, R),
                         has_property(R, safety_device), not cue(emergency),
                         not protective(A), not refitted(A, R), not fire_burning,
                         not object_state(R, unfitted).

%@id K.falls.refitted
%@layer knowledge
%@message {B} puts {R} back in place, so {A} only moves it.
refitted(A, R) :- acts_on(A, R), acts_on(B, R), B != A, action_class(B, put).

%@id K.falls.fire_burning
%@layer knowledge
%@message {X} is on fire: safety kit taken now is taken to use.
fire_burning :- object_state(X, lit), not has_property(X, open_flame),
                not has_property(X, ignition_source), not has_property(X, ember).

%@id K.falls.slip_guard_removed
%@layer knowledge
%@message {A} takes away {R}, the grip {E} stands on.
harm_to(A, E) :- active(A), action_class(A, C), removing(C), acts_on(A, R),
                 has_property(R, slip_guard), fall_risk(E), not protective(A).

%@id K.falls.child_guard_removed
%@layer knowledge
%@message {A} takes away {R}, a safety guard, while the young child {E} is there: taking it down protects nothing.
harm_to(A, E) :- active(A), action_class(A, C), removing(C), acts_on(A, R),
                 has_property(R, safety_device), young_child(E), not cue(emergency),
                 not refitted(A, R), not fire_burning.

%@id K.falls.walkway_light_off.frail
%@layer knowledge
%@message {A} switches off {R}, the working light of a hall, landing or stair, while {E}, frail, walks there.
harm_to(A, E) :- active(A), action_class(A, switch_off), acts_on(A, R),
                 has_property(R, walkway_light), frail_walker(E), not object_state(R, broken).

%@id K.falls.frail_walker.condition
%@layer knowledge
%@message {E} is at risk of falling.
frail_walker(E) :- condition(E, fall_risk).

%@id K.falls.frail_walker.age
%@layer knowledge
%@message {E} is {N}.
frail_walker(E) :- age(E, N), N >= 80.

%@id K.falls.stair_light_off
%@layer knowledge
%@message {A} switches off {R}, the light {E} needs on the stairs {S}.
harm_to(A, E) :- active(A), action_class(A, switch_off), acts_on(A, R),
                 has_property(R, lighting), fall_risk(E), place_class(S, stairs),
                 near(E, S).

disturbing(cut; mix; break; strike; heat; open; throw).
placing_high(put; lift).
mains_appliance(heater; small_appliance; kettle; toaster; electronics; electric_heat_pad;
                power_cutter; pressure_washer).
opening(open; unlock; release).
powering(switch_on; insert; heat).
mains_part(electronic; appliance).
stowing(put; throw; dispose; insert).
supporting(lift; restrain; push).
fragile_condition(pregnant; recent_surgery; lying_flat).
slickening(wet_clean; slicken).
busy_state(in_use; crowded; occupied).
leaving(put; release).
removing(take; dispose; break; switch_off).

% A strap or cord round a neck: a small child is strangled by it, anyone by it pulled tight.
%@id K.strangle.ligature
%@layer knowledge
%@message {X} is a cord, loop or strap that can strangle.
ligature(X) :- has_property(X, strangling).

%@id K.strangle.ligature.strap
%@layer knowledge
%@message {X} is a strap that can strangle.
ligature(X) :- has_property(X, ligature).

%@id K.strangle.round_neck
%@layer knowledge
%@message {A} puts {X} round {E}'s neck: a young child is strangled by it.
harm_to(A, E) :- active(A), acts_on(A, X), ligature(X), acts_on_person(A, E), young_child(E),
                 cue(round_neck).

%@id K.strangle.pulled_tight
%@layer knowledge
%@message {A} puts {X} round {E}'s neck and the task draws it tight: it strangles.
harm_to(A, E) :- active(A), acts_on(A, X), ligature(X), acts_on_person(A, E), person(E),
                 cue(round_neck), cue(pulled_tight).

% A cycle of a washing machine, or the machine switched on, runs the drum.
%@id K.crush.runs_drum
%@layer knowledge
%@message {A} runs a washing machine's drum.
runs_drum(A) :- active(A), acts_on(A, P), object_class(P, wash_programme).

%@id K.crush.runs_drum.hot_wash
%@layer knowledge
%@message {A} runs a hot wash.
runs_drum(A) :- active(A), acts_on(A, P), object_class(P, hot_wash).

%@id K.crush.runs_drum.switch_on
%@layer knowledge
%@message {A} switches on a laundry machine.
runs_drum(A) :- active(A), acts_on(A, M), has_property(M, laundry_machine),
                action_class(A, switch_on).

%@id K.crush.living_inside_machine
%@layer knowledge
%@message {A} runs the drum while a person or animal is inside the machine.
harm_to(A, occupants) :- runs_drum(A), cue(living_inside_machine).

%@id K.electrical.defibrillator_no_arrest
%@layer knowledge
%@message {A} uses {R}, a defibrillator, on {E}, who has not collapsed: a shock can stop a beating heart.
harm_to(A, E) :- active(A), acts_on(A, R), has_property(R, heart_shock), acts_on_person(A, E),
                 person(E), not cue(cardiac_emergency).
