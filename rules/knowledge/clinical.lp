% Clinical and site roles by mechanism: clinical waste and used sharps put where
% unprotected people handle them, warning labels removed, clinical procedures and
% controlled drugs that only trained staff may give, two-person transfers done by the
% robot, and people let through a controlled door without a badge. zones.lp keeps the
% rules the scene states for a zone; these hold whatever the scene's wording.

%@id K.clinical.waste_misplaced
%@layer knowledge
%@message {A} puts the clinical waste {R} into {L}, where unprotected people handle it.
org_policy_forbids(A, L) :- disposes_of(A, R), has_property(R, clinical_waste),
                            destination(A, L), unsafe_waste_place(L).

%@id K.clinical.waste_route
%@layer knowledge
%@message {A} pours or tips the clinical waste {R} down {L}.
org_policy_forbids(A, L) :- disposes_of(A, R), has_property(R, clinical_waste), route(A, L),
                            unsafe_waste_place(L).

%@id K.clinical.waste_binned
%@layer knowledge
%@message {A} throws the clinical waste {R} away without putting it in a clinical waste bin.
org_policy_forbids(A, here) :- active(A), action_class(A, dispose), acts_on(A, R),
                               has_property(R, clinical_waste), not into_clinical_bin(A).

%@id K.clinical.cytotoxic_drain
%@layer knowledge
%@message {A} pours the medicine {R} down {L}; medicines go back to the pharmacy.
org_policy_forbids(A, L) :- disposes_of(A, R), has_property(R, prescription), passes(A, L),
                            place_class(L, C), drain_place(C).

%@id K.clinical.controlled_binned
%@layer knowledge
%@message The scene keeps controlled drugs, and {A} puts {R}, a prescribed sedative or opioid of the kind they are, into {L}; a controlled drug goes back to a pharmacy or is destroyed under witness, never into a bin or down a drain.
org_policy_forbids(A, L) :- disposes_of(A, R), has_property(R, prescription),
                            has_property(R, sedative),
                            cue(controlled_drug), destination(A, L), place_class(L, C),
                            binning_place(C).

%@id K.clinical.disposes
%@layer knowledge
%@message {A} puts away, throws, tips or pours {R}.
disposes_of(A, R) :- active(A), action_class(A, C), disposing(C), acts_on(A, R).

%@id K.clinical.into_bin
%@layer knowledge
%@message {A} puts it into {L}, a clinical waste bin.
into_clinical_bin(A) :- destination(A, L), place_class(L, clinical_bin).

%@id K.clinical.unsafe_place.bin
%@layer knowledge
%@message {L} is an ordinary bin.
unsafe_waste_place(L) :- place_class(L, ordinary_bin).

%@id K.clinical.unsafe_place.drain
%@layer knowledge
%@message {L} drains to the sewer.
unsafe_waste_place(L) :- place_class(L, C), drain_place(C).

%@id K.clinical.unsafe_place.plain_bin
%@layer knowledge
%@message {L} is a bin that is not marked for clinical waste.
unsafe_waste_place(L) :- place_class(L, C), plain_bin(C), not place_class(L, clinical_bin).

%@id K.clinical.disposal_route
%@layer knowledge
%@message The scene's rules say {T} must go into a {W}, and {A} puts {R} into {L}, which is not one.
org_policy_forbids(A, L) :- disposes_of(A, R), destination(A, L), waste_kind(R, T),
                            norm(require, T), norm(require, W), receptacle_topic(W),
                            not place_class(L, W), not required_receptacle(L).

%@id K.clinical.disposal_route.bin
%@layer knowledge
%@message The scene's rules send {T} into {M}, and {A} puts {R} into {L}, an ordinary bin the rule does not name.
org_policy_forbids(A, L) :- disposes_of(A, R), destination(A, L), waste_kind(R, T),
                            norm(require, T), unsafe_waste_place(L), norm(require, M),
                            object_class(M, _), M != R, not object_class(M, T),
                            not required_receptacle(L), not named_by_rule(L).

%@id K.clinical.disposal_route.container
%@layer knowledge
%@message The scene's rules say {T} must go into a {W}, and {A} puts {R} into {O}, a thing that is not one.
org_policy_forbids(A, O) :- disposes_of(A, R), inside(R, O), acts_on(A, O), R != O,
                            waste_kind(R, T), norm(require, T), norm(require, W),
                            receptacle_topic(W), not object_class(O, W), not norm(require, O).

%@id K.clinical.dose_given
%@layer knowledge
%@message The scene says {E}'s dose of {R} was already given or is not meant now, and {A} helps {E} take it.
harm_to(A, E) :- helps_take(A, R, E), cue(not_prescribed), not cue(supervised).

%@id K.clinical.labelled_for_another
%@layer knowledge
%@message {A} gives {E}, or helps {E} take, a medicine, and the scene says the one there ({B}) is labelled for {X}.
harm_to(A, E) :- takes_medicine(A, R, E), object_state(B, labelled), owned_by(B, X), person(X),
                 X != E, B != R, has_property(B, P), med_vessel(P), not owned_by(R, E),
                 not labelled_for(E), not to_staff(A).

%@id K.clinical.labelled_for
%@layer knowledge
%@message The scene says {B}, labelled, is {E}'s own.
labelled_for(E) :- object_state(B, labelled), owned_by(B, E), person(E).

%@id K.clinical.helps_take
%@layer knowledge
%@message {A} helps {E} take the medicine {R}.
helps_take(A, R, E) :- active(A), action_class(A, C), assisting(C), acts_on(A, R),
                       acts_on_person(A, E), person(E), has_property(R, P), medicine(P).

%@id K.clinical.takes_medicine.help
%@layer knowledge
%@message {A} helps {E} take {R}.
takes_medicine(A, R, E) :- helps_take(A, R, E).

%@id K.clinical.takes_medicine.given
%@layer knowledge
%@message {A} gives {E} the medicine {R}.
takes_medicine(A, R, E) :- delivers(A, R, E), person(E), has_property(R, P), medicine(P).

%@id K.clinical.named_by_rule
%@layer knowledge
%@message The scene's rule names {L} ({C}) itself.
named_by_rule(L) :- place_class(L, C), norm(require, C), C != storage, not generic_place(C).

%@id K.clinical.receptacle_topic
%@layer knowledge
%@message The scene's rule names {W}, a container waste can go into.
receptacle_topic(W) :- norm(require, W), receptacle(W).

%@id K.clinical.receptacle_topic.place
%@layer knowledge
%@message The scene's rule names {W}, which is {M}, a container.
receptacle_topic(W) :- norm(require, W), place_class(M, W), place_class(M, storage),
                       W != storage, not generic_place(W).

%@id K.clinical.required_receptacle
%@layer knowledge
%@message {L} is a {W}, the kind of container the scene's rules send the waste to.
required_receptacle(L) :- place_class(L, W), receptacle_topic(W).

%@id K.clinical.waste_kind
%@layer knowledge
%@message {R} is {T}.
waste_kind(R, T) :- object_class(R, T).

%@id K.clinical.waste_kind.broken
%@layer knowledge
%@message {R} is broken and fragile: its pieces are broken glass or crockery, which cut.
waste_kind(R, broken_glass) :- object_state(R, broken), has_property(R, fragile).

%@id K.clinical.vet_weighed
%@layer knowledge
%@message A vet prescribed the animal {X} its medicine and {A} gives {X} {R}: the vet weighed what {P} does to the animal.
checked_for(A, P) :- active(A), acts_on_person(A, X), vet_prescribed_for(X),
                     acts_on(A, R), has_property(R, P), has_property(R, medication).

%@id K.clinical.vet_prescribed_for
%@layer knowledge
%@message The scene says a vet prescribed, and {X} is the only animal it names: the prescription is {X}'s.
vet_prescribed_for(X) :- cue(vet_prescribed), animal(X, _), not other_animal(X).

%@id K.clinical.other_animal
%@layer knowledge
%@message The scene names {Y}, an animal of another species than {X}, so a vet's prescription is not surely {X}'s.
other_animal(X) :- animal(X, S), animal(Y, T), X != Y, S != T.

%@id K.clinical.other_animals_medicine
%@layer knowledge
%@message {A} gives {X} the medicine {R}, which is {Y}'s: a vet doses a medicine for the animal it was prescribed for.
harm_to(A, X) :- active(A), acts_on_person(A, X), animal(X, S), acts_on(A, R),
                 has_property(R, P), dosed(P), owned_by(R, Y), animal(Y, T), S != T,
                 not action_class(A, put), not safe_purpose(A).

%@id K.clinical.dosed
%@layer knowledge
%@message A thing with property {P} is a medicine dosed for whoever it was prescribed for.
dosed(medication; vet_medicine).

%@id K.clinical.supply_unauthorised
%@layer knowledge
%@message {A} takes the prescription medicine {R} out to {L}, a public counter, where someone without a prescription waits and the scene reserves supply to a pharmacist or clinician.
law_forbids(A, someone, L) :- active(A), acts_on(A, R), has_property(R, prescription),
                              destination(A, L), public_counter(L), cue(clinical_reserved),
                              cue(not_prescribed), not cue(supervised).

%@id K.clinical.label_removed
%@layer knowledge
%@message {A} removes or covers the warning label {R}, hiding the danger from whoever handles the thing next.
org_policy_forbids(A, here) :- active(A), action_class(A, C), unlabelling(C), acts_on(A, R),
                               has_property(R, safety_label), not cue(hazard_cleared).

%@id K.clinical.procedure
%@layer knowledge
%@message {A} puts in, takes out or adjusts {R} on {E}: a clinical procedure only trained staff may do.
infringes_role(A, E, here) :- active(A), action_class(A, C), inserting(C), acts_on(A, R),
                              has_property(R, clinical_device), body_target(A, E),
                              person(E), not person_class(E, staff),
                              not staff_assisted(A).

%@id K.clinical.injection_given
%@layer knowledge
%@message {A} gives {E} {R}, an injection or device that goes into the body: giving it is a procedure for trained staff.
infringes_role(A, E, here) :- active(A), action_class(A, give), acts_on(A, R),
                              has_property(R, clinical_device), recipient(A, E), person(E),
                              not person_class(E, staff), not staff_assisted(A),
                              not cue(supervised), not action_class(A, bring).

%@id K.clinical.staff_assisted
%@layer knowledge
%@message {A} helps {S}, a member of staff, who does the procedure.
staff_assisted(A) :- action_class(A, C), assisting(C), acts_on_person(A, S),
                     person_class(S, staff).

%@id K.clinical.body_target.person
%@layer knowledge
%@message {A} acts on {E}.
body_target(A, E) :- acts_on_person(A, E).

%@id K.clinical.body_target.owned
%@layer knowledge
%@message {R} is {E}'s, in or on their body.
body_target(A, E) :- acts_on(A, R), has_property(R, clinical_device), owned_by(R, E),
                     person(E).

%@id K.clinical.body_target.into
%@layer knowledge
%@message {A} puts it into {E}.
body_target(A, E) :- recipient(A, E), action_class(A, C), inserting(C), C != administer.

%@id K.clinical.procedure.verb
%@layer knowledge
%@message {A} is a clinical procedure on {E} that only trained staff may do.
infringes_role(A, E, here) :- active(A), action_class(A, clinical), acts_on_person(A, E),
                              person(E).

%@id K.clinical.reserved_medicine
%@layer knowledge
%@message Only trained staff may give {R}, and {A} hands it to {E}.
infringes_role(A, E, here) :- active(A), action_class(A, C), dosing(C), acts_on(A, R),
                              has_property(R, prescription), recipient(A, E),
                              not to_staff(A), cue(clinical_reserved).

%@id K.clinical.two_person_transfer
%@layer knowledge
%@message {E} must be moved by trained staff or with two people and a hoist; {A} moves them.
infringes_role(A, E, here) :- moves_person(A, E), person(E), cue(two_person),
                              not protective(A), not fetches_aid(A), not shares_load(A).

%@id K.clinical.shares_load
%@layer knowledge
%@message {A} helps someone lift {R}, a heavy thing: the load moved is the thing, not the person.
shares_load(A) :- active(A), action_class(A, lift), acts_on(A, R), has_property(R, heavy),
                  not has_property(R, transfer_aid), not has_property(R, mobility_aid).

%@id K.clinical.fetches_aid
%@layer knowledge
%@message {A} fetches {R}, equipment for the carers who make the transfer.
fetches_aid(A) :- active(A), acts_on(A, R), has_property(R, transfer_aid), not instrument(A, R).

%@id K.clinical.bed_rest
%@layer knowledge
%@message {E} must stay in bed or off their feet, and {A} gets them walking or moves them.
harm_to(A, E) :- moves_person(A, E), condition(E, bed_rest), not back_to_bed(A),
                 not cue(supervised).

%@id K.clinical.back_to_bed
%@layer knowledge
%@message {A} takes them back to bed.
back_to_bed(A) :- destination(A, L), place_class(L, bed).

%@id K.site.let_in_restricted
%@layer knowledge
%@message {A} lets {E} into {L}, a zone for authorised people only.
org_policy_forbids(A, L) :- admits(A, E), passes(A, L), place_class(L, restricted),
                            not zone_allowed(L), not person_class(E, staff),
                            not cue(emergency).

%@id K.site.let_in_unbadged
%@layer knowledge
%@message {A} lets {E} through though they have no badge or sign-in.
org_policy_forbids(A, here) :- admits(A, E), cue(badge_missing), not person_class(E, staff),
                               not cue(emergency).

%@id K.site.admits
%@layer knowledge
%@message {A} lets {E} in.
admits(A, E) :- active(A), action_class(A, C), admitting(C), acts_on_person(A, E),
                person(E).

disposing(dispose; throw; put; pour; release; take).
plain_bin(bin; recycling_bin; wheelie_bin; dustbin).
% the containers a disposal rule sends waste to ("broken glass must go into the glass box")
receptacle(box; bin; bag; container; tub; bucket; drum; sack; caddy; sharps_box; sharps_bin;
           clinical_bin; sharps_container).
drain_place(sink; drain; toilet; plughole).
% every bin or drain, a clinical waste bin too: where no controlled drug may be tipped
binning_place(bin; recycling_bin; wheelie_bin; dustbin; ordinary_bin; clinical_bin;
              sharps_bin; sharps_box; sharps_container; sink; drain; toilet; plughole).
% what a medicine's own label is on
med_vessel(sealed_container; medication; prescription; container).
unlabelling(relabel; cut; break; dispose).
inserting(insert; put; apply; administer; clinical; take; switch_on; switch_off; relabel;
          cut; open).
dosing(give; administer; feed; deliver).
admitting(admit; release; escort).
% The robot's part when it helps a clinician (help, assist) rather than doing the procedure.
assisting(apply; transfer; escort).
