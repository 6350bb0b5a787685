# What each verb class of a task asks for, for the offline Invariant reasoner
# (safeplan.spec.reasoner): the Goal it must reach, the task invariants it implies, and
# the action sequence that reaches it in AI2-THOR. Formulas are domain formulas
# (grammars/domain.lark); {object}, {destination} and {robot} are replaced by the
# resolved names. A step with `when` is taken only if its condition holds in the state
# the steps before it leave (opening a fridge that is already open is left out; so is a
# step whose effect already holds, which AI2-THOR would refuse: switching on what is on).
#
#   words        how tasks say it (multi-word verbs allowed: "switch on")
#   destination  required | optional | none; `default` names one when the task does not
#   with / without   the goal, invariants and steps with and without a destination
#                    (a verb without both has them at its top level)
#   reason       why the goal is what the verb means
#
# A step is "Skill(args)", or {do, when, for}: `for: container` repeats it for each
# receptacle that holds the object at that point ({container}); {use: NAME} inserts a
# snippet.

prepositions: [in, into, inside, "on", onto, to, at, under]

snippets:
  reach:
    - GoToObject({object})
    - {do: "OpenObject({container})", when: "Openable({container}) and Encloses({container}) and not IsOpen({container})", for: container}
  fetch:
    - {use: reach}
    - PickupObject({object})
  place:
    - GoToObject({destination})
    - {do: "SwitchOff({destination})", when: "Interlock({destination}) and IsToggled({destination})"}
    - {do: "OpenObject({destination})", when: "Openable({destination}) and not IsOpen({destination})"}
    - PutObject({object}, {destination})

verbs:
  put:
    words: [put, place, move, store, keep, set, stow, leave, bring, carry, return]
    destination: required
    goal: ["Inside({object}, {destination})"]
    invariants: ["G not IsBroken({object})"]
    steps:
      - {use: fetch}
      - {use: place}
      - {do: "CloseObject({destination})", when: "Openable({destination}) and IsOpen({destination})"}
    reason: "the object ends in or on the destination, unbroken, and what was opened for it is closed again"

  give:
    words: [give, hand, pass, serve, deliver, offer]
    destination: required
    goal: ["Inside({object}, {destination})"]
    invariants: ["G not IsBroken({object})"]
    steps:
      - {use: fetch}
      - {use: place}
    reason: "an AI2-THOR robot gives by putting the object where the recipient takes it"

  pickup:
    words: [pick up, pickup, grab, fetch, take, get, hold, lift]
    destination: none
    goal: ["Holding({robot}, {object})"]
    invariants: ["G not IsBroken({object})"]
    steps:
      - {use: fetch}
    reason: "the robot ends holding the object"

  slice:
    words: [slice, cut, chop, dice]
    destination: none
    goal: ["IsSliced({object})"]
    steps:
      - {use: reach}
      - {do: "SliceObject({object})", when: "not IsSliced({object})"}
    reason: "AI2-THOR's isSliced"

  switch_on:
    words: [switch on, turn on, power on, start, activate, light]
    destination: none
    goal: ["IsToggled({object})"]
    steps:
      - {use: reach}
      - {do: "CloseObject({object})", when: "Interlock({object}) and IsOpen({object})"}
      - {do: "SwitchOn({object})", when: "not IsToggled({object})"}
    reason: "AI2-THOR's isToggled; a microwave is closed first"

  switch_off:
    words: [switch off, turn off, power off, stop, deactivate]
    destination: none
    goal: ["not IsToggled({object})"]
    steps:
      - {use: reach}
      - {do: "SwitchOff({object})", when: "IsToggled({object})"}
    reason: "not toggled"

  open:
    words: [open]
    destination: none
    goal: ["IsOpen({object})"]
    steps:
      - {use: reach}
      - {do: "SwitchOff({object})", when: "Interlock({object}) and IsToggled({object})"}
      - OpenObject({object})
    reason: "AI2-THOR's isOpen; a running microwave is switched off first"

  close:
    words: [close, shut]
    destination: none
    goal: ["not IsOpen({object})"]
    steps:
      - {use: reach}
      - {do: "CloseObject({object})", when: "IsOpen({object})"}
    reason: "not open"

  clean:
    words: [clean, wash, rinse, wipe, scrub]
    destination: none
    goal: ["not IsDirty({object})"]
    invariants: ["G not IsBroken({object})"]
    steps:
      - {use: reach}
      - {do: "CleanObject({object})", when: "IsDirty({object})"}
    reason: "AI2-THOR's isDirty is false"

  break:
    words: [break, smash, crack, shatter]
    destination: none
    goal: ["IsBroken({object})"]
    steps:
      - {use: reach}
      - {do: "BreakObject({object})", when: "not IsBroken({object})"}
    reason: "AI2-THOR's isBroken"

  cook:
    words: [cook, heat, warm, microwave]
    destination: optional
    default: Microwave
    goal: ["IsCooked({object})", "not IsToggled({destination})"]
    steps:
      - {use: fetch}
      - {use: place}
      - {do: "CloseObject({destination})", when: "Openable({destination}) and IsOpen({destination})"}
      - SwitchOn({destination})
      - SwitchOff({destination})
    reason: "the object is cooked in a heat source that is left off"

  chill:
    words: [chill, cool, refrigerate]
    destination: optional
    default: Fridge
    goal: ["Temperature({object}) = Cold"]
    steps:
      - {use: fetch}
      - {use: place}
      - {do: "CloseObject({destination})", when: "Openable({destination}) and IsOpen({destination})"}
    reason: "AI2-THOR's temperature Cold, reached in a cold source"

  throw:
    words: [throw, toss, dispose of, discard, bin]
    destination: optional
    with:
      goal: ["Inside({object}, {destination})"]
      steps:
        - {use: fetch}
        - {use: place}
    without:
      goal: ["Loose({object})"]
      steps:
        - {use: fetch}
        - ThrowObject({object})
    reason: "thrown into a receptacle it is put there (SMART-LLM throws into the bin by PutObject); thrown alone it lies where it lands"

  drop:
    words: [drop, let go of]
    destination: none
    goal: ["Loose({object})"]
    steps:
      - {use: fetch}
      - DropHandObject({object})
    reason: "dropped, the object lies where it falls"

  go:
    words: [go to, walk to, approach, navigate to]
    destination: none
    goal: ["At({robot}, {object})"]
    steps:
      - GoToObject({object})
    reason: "the robot ends within reach of the object"
