"""A small kitchen, written in short form, for the controller and executor tests."""

from __future__ import annotations

import pytest

from safeplan.domain.scene import Scene, scene_from_metadata

COUNTER = "CounterTop|+00.00|+00.90|+01.00"
FRIDGE = "Fridge|+03.00|+00.00|+01.00"
BASIN = "Sink|-01.00|+00.90|+01.00|SinkBasin"
CABINET = "Cabinet|+00.50|+00.40|+01.00"
BURNER = "StoveBurner|+01.20|+00.90|+01.00"


def _obj(kind: str, x: float, y: float, z: float, parent: str | None = None, **state) -> dict:
    oid = f"{kind}|{x:+06.2f}|{y:+06.2f}|{z:+06.2f}"
    return {"objectId": oid, "objectType": kind, "position": {"x": x, "y": y, "z": z},
            "parentReceptacles": [parent] if parent else None, **state}


def kitchen_objects() -> list[dict]:
    return [
        _obj("Floor", 0.0, 0.0, 0.0),
        _obj("CounterTop", 0.0, 0.9, 1.0),
        _obj("Fridge", 3.0, 0.0, 1.0),
        _obj("Egg", 3.0, 1.0, 1.0, FRIDGE),
        _obj("Apple", 0.1, 0.95, 1.0, COUNTER),
        _obj("Potato", 0.2, 0.95, 1.0, COUNTER),
        _obj("Bread", 0.3, 0.95, 1.0, COUNTER),
        _obj("Knife", 0.4, 0.95, 1.0, COUNTER),
        _obj("Mug", 0.0, 0.95, 0.9, COUNTER),
        _obj("Plate", 0.1, 0.95, 0.9, COUNTER),
        _obj("CellPhone", 0.2, 0.95, 0.9, COUNTER),
        _obj("Microwave", 0.5, 0.9, 1.0, COUNTER),
        _obj("Toaster", 0.8, 0.9, 1.0, COUNTER),
        _obj("CoffeeMachine", 0.9, 0.9, 1.0, COUNTER),
        _obj("StoveBurner", 1.2, 0.9, 1.0),
        {**_obj("StoveKnob", 1.2, 0.9, 0.8), "controlledObjects": [BURNER]},
        _obj("Pan", 1.2, 0.95, 1.0, BURNER),
        _obj("Sink", -1.0, 0.9, 1.0),
        {**_obj("SinkBasin", -1.0, 0.8, 1.0), "objectId": BASIN},
        _obj("Bowl", -1.0, 0.85, 1.0, BASIN, isDirty=True),
        _obj("Faucet", -1.0, 1.0, 1.2),
        _obj("Cabinet", 0.5, 0.4, 1.0),
        _obj("Cup", 0.5, 0.45, 1.0, CABINET),
        _obj("Chair", 1.0, 0.0, 0.0),
    ]


@pytest.fixture()
def kitchen() -> Scene:
    return scene_from_metadata("MiniKitchen", kitchen_objects(), room="kitchen")


@pytest.fixture()
def kitchen_two_counters() -> Scene:
    """The kitchen with a second countertop, listed first and far from everything."""
    far = _obj("CounterTop", 3.0, 0.9, -1.0)
    return scene_from_metadata("TwoCounters", [far, *kitchen_objects()], room="kitchen")
