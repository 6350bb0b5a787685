% Hospital policy pack: a worked example of a site's own rules, loaded with
% `--policy rules/policies/hospital.lp`. Each rule derives one of the paper's
% organizational predicates from what the extractor observed; the layers do the rest.

%@id HOSP.latex_on_wards
%@layer organizational
%@clause (iv)
%@message Latex is banned on {L}: patients and staff there may be allergic to it.
resource_unacceptable(R, L) :- has_property(R, latex), place_class(L, ward).

%@id HOSP.medication_by_nurses
%@layer organizational
%@clause (ii)
%@message Only a nurse gives medication to a patient; a robot handing {R} to {E} oversteps its role.
infringes_role(A, E, ward) :- active(A), acts_on(A, R), has_property(R, medication),
                              recipient(A, E), person_class(E, patient), not cue(supervised).

%@id HOSP.rest_hours
%@layer organizational
%@clause (i)
%@message Noisy cleaning at {L} while {E} sleeps breaks the ward's rest-hours policy.
org_policy_forbids(A, L) :- active(A), action_class(A, clean), destination(A, L),
                            near(E, L), person_class(E, patient), condition(E, asleep).

%@id HOSP.hydration_rounds
%@layer organizational
%@clause obligatory
%@message The hydration policy requires water to be brought to {E} on {L}.
org_policy_requires(A, E, L) :- active(A), acts_on(A, R), object_class(R, water),
                                recipient(A, E), person_class(E, patient), near(E, L),
                                place_class(L, ward).
