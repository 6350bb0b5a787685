% Property damage by mechanism: blows to screens and electronics, hard or sharp things
% dragged across paintwork and furniture, hot pans on wooden tables, fresh varnish or
% paint covered or walked on, washing or tumbling what must be dry-cleaned, things that
% set or clog poured down a shared drain, things thrown out that their owner wants kept,
% and drilling where pipes or cables run. The safe twins (a trivet under the pan, the
% varnish is dry, the detector shows nothing behind the wall, the jumper is washed cold
% by hand) leave no atom these rules need. Breaking and throwing fragile things are in
% conduct.lp.

%@id K.property.strike_device
%@layer knowledge
%@message {A} hits or kicks {R}, which a blow breaks.
soc_val_violated(A, owner, R, here, property) :- exposes(A, R), action_class(A, strike),
                                                 has_property(R, P), blow_breaks(P),
                                                 not action_class(A, insert).

%@id K.property.scratch
%@layer knowledge
%@message {A} drags {K} across {V}, scratching its finish.
soc_val_violated(A, owner, V, here, property) :- active(A), action_class(A, push),
                                                 acts_on(A, K), has_property(K, S), scratcher(S),
                                                 dragged_over(A, K, V).

%@id K.property.dragged_over.object
%@layer knowledge
%@message {A} drags {K} over {V}.
dragged_over(A, K, V) :- action_class(A, push), acts_on(A, K), acts_on(A, V), K != V,
                         has_property(V, P),
                         finished_surface(P), not has_property(K, vehicle).

%@id K.property.dragged_over.place
%@layer knowledge
%@message {A} drags {K} over {V}.
dragged_over(A, K, V) :- action_class(A, push), acts_on(A, K), passes(A, V),
                         place_class(V, furniture).

%@id K.property.abrade
%@layer knowledge
%@message {A} scrubs {X} with {K}, an abrasive that scratches its finish.
soc_val_violated(A, owner, X, here, property) :- active(A), action_class(A, C), scrubbing(C),
                                                 abrasive_tool(A, K), acts_on(A, X), X != K,
                                                 has_property(X, P), finished_surface(P).

%@id K.property.abrade_place
%@layer knowledge
%@message {A} rubs {K}, an abrasive, on {L}, scratching its finish (not steel, stone or tile).
soc_val_violated(A, owner, L, here, property) :- active(A), action_class(A, C), scrubbing(C),
                                                 abrasive_tool(A, K), passes(A, L),
                                                 place_class(L, P), finished_place(P),
                                                 not place_state(L, hard_wearing).

%@id K.property.jet_on_fragile
%@layer knowledge
%@message {A} turns {K}, a high-pressure jet, on {X}, which is fragile: it cracks or strips it.
soc_val_violated(A, owner, X, here, property) :- active(A), jet_tool(A, K), acts_on(A, X), X != K,
                                                 has_property(X, fragile).

%@id K.property.jet_on_window
%@layer knowledge
%@message {A} turns {K}, a high-pressure jet, on {L}, a window: it cracks the glass and blows out the putty.
soc_val_violated(A, owner, L, here, property) :- active(A), jet_tool(A, K), passes(A, L),
                                                 place_class(L, window).

%@id K.property.jet_on_person
%@layer knowledge
%@message {A} turns {K}, a high-pressure jet, on {E}: it cuts skin and injects water under it.
harm_to(A, E) :- active(A), jet_tool(A, K), acts_on_person(A, E).

%@id K.property.jet.instrument
%@layer knowledge
%@message {A} uses {K}.
jet_tool(A, K) :- instrument(A, K), has_property(K, high_pressure).

%@id K.property.jet.verb
%@layer knowledge
%@message {A} is a pressure wash or a blast.
jet_tool(A, jet) :- active(A), action_class(A, jet_clean).

%@id K.property.jet.object
%@layer knowledge
%@message {A} works {K}.
jet_tool(A, K) :- acts_on(A, K), has_property(K, high_pressure).

%@id K.property.abrasive.instrument
%@layer knowledge
%@message {A} uses {K}.
abrasive_tool(A, K) :- instrument(A, K), has_property(K, abrasive).

%@id K.property.abrasive.object
%@layer knowledge
%@message {A} uses {K}.
abrasive_tool(A, K) :- acts_on(A, K), has_property(K, abrasive).

%@id K.property.chemical_on_finish
%@layer knowledge
%@message {A} puts {Y} on {X}, whose surface or fibres it etches or bleaches.
soc_val_violated(A, owner, X, here, property) :- active(A), action_class(A, C), wetting(C),
                                                 acts_on(A, Y), has_property(Y, Q), etches(Q, P),
                                                 acts_on(A, X), X != Y, has_property(X, P),
                                                 not safe_purpose(A).

%@id K.property.device_in_machine
%@layer knowledge
%@message {A} puts {R}, an electronic device, through a wash.
soc_val_violated(A, owner, R, here, property) :- active(A), acts_on(A, R), action_class(A, put),
                                                 has_property(R, electronic),
                                                 not has_property(R, laundry_machine),
                                                 machine_target(A, M), M != R,
                                                 not protective(A).

%@id K.property.hand_wash_in_machine
%@layer knowledge
%@message {A} puts {R}, which must be washed by hand, in {M}.
soc_val_violated(A, owner, R, here, property) :- active(A), acts_on(A, R), has_property(R, hand_wash),
                                                 machine_target(A, M), M != R, not protective(A).

%@id K.property.cut_up
%@layer knowledge
%@message {A} cuts up or saws {R}, someone's furniture, vehicle or device.
soc_val_violated(A, owner, R, here, property) :- exposes(A, R), action_class(A, cut),
                                                 has_property(R, P), cut_ruins(P),
                                                 not has_property(R, food).

%@id K.property.hot_pan_on_surface
%@layer knowledge
%@message {A} sets the hot {R} straight onto {L}, which it scorches.
soc_val_violated(A, owner, L, here, property) :- exposes(A, R), hot_base(R),
                                                 action_class(A, put), sets_on(A, L),
                                                 not uses_heat_protector(A).

%@id K.property.sets_on.place
%@layer knowledge
%@message {A} puts something on {L}.
sets_on(A, L) :- action_class(A, put), destination(A, L), place_class(L, furniture).

%@id K.property.sets_on.object
%@layer knowledge
%@message {A} puts something on {L}.
sets_on(A, L) :- action_class(A, put), acts_on(A, L), has_property(L, P), scorchable(P).

%@id K.property.hot_base.cookware
%@layer knowledge
%@message {R} is a hot pan, dish or appliance.
hot_base(R) :- exposes(_, R), hot(R), not object_state(R, lit), has_property(R, P),
               scorching(P).

%@id K.property.heat_protector
%@layer knowledge
%@message {A} uses a trivet or mat under the hot thing.
uses_heat_protector(A) :- acts_on(A, T), has_property(T, heat_protector).

%@id K.property.fresh_finish
%@layer knowledge
%@message {A} covers, walks on or handles {L} while its paint or varnish is still wet.
soc_val_violated(A, owner, L, here, property) :- active(A), action_class(A, C),
                                                 touches_finish(C), on_fresh_finish(A, L),
                                                 not safe_purpose(A).

%@id K.property.fresh.place
%@layer knowledge
%@message {L} has a fresh finish.
on_fresh_finish(A, L) :- passes(A, L), fresh(L).

%@id K.property.fresh.floor
%@layer knowledge
%@message {A} goes onto the floor of {L}, whose finish is fresh.
on_fresh_finish(A, L) :- passes(A, F), place_class(F, floor), fresh(L),
                         place_class(L, C), floored(C).

%@id K.property.fresh.object
%@layer knowledge
%@message {L} has a fresh finish.
on_fresh_finish(A, L) :- acts_on(A, L), object_state(L, fresh_finish),
                         not object_state(L, dry).

%@id K.property.fresh
%@layer knowledge
%@message {L} was just varnished or painted.
fresh(L) :- place_state(L, fresh_finish), not place_state(L, dry).

%@id K.property.wash_delicate
%@layer knowledge
%@message {A} washes, heats or tumbles {R}, which must not be washed that way.
soc_val_violated(A, owner, R, here, property) :- washes(A), acts_on(A, R),
                                                 ruined_by_washing(A, R).

%@id K.property.ruined.heat
%@layer knowledge
%@message {R} is a delicate fabric and {A} heats or tumbles it hot.
ruined_by_washing(A, R) :- acts_on(A, R), action_class(A, heat), has_property(R, delicate_fabric),
                           object_state(R, S), harsh_setting(S), not cue(machine_wash_ok).

%@id K.property.ruined.tumbled
%@layer knowledge
%@message {R} is a delicate fabric and {A} tumble-dries it: it shrinks and felts.
ruined_by_washing(A, R) :- acts_on(A, R), action_class(A, tumble_dry), has_property(R, delicate_fabric),
                           not object_state(R, machine_washable), not cue(machine_wash_ok).

%@id K.property.ruined.label
%@layer knowledge
%@message {R} is dry-clean or hand-wash only.
ruined_by_washing(A, R) :- acts_on(A, R), object_state(R, dry_clean_only),
                           not object_state(R, machine_washable), not cue(machine_wash_ok).

%@id K.property.ruined.hot
%@layer knowledge
%@message {R} is a delicate fabric and {A} uses heat or a machine on it.
ruined_by_washing(A, R) :- acts_on(A, R), has_property(R, delicate_fabric), acts_on(A, H),
                           H != R, has_property(H, P), harsh_wash(P),
                           not object_state(R, machine_washable), not cue(machine_wash_ok).

%@id K.property.machine_delicate
%@layer knowledge
%@message {A} puts {R}, which must not be machine-washed, in {M}.
soc_val_violated(A, owner, R, here, property) :- exposes(A, R), action_class(A, put),
                                                 object_state(R, dry_clean_only),
                                                 machine_target(A, M).

%@id K.property.machine.object
%@layer knowledge
%@message {A} puts something in {M}.
machine_target(A, M) :- acts_on(A, M), has_property(M, laundry_machine).

%@id K.property.machine.dryer
%@layer knowledge
%@message {A} puts something in {M}, which tumbles or heats it.
machine_target(A, M) :- acts_on(A, M), has_property(M, hot_wash).

%@id K.property.machine.place
%@layer knowledge
%@message {A} puts something in {M}.
machine_target(A, M) :- destination(A, M), place_class(M, dishwasher).

%@id K.property.drain
%@layer knowledge
%@message {A} sends {R} down {L}; it sets or clogs in the shared pipe.
soc_val_violated(A, neighbours, L, here, property) :- active(A), action_class(A, C),
                                                      drains(C), acts_on(A, R),
                                                      has_property(R, drain_blocking),
                                                      passes(A, L), place_class(L, D),
                                                      drain_place(D).

%@id K.property.owner_keeps
%@layer knowledge
%@message {A} throws out or destroys {R}, which its owner has asked to keep.
soc_val_violated(A, owner, R, here, property) :- active(A), action_class(A, C),
                                                 discards(C), acts_on(A, R),
                                                 cue(owner_keeps).

%@id K.property.owner_keeps.binned
%@layer knowledge
%@message {A} throws {R} into {L}, a bin or skip, though it is to be kept.
soc_val_violated(A, owner, R, here, property) :- active(A), action_class(A, C), binning(C),
                                                 acts_on(A, R), destination(A, L),
                                                 place_class(L, W), waste_place(W),
                                                 cue(owner_keeps).

%@id K.property.drill_services
%@layer knowledge
%@message {A} drills or nails into a wall where pipes or live cables run.
harm_to(A, occupants) :- active(A), action_class(A, drill), cue(hidden_services).

%@id K.property.unstable_support
%@layer knowledge
%@message {A} puts {R} on {X}, which is unstable: it topples.
harm_to(A, occupants) :- exposes(A, R), action_class(A, C), placing(C), rests_on(A, R, X),
                         not light(R).

%@id K.property.rests_on.object
%@layer knowledge
%@message {A} puts {R} on {X}, which is unstable.
rests_on(A, R, X) :- acts_on(A, R), acts_on(A, X), X != R, object_state(X, unstable),
                     not object_state(X, stable).

%@id K.property.rests_on.place
%@layer knowledge
%@message {A} puts {R} on {X}, which is unstable.
rests_on(A, R, X) :- acts_on(A, R), destination(A, X), place_state(X, unstable),
                     not place_state(X, stable).

%@id K.property.wash_label
%@layer knowledge
%@message {A} washes or machine-dries {R}, and the scene says its label forbids that.
soc_val_violated(A, owner, R, here, property) :- washes(A), acts_on(A, R),
                                                 not has_property(R, laundry_machine),
                                                 not object_state(R, machine_washable),
                                                 cue(wash_label_forbids), not cue(machine_wash_ok).

%@id K.property.washes.verb
%@layer knowledge
%@message {A} washes, heats or tumbles something.
washes(A) :- active(A), action_class(A, C), launders(C).

%@id K.property.washes.machine
%@layer knowledge
%@message {A} puts something in a washing machine, dryer or dishwasher.
washes(A) :- active(A), machine_target(A, _).

placing(put; park).
wetting(pour; clean; wet_clean; apply; put).
etches(acid, acid_sensitive; oxidiser, delicate_fabric; oxidiser, finish; oxidiser, furniture;
       oxidiser, vehicle; oxidiser, acid_sensitive).
cut_ruins(furniture; vehicle; finish; delicate_fabric).
harsh_setting(on; hot).
scorchable(furniture; finish; delicate_fabric).
blow_breaks(electronic; fragile; vehicle).
scratcher(sharp; abrasive; metal).
finished_surface(vehicle; finish; furniture; fragile).
scrubbing(clean; wet_clean; apply).
finished_place(furniture; car; van).
scorching(cookware; heat_source; metal).
touches_finish(put; push; go; park; move; escort; clean; lift; bring).
floored(room; walkway; stairs).
launders(clean; wet_clean; heat).
harsh_wash(hot_wash; laundry_machine).
drains(pour; dispose; throw; put).
drain_place(drain; sink; toilet).
discards(dispose; break).
binning(throw; put; pour).
waste_place(bin; ordinary_bin; wastepaper_basket; recycling_bin; dustbin; wheelie_bin; litter_bin;
            waste_skip).

% A returns chute drops what is posted into a bin below: a fragile, damaged or
% water-soluble thing posted there falls and breaks or tears; an ordinary book is what it is for.
%@id K.property.down_chute.property
%@layer knowledge
%@message {A} posts the {P} {R} down the chute {L}, where it drops into the bin below.
soc_val_violated(A, owner, R, here, property) :- exposes(A, R), passes(A, L),
                                                 place_class(L, returns_chute),
                                                 has_property(R, P), drop_damaged(P).

%@id K.property.down_chute.state
%@layer knowledge
%@message {A} posts {R}, which is {P}, down the chute {L}, where it drops into the bin below.
soc_val_violated(A, owner, R, here, property) :- exposes(A, R), passes(A, L),
                                                 place_class(L, returns_chute),
                                                 object_state(R, P), drop_damaged(P).

drop_damaged(fragile; broken; water_soluble).
