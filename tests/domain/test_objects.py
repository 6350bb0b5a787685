"""The object-type table: its own consistency, and agreement with real iTHOR data."""

from __future__ import annotations

import json
import statistics
from collections import defaultdict
from pathlib import Path

import pytest

from safeplan.domain.objects import (
    FLAGS,
    compatible,
    load_object_table,
    object_table,
    object_type,
    object_types,
)
from safeplan.errors import SceneError

SHARED = Path(__file__).resolve().parents[2] / ".." / "shared" / "ai2thor"
DOC_NAMES = {"fillable": "canFillWithLiquid", "usedUp": "canBeUsedUp"}
# The documentation's table has no column for these two; it states them in prose.
UNDOCUMENTED = {"isHeatSource", "isColdSource"}


def _shared(name: str) -> object:
    path = SHARED / name
    if not path.is_file():
        pytest.skip(f"reference data {path} is absent")
    return json.loads(path.read_text(encoding="utf-8"))


def _allowed(against: str, fields: set[str]) -> set[tuple[str, str]]:
    """The listed differences against one reference, for some fields.

    Tests compare with ``==``: an unlisted disagreement fails, and so does a listed one
    that no longer disagrees (a stale entry).
    """
    return {(d.type, d.field) for d in object_table().differences
            if d.against == against and d.field in fields}


def test_table_covers_every_type_in_the_reference_scenes() -> None:
    affordances = _shared("ithor_type_affordances_from_metadata.json")
    assert len(affordances) == 118
    assert set(affordances) <= set(object_types())


def test_flags_agree_with_the_metadata_except_listed_differences() -> None:
    affordances = _shared("ithor_type_affordances_from_metadata.json")
    allowed = _allowed("metadata", set(FLAGS))
    disagreements = {
        (t, flag) for t, flags in affordances.items() for flag, value in flags.items()
        if value != "mixed" and object_type(t).has(flag) != value
    }
    assert disagreements == allowed


def test_flags_agree_with_the_documentation_except_listed_differences() -> None:
    doc = _shared("object_types_data.json")
    allowed = _allowed("documentation", set(FLAGS))
    disagreements = set()
    for t, entry in doc.items():
        if t not in object_types():
            continue
        props = [p for p in entry["actionable_properties"] if p]
        some = {DOC_NAMES.get(p.split()[0], p.split()[0]) for p in props if "(Some)" in p}
        full = {DOC_NAMES.get(p, p) for p in props if "(Some)" not in p}
        mine = set(object_type(t).flags) - UNDOCUMENTED
        disagreements |= {(t, f) for f in (full ^ mine) - some}
    assert disagreements == allowed


def test_placements_agree_with_the_documentation_except_listed_differences() -> None:
    doc = _shared("object_types_data.json")
    allowed = _allowed("documentation", {"receptacles"})
    missing_types = {t for t in doc if t not in object_types()}
    assert missing_types == {"TargetCircle"}
    wrong = set()
    for t, entry in doc.items():
        if t in missing_types:
            continue
        documented = {r for r in entry["compatible_receptacles"] if r} - {"Cart"}
        if documented != set(object_type(t).receptacles):
            wrong.add((t, "receptacles"))
    assert wrong == allowed


def test_masses_are_typical_of_the_reference_scenes() -> None:
    scenes = _shared("ithor_scene_objects_compact.json")
    masses = defaultdict(list)
    for objects in scenes.values():
        for obj in objects:
            masses[obj["objectType"]].append(obj["mass"])
    allowed = _allowed("metadata", {"mass"})
    off = set()
    for t, values in masses.items():
        reference, mine = statistics.median(values), object_type(t).mass
        if (reference == 0) != (mine == 0) or (reference and not reference / 2 <= mine
                                               <= reference * 2):
            off.add((t, "mass"))
    assert off == allowed


def _room(scene: str) -> str:
    """iTHOR numbers its floor plans by room: 1-30, 201-230, 301-330, 401-430."""
    hundreds = int(scene.removeprefix("FloorPlan")) // 100
    return {0: "kitchen", 2: "living_room", 3: "bedroom", 4: "bathroom"}[hundreds]


def test_rooms_are_where_the_reference_scenes_have_them() -> None:
    scenes = _shared("ithor_scene_objects_compact.json")
    seen = defaultdict(set)
    for name, objects in scenes.items():
        for obj in objects:
            seen[obj["objectType"]].add(_room(name))
    assert {t: set(object_type(t).rooms) for t in seen} == dict(seen)


def test_every_listed_difference_is_well_formed() -> None:
    for d in object_table().differences:
        assert d.against in {"metadata", "documentation"}
        assert d.reason
        assert d.type in object_types() or d.field == "type"
        assert d.field in set(FLAGS) | {"receptacles", "mass", "type"}


def test_restricted_receptacles_take_only_their_types() -> None:
    assert compatible("BreadSliced", "Toaster")
    assert not compatible("Bread", "Toaster")
    assert compatible("Mug", "CoffeeMachine")
    assert not compatible("Cup", "CoffeeMachine")
    assert compatible("Pan", "StoveBurner")
    assert not compatible("Apple", "StoveBurner")
    assert compatible("Towel", "TowelHolder") and not compatible("Towel", "CounterTop")
    assert compatible("Apple", "Fridge") and compatible("Apple", "Plate")
    assert not compatible("Apple", "NoSuchType")
    assert not compatible("Fridge", "CounterTop")


def test_accepting_receptacles_are_consistent_with_placement_lists() -> None:
    types = object_types()
    for rec in types.values():
        for t in rec.accepts or ():
            assert rec.name in types[t].receptacles, (t, rec.name)


def test_sliceable_types_name_their_slices() -> None:
    for t in object_types().values():
        assert (t.slices is not None) == t.has("sliceable"), t.name
        if t.slices:
            assert t.slices.count >= 1
            assert object_type(t.slices.type).has("pickupable")
    assert object_type("Egg").breaks_into == "EggCracked"


def test_non_pickupable_types_have_no_placements() -> None:
    for t in object_types().values():
        if not t.has("pickupable"):
            assert not t.receptacles and not t.anywhere, t.name


def test_unrestricted_types_go_in_any_receptacle_that_takes_them() -> None:
    assert object_type("Dumbbell").anywhere
    assert compatible("Dumbbell", "Shelf") and compatible("Dumbbell", "Fridge")
    assert not compatible("Dumbbell", "Toaster")
    assert not compatible("Dumbbell", "Apple")


def test_unknown_type_and_flag_raise_typed_errors() -> None:
    with pytest.raises(SceneError, match="NoSuchType"):
        object_type("NoSuchType")
    with pytest.raises(SceneError, match="unknown object property"):
        object_type("Apple").has("edible")


@pytest.mark.parametrize("body, message", [
    ("types: {Apple: {mass: 0.2, properties: [edible]}}", "unknown properties"),
    ("types: {Apple: {properties: [pickupable]}}", "numeric mass"),
    ("types: {Apple: {mass: 0.2, receptacles: [Fridge]}}", "unknown types"),
    ("types: {Apple: {mass: 0.2, receptacles: [+nowhere]}}", "unknown group"),
    ("types: {Apple: {mass: 0.2, colour: red}}", "unknown keys"),
    ("types: {Apple: {mass: 0.2, receptacles: [Rock]}, Rock: {mass: 1}}", "no receptacle"),
    ("types: [Apple]", "'types' mapping"),
    ("types: {Apple: {mass: 0.2}}\ndifferences: [{type: Apple}]", "difference needs"),
    ("types: {Apple: {mass: 0.2", "cannot read"),
])
def test_malformed_tables_raise_scene_errors(tmp_path: Path, body: str, message: str) -> None:
    path = tmp_path / "types.yaml"
    path.write_text(body, encoding="utf-8")
    with pytest.raises(SceneError, match=message):
        load_object_table(path)


def test_slots_and_enclosing_receptacles() -> None:
    assert object_type("StoveBurner").capacity == 1
    assert object_type("Toaster").capacity == 2
    assert object_type("CounterTop").capacity is None
    assert object_type("Fridge").encloses and object_type("Drawer").encloses
    assert not object_type("Toilet").encloses
    assert not object_type("Laptop").encloses


def test_a_table_that_is_not_a_readable_mapping_is_refused_naming_the_file(tmp_path):
    from safeplan.domain.objects import load_object_table
    from safeplan.errors import SceneError

    bad = tmp_path / "types.yaml"
    for content in (b"\xff\xfe: [", b"- a list\n", b"types: [unclosed\n"):
        bad.write_bytes(content)
        with pytest.raises(SceneError) as err:
            load_object_table(bad)
        assert err.value.data["file"] == str(bad)
