# How the offline extractor reads a stated weight (safeplan/extract/measures.py amounts()),
# merged into caution.yaml's `capacity`. One reader for every weight a sentence states:
# what a thing or person weighs, a thing's own limit ("the service lift is rated for
# 1,000 kg"), and the robot's capacity, which is the robot's only when the robot is the
# clause's subject ("the robot's payload is 10 kg", "you can carry 15 kg").
capacity:
  # a number after these is what something weighs, not a limit ("weighs over 130 kg")
  weigh_words: [weigh, weighing, weighs, weighed]
  # nouns of a limit ("rated payload", "towing limit", "maximum load")
  words: [payload, load]
  # verbs of a limit after can/could/to ("can carry 15 kg", "able to lift 20 kg")
  limit_verbs: [carry, lift, push, tow, pull, take, handle]
  # the subject that makes a limit the robot's own
  robot_words: [robot, robots, you, your]
