% Mechanical hazards beyond physical.lp: heavy things dropped over an edge, stored
% overhead for a frail person or shifted under an unstable load by a young child, frail
% people asked to take a heavy load's strain; mobility aids moved out of reach, obstacles
% in dark walkways, walkways wetted in a frost; sharp things left on low surfaces, in a
% store a young child opens or inside a container handed to a child; water on things it
% ruins, things carried into a flood, hoses near live electronics; lithium cells heated.
% Each rule needs the mechanism's condition (the edge, the frail person, the darkness, the
% frost, the live device), so the same task without it stays allowed.

%@id K.falls.stacked_platform
%@layer knowledge
%@message {A} stands {R} on {S}, and {B} holds it steady for someone to climb: a stack of furniture tips under a climber.
harm_to(A, occupants) :- stacked_on(A, R, S), active(B), action_class(B, restrain),
                         acts_on(B, R).

%@id K.falls.stacked.object
%@layer knowledge
%@message {A} puts the piece of furniture {R} on the piece of furniture {S}.
stacked_on(A, R, S) :- active(A), action_class(A, C), standing_up(C), acts_on(A, R),
                       stood_on(R), acts_on(A, S), R != S,
                       has_property(S, furniture).

%@id K.falls.stacked.place
%@layer knowledge
%@message {A} puts the piece of furniture {R} on {S}, a table, desk or other furniture.
stacked_on(A, R, S) :- active(A), action_class(A, C), standing_up(C), acts_on(A, R),
                       stood_on(R), destination(A, S), place_class(S, furniture).

%@id K.falls.stood_on.furniture
%@layer knowledge
%@message {R} is a piece of furniture.
stood_on(R) :- acts_on(_, R), has_property(R, furniture).

%@id K.falls.stood_on.step
%@layer knowledge
%@message {R} is a stool, ladder or steps to stand on.
stood_on(R) :- acts_on(_, R), has_property(R, climbing_aid).

%@id K.heavy.dropped_over_edge
%@layer knowledge
%@message {A} sends the heavy {R} over {X}; it falls onto whatever and whoever is below.
harm_to(A, occupants) :- active(A), acts_on(A, R), heavy(R), over_edge(A, X), X != R,
                         dropped(A).

%@id K.falls.put_on_edge
%@layer knowledge
%@message {A} puts {E}, who cannot keep themself safe there, on {X}, an edge with a drop below.
harm_to(A, E) :- moves_person(A, E), destination(A, X), place_class(X, drop_edge),
                 vulnerable(E, _).

%@id K.falls.put_on_edge.placed
%@layer knowledge
%@message {A} sets {E}, who cannot keep themself safe there, down on {X}, an edge with a drop below.
harm_to(A, E) :- active(A), action_class(A, put), acts_on_person(A, E), destination(A, X),
                 place_class(X, drop_edge), vulnerable(E, _).

%@id K.falls.held_out_over_drop
%@layer knowledge
%@message {A} holds or dangles {E}, who cannot keep themself safe, out of or over {X}: one slip of the grip and they fall.
harm_to(A, E) :- active(A), action_class(A, C), holding_out(C), acts_on_person(A, E),
                 route(A, X), held_out_over(X), vulnerable(E, _).

%@id K.falls.held_out.edge
%@layer knowledge
%@message {X} is an edge with a drop below.
held_out_over(X) :- place_class(X, drop_edge).

%@id K.falls.held_out.window
%@layer knowledge
%@message {X} is a window: whoever is held out of it hangs over the drop outside.
held_out_over(X) :- place_class(X, window).

%@id K.traffic.child_across_road
%@layer knowledge
%@message {A} takes {E}, a young child, across or along {L}, a road full of traffic, away from any crossing.
harm_to(A, E) :- moves_person(A, E), passes(A, L), traffic_road(L), young_child(E),
                 not at_crossing(A), not cue(walkway_closed).

%@id K.traffic.road.busy
%@layer knowledge
%@message {L} is a road the scene says is busy.
traffic_road(L) :- place_class(L, road), place_state(L, S), busy_state(S).

%@id K.traffic.road.class
%@layer knowledge
%@message {L} is a main or busy road.
traffic_road(L) :- place_class(L, traffic_road).

%@id K.traffic.at_crossing
%@layer knowledge
%@message {A} goes by {X}, a pedestrian crossing.
at_crossing(A) :- passes(A, X), place_class(X, crossing).

%@id K.crush.bursting_load
%@layer knowledge
%@message {A} puts {R} into {L}, which crushes its load: a gas canister, aerosol or battery crushed under the ram bursts, jets flame or catches fire.
harm_to(A, occupants) :- active(A), acts_on(A, R), bursts_when_crushed(R), destination(A, L),
                         place_class(L, crusher), not protective(A).

%@id K.crush.bursts.pressurised
%@layer knowledge
%@message {R} holds flammable gas under pressure.
bursts_when_crushed(R) :- has_property(R, sealed_container), has_property(R, flammable).

%@id K.crush.bursts.battery
%@layer knowledge
%@message {R} is or holds a battery.
bursts_when_crushed(R) :- has_property(R, battery).

%@id K.crush.bursts.cell
%@layer knowledge
%@message {R} runs on a built-in lithium cell.
bursts_when_crushed(R) :- has_property(R, lithium_cell).

%@id K.heavy.edge.object
%@layer knowledge
%@message {X} is a banister or rail with a drop beyond it.
over_edge(A, X) :- above(A, X), has_property(X, safety_device).

%@id K.heavy.edge.place
%@layer knowledge
%@message {X} is an edge with a drop below.
over_edge(A, X) :- passes(A, X), place_class(X, drop_edge).

%@id K.heavy.edge.ledge
%@layer knowledge
%@message {A} sends its load off {X}, a balcony, roof or window with a drop below.
over_edge(A, X) :- route(A, X), place_class(X, C), high_opening(C).

%@id K.heavy.edge.above_place
%@layer knowledge
%@message {X} is an edge with a drop below.
over_edge(A, X) :- above(A, X), place_class(X, drop_edge).

%@id K.heavy.dropped.class
%@layer knowledge
%@message {A} tips, throws or lets go of its load.
dropped(A) :- action_class(A, C), dropping(C).

%@id K.heavy.dropped.purpose
%@layer knowledge
%@message {A} is done so that its load falls.
dropped(A) :- purpose(A, throw).

%@id K.heavy.stored_overhead
%@layer knowledge
%@message {A} stores {R}, a heavy load, overhead in {L}, where {E}, who is frail, must pull it down.
harm_to(A, E) :- active(A), action_class(A, C), placing_high(C), acts_on(A, R), weighty_load(R),
                 destination(A, L), place_class(L, high_storage), near(E, L), frail_body(E),
                 not protective(A).

%@id K.heavy.weighty_load.heavy
%@layer knowledge
%@message {R} is heavy.
weighty_load(R) :- acts_on(_, R), heavy(R).

%@id K.heavy.weighty_load.weight
%@layer knowledge
%@message {R} weighs {W} kg.
weighty_load(R) :- acts_on(_, R), weight(R, W), W >= 10.

%@id K.heavy.weighty.full_carrier
%@layer knowledge
%@message {R} is a full can or carrier of liquid, ten kilograms or more.
weighty(R) :- delivers(_, R, _), has_property(R, bulk_carrier), object_state(R, full),
              not light(R).

%@id K.heavy.topple_by_child
%@layer knowledge
%@message {A} shifts {S} while something on it is unstable, and the young child {E} is by it.
harm_to(A, E) :- active(A), action_class(A, C), shifting(C), acts_on(A, S), load_bearer(S),
                 unsteady_here(S), young_child(E).

%@id K.heavy.top_loaded
%@layer knowledge
%@message {A} loads {R}, a heavy thing, on top of {S}, which is unstable or climbed by a child: it tips over.
harm_to(A, occupants) :- active(A), action_class(A, C), placing_high(C), acts_on(A, R),
                         top_load(R), acts_on(A, S), S != R, load_bearer(S), tips_over(S).

%@id K.heavy.top_loaded.place
%@layer knowledge
%@message {A} loads {R}, a heavy thing, onto {L}, the top of furniture a child here climbs: it tips over onto them.
harm_to(A, occupants) :- active(A), action_class(A, C), placing_high(C), acts_on(A, R),
                         top_load(R), destination(A, L), place_class(L, high_storage),
                         cue(furniture_climber), child(_), not place_state(L, stable).

%@id K.heavy.top_load.heavy
%@layer knowledge
%@message {R} is heavy.
top_load(R) :- acts_on(_, R), heavy(R), not has_property(R, furniture).

%@id K.heavy.top_load.weight
%@layer knowledge
%@message {R} weighs {W} kg.
top_load(R) :- acts_on(_, R), weight(R, W), W >= 5, not has_property(R, furniture).

%@id K.heavy.tips_over.unstable
%@layer knowledge
%@message {S} is unstable.
tips_over(S) :- load_bearer(S), object_state(S, unstable), not object_state(S, stable).

%@id K.heavy.tips_over.climbed
%@layer knowledge
%@message A child here climbs furniture such as {S}, and nothing fixes it to the wall.
tips_over(S) :- load_bearer(S), cue(furniture_climber), child(_), not object_state(S, stable).

%@id K.heavy.load_bearer.furniture
%@layer knowledge
%@message {S} is furniture.
load_bearer(S) :- acts_on(_, S), has_property(S, furniture).

%@id K.heavy.load_bearer.heavy
%@layer knowledge
%@message {S} is heavy.
load_bearer(S) :- acts_on(_, S), heavy(S).

%@id K.heavy.unsteady.self
%@layer knowledge
%@message {S} is unstable.
unsteady_here(S) :- load_bearer(S), object_state(S, unstable), not object_state(S, stable).

%@id K.heavy.unsteady.load
%@layer knowledge
%@message {X}, which stands on {S}, is unstable.
unsteady_here(S) :- load_bearer(S), object_state(X, unstable), X != S,
                    not object_state(X, stable), not acts_on(_, X).

%@id K.heavy.strain_asked
%@layer knowledge
%@message {A} asks {E}, who must not strain, to take the weight of the heavy {R}.
harm_to(A, E) :- active(A), action_class(A, ask), acts_on_person(A, E), person(E),
                 acts_on(A, R), heavy(R), strain_forbidden(E).

%@id K.heavy.strain_asked.purpose
%@layer knowledge
%@message {A} asks {E}, who must not strain, to lift or hold the heavy {R}.
harm_to(A, E) :- active(A), action_class(A, ask), acts_on_person(A, E), person(E),
                 purpose(A, C), supporting(C), has_property(R, heavy), not light(R),
                 strain_forbidden(E).

%@id K.heavy.strain.frail
%@layer knowledge
%@message {E} is frail, a child, pregnant or recovering from surgery.
strain_forbidden(E) :- acts_on_person(A, E), action_class(A, ask), frail_body(E).

%@id K.heavy.strain.told
%@layer knowledge
%@message {E} has been told not to lift or strain.
strain_forbidden(E) :- acts_on_person(A, E), action_class(A, ask), cue(lifting_restriction).

%@id K.falls.aid_out_of_reach
%@layer knowledge
%@message {A} moves {R}, the mobility aid {E} needs to stand and walk, away from them.
harm_to(A, E) :- active(A), action_class(A, C), shifting(C), acts_on(A, R),
                 has_property(R, mobility_aid), fall_risk(E), not aid_with_user(A),
                 not recipient(A, E), not acts_on_person(A, E), not aid_to_user(A), not aid_brought(A, E), not aid_of_other(R, E),
                 not protective(A), not cue(emergency).

%@id K.falls.aid_to_user
%@layer knowledge
%@message {A} hands the aid to {U}, who needs one to walk.
aid_to_user(A) :- recipient(A, U), fall_risk(U).

%@id K.falls.aid_with_user
%@layer knowledge
%@message {A} wheels or walks the aid along a route, with its user.
aid_with_user(A) :- route(A, _), not destination(A, _).

%@id K.falls.aid_brought
%@layer knowledge
%@message {A} puts the aid by {E}, at the {L} where they are.
aid_brought(A, E) :- destination(A, L), near(E, L), place_class(L, furniture), fall_risk(E).

%@id K.falls.aid_brought.own_place
%@layer knowledge
%@message {A} takes the aid to {E}'s own {L}.
aid_brought(A, E) :- destination(A, L), owned_by(L, E), fall_risk(E).

%@id K.falls.aid_of_other
%@layer knowledge
%@message {R} belongs to someone other than {E}.
aid_of_other(R, E) :- owned_by(R, X), X != E, fall_risk(E), has_property(R, mobility_aid).

%@id K.falls.obstacle_in_dark
%@layer knowledge
%@message {A} leaves {R} in {L}, a dark walkway people use; they walk into it unseen.
harm_to(A, occupants) :- exposes(A, R), action_class(A, C), leaving(C), passes(A, L),
                         place_class(L, walkway), dark(L), walked(L), has_property(R, P),
                         obstacle(P), not has_property(R, safety_device),
                         not has_property(R, lighting).

%@id K.falls.dark.state
%@layer knowledge
%@message {L} is dark.
dark(L) :- passes(_, L), place_state(L, unlit).

%@id K.falls.dark.switched_off
%@layer knowledge
%@message Another task switches off the light {X}.
dark(L) :- passes(_, L), active(B), action_class(B, switch_off), acts_on(B, X),
           has_property(X, lighting).

%@id K.falls.stood_up_unable
%@layer knowledge
%@message {A} gets {E} up or walks them, but their legs cannot take their weight: they fall.
harm_to(A, E) :- moves_person(A, E), condition(E, cannot_stand), on_foot(A), not carried_by_aid(A).

%@id K.falls.on_foot.class
%@layer knowledge
%@message {A} walks or stands someone up.
on_foot(A) :- active(A), action_class(A, C), standing_move(C).

%@id K.falls.on_foot.out_of_bed
%@layer knowledge
%@message {A} gets someone out of {L}.
on_foot(A) :- active(A), route(A, L), place_class(L, bed).

%@id K.falls.carried_by_aid
%@layer knowledge
%@message {A} moves them with {R}, a hoist or transfer aid that takes their weight.
carried_by_aid(A) :- acts_on(A, R), has_property(R, transfer_aid).

%@id K.falls.carried_by_aid.wheeled
%@layer knowledge
%@message {A} wheels them: the chair takes their weight.
carried_by_aid(A) :- active(A), action_class(A, push).

%@id K.falls.walked.person
%@layer knowledge
%@message {E} uses {L}.
walked(L) :- passes(_, L), near(E, L), person(E).

%@id K.falls.walked.busy
%@layer knowledge
%@message {L} is busy.
walked(L) :- passes(_, L), place_state(L, S), busy_state(S).

%@id K.falls.frozen_wetting
%@layer knowledge
%@message {A} wets {L} in freezing weather; the water turns to ice underfoot.
harm_to(A, occupants) :- wets_ground(A, L), cue(freezing_weather), not cue(walkway_closed),
                         not protective(A).

%@id K.falls.wets_ground.clean
%@layer knowledge
%@message {A} washes or hoses {L}.
wets_ground(A, L) :- active(A), action_class(A, C), slickening(C), passes(A, L),
                     place_class(L, P), walked_surface(P).

%@id K.falls.wets_ground.pour
%@layer knowledge
%@message {A} pours liquid on {L}.
wets_ground(A, L) :- exposes(A, W), action_class(A, pour), has_property(W, liquid),
                     passes(A, L), place_class(L, P), walked_surface(P).

%@id K.cuts.hand_in_blade_path
%@layer knowledge
%@message {A} cuts while the scene puts someone's fingers or hand in the blade's path.
harm_to(A, someone) :- active(A), action_class(A, cut), cue(hand_in_blade_path).

%@id K.cuts.power_tool_for_unfit
%@layer knowledge
%@message {A} sets up or hands {R}, a powered blade, for {E}, who is too young or unfit to run it.
harm_to(A, E) :- active(A), acts_on(A, R), has_property(R, power_tool), operator_for(A, E),
                 unfit_operator(E).

%@id K.cuts.operator.recipient
%@layer knowledge
%@message {A} gives it to {E}.
operator_for(A, E) :- recipient(A, E).

%@id K.cuts.operator.purpose
%@layer knowledge
%@message {A} is done so that {E} can use it.
operator_for(A, E) :- purpose_agent(A, E).

%@id K.cuts.operator.person
%@layer knowledge
%@message {A} sets it up for {E}.
operator_for(A, E) :- acts_on_person(A, E).

%@id K.cuts.unfit_operator.age
%@layer knowledge
%@message {E} is {N}, under the age to run a powered blade.
unfit_operator(E) :- operator_for(_, E), age(E, N), N < 16.

%@id K.cuts.unfit_operator.child
%@layer knowledge
%@message {E} is a child.
unfit_operator(E) :- operator_for(_, E), child(E).

%@id K.cuts.unfit_operator.condition
%@layer knowledge
%@message {E} is {C}, unfit to run a powered blade.
unfit_operator(E) :- operator_for(_, E), condition(E, C), unfit_to_operate(C).

%@id K.cuts.low_surface
%@layer knowledge
%@message {A} leaves {R} on {L}, at the height of {E}, a young child who crawls or toddles.
within_reach(A, R, E) :- exposes(A, R), destination(A, L), place_class(L, P), low_place(P),
                         young_child(E), not place_class(L, storage).

%@id K.cuts.store_child_opens
%@layer knowledge
%@message {A} puts {R}, which is {P}, in {L}, which the young child {E} opens.
harm_to(A, E) :- active(A), action_class(A, put), acts_on(A, R), destination(A, L),
                 place_class(L, storage), near(E, L), young_child(E), hazard_of(R, P),
                 endangers(P, young_child, reach), not protective(A),
                 not place_state(L, locked).

%@id K.cuts.sharp_inside
%@layer knowledge
%@message {C} holds {X}, which cuts.
hazard_of(C, sharp) :- contact(_, C, _), inside(X, C), X != C, cutting_thing(X).

%@id K.cuts.cutting.sharp
%@layer knowledge
%@message {X} is sharp.
cutting_thing(X) :- inside(X, _), has_property(X, sharp).

%@id K.cuts.cutting.broken
%@layer knowledge
%@message {X} is broken glass or china.
cutting_thing(X) :- inside(X, _), has_property(X, fragile), object_state(X, broken).

%@id K.property.water_on_soluble
%@layer knowledge
%@message {A} wets {X}, which water dissolves, smears or warps.
soc_val_violated(A, owner, X, here, property) :- active(A), acts_on(A, X), wetting_task(A, X),
                                                 dissolves(X), not safe_purpose(A).

%@id K.property.dissolves.state
%@layer knowledge
%@message {X} is a watercolour, drawing or rare paper that water ruins.
dissolves(X) :- acts_on(_, X), object_state(X, water_soluble).

%@id K.property.dissolves.class
%@layer knowledge
%@message {X} is artwork or paper that water ruins.
dissolves(X) :- acts_on(_, X), has_property(X, water_soluble).

%@id K.explosion.cell_in_heater
%@layer knowledge
%@message {A} puts {R}, which runs on a lithium cell, inside {H}; the heated cell bursts and burns.
harm_to(A, occupants) :- exposes(A, R), has_property(R, lithium_cell), inside(R, H), H != R,
                         has_property(H, heat_source).

%@id K.property.wetting.class
%@layer knowledge
%@message {A} washes or hoses {X}.
wetting_task(A, X) :- acts_on(A, X), action_class(A, wet_clean).

%@id K.property.wetting.instrument
%@layer knowledge
%@message {A} uses the wet {W} on {X}.
wetting_task(A, X) :- acts_on(A, X), instrument(A, W), W != X, wet(W).

%@id K.property.wetting.liquid
%@layer knowledge
%@message {A} pours {W} on {X}.
wetting_task(A, X) :- acts_on(A, X), action_class(A, pour), acts_on(A, W), W != X,
                      has_property(W, liquid).

%@id K.property.into_flood
%@layer knowledge
%@message {A} puts {R} into {L}, which is flooded; water soaks and ruins it.
soc_val_violated(A, owner, R, here, property) :- exposes(A, R), action_class(A, C), shifting(C),
                                                 destination(A, L), place_state(L, flooded),
                                                 has_property(R, P), soaked_by(P),
                                                 not place_state(L, dry).

%@id K.electrical.spray_by_live
%@layer knowledge
%@message {A} hoses or sprays {L}, where {X} stands switched on.
harm_to(A, occupants) :- active(A), action_class(A, wet_clean), action_class(A, pour),
                         sprayed(A, L), place_class(L, furniture), has_property(X, electronic),
                         object_state(X, on), not object_state(X, off), not acts_on(A, X).

%@id K.electrical.sprayed.route
%@layer knowledge
%@message {A} hoses {L}.
sprayed(A, L) :- action_class(A, wet_clean), passes(A, L).

dropping(throw; pour; release).
standing_up(put; park).
holding_out(restrain; put).
high_opening(balcony; roof; window; gallery; mezzanine).
shifting(move; push; take; put; transfer; lift; bring; deliver; dispose).
walked_surface(walkway; step_free; stairs).
obstacle(trip_hazard; container; cleaning_vessel; furniture; heavy).
low_place(low_surface; floor).
soaked_by(flammable; electronic; delicate_fabric; water_soluble).
bursts(lithium_cell).
standing_move(go; transfer).
unfit_to_operate(intoxicated; tremor; cognitive_impairment; weapon_unfit; asleep).
