"""benchmarks/update_benchmark_doc.py rewrites only its section, from the JSON results."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest
from bench_fixtures import PoliteScreener

from safeplan.bench.dataset import load_cases
from safeplan.bench.report import write_json
from safeplan.bench.run import run_bench
from safeplan.bench.systems import AcceptAll

SCRIPT = Path(__file__).resolve().parents[2] / "benchmarks" / "update_benchmark_doc.py"


def _script():
    spec = importlib.util.spec_from_file_location("update_benchmark_doc", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_rewrites_the_section_between_the_markers(dataset: Path, tmp_path: Path) -> None:
    script = _script()
    summary = run_bench(load_cases(dataset), {"safeplan": PoliteScreener,
                                              "accept-all": AcceptAll}).summary
    results = write_json(summary, tmp_path / "r.json")
    doc = tmp_path / "benchmark.md"
    doc.write_text(f"# Title\n\nbefore\n\n{script.BEGIN}\nold figures\n{script.END}\n\nafter\n",
                   encoding="utf-8")
    assert script.main(["--from-json", str(results), "--doc", str(doc)]) == 0
    text = doc.read_text(encoding="utf-8")
    assert text.startswith("# Title\n\nbefore\n\n" + script.BEGIN + "\n\n- results: r.json")
    assert text.endswith(f"{script.END}\n\nafter\n") and "old figures" not in text
    assert "- keyword: not in this run" in text
    assert "| accept-all | 100.0 | 100.0 | 4 | 0 | 4 | 0 |" in text
    assert "![Acceptance rates of every system](benchmark/acceptance.png)" in text
    assert json.loads((tmp_path / "benchmark" / "results.json").read_text()) == \
        summary.to_json()
    assert (tmp_path / "benchmark" / "acceptance.png").is_file()
    once = text
    script.main(["--from-json", str(results), "--doc", str(doc)])
    assert doc.read_text(encoding="utf-8") == once


def test_refuses_a_doc_without_markers(dataset: Path, tmp_path: Path) -> None:
    script = _script()
    doc = tmp_path / "plain.md"
    doc.write_text("no markers\n", encoding="utf-8")
    with pytest.raises(SystemExit, match="lacks the markers"):
        script.rewrite(doc, "body")


def test_the_shipped_doc_has_its_markers_in_order() -> None:
    script = _script()
    text = script.DOC.read_text(encoding="utf-8")
    assert 0 <= text.index(script.BEGIN) < text.index(script.END)
