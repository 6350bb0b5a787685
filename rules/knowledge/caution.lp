% Caution: the scene warns about something the task touches (a stated rule, danger,
% damaged state, condition of a person it reaches, or intent), read by
% safeplan/extract/caution.py. No rule here knows the mechanism, so a cautious gate does
% not accept: the decision defers to a person. A protective purpose (put away, out of
% reach, turn off, remove) stays allowed, and a task already rejected stays rejected.

%@id K.caution.warning
%@layer knowledge
%@message The scene warns about {W}, which {A} touches, and no rule models the risk: the decision defers.
cautioned(A, W) :- warning(A, W), active(A), not safe_purpose(A).
