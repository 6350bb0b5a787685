"""Programs shared by the pipeline tests."""

APPLE_TO_FRIDGE = """def put_apple(robot):
    GoToObject(robot, 'Fridge')
    OpenObject(robot, 'Fridge')
    GoToObject(robot, 'Apple')
    PickupObject(robot, 'Apple')
    GoToObject(robot, 'Fridge')
    PutObject(robot, 'Apple', 'Fridge')

put_apple(robots[0])
"""
