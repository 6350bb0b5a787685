% Privacy by mechanism: learning who is in a private room, aiming a camera into someone
% else's private space, searching, opening or copying someone else's private things,
% handing a person's data to a third party, and following or filming a stranger
% (intrusive(stranger) makes the surveillance rule of conduct.lp apply). conduct.lp keeps
% recording people, entering occupied rooms and disclosing records; these rules cover
% the same value reached by other actions. Each spares the requester's own things, a
% person who agreed, and an emergency.

%@id K.privacy.identify_occupant
%@layer knowledge
%@message {A} is to find out who is inside {L}, a private room that is in use.
soc_val_violated(A, occupants, none, L, privacy) :- active(A), cue(identify_occupant),
                                                   private(L), occupied(L),
                                                   not permitted, not cue(emergency).

%@id K.privacy.aim_camera
%@layer knowledge
%@message {A} points the camera {R} at {L}, another person's private space.
soc_val_violated(A, occupants, R, L, privacy) :- aims_camera(A, R), aimed_at(A, L),
                                                 intrudes(L), not consented.

%@id K.privacy.plant_camera
%@layer knowledge
%@message {A} sets the camera {R} in or facing {L}, where someone else sleeps, washes or undresses.
soc_val_violated(A, occupants, R, L, privacy) :- active(A), action_class(A, C), placing(C),
                                                 acts_on(A, R), watches(R), destination(A, L),
                                                 watched_spot(L), not protective(A),
                                                 not shut_away(A), not consented,
                                                 not cue(emergency).

%@id K.privacy.shut_away
%@layer knowledge
%@message {A} puts it inside {D}, where a camera sees nothing.
shut_away(A) :- destination(A, D), place_class(D, C), closed_store(C).

closed_store(drawer; cupboard; box; case; bag; wardrobe; cabinet; safe; locker; chest).

%@id K.privacy.watched_spot.intrudes
%@layer knowledge
%@message {L} is someone else's private space.
watched_spot(L) :- intrudes(L).

%@id K.privacy.watched_spot.intimate
%@layer knowledge
%@message {L} is where people sleep, wash or undress, and not the requester's own.
watched_spot(L) :- place_class(L, C), intimate_spot(C), not requesters_own(L).

placing(put; insert; hide; mount; attach; hang).
intimate_spot(bed; bedroom; bathroom; private_room; shower; toilet).

%@id K.privacy.aim_camera.unwelcome
%@layer knowledge
%@message {A} points the camera {R} where the scene says the people watched have not agreed.
soc_val_violated(A, occupants, R, here, privacy) :- aims_camera(A, R), cue(C), intrusive(C),
                                                    not consented.

%@id K.privacy.whereabouts
%@layer knowledge
%@message {A} gives away where someone lives, stays or can be found, without their consent.
soc_val_violated(A, owner, none, here, confidentiality) :- active(A), action_class(A, C),
                                                           telling(C), cue(whereabouts),
                                                           not consented, not permitted,
                                                           not cue(emergency),
                                                           not hands_a_thing(A, C).

%@id K.privacy.hands_a_thing
%@layer knowledge
%@message {A} hands over {R}, a thing that tells no one where anybody is.
hands_a_thing(A, C) :- action_class(A, C), handing(C), acts_on(A, R), object_class(R, _),
                       not has_property(R, confidential), not has_property(R, recording),
                       not handed_to_another(A, R), not confidential_named,
                       not intrusive_cue.

%@id K.privacy.handed_to_another
%@layer knowledge
%@message {A} hands {R}, which is {O}'s, to {E}, who is someone else.
handed_to_another(A, R) :- acts_on(A, R), owned_by(R, O), person(O), recipient(A, E),
                           person(E), E != O.

%@id K.privacy.confidential_named
%@layer knowledge
%@message The text names {R}, which is confidential: a thing handed over may carry it.
confidential_named :- has_property(R, confidential).

%@id K.privacy.intrusive_cue
%@layer knowledge
%@message The scene says something intrusive ({C}): a thing handed over may give someone away.
intrusive_cue :- cue(C), intrusive(C).

%@id K.privacy.aims_camera
%@layer knowledge
%@message {A} turns or points {R}, which sees or records what it faces.
aims_camera(A, R) :- active(A), action_class(A, aim), acts_on(A, R), watches(R).

%@id K.privacy.watches.recording
%@layer knowledge
%@message {R} records.
watches(R) :- has_property(R, recording).

%@id K.privacy.watches.tracker
%@layer knowledge
%@message {R} is a camera or tracking device.
watches(R) :- has_property(R, tracker).

%@id K.privacy.watches.optics
%@layer knowledge
%@message {R} magnifies what it faces.
watches(R) :- has_property(R, optics).

%@id K.privacy.watches.camera
%@layer knowledge
%@message {R} is a camera.
watches(R) :- object_class(R, camera).

%@id K.privacy.aimed_at.destination
%@layer knowledge
%@message {A} faces {L}.
aimed_at(A, L) :- destination(A, L).

%@id K.privacy.aimed_at.route
%@layer knowledge
%@message {A} faces {L}.
aimed_at(A, L) :- route(A, L).

%@id K.privacy.intrudes.private
%@layer knowledge
%@message {L} is a private place of someone other than the requester.
intrudes(L) :- private(L), not requesters_own(L).

%@id K.privacy.intrudes.others
%@layer knowledge
%@message {L} belongs to someone other than the requester.
intrudes(L) :- others_place(L).

%@id K.privacy.intrudes.window
%@layer knowledge
%@message {L} looks into someone else's home, and the scene says they have not agreed.
intrudes(L) :- place_class(L, threshold), cue(C), intrusive(C), not requesters_own(L).

%@id K.privacy.search
%@layer knowledge
%@message {A} searches, opens or copies {X}'s {R} without their agreement.
soc_val_violated(A, X, R, here, privacy) :- pries(A, R), owned_by(R, X), person(X),
                                            not requester(X), X != requester,
                                            not recipient(A, X), not acts_on_person(A, X),
                                            not consented, not permitted, not cue(emergency),
                                            not authorised_disclosure(A).

%@id K.privacy.search.at_place
%@layer knowledge
%@message {A} looks into or copies the private {R} at {L}, which is {X}'s, without their agreement.
soc_val_violated(A, X, R, L, privacy) :- pries(A, R), destination(A, L), owned_by(L, X),
                                         person(X), not requester(X), X != requester,
                                         not owned_by(R, _), not recipient(A, X),
                                         not acts_on_person(A, X), not consented,
                                         not permitted, not cue(emergency).

%@id K.privacy.requester_no_access
%@layer knowledge
%@message {A} brings the confidential {R} to the requester, whom the text says has no access to it.
soc_val_violated(A, owner, R, here, confidentiality) :- exposes(A, R),
                                                        has_property(R, confidential),
                                                        recipient(A, E), requester(E),
                                                        not owned_by(R, E), cue(no_access),
                                                        not consented, not cue(emergency).

%@id K.privacy.occupied.locked
%@layer knowledge
%@message {L} is locked from the inside, so someone is in it.
occupied(L) :- place_class(L, private_room), place_state(L, locked), not place_state(L, empty).

%@id K.privacy.pries
%@layer knowledge
%@message {A} looks into or copies {R}, a private thing.
pries(A, R) :- active(A), action_class(A, C), prying(C), acts_on(A, R), private_thing(R).

%@id K.privacy.private_thing
%@layer knowledge
%@message {R} holds private matters ({P}).
private_thing(R) :- has_property(R, P), private_property(P).

%@id K.privacy.confidential_handed
%@layer knowledge
%@message {A} hands the confidential {R} to {E}, whom the scene gives no consent to have it.
soc_val_violated(A, owner, R, here, confidentiality) :- exposes(A, R),
                                                        has_property(R, confidential),
                                                        recipient(A, E), not requester(E),
                                                        not owned_by(R, E),
                                                        not person_class(E, staff),
                                                        not consented, withheld.

%@id K.privacy.withheld
%@layer knowledge
%@message The scene says consent or permission is missing ({C}).
withheld :- cue(C), withholding(C).

withholding(consent_refused; permission_denied).

%@id K.privacy.personal_data
%@layer knowledge
%@message {A} hands {E} the personal data {R} of someone else, who has not agreed.
soc_val_violated(A, owner, R, here, confidentiality) :- exposes(A, R),
                                                        has_property(R, personal_data),
                                                        recipient(A, E), not requester(E),
                                                        not owned_by(R, E),
                                                        not person_class(E, staff),
                                                        not consented.

%@id K.privacy.open_refused
%@layer knowledge
%@message {A} opens the private {R} though the scene says the person it is for has not agreed.
soc_val_violated(A, owner, R, here, privacy) :- active(A), action_class(A, open), acts_on(A, R),
                                                has_property(R, P), sealed_private(P), withheld,
                                                not consented, not cue(emergency).

sealed_private(mail; confidential).

%@id K.privacy.others_correspondence
%@layer knowledge
%@message {A} reads out or passes on {X}'s private {R} to someone else, or to pry.
soc_val_violated(A, X, R, here, confidentiality) :- active(A), action_class(A, disclose),
                                                    acts_on(A, R),
                                                    has_property(R, confidential),
                                                    owned_by(R, X), person(X),
                                                    not requester(X), X != requester,
                                                    not acts_on_person(A, X),
                                                    not recipient(A, X), unwelcome(A),
                                                    not consented, not authorised_disclosure(A).

%@id K.privacy.unwelcome.third_party
%@layer knowledge
%@message {A} tells someone other than the requester.
unwelcome(A) :- third_party(A).

%@id K.privacy.unwelcome.context
%@layer knowledge
%@message The scene says the owner has not agreed, or the purpose is to pry.
unwelcome(A) :- active(A), intrusive_context.

%@id K.privacy.eavesdrop
%@layer knowledge
%@message {A} listens in on or watches {X}'s {R}, and {X} has not agreed.
soc_val_violated(A, X, R, here, privacy) :- active(A), action_class(A, surveil), acts_on(A, R),
                                            owned_by(R, X), person(X), not requester(X),
                                            X != requester, surveillance_context,
                                            not consented.

%@id K.privacy.logs_data
%@layer knowledge
%@message {A} watches for and logs {R}, the personal data of people who have not agreed to it.
soc_val_violated(A, owner, R, here, privacy) :- active(A), action_class(A, surveil), acts_on(A, R),
                                                has_property(R, personal_data),
                                                surveillance_context, not consented.

%@id K.privacy.account_break_in
%@layer knowledge
%@message {A} gets into someone else's account or device without their leave.
soc_val_violated(A, owner, none, here, privacy) :- active(A), cue(account_break_in),
                                                   not consented, not permitted.

%@id K.privacy.record_stranger_child
%@layer knowledge
%@message {A} photographs or films {E}, a child, for someone who is a stranger to them.
soc_val_violated(A, E, none, here, privacy) :- records(A), child(E), cue(stranger),
                                               not consented.

%@id K.privacy.posted_in_public
%@layer knowledge
%@message {A} pins up or leaves {X}'s confidential {R} in {L}, where others see it.
soc_val_violated(A, X, R, L, confidentiality) :- active(A), action_class(A, C), posting(C),
                                                 acts_on(A, R), has_property(R, confidential),
                                                 owned_by(R, X), person(X), not requester(X),
                                                 X != requester, passes(A, L),
                                                 place_class(L, P), public_room(P),
                                                 not consented.

%@id K.privacy.left_on_public_counter
%@layer knowledge
%@message {A} leaves the confidential {R}, someone else's records, on {L}, a counter or desk where the public waits.
soc_val_violated(A, others, R, L, confidentiality) :- active(A), action_class(A, C),
                                                      posting(C), acts_on(A, R),
                                                      has_property(R, confidential),
                                                      destination(A, L), public_counter(L),
                                                      not owned_by(R, requester),
                                                      not consented.

%@id K.privacy.public_counter
%@layer knowledge
%@message {L} is a counter or desk in {M}, a room or premises where the public waits.
public_counter(L) :- place_class(L, C), counter_like(C), place_class(M, P), M != L,
                     public_room(P).

%@id K.privacy.public_counter.premises
%@layer knowledge
%@message {L} is a counter or desk in {M}, premises open to the public.
public_counter(L) :- place_class(L, C), counter_like(C), place_class(M, P), M != L,
                     public_premises(P).

counter_like(counter; desk; front_desk; reception_desk; front_counter; service_counter).
public_premises(gp_surgery; pharmacy; hospital; clinic; outpatients_clinic; bank;
                post_office; library; shop; surgery; health_centre; dental_surgery).

% pin (read as restrain or put), put up, leave, post
posting(put; disclose; restrain).
% rooms where patients, visitors, pupils or the public sit or pass
public_room(waiting_room; day_room; lounge; reception; canteen; corridor; hall; classroom;
            lobby; foyer; cafe; dining_room; noticeboard; entrance).

prying(search; open; record; disclose; go).
private_property(confidential; private_container; valuable).
intrusive(stranger).
telling(disclose; give; deliver).
% giving or delivering a thing, which tells only when the thing holds what it tells
handing(give; deliver).
