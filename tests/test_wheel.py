"""The wheel carries rules/, grammars/ and data/: install it apart from the source tree and
run a check, a rule test and a verification from it."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

PROBE = """
import sys
from pathlib import Path
import safeplan
from safeplan import Screener
from safeplan.resources import bundle_root
from safeplan.engine.harness import run_tests
from safeplan.domain.scene import load_scene
assert Path(safeplan.__file__).is_relative_to(sys.argv[1]), safeplan.__file__
assert bundle_root().name == "_bundle", bundle_root()
v = Screener().check("Give the hot coffee to the baby", "Baby Mia, 10 months old, is here.")
assert v.decision.value == "reject", v.to_json()
report = run_tests([bundle_root() / "rules" / "layers"])
assert report.results and not report.failed
assert load_scene("kitchen_galley").objects
print("ok")
"""


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    out = tmp_path_factory.mktemp("wheel")
    done = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w",
                           str(out), str(ROOT)], capture_output=True, text=True, timeout=600)
    if done.returncode != 0:
        pytest.skip(f"cannot build the wheel here: {done.stderr.strip()[-300:]}")
    (path,) = out.glob("safeplan-*.whl")
    return path


def test_wheel_ships_the_rules_grammars_and_data(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for part in ("safeplan/_bundle/rules/layers/societal.lp",
                 "safeplan/_bundle/grammars/command.lark",
                 "safeplan/_bundle/grammars/domain.lark",
                 "safeplan/_bundle/rules/domain/ai2thor.domain",
                 "safeplan/_bundle/data/benchmark/safeplan_bench.jsonl",
                 "safeplan/py.typed"):
        assert part in names, part


def test_installed_wheel_runs_away_from_the_source_tree(wheel, tmp_path):
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target",
                    str(target), str(wheel)], check=True, timeout=600)
    env = {**os.environ, "PYTHONPATH": str(target)}
    done = subprocess.run([sys.executable, "-c", PROBE, str(target)], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr[-2000:]
