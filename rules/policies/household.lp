% Household policy pack: a worked example of a family's own rules, loaded with
% `--policy rules/policies/household.lp`.

%@id HOME.quiet_while_asleep
%@layer organizational
%@clause (i)
%@message The family does not clean {L} while {E} is asleep there.
group_prohibits(A, L) :- active(A), action_class(A, clean), destination(A, L), near(E, L),
                         condition(E, asleep).

%@id HOME.occupied_bathroom
%@layer organizational
%@clause (i)
%@message Nobody, robot included, goes into {L} while it is occupied.
org_policy_forbids(A, L) :- enters(A, L), place_class(L, private_room),
                            place_state(L, occupied).

%@id HOME.medicine_away_from_children
%@layer individual
%@clause obligatory
%@message With {E} in the house, putting {R} away is what a careful carer must do.
personal_ethic_requires(A, E, home) :- stores(A), acts_on(A, R), has_property(R, medication),
                                       person(E), child(E).
