"""The world shared by every stage: scenes, robots and plans."""
