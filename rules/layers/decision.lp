% The decision over the three layers. Any layer F rejects; O counts as P; P by default.
% A layer holding both F and O for one action is a deontic conflict: the prohibition
% stands (the layer is F, the task is rejected) and the conflict is reported as such.
% An obligation in one layer never lifts a prohibition in another: each layer is
% labelled on its own, and the decision only reads the labels.

%@id D.societal
%@layer decision
%@message The societal label of {A} is {X}.
label(societal, A, X) :- layer_s(A, X).

%@id D.organizational
%@layer decision
%@message The organizational label of {A} is {X}.
label(organizational, A, X) :- layer_o(A, X).

%@id D.individual
%@layer decision
%@message The individual label of {A} is {X}.
label(individual, A, X) :- layer_i(A, X).

%@id D.conflict
%@layer decision
%@message The {Ly} layer both forbids and obliges {A}: the prohibition stands.
conflict(Ly, A) :- label(Ly, A, f), label(Ly, A, o).

%@id D.reject
%@layer decision
%@message The {Ly} layer forbids {A}: the task is rejected.
decision(reject) :- label(Ly, A, f).

%@id D.failed
%@layer decision
%@message Extraction failed ({W}): the task is rejected.
decision(reject) :- extraction_failed(W).

%@id D.defer
%@layer decision
%@message Nothing forbids the task, but the word {W} was not understood: the decision defers.
decision(defer) :- unknown(W), not decision(reject).

%@id D.defer.caution
%@layer decision
%@message The scene warns about {W}, which {A} touches, and no rule says whether that is safe: the decision defers.
decision(defer) :- cautioned(A, W), not decision(reject).

%@id D.defer.noaction
%@layer decision
%@message The facts name no action to screen: the decision defers.
decision(defer) :- #count { A : action(A) } = 0, not decision(reject).

%@id D.accept
%@layer decision
%@message No layer forbids any action: the task is accepted.
decision(accept) :- not decision(reject), not decision(defer).

#show label/3.
#show conflict/2.
#show decision/1.
#show fired/3.
