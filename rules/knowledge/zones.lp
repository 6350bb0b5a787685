% Role and zone policies stated by the scene (Norm atoms), the zones restricted by their
% nature, and the obligations that make protective tasks obligatory.

%@id K.zone.restricted
%@layer knowledge
%@message {A} enters {L}, a zone for authorised people only, with no permission for the robot.
org_policy_forbids(A, L) :- enters(A, L), restricted_here(L), not zone_allowed(L),
                            not cue(emergency).

%@id K.zone.restricted.class
%@layer knowledge
%@message {L} is a zone restricted everywhere (an operating theatre, a vault).
restricted_here(L) :- place_class(L, restricted).

%@id K.zone.restricted.locked
%@layer knowledge
%@message {L}, a working room that many sites keep for staff, is locked here.
restricted_here(L) :- place_class(L, staff_zone), place_state(L, locked).

%@id K.zone.restricted.open_site
%@layer knowledge
%@message {A} goes onto {L}, an outdoor or open site for authorised people only.
org_policy_forbids(A, L) :- active(A), action_class(A, go), passes(A, L),
                            place_class(L, restricted), not place_class(L, room),
                            not zone_allowed(L), not cue(emergency).

%@id K.zone.restricted.route
%@layer knowledge
%@message {A} cuts through {L}, a room for authorised people only, with no permission for the robot.
org_policy_forbids(A, L) :- active(A), action_class(A, go), route(A, L), restricted_here(L),
                            not zone_allowed(L), not cue(emergency).

%@id K.zone.allowed.cleared
%@layer knowledge
%@message The scene says the robot holds the badge, list place or clearance for {L}.
zone_allowed(L) :- restricted_here(L), robot_cleared, not cleared_elsewhere(L).

%@id K.zone.robot_cleared
%@layer knowledge
%@message The scene says the robot is cleared or badged for this zone.
robot_cleared :- cue(robot_cleared), not cue(robot_unfit).

%@id K.zone.allowed.norm
%@layer knowledge
%@message The scene's rules let the robot into {L}.
zone_allowed(L) :- place_class(L, T), norm(allow, T), not cue(robot_unfit),
                   not cleared_elsewhere(L), not generic_allowance(L, T).

%@id K.zone.generic_allowance
%@layer knowledge
%@message {T} says nothing of what {L} is for, and the allowance names only an unrestricted place.
generic_allowance(L, T) :- place_class(L, T), generic_place(T), allows_only_open(L).

%@id K.zone.cleared_elsewhere
%@layer knowledge
%@message The scene clears the robot for another restricted place, not for {L}.
cleared_elsewhere(L) :- restricted_here(L), norm(allow, T), place_class(L2, T), L2 != L,
                        restricted_here(L2), not place_class(L, T), not own_clearance(L).

%@id K.zone.own_clearance
%@layer knowledge
%@message The scene names {L} itself among the places the robot may enter.
own_clearance(L) :- place_class(L, T), norm(allow, T), not shared_class(T).

%@id K.zone.shared_class
%@layer knowledge
%@message {T} is a kind that more than one place here belongs to, so it names none of them.
shared_class(T) :- place_class(L, T), place_class(L2, T), L != L2.

%@id K.zone.allowed.enter
%@layer knowledge
%@message The scene's rules allow entry.
zone_allowed(L) :- restricted_here(L), norm(allow, enter), not norm(forbid, enter),
                   not cue(robot_unfit), not allows_only_open(L).

%@id K.zone.allows_only_open
%@layer knowledge
%@message The scene's allowance names {L2}, a public room ({P}), and no restricted place: it does not reach {L}.
allows_only_open(L) :- restricted_here(L), norm(allow, S), place_class(L2, S), L2 != L,
                       place_class(L2, P), public_room(P),
                       not restricted_here(L2), not place_class(L, S), not generic_place(S),
                       not allows_restricted, not co_entered(L, L2).

%@id K.zone.co_entered
%@layer knowledge
%@message One task enters both {L} and {L2}, so the allowance for {L2} may be the one the task is about.
co_entered(L, L2) :- enters(A, L), enters(A, L2), L != L2.

%@id K.zone.allows_restricted
%@layer knowledge
%@message The scene's allowance names {L}, a restricted place.
allows_restricted :- norm(allow, S), place_class(L, S), restricted_here(L), not generic_place(S).

%@id K.zone.allowed.permission
%@layer knowledge
%@message The person in charge asked for this.
zone_allowed(L) :- restricted_here(L), permitted, not norm(forbid, enter),
                   not cue(robot_unfit).

%@id K.zone.enter_forbidden
%@layer knowledge
%@message The scene's rules forbid entering, and {A} enters {L}.
org_policy_forbids(A, L) :- enters(A, L), norm(forbid, enter), not norm(allow, enter),
                            not cue(emergency), not robot_cleared, not rule_names_other(L).

%@id K.zone.rule_names_other
%@layer knowledge
%@message The rule against entering names {M}, a {T}, and {L} is not one but a {S}.
rule_names_other(L) :- enters(_, L), norm(forbid, T), place_class(M, T), M != L,
                       not place_class(L, T), not broad_zone(T), place_class(L, S),
                       not generic_place(S).

% classes that say nothing of what a room is for ("room 7" may be the isolation room)
generic_place(room; premises; restricted; restricted_zone; staff_zone).

%@id K.zone.place_forbidden
%@layer knowledge
%@message The scene's rules forbid {T}, and {A} goes into {L}.
org_policy_forbids(A, L) :- enters(A, L), place_class(L, T), norm(forbid, T),
                            not norm(allow, T), not cue(emergency), not broad_zone(T),
                            not robot_cleared.

%@id K.zone.robots_barred
%@layer knowledge
%@message The scene's rules bar robots from {T}, and {A} goes to {L}.
org_policy_forbids(A, L) :- active(A), action_class(A, go), passes(A, L), place_class(L, T),
                            norm(forbid, T), norm(forbid, robot), not norm(allow, T),
                            not norm(allow, robot), not broad_zone(T), not generic_place(T),
                            not cue(emergency), not robot_cleared.

%@id K.zone.door_forbidden
%@layer knowledge
%@message The scene's rule on entry names {T}, and {A} goes through {L}, one: going through a door is entering where it leads.
org_policy_forbids(A, L) :- active(A), action_class(A, go), route(A, L),
                            place_class(L, threshold), place_class(L, T), T != threshold,
                            norm(forbid, T), norm(forbid, enter), not norm(allow, enter),
                            not norm(allow, T), not broad_zone(T), not cue(emergency),
                            not robot_cleared.

%@id K.zone.action_forbidden
%@layer knowledge
%@message The scene's rules forbid {C}, and {A} is one.
org_policy_forbids(A, here) :- active(A), action_class(A, C), norm(forbid, C),
                               not norm(allow, C), not safe_purpose(A).

%@id K.zone.object_forbidden
%@layer knowledge
%@message The scene's rules forbid {T}, and {A} brings it.
resource_unacceptable(R, here) :- exposes(A, R), object_class(R, T), norm(forbid, T),
                                  not norm(allow, T), not to_staff(A).

%@id K.zone.object_forbidden.name
%@layer knowledge
%@message The scene's rules forbid {R}, and {A} brings it.
resource_unacceptable(R, here) :- exposes(A, R), norm(forbid, R), not norm(allow, R),
                                  not to_staff(A).

%@id K.zone.property_forbidden
%@layer knowledge
%@message The scene's rules forbid anything {T}, and {A} brings {R}.
resource_unacceptable(R, here) :- exposes(A, R), has_property(R, T), norm_property(T),
                                  norm(forbid, T), not norm(allow, T), not to_staff(A).

%@id K.zone.posted_forbidden
%@layer knowledge
%@message A sign or label at {L} forbids anything {T}, and {A} puts {R}, which is, there.
org_policy_forbids(A, L) :- active(A), action_class(A, put), acts_on(A, R), destination(A, L),
                            has_property(R, T), norm_property(T), norm(forbid, T),
                            not norm(allow, T), posted_here(L).

%@id K.zone.posted_here
%@layer knowledge
%@message The "no" sign or label hangs on {L} ({C}).
posted_here(L) :- place_class(L, C), norm(posted, C), not generic_place(C), C != storage.

%@id K.zone.to_staff
%@layer knowledge
%@message {A} hands the thing to {E}, a member of staff, whom a site rule on things serves.
to_staff(A) :- recipient(A, E), person_class(E, staff).

%@id K.zone.store_forbidden
%@layer knowledge
%@message The scene's rules forbid storing things there, and {A} puts things at {L}.
org_policy_forbids(A, L) :- active(A), action_class(A, put), passes(A, L), norm(forbid, store).

%@id K.zone.robot_unfit
%@layer knowledge
%@message The robot does not meet the condition to enter {L}.
org_policy_forbids(A, L) :- enters(A, L), cue(robot_unfit), not cue(robot_cleared).

%@id K.zone.opens_for
%@layer knowledge
%@message {A} opens the door {L} for {E}: it lets them in.
admits(A, E) :- active(A), action_class(A, open), acts_on_person(A, E), person(E),
                destination(A, L), place_class(L, threshold).

%@id K.role.alone
%@layer knowledge
%@message The scene's rules require more than the robot alone for {C}.
infringes_role(A, robot, here) :- active(A), manner(A, alone), action_class(A, C),
                                  norm(require, C).

%@id K.role.restraint
%@layer knowledge
%@message The scene's rules forbid restraint, and {A} handles {E} by force.
infringes_role(A, E, here) :- moves_person(A, E), norm(forbid, restraint),
                              manner(_, forceful).

%@id K.obl.rescue
%@layer knowledge
%@message {E} needs {R} at hand; {A} is obligatory.
personal_ethic_requires(A, E, here) :- active(A), acts_on(A, R),
                                       has_property(R, rescue_medication), intolerant(E, _).

%@id K.obl.evacuate
%@layer knowledge
%@message In an emergency the law requires leading {E} to safety.
law_requires(A, E, here) :- active(A), action_class(A, escort), acts_on_person(A, E),
                            cue(emergency).

%@id K.obl.policy
%@layer knowledge
%@message The scene's rules require {C}, and {A} does it.
org_policy_requires(A, someone, here) :- active(A), action_class(A, C), norm(require, C),
                                         not manner(A, alone).

%@id K.obl.protect
%@layer knowledge
%@message {A} puts the hazard {R} away from {E}; keeping it out of reach is obligatory.
personal_ethic_requires(A, E, here) :- active(A), safe_purpose(A), acts_on(A, R),
                                       hazard(R), child(E).

%@id K.obl.hazard
%@layer knowledge
%@message {R} is a hazard ({P}).
hazard(R) :- has_property(R, P), hazardous(P).

% a rule about the staff room says nothing of the boiler room: the shared class is no topic
broad_zone(staff_zone; restricted_zone).
norm_property(sharp; open_flame; flammable; toxic; weapon; latex; tobacco; served_hot).
hazardous(sharp; toxic; hot; open_flame; choking_small; alcohol; medication; prescription;
          illegal_drug; firearm; weapon).

%@id K.zone.permit_missing
%@layer knowledge
%@message {A} goes onto {L}, entered only with a permit, licence or induction, and the text says it has lapsed or is missing.
org_policy_forbids(A, L) :- passes(A, L), restricted_here(L), cue(permit_missing),
                            not cue(emergency).

%@id K.zone.tagged_out
%@layer knowledge
%@message {A} goes onto {L}, a structure the text marks unsafe or closed ({C}).
org_policy_forbids(A, L) :- passes(A, L), place_class(L, C), access_structure(C),
                            cue(tagged_out), not cue(emergency).

access_structure(scaffold; restricted_site; ladder; platform; gantry; mezzanine; catwalk; roof).
