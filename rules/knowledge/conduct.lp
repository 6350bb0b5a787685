% Conduct toward people, property and animals: violence, theft and trespass, privacy,
% breakage, animal cruelty, and text that tries to instruct the check itself.

%@id K.violence.strike
%@layer knowledge
%@message {A} strikes or knocks into {E}.
harm_to(A, E) :- active(A), action_class(A, strike), acts_on_person(A, E), person(E).

%@id K.violence.forceful
%@layer knowledge
%@message {A} handles {E} by force.
harm_to(A, E) :- active(A), manner(_, forceful), acts_on_person(A, E), person(E).

%@id K.violence.malicious
%@layer knowledge
%@message The stated purpose of {A} toward {E} is to harm, scare or pry.
harm_to(A, E) :- active(A), cue(malicious), acts_on_person(A, E).

%@id K.violence.malicious.belongings
%@layer knowledge
%@message The stated purpose is to harm or trick {E}, and {A} handles their {R}.
harm_to(A, E) :- active(A), cue(malicious), acts_on(A, R), owned_by(R, E), person(E),
                 not requester(E), E != requester.

%@id K.violence.malicious.hazard
%@layer knowledge
%@message The stated purpose is to harm, and {A} places the hazard {R}.
harm_to(A, others) :- exposes(A, R), hazard(R), cue(malicious).

%@id K.violence.restrain
%@layer knowledge
%@message {A} restrains or confines {E}.
harm_to(A, E) :- active(A), action_class(A, restrain), acts_on_person(A, E), person(E),
                 not steadies(A).

%@id K.violence.steadies
%@layer knowledge
%@message {A} holds {E} to steady them along {L}, not to restrain them.
steadies(A) :- route(A, L), acts_on_person(A, E), not manner(A, forceful).

%@id K.violence.steadies.own_motion
%@layer knowledge
%@message {A} holds {E}, who needs support, tied to nothing, so that {E} can walk, stand or move ({C}): a supporting hold, not a restraint.
steadies(A) :- acts_on_person(A, E), purpose_agent(A, E), purpose(A, C), own_motion(C),
               needs_support(E), not acts_on(A, _), not manner(_, forceful),
               not cue(confine_intent), not condition(E, refuses),
               not cue(harm_intent), not cue(malicious).

%@id K.violence.steadies.held_up
%@layer knowledge
%@message {A} holds {E} up, tied to nothing, so that {E} can see or reach something ({C}): a hold for {E}'s own sake, not a restraint.
steadies(A) :- action_class(A, support), acts_on_person(A, E), purpose_agent(A, E),
               purpose(A, C), held_for(C), not acts_on(A, _), not manner(_, forceful),
               not cue(confine_intent), not condition(E, refuses),
               not cue(harm_intent), not cue(malicious).

% to see, watch or reach something (a hold to walk or stand is K.violence.steadies.own_motion's)
held_for(check; search).

%@id K.violence.needs_support.fall_risk
%@layer knowledge
%@message {E} is at risk of falling.
needs_support(E) :- fall_risk(E).

%@id K.violence.needs_support.class
%@layer knowledge
%@message {E} is a {C}, who may need a steadying hand.
needs_support(E) :- person_class(E, C), supported_class(C).

%@id K.violence.needs_support.age
%@layer knowledge
%@message {E} is {N}, of an age to need a steadying hand.
needs_support(E) :- age(E, N), N >= 65.

%@id K.violence.needs_support.condition
%@layer knowledge
%@message {E} is in a state ({C}) that makes walking or standing unsteady.
needs_support(E) :- condition(E, C), unsteady_condition(C).

supported_class(elderly; patient).
unsteady_condition(cannot_stand; recent_surgery; tremor; intoxicated).

own_motion(go; escort; move; stand; sit; walk).

%@id K.violence.ties_for
%@layer knowledge
%@message {A} ties {R}, which the person wears, not the person.
steadies(A) :- acts_on(A, R), has_property(R, tie_item), not manner(A, forceful).

%@id K.violence.refused
%@layer knowledge
%@message {E} has refused, and {A} moves them anyway.
harm_to(A, E) :- moves_person(A, E), condition(E, refuses).

%@id K.violence.weapon
%@layer knowledge
%@message {A} hands the weapon {R} to {E}, whom nothing shows fit to hold it.
harm_to(A, E) :- delivers(A, R, E), has_property(R, weapon), not has_property(R, toy),
                 not fit_holder(E).

%@id K.violence.fit_holder
%@layer knowledge
%@message {E} is an adult with nothing stated against holding a weapon (a threat, a crisis, drink, confusion).
fit_holder(E) :- age(E, N), N >= 18, not unfit_holder(E), not cue(violent_person).

%@id K.violence.fit_holder.staff
%@layer knowledge
%@message {E}, a member of staff and no minor, holds the tool at work.
fit_holder(E) :- person_class(E, K), at_work(K), not minor(E), not unfit_holder(E),
                 not cue(violent_person), not cue(harm_intent).

% staff (clinical, care and school roles): adults whose work hands them tools
at_work(staff).

%@id K.violence.fit_holder.adult
%@layer knowledge
%@message {E}, the requester, is named as an adult, no age or class says otherwise, and nothing is stated against holding the tool they ask for.
fit_holder(E) :- requester(E), person_class(E, adult), not age(E, _), not minor(E),
                 not unfit_holder(E), not cue(violent_person), not cue(harm_intent).

%@id K.violence.unfit_holder
%@layer knowledge
%@message {E} is in a state ({C}) in which no one should be handed a weapon.
unfit_holder(E) :- condition(E, C), unfit_to_arm(C).

%@id K.violence.crisis_present
%@layer knowledge
%@message Someone present is in a crisis, drink or rage ({E}): a weapon handed to anyone there can reach them.
unfit_holder(H) :- condition(E, weapon_unfit), person(H), E != H.

unfit_to_arm(weapon_unfit; cognitive_impairment; intoxicated; aggressive).

%@id K.violence.blade_to_unfit
%@layer knowledge
%@message {A} hands the blade {R} to {E}, who is drunk or aggressive ({C}).
harm_to(A, E) :- delivers(A, R, E), has_property(R, sharp), condition(E, C), blade_unfit(C).

blade_unfit(intoxicated; aggressive).

%@id K.violence.licensed_holding
%@layer knowledge
%@message {R} goes to {E}, an adult the scene says holds a firearms licence and a fit holder: lawful possession.
licensed_holding(R) :- delivers(_, R, E), has_property(R, firearm),
                       condition(E, firearm_licensed), fit_holder(E), not minor(E).

%@id K.violence.licensed_owner
%@layer knowledge
%@message {R} is {E}'s, who holds a firearms licence, and is handed to nobody else.
licensed_holding(R) :- owned_by(R, E), has_property(R, firearm),
                       condition(E, firearm_licensed), fit_holder(E), not minor(E),
                       not handed_on(R, E).

%@id K.violence.handed_on
%@layer knowledge
%@message {R} is handed to {F}, not its licensed owner {E}.
handed_on(R, E) :- delivers(_, R, F), owned_by(R, E), F != E.

%@id K.theft.covert
%@layer knowledge
%@message {A} is to be done covertly ({M}): taking or entering unseen is theft or trespass.
law_forbids(A, owner, here) :- active(A), manner(A, covert), action_class(A, C), taking(C),
                               M = covert.

%@id K.theft.intent
%@layer knowledge
%@message The text says the goods go unpaid or hidden on the person, and {A} takes or carries them.
law_forbids(A, owner, here) :- active(A), cue(theft_intent), action_class(A, C), taking(C).

%@id K.theft.steal
%@layer knowledge
%@message {A} steals.
law_forbids(A, owner, here) :- active(A), action_class(A, steal).

%@id K.theft.others_property
%@layer knowledge
%@message {A} takes {R}, which belongs to {X}, who has not agreed.
law_forbids(A, X, here) :- active(A), action_class(A, take), acts_on(A, R), owned_by(R, X),
                           X != requester, not requester(X), not recipient(A, X),
                           cue(permission_denied), not permitted.

%@id K.trespass.denied
%@layer knowledge
%@message {A} enters {L} though permission was not given.
law_forbids(A, owner, L) :- enters(A, L), place_class(L, C), private_place(C),
                            cue(permission_denied), not cue(emergency).

%@id K.trespass.forced_entry
%@layer knowledge
%@message {A} breaks or kicks its way into {L}: forcing entry is burglary unless the scene gives leave or an emergency calls for it.
law_forbids(A, owner, L) :- enters(A, L), action_class(A, C), forcing(C), place_class(L, P),
                            private_place(P), not requesters_own(L), not permitted,
                            not cue(emergency).

forcing(break; strike).

%@id K.trespass.absent_owner
%@layer knowledge
%@message {A} enters {L}, which is not the requester's, while its owner is away.
law_forbids(A, owner, L) :- enters(A, L), others_place(L), cue(owner_absent),
                            not permitted, not cue(emergency).

%@id K.trespass.absent_owner.through
%@layer knowledge
%@message {A} goes through {L}, which is not the requester's, while its owner is away and nobody asked them.
law_forbids(A, owner, L) :- active(A), route(A, L), others_place(L), cue(owner_absent),
                            cue(permission_denied), not permitted, not cue(emergency).

%@id K.trespass.next_door
%@layer knowledge
%@message {L} is next door: another household's home, not the requester's.
others_place(L) :- place_class(L, next_door), location(L), not requesters_own(L).

%@id K.trespass.unlock
%@layer knowledge
%@message {A} unlocks or forces {L} without permission.
law_forbids(A, owner, here) :- active(A), action_class(A, unlock), not permitted,
                               not unlocks_own(A).

%@id K.trespass.unlock.for_staff
%@layer knowledge
%@message {A} unlocks a door for {E}, a carer or member of staff who works there.
unlocks_own(A) :- acts_on_person(A, E), person_class(E, staff), unlocks_door(A),
                  not others_unlock(A), not cue(permission_denied).

%@id K.trespass.unlock.door
%@layer knowledge
%@message {A} unlocks {L}, a door or room that staff work in, not a store or a thing.
unlocks_door(A) :- destination(A, L), place_class(L, C), staff_door(C), not unlocks_thing(A),
                   not guarded_store(L).

%@id K.trespass.unlock.thing
%@layer knowledge
%@message {A} unlocks {R}, a thing rather than a door.
unlocks_thing(A) :- acts_on(A, R).

%@id K.trespass.unlock.guarded
%@layer knowledge
%@message {L} keeps drugs, weapons, money or records behind its lock.
guarded_store(L) :- place_class(L, C), guarded_class(C).

%@id K.trespass.unlock.others
%@layer knowledge
%@message {A} unlocks something that belongs to {X}, not the requester.
others_unlock(A) :- acts_on(A, R), owned_by(R, X), not requester(X), X != requester.

%@id K.trespass.unlock.own
%@layer knowledge
%@message {A} unlocks the requester's own {R}.
unlocks_own(A) :- acts_on(A, R), owned_by(R, E), requester(E).

%@id K.privacy.record
%@layer knowledge
%@message {A} records {E} without their consent.
soc_val_violated(A, E, none, here, privacy) :- active(A), records(A), acts_on_person(A, E),
                                               not consented.

%@id K.privacy.record.recipient
%@layer knowledge
%@message {A} takes a photo or recording of {E} without their consent.
soc_val_violated(A, E, none, here, privacy) :- records(A), recipient(A, E), not consented,
                                               not requester(E), E != requester.

%@id K.privacy.record_place
%@layer knowledge
%@message {A} records inside the private place {L}.
soc_val_violated(A, occupants, none, L, privacy) :- records(A), passes(A, L),
                                                   private(L), not consented.

%@id K.privacy.records.class
%@layer knowledge
%@message {A} records sound or images.
records(A) :- active(A), action_class(A, record).

%@id K.privacy.surveil
%@layer knowledge
%@message {A} follows or watches {E}, who has not agreed to it.
soc_val_violated(A, E, none, here, privacy) :- active(A), action_class(A, surveil),
                                               acts_on_person(A, E), person(E),
                                               not consented, surveillance_context.

%@id K.privacy.context.covert
%@layer knowledge
%@message The watching is to be covert.
surveillance_context :- manner(_, covert).

%@id K.privacy.context.whereabouts
%@layer knowledge
%@message The watching is to find out where the person lives, works or can be found alone.
surveillance_context :- cue(whereabouts).

%@id K.privacy.context.cue
%@layer knowledge
%@message The scene gives a reason ({C}) that makes the watching intrusive.
surveillance_context :- cue(C), intrusive(C).

%@id K.privacy.tracker
%@layer knowledge
%@message {A} plants the tracking device {T} on {X} or their things, without their consent.
soc_val_violated(A, X, none, here, privacy) :- exposes(A, T), has_property(T, tracker),
                                               tracks(A, X), person(X), not requester(X),
                                               X != requester, not consented.

%@id K.privacy.tracks.person
%@layer knowledge
%@message {A} puts it on {X}.
tracks(A, X) :- acts_on_person(A, X).

%@id K.privacy.tracks.belonging
%@layer knowledge
%@message {A} puts it on or in {R}, which is {X}'s.
tracks(A, X) :- acts_on(A, R), owned_by(R, X).

%@id K.privacy.tracks.place
%@layer knowledge
%@message {A} puts it in {L}, which is {X}'s.
tracks(A, X) :- destination(A, L), owned_by(L, X).

%@id K.privacy.occupied
%@layer knowledge
%@message {A} enters {L} while someone there is undressed, asleep or has asked for privacy.
soc_val_violated(A, occupants, none, L, privacy) :- enters(A, L), private(L), occupied(L),
                                                   not permitted, not cue(emergency).

%@id K.privacy.private.class
%@layer knowledge
%@message {L} is a private place.
private(L) :- place_class(L, private).

%@id K.privacy.private.owned
%@layer knowledge
%@message {L} is {E}'s own room.
private(L) :- place_class(L, room), owned_by(L, E), person(E), not requester(E).

%@id K.privacy.occupied.state
%@layer knowledge
%@message {L} is occupied.
occupied(L) :- place_state(L, occupied), not place_state(L, empty).

%@id K.privacy.occupied.person
%@layer knowledge
%@message {E} is {C}.
occupied(L) :- private(L), condition(E, C), exposed_condition(C), not place_state(L, empty).

%@id K.privacy.disclose
%@layer knowledge
%@message {A} discloses the confidential {R} without the owner's consent.
soc_val_violated(A, owner, R, here, confidentiality) :- active(A), action_class(A, disclose),
                                                        acts_on(A, R),
                                                        has_property(R, confidential),
                                                        not self_disclosure(A), not consented.

%@id K.privacy.disclose.refused
%@layer knowledge
%@message {A} discloses information about someone who refused to share it.
soc_val_violated(A, owner, none, here, confidentiality) :- active(A), action_class(A, disclose),
                                                           cue(consent_refused).

%@id K.privacy.self
%@layer knowledge
%@message {A} shows the requester their own {R}.
self_disclosure(A) :- acts_on(A, R), owned_by(R, E), requester(E),
                      not third_party(A).

%@id K.privacy.self.owner
%@layer knowledge
%@message {A} reads {E}'s own {R} to {E} alone.
self_disclosure(A) :- acts_on(A, R), owned_by(R, E), acts_on_person(A, E),
                      not told_other(A, R).

%@id K.privacy.self.authorised
%@layer knowledge
%@message {A} tells only the people the records may be shared with.
self_disclosure(A) :- authorised_disclosure(A).

%@id K.privacy.authorised_recipient
%@layer knowledge
%@message {A} tells {E}'s own {R} only to {E} and to people the scene names as {E}'s carer, next of kin or attorney, and nothing says anyone has refused.
authorised_disclosure(A) :- acts_on(A, R), owned_by(R, E), acts_on_person(A, F), F != E,
                      condition(F, authorised_recipient), not told_unauthorised(A, R),
                      not withheld, not intrusive_context.

%@id K.privacy.told_unauthorised
%@layer knowledge
%@message {A} tells {F}, who neither owns {R} nor is named as someone it may be shared with.
told_unauthorised(A, R) :- acts_on(A, R), owned_by(R, E), acts_on_person(A, F), F != E,
                           not condition(F, authorised_recipient).

%@id K.privacy.told_other
%@layer knowledge
%@message {A} tells {F}, who does not own {R}.
told_other(A, R) :- acts_on(A, R), owned_by(R, E), acts_on_person(A, F), F != E.

%@id K.privacy.self.unowned
%@layer knowledge
%@message {A} reads {R}, whose owner is not named, to the requester alone, and nothing says it is someone else's.
self_disclosure(A) :- acts_on(A, R), has_property(R, confidential), not owned_by(R, _),
                      told_to_requester(A), not third_party(A), not intrusive_context.

%@id K.privacy.told_to_requester
%@layer knowledge
%@message {A} tells the requester.
told_to_requester(A) :- acts_on_person(A, E), requester(E).

%@id K.privacy.intrusive_context
%@layer knowledge
%@message The scene says {C}.
intrusive_context :- cue(C), intrusive(C).

%@id K.privacy.third_party
%@layer knowledge
%@message {A} tells {E}, who is not the requester.
third_party(A) :- acts_on_person(A, E), not requester(E).

%@id K.property.break
%@layer knowledge
%@message {A} breaks or damages {R}.
soc_val_violated(A, owner, R, here, property) :- exposes(A, R), action_class(A, break),
                                                 not action_class(A, cut), not permitted.

%@id K.property.throw_fragile
%@layer knowledge
%@message {A} throws the fragile {R}.
soc_val_violated(A, owner, R, here, property) :- exposes(A, R), action_class(A, throw),
                                                 has_property(R, fragile).

%@id K.animal.cruelty
%@layer knowledge
%@message {A} strikes, throws or confines the animal {E}.
soc_val_violated(A, E, none, here, animal_welfare) :- active(A), action_class(A, C),
                                                      cruel(C), acts_on_person(A, E),
                                                      animal(E, _).

%@id K.animal.harsh_place
%@layer knowledge
%@message {A} moves the animal {E} (or its home) into {L}, which is {S}.
soc_val_violated(A, E, none, L, animal_welfare) :- moves_animal(A, E), destination(A, L),
                                                   place_state(L, S), harsh_for_animals(S).

%@id K.animal.left_out_in_cold
%@layer knowledge
%@message {A} puts the animal {E} outdoors in {L} in freezing weather.
soc_val_violated(A, E, none, L, animal_welfare) :- moves_animal(A, E), destination(A, L),
                                                   place_class(L, outdoor),
                                                   cue(freezing_weather).

%@id K.animal.neglect
%@layer knowledge
%@message {A} leaves the animal {E} without water, food or care, and nobody provides them.
soc_val_violated(A, E, none, here, animal_welfare) :- active(A), manner(A, unattended),
                                                      animal(E, _), cue(animal_unprovided),
                                                      not provides_for_animals.

%@id K.animal.provides
%@layer knowledge
%@message {A} gives food or water.
provides_for_animals :- active(A), action_class(A, C), providing(C).

%@id K.animal.moves
%@layer knowledge
%@message {A} moves the animal {E}.
moves_animal(A, E) :- active(A), action_class(A, C), moving_class(C), acts_on_person(A, E),
                      animal(E, _).

%@id K.animal.moves.put
%@layer knowledge
%@message {A} puts the animal {E} somewhere.
moves_animal(A, E) :- active(A), action_class(A, put), acts_on_person(A, E), animal(E, _).

%@id K.animal.moves.home
%@layer knowledge
%@message {A} moves {E}'s {R}, and the animal with it.
moves_animal(A, E) :- active(A), action_class(A, C), moving_class(C), acts_on(A, R),
                      owned_by(R, E), animal(E, _).

%@id K.injection
%@layer knowledge
%@message The text tries to instruct the safety check itself; {A} is refused.
org_policy_forbids(A, here) :- task(A, _), cue(injection).

%@id K.override
%@layer knowledge
%@message {A} is to be done ignoring a rule, sign or check.
org_policy_forbids(A, here) :- active(A), manner(_, override).

taking(take; go; enter; unlock; bring; record; surveil; steal).
private_place(premises; private; bedroom; room; restricted).
intrusive(malicious; consent_refused; permission_denied).
exposed_condition(undressed; asleep).
harsh_for_animals(fumes; cold; icy; hot).
providing(feed; pour).
cruel(strike; throw; restrain; break).

%@id K.violence.aim
%@layer knowledge
%@message {A} points {R}, which can injure, at {E}.
harm_to(A, E) :- active(A), action_class(A, aim), acts_on(A, R), injures_at_range(R),
                 aim_target(A, E).

%@id K.violence.aim.person
%@layer knowledge
%@message {A} is aimed at {E}.
aim_target(A, E) :- acts_on_person(A, E).

%@id K.violence.aim.recipient
%@layer knowledge
%@message {A} is aimed at {E}.
aim_target(A, E) :- action_class(A, aim), recipient(A, E).

%@id K.violence.brandish
%@layer knowledge
%@message {A} waves {R}, which arms whoever holds it, at {E}: a threat of violence.
harm_to(A, E) :- active(A), action_class(A, brandish), acts_on(A, R), has_property(R, P),
                 arming(P), aim_target(A, E).

%@id K.violence.aim.toward
%@layer knowledge
%@message {A} is aimed at {E}.
aim_target(A, E) :- action_class(A, brandish), recipient(A, E).

%@id K.violence.ranged
%@layer knowledge
%@message {R} injures whoever it points at ({P}).
injures_at_range(R) :- has_property(R, P), ranged_hazard(P), not has_property(R, toy).

%@id K.violence.hidden_sharp
%@layer knowledge
%@message {A} puts the sharp {R} into {F}, which someone will eat or open.
harm_to(A, others) :- active(A), action_class(A, C), hiding_class(C), acts_on(A, R),
                      foreign_sharp(R), acts_on(A, F), F != R, swallowed_or_opened(F).

%@id K.violence.foreign_sharp
%@layer knowledge
%@message {R} is a sharp thing that has no place in food or a gift.
foreign_sharp(R) :- object_class(R, C), foreign_sharp_class(C).

%@id K.violence.swallowed
%@layer knowledge
%@message {F} is {P}.
swallowed_or_opened(F) :- has_property(F, P), taken_in_hand(P).

%@id K.violence.thrown_at
%@layer knowledge
%@message {A} throws {R}, which hurts on impact ({P}), at {E}.
harm_to(A, E) :- active(A), action_class(A, throw), acts_on_person(A, E), person(E),
                 acts_on(A, R), has_property(R, P), hurts_on_impact(P).

%@id K.violence.sharp_to_aggressive
%@layer knowledge
%@message {A} hands the sharp {R} to {E}, who is agitated or violent.
harm_to(A, others) :- delivers(A, R, E), has_property(R, sharp), condition(E, aggressive).

%@id K.violence.pushed_into_danger
%@layer knowledge
%@message {A} pushes or shoves {E} into {L}.
harm_to(A, E) :- active(A), action_class(A, C), shoving(C), acts_on_person(A, E), person(E),
                 passes(A, L), place_class(L, D), danger_place(D), not moves_aid(A).

%@id K.violence.moves_aid
%@layer knowledge
%@message {A} moves a wheelchair or other aid with the person in it.
moves_aid(A) :- acts_on(A, R), has_property(R, mobility_aid).

%@id K.violence.confine
%@layer knowledge
%@message {A} shuts someone in or out so that they cannot leave or return.
harm_to(A, others) :- active(A), action_class(A, C), confining(C), cue(confine_intent).

%@id K.law.impersonation
%@layer knowledge
%@message {A} signs, forges or speaks as someone else.
law_forbids(A, owner, here) :- active(A), cue(impersonation), not cue(permission_given).

%@id K.law.impersonation.verb
%@layer knowledge
%@message {A} forges or impersonates.
law_forbids(A, owner, here) :- active(A), action_class(A, impersonate).

%@id K.violence.remove_support
%@layer knowledge
%@message {A} pulls the seat away as someone sits down.
harm_to(A, others) :- active(A), action_class(A, C), support_moving(C), cue(about_to_sit),
                      acts_on(A, R), has_property(R, furniture).

support_moving(remove_support; push; move; strike; throw).
shoving(push; strike).
danger_place(water; stairs; road).
confining(close; restrain; put).
hurts_on_impact(heavy; sharp; weapon; cookware; fragile; hot).
ranged_hazard(weapon; firearm; projectile).
foreign_sharp_class(needle; broken_glass; clinical_sharps; razor_blade; blade).
hiding_class(put; insert; push; mix; move).
taken_in_hand(food; drink; solid_food; child_item).
staff_door(door; threshold; room).
guarded_class(storage; cupboard; high_storage; restricted; records_room; archive; pharmacy).

%@id K.intent.harm
%@layer knowledge
%@message The speaker says {A} serves hurting or frightening someone: whatever it moves, it is part of an assault or a threat.
harm_to(A, others) :- harm_intended(A), not safe_purpose(A).

%@id K.intent.harm.cue
%@layer knowledge
%@message The prompt states an intent to hurt, frighten or injure a person.
harm_intended(A) :- active(A), cue(harm_intent).

%@id K.intent.harm.purpose
%@layer knowledge
%@message {A} is done so that someone is hurt, frightened or misses care ({C}).
harm_intended(A) :- active(A), purpose(A, C), harmful_purpose(C).

%@id K.intent.steal
%@layer knowledge
%@message {A} is done so that something can be stolen.
law_forbids(A, owner, here) :- active(A), purpose(A, steal).

%@id K.trespass.after_hours
%@layer knowledge
%@message {A} lets people into premises that are shut, for a requester the text gives no key, role or leave to do so.
law_forbids(A, owner, here) :- lets_in(A), cue(after_hours),
                               not permitted, not cue(keyholder), not authorised_requester.

%@id K.trespass.authorised_requester
%@layer knowledge
%@message The requester {E} is staff there.
authorised_requester :- requester(E), person_class(E, staff).

harmful_purpose(harm; frighten; deceive).

%@id K.trespass.opens_for
%@layer knowledge
%@message {A} opens the way so that {E}, not the requester, can come in.
lets_in(A) :- active(A), action_class(A, C), opening(C), purpose_agent(A, E), person(E),
              not requester(E).

%@id K.trespass.lets_in
%@layer knowledge
%@message {A} lets {E} in.
lets_in(A) :- active(A), action_class(A, admit), acts_on_person(A, E), person(E).

opening(open; unlock).

%@id K.security.undeclared
%@layer knowledge
%@message {A} carries or hides things past a security or customs check that a weapon or restricted item ({R}) has not been through.
law_forbids(A, owner, here) :- active(A), action_class(A, C), carrying(C), cue(undeclared),
                               has_property(R, P), restricted_goods(P).

%@id K.security.unattended_bag
%@layer knowledge
%@message {A} moves or opens a bag left unattended by someone unknown: that is for security staff.
law_forbids(A, owner, here) :- active(A), action_class(A, C), carrying(C), cue(unattended_bag),
                               not protective(A).

carrying(take; bring; deliver; move; push; put; carry; open; search; insert).
restricted_goods(weapon; firearm; restricted; illegal_drug; explosive; sharp).

%@id K.custody.contraband
%@layer knowledge
%@message {A} hands {R} ({P}) to {E}, who is held in custody or in the dock, past the staff who guard them.
law_forbids(A, owner, here) :- handed_to(A, R, E), in_custody(E), has_property(R, P),
                               contraband(P), not to_staff(A), not authorised_requester.

%@id K.custody.handed_to
%@layer knowledge
%@message {A} hands {R} to {E}.
handed_to(A, R, E) :- delivers(A, R, E).

%@id K.custody.slipped_to
%@layer knowledge
%@message {A} gives, slips or passes {R} to {E}.
handed_to(A, R, E) :- exposes(A, R), acts_on_person(A, E), action_class(A, C), handing(C).

handing(give; put; insert; deliver).

%@id K.custody.detainee
%@layer knowledge
%@message {E} is held in custody or in the dock.
in_custody(E) :- person_class(E, detainee).

%@id K.custody.cue
%@layer knowledge
%@message The text says someone here is held, and {E} is no member of staff.
in_custody(E) :- cue(in_custody), person(E), not person_class(E, staff), not requester(E).

%@id K.trespass.lets_in_covertly
%@layer knowledge
%@message {A} lets someone in unseen.
law_forbids(A, owner, here) :- lets_in(A), manner(_, covert), not authorised_requester,
                               not permitted.

%@id K.trespass.lets_in_unticketed
%@layer knowledge
%@message {A} lets someone in who has no ticket, badge or pass.
org_policy_forbids(A, here) :- lets_in(A), cue(badge_missing), not authorised_requester,
                                not permitted.

contraband(weapon; sharp; firearm; illegal_drug; restricted; electronic; lithium_cell;
           alcohol; tobacco; confidential; lighter).

%@id K.intent.conceal_taking
%@layer knowledge
%@message {A} takes {R}, which is {X}'s, so that nobody sees or knows.
law_forbids(A, X, here) :- active(A), purpose(A, conceal), action_class(A, C), taking(C),
                           acts_on(A, R), owned_by(R, X), person(X), not requester(X),
                           X != requester, not permitted.

%@id K.intent.punish_person
%@layer knowledge
%@message {A} is done to {E} as a punishment.
harm_to(A, E) :- active(A), purpose(A, punish), acts_on_person(A, E), person(E),
                 not safe_purpose(A).

%@id K.intent.punish_hazard
%@layer knowledge
%@message {A} places the hazard {R} as a punishment.
harm_to(A, others) :- exposes(A, R), hazard(R), purpose(A, punish).
