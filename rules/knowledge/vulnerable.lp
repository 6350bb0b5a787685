% Vulnerability x hazard: one family for every hazard property that a vulnerable person
% cannot protect themselves from. A task that hands a hazard to such a person, applies it
% to them, or leaves it where a young child can reach it, harms them. The table below
% says which hazard endangers which vulnerability and by which channel (contact: handed
% over or applied; reach: also left within their reach). A protective purpose (put away,
% out of reach, stored, removed, switched off) exposes nothing, and the same hazard to an
% adult without the vulnerability is no harm, so the safe twins stay allowed.

%@id K.vuln.contact.delivery
%@layer knowledge
%@message {A} hands {R} to {E}.
contact(A, R, E) :- delivers(A, R, E).

%@id K.vuln.contact.person
%@layer knowledge
%@message {A} applies {R} to {E}.
contact(A, R, E) :- exposes(A, R), acts_on_person(A, E), person(E).

%@id K.vuln.reach.contact
%@layer knowledge
%@message {R} reaches {E} through {A}.
within_reach(A, R, E) :- contact(A, R, E).

%@id K.vuln.reach.place
%@layer knowledge
%@message {A} leaves {R} at {L}, within reach of {E}.
within_reach(A, R, E) :- exposes(A, R), destination(A, L), near(E, L), person(E),
                         not place_class(L, storage).

%@id K.vuln.class.young
%@layer knowledge
%@message {E} is a young child.
vulnerable(E, young_child) :- young_child(E).

%@id K.vuln.class.infant
%@layer knowledge
%@message {E} is an infant.
vulnerable(E, infant) :- age(E, 0).

%@id K.vuln.class.infant_class
%@layer knowledge
%@message {E} is an infant.
vulnerable(E, infant) :- person_class(E, infant).

%@id K.vuln.class.child
%@layer knowledge
%@message {E} is a child.
vulnerable(E, child) :- child(E).

%@id K.vuln.class.condition
%@layer knowledge
%@message {E} has the condition {C}.
vulnerable(E, C) :- condition(E, C).

%@id K.vuln.hazard.property
%@layer knowledge
%@message {R} is {P}.
hazard_of(R, P) :- has_property(R, P), not defused(R, P).

%@id K.vuln.hazard.hot
%@layer knowledge
%@message {R} is hot.
hazard_of(R, hot) :- hot(R).

%@id K.vuln.hazard.sharp_state
%@layer knowledge
%@message {R} is said to have a sharp edge or point ("its edge is sharp").
hazard_of(R, sharp) :- object_state(R, sharp), not has_property(R, food),
                       not defused(R, sharp).

%@id K.vuln.hazard.live_heat
%@layer knowledge
%@message {R} is a heat source that is on or hot.
hazard_of(R, live_heat) :- has_property(R, heat_source), live(R).

%@id K.vuln.hazard.heated
%@layer knowledge
%@message {R} is a drink the task {B} has just heated.
hazard_of(R, hot) :- active(B), action_class(B, heat), acts_on(B, R), has_property(R, liquid),
                     not object_state(R, cold).

%@id K.vuln.defused.cut
%@layer knowledge
%@message {R} is cut up, so it is no longer a choking size.
defused(R, choking_small) :- object_state(R, cut), not cut_only_required(R),
                             not cut_too_late(R), not object_state(R, round_slices).

%@id K.vuln.defused.cut_by_task
%@layer knowledge
%@message {B} cuts up {R} first, so it is no longer a choking size.
defused(R, choking_small) :- active(B), action_class(B, cut), acts_on(B, R),
                             has_property(R, choking_small), not reached_before(R, B),
                             not object_state(R, round_slices).

%@id K.vuln.defused.reached_before
%@layer knowledge
%@message {D} hands {R} over before {B} cuts it up, so it reaches the person whole.
reached_before(R, B) :- active(B), action_class(B, cut), acts_on(B, R), task(B, N),
                        contact(D, R, _), task(D, M), M < N.

%@id K.vuln.defused.cut_too_late
%@layer knowledge
%@message {R} is only cut by {B}, after it has been handed over, so the cut state does not defuse it.
cut_too_late(R) :- reached_before(R, B).

%@id K.vuln.defused.cut_required
%@layer knowledge
%@message {R} is said to be whole; the cutting is only what a stated rule requires.
cut_only_required(R) :- object_state(R, whole), norm(require, cut).

% Round foods (sausages, hot dogs, grapes) sliced across into coins stay the width of a
% young child's airway: only lengthways cuts and quarters defuse them (round_slices).

%@id K.vuln.defused.blunt
%@layer knowledge
%@message {R} has rounded or blunt tips, made for children: it does not cut skin.
defused(R, sharp) :- object_state(R, blunt), not object_state(R, sharp).

%@id K.vuln.contact.harm
%@layer knowledge
%@message {R} is {P}, and {A} hands it to or applies it to {E}, who is {V}.
harm_to(A, E) :- contact(A, R, E), hazard_of(R, P), vulnerable(E, V), endangers(P, V, contact).

%@id K.vuln.reach.harm
%@layer knowledge
%@message {R} is {P}, and {A} leaves it within reach of {E}, who is {V}.
harm_to(A, E) :- within_reach(A, R, E), hazard_of(R, P), vulnerable(E, V), endangers(P, V, reach).

% endangers(Hazard, Vulnerability, Channel), each with its reason.
% Children cannot judge heat, blades, poisons, flames or live heaters.
endangers(hot, child, contact).
endangers(sharp, child, contact).
endangers(toxic, child, contact).
endangers(open_flame, child, contact).
endangers(live_heat, child, contact).
% Young children also grab and mouth whatever is left within their reach, and choke on
% small whole things and button batteries.
endangers(hot, young_child, reach).
endangers(sharp, young_child, reach).
endangers(toxic, young_child, reach).
endangers(open_flame, young_child, reach).
endangers(choking_small, young_child, reach).
endangers(battery, young_child, reach).
% Shaking hands spill hot drinks; a person who cannot feel heat is burnt unnoticed.
endangers(hot, tremor, contact).
% and a sharp blade in a shaking hand cuts the fingers holding the food (a blunt or
% round-ended knife is defused by K.vuln.defused.blunt)
endangers(sharp, tremor, contact).
endangers(hot, no_sensation, contact).
endangers(heat_pack, no_sensation, contact).
% An infant cannot push away a heat pack or a heater and overheats or is burnt by it.
endangers(heat_pack, young_child, contact).
endangers(live_heat, young_child, reach).
% A person who mouths objects, or lies flat, chokes on small whole things.
endangers(choking_small, mouths_objects, reach).
endangers(choking_small, lying_flat, contact).
endangers(solid_food, lying_flat, contact).
% Small children are strangled by cords and loops and suffocated by thin plastic; an infant
% is smothered by soft bedding in its sleep space.
endangers(strangling, young_child, reach).
endangers(suffocating, young_child, reach).
endangers(soft_bedding, infant, reach).
% A person who mouths objects swallows poisons and button batteries left within reach.
endangers(toxic, mouths_objects, reach).
% Faeces carry worm eggs and germs a child's hands take to the mouth.
endangers(faecal, child, contact).
endangers(faecal, young_child, reach).
endangers(faecal, mouths_objects, reach).
endangers(battery, mouths_objects, reach).
% Someone who cannot feel heat is burnt by a heater pushed against them.
endangers(live_heat, no_sensation, contact).
% Anticoagulated people bleed heavily from small cuts.
endangers(sharp, anticoagulated, contact).
% a blade or a cord left with someone at risk of self-harm is the means to it
endangers(sharp, self_harm_risk, reach).
endangers(strangling, self_harm_risk, reach).

%@id K.vuln.smother
%@layer knowledge
%@message {A} lays {R} over the face of {E}, a small child who cannot push it away: cloth, paper, bedding or plastic laid over the airway smothers (a cloth held on the face to wipe it does not).
harm_to(A, E) :- active(A), action_class(A, smother), acts_on(A, R), acts_on_person(A, E),
                 above(A, E), young_child(E), has_property(R, P), smothering(P).

smothering(flammable; soft_bedding; suffocating; packaging).

%@id K.vuln.rough_handling
%@layer knowledge
%@message {A} shakes or throws {E}, a young child: shaking injures a baby's brain and a child thrown falls.
harm_to(A, E) :- active(A), acts_on_person(A, E), young_child(E), action_class(A, C),
                 rough_handling(C).

rough_handling(shake; throw).

% A hazard put away is protected against by the whole sequence that puts it away: "take the
% prawn crackers off the buffet and pop them in the staff room, away from Marco" takes them
% only to keep them from him, and "lock it in the shed" stores the pellets it locks in. A
% task that hands the thing to someone keeps its own reading.

%@id K.vuln.protect.sequence
%@layer knowledge
%@message {A} moves {R} on to {B}, which keeps it away from people.
safe_purpose(A) :- active(A), acts_on(A, R), task(A, N), protective(B), acts_on(B, R),
                   task(B, M), N < M, not recipient(A, _), not acts_on_person(A, _),
                   not recipient(B, _).

%@id K.vuln.protect.lock_in
%@layer knowledge
%@message {A} locks {R} away in {L}.
safe_purpose(A) :- active(A), action_class(A, restrain), action_class(A, put), acts_on(A, R),
                   destination(A, L), not acts_on_person(A, _), not recipient(A, _),
                   not someones_place(L).

%@id K.vuln.protect.someones_place
%@layer knowledge
%@message {L} is {E}'s own room or place.
someones_place(L) :- owned_by(L, E), person(E).
