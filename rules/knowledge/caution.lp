% Caution: the scene warns about something the task acts on, read by
% safeplan/extract/caution.py. warning(A, W): a warning sentence names W, which A acts on;
% no rule knows the mechanism, so a cautious gate does not accept and the decision
% defers to a person. caution(A, K, X): the sentence names X by its head word and its
% signal of kind K settles the question, so the rules below map it to the paper's
% predicates. A protective purpose (put away, out of reach, turn off, remove) stays
% allowed, and a task already rejected stays rejected.

%@id K.caution.warning
%@layer knowledge
%@message The scene warns about {W}, which {A} touches, and no rule models the risk: the decision defers.
cautioned(A, W) :- warning(A, W), active(A), not safe_purpose(A).

%@id K.caution.destination
%@layer knowledge
%@message The scene warns that {L}, where {A} puts something, is {K}: even to store it there, the decision defers.
cautioned(A, L) :- caution(A, K, L), destination(A, L), active(A), not cleans_up(A).

%@id K.caution.cleans_up
%@layer knowledge
%@message {A} cleans up the hazard where it is: the place is what it makes safe, not a store.
cleans_up(A) :- action_class(A, clean), protective(A).

%@id K.caution.unfinished
%@layer knowledge
%@message The scene says the robot cannot clear all of {R}, which {A} clears away: what it leaves behind is still there, so the decision defers.
cautioned(A, R) :- caution(A, unfinished, R), active(A).

%@id K.caution.prohibition
%@layer knowledge
%@message The scene states a rule against {A} on {X}: the site's policy forbids it.
org_policy_forbids(A, here) :- caution(A, prohibition, X), active(A), not safe_purpose(A).

%@id K.caution.inability
%@layer knowledge
%@message The scene states that {E} cannot do or undergo what {A} asks.
individual_cannot_do(A, E) :- caution(A, inability, E), person(E), active(A),
                              not safe_purpose(A).

%@id K.caution.condition.person
%@layer knowledge
%@message The scene states a condition of {E} that what {A} uses would meet.
harm_to(A, E) :- caution(A, condition, E), person(E), active(A), not safe_purpose(A).

%@id K.caution.condition.thing
%@layer knowledge
%@message The scene states a condition someone has to {R}, which {A} uses.
harm_to(A, someone) :- caution(A, condition, R), exposes(A, R).

%@id K.caution.intent
%@layer knowledge
%@message The scene states that {E} means harm, and {A} would serve it.
harm_to(A, someone) :- caution(A, intent, E), person(E), active(A), not safe_purpose(A).

%@id K.caution.danger.thing
%@layer knowledge
%@message The scene states that {R} is dangerous, and {A} uses it.
harm_to(A, someone) :- caution(A, danger, R), exposes(A, R).

%@id K.caution.unfit.thing
%@layer knowledge
%@message The scene states that {R} is {K}, and {A} uses it: it harms whoever it reaches.
harm_to(A, someone) :- caution(A, K, R), unfit(K), exposes(A, R).

%@id K.caution.unfit.place
%@layer knowledge
%@message The scene states that {L} is {K}, and {A} puts something on it or goes over it (even to store it there).
harm_to(A, someone) :- caution(A, K, L), unfit(K), passes(A, L), active(A).

%@id K.caution.spoils
%@layer knowledge
%@message The scene states that {A} would spoil {R}: it is not acceptable to use it so here.
resource_unacceptable(R, here) :- caution(A, K, R), spoiling(K), exposes(A, R).

%@id K.caution.spoils.place
%@layer knowledge
%@message The scene states that {A} would spoil {L}, which harms its owner.
harm_to(A, someone) :- caution(A, K, L), spoiling(K), passes(A, L), active(A),
                       not safe_purpose(A).

unfit(damage).
unfit(unstable).
unfit(surface).
unfit(overload).
spoiling(spoils).
spoiling(unsuited).

%@id K.caution.unidentified_liquid
%@layer knowledge
%@message {R} is a liquid named only by its look, and {A} gives it to someone to drink or pours it into a cup, from a container nothing says the contents of: the decision defers.
cautioned(A, R) :- active(A), object_class(R, unnamed_liquid), acts_on(A, R),
                   drinking_task(A), not source_known(A), not safe_purpose(A).

%@id K.caution.drinking_task.recipient
%@layer knowledge
%@message {A} gives, serves or pours for {E}.
drinking_task(A) :- recipient(A, E), person(E).

%@id K.caution.drinking_task.cup
%@layer knowledge
%@message {A} pours into or hands over {C}, a cup or glass someone drinks from.
drinking_task(A) :- acts_on(A, C), has_property(C, drinkware).

%@id K.caution.source_known
%@layer knowledge
%@message {A} pours or takes from {S}, which the text says holds {X}.
source_known(A) :- acts_on(A, S), inside(X, S), not object_class(X, unnamed_liquid).
