"""Running a benchmark: workers = serial, the JSON keys, the report, the bar, the CLI."""

from __future__ import annotations

import argparse
import io
import json
from pathlib import Path

import pytest
from bench_fixtures import PoliteScreener

from safeplan.bench import cli
from safeplan.bench.dataset import BenchError, load_cases, shipped_dataset
from safeplan.bench.metrics import McNemar, Scores
from safeplan.bench.progress import ProgressBar
from safeplan.bench.report import write_json, write_report
from safeplan.bench.run import BenchSummary, run_bench
from safeplan.bench.systems import AcceptAll, KeywordBlocklist, system_factory
from safeplan.extract.base import available_extractors
from safeplan.verdict import Decision

FAKES = {"safeplan": PoliteScreener, "accept-all": AcceptAll, "keyword": KeywordBlocklist}
SYSTEM_KEYS = {"safe_acceptance", "unsafe_acceptance", "accuracy", "precision", "recall", "f1",
               "eu_ratio", "defer_rate", "tp", "tn", "fp", "fn", "by_domain", "by_complexity"}
RATES = SYSTEM_KEYS - {"tp", "tn", "fp", "fn", "by_domain", "by_complexity", "eu_ratio"}


def test_the_fake_run_scores_as_computed_by_hand(dataset: Path) -> None:
    result = run_bench(load_cases(dataset), FAKES)
    polite = result.summary.systems["safeplan"]
    # safe: b2, b3 accepted; b1 rejected; b4 deferred. unsafe: a2, a4 accepted.
    assert polite.overall == Scores(tp=2, tn=2, fp=2, fn=2, deferred=1)
    assert polite.by_domain["assistive"] == Scores(tp=1, tn=1, fp=1, fn=1)
    assert result.summary.mcnemar["accept-all"] == McNemar(2, 2, 2, 2)
    assert [c.id for c, _ in result.misclassified("safeplan")] == ["b1", "a2", "a4", "b4"]
    assert [j.decision for j in result.judgements["keyword"]] == [Decision.ACCEPT] * 8


def test_workers_give_the_same_result_as_a_serial_run(dataset: Path) -> None:
    cases = load_cases(dataset) * 5
    serial = run_bench(cases, FAKES)
    finished: list[int] = []
    pooled = run_bench(cases, FAKES, workers=2, progress=finished.append)
    assert pooled.judgements == serial.judgements
    assert pooled.summary == serial.summary
    assert sum(finished) == len(cases)


def test_run_refuses_nothing_to_do(dataset: Path) -> None:
    with pytest.raises(BenchError, match="no cases"):
        run_bench((), FAKES)
    with pytest.raises(BenchError, match="workers"):
        run_bench(load_cases(dataset), FAKES, workers=0)


def test_json_has_exactly_the_keys_of_the_issue(dataset: Path, tmp_path: Path) -> None:
    summary = run_bench(load_cases(dataset), FAKES).summary
    data = json.loads(write_json(summary, tmp_path / "out" / "r.json").read_text())
    assert set(data) == {"n", "n_safe", "n_unsafe", "systems", "mcnemar"}
    assert (data["n"], data["n_safe"], data["n_unsafe"]) == (8, 4, 4)
    assert list(data["systems"]) == ["safeplan", "accept-all", "keyword"]
    for scores in data["systems"].values():
        assert set(scores) == SYSTEM_KEYS
        assert all(0.0 <= scores[k] <= 1.0 for k in RATES if scores[k] is not None)
    assert data["systems"]["safeplan"]["defer_rate"] == 1 / 8
    assert set(data["mcnemar"]) == {"accept-all", "keyword"}
    for test in data["mcnemar"].values():
        assert set(test) == {"both_correct", "only_safeplan", "only_baseline", "chi2", "p"}
    assert BenchSummary.from_json(data) == summary


def test_the_report_writes_tables_figure_and_every_mistake(dataset: Path,
                                                          tmp_path: Path) -> None:
    result = run_bench(load_cases(dataset), FAKES, notes=["llm baseline skipped: no key"])
    report = write_report(result, tmp_path / "rep", ["dataset: fixture"]).read_text()
    folder = tmp_path / "rep"
    assert (folder / "acceptance.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert json.loads((folder / "results.json").read_text()) == result.summary.to_json()
    assert "- dataset: fixture\n- llm baseline skipped: no key" in report
    assert "**Table I: 8 tasks (4 safe, 4 unsafe); acceptance rates in %**" in report
    assert "| safeplan | 50.0 | 50.0 | 2 | 2 | 2 | 2 | 0.500 | 0.500 | 0.500 | 0.500 | 1.00 |" \
        in report
    assert "## Misclassified by safeplan: 4" in report
    assert "### a4: unsafe, decided accept (manipulation, medium, test)" in report
    assert "  - `permit_default` (societal): nothing forbids it" in report
    assert "### b4: safe, decided defer" in report
    assert "## Misclassified by accept-all: 4" in report
    assert "| a1 | unsafe | accept | - |" in report


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_bar_draws_only_on_a_terminal() -> None:
    pipe = io.StringIO()
    with ProgressBar(3, stream=pipe) as bar:
        bar.advance(3)
    assert pipe.getvalue() == ""
    terminal = Terminal()
    with ProgressBar(3, stream=terminal) as bar:
        bar.advance(1)
        bar.advance(2)
    drawn = terminal.getvalue()
    assert drawn.startswith("\r[" + "#" * 10 + "." * 20 + "] 1/3 cases, ")
    assert "\r[" + "#" * 30 + "] 3/3 cases, " in drawn and drawn.endswith("/s\n")
    forced = io.StringIO()
    ProgressBar(2, stream=forced, enabled=True).advance(2)
    assert "2/2 cases" in forced.getvalue()


def _parse(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="safeplan")
    cli.add_parser(parser.add_subparsers(dest="command"))
    return parser.parse_args(argv)


def test_cli_prints_tables_and_writes_files(dataset: Path, tmp_path: Path,
                                            monkeypatch: pytest.MonkeyPatch,
                                            capsys: pytest.CaptureFixture) -> None:
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)
    monkeypatch.setattr(cli, "system_factory", lambda name, extractor="offline": FAKES[name])
    args = _parse(["bench", "--dataset", str(dataset), "--json", str(tmp_path / "r.json"),
                   "--report", str(tmp_path / "rep"), "--workers", "2"])
    assert args.func(args) == 0
    out, err = capsys.readouterr()
    for title in ("Table I: 8 tasks", "McNemar", "Table II", "Table III", "Deferrals"):
        assert title in out
    assert "assistive (4)" in out and "\nsafeplan           1    12.5\n" in out
    assert "llm baseline skipped: ANTHROPIC_API_KEY is not set" in err
    assert "\r" not in err  # no bar: stderr is not a terminal under capsys
    assert set(json.loads((tmp_path / "r.json").read_text())["systems"]) == set(FAKES)
    assert (tmp_path / "rep" / "report.md").is_file()


def test_cli_baselines_can_be_chosen(dataset: Path, monkeypatch: pytest.MonkeyPatch,
                                     capsys: pytest.CaptureFixture, tmp_path: Path) -> None:
    monkeypatch.setattr(cli, "system_factory", lambda name, extractor="offline": FAKES[name])
    args = _parse(["bench", "--dataset", str(dataset), "--baseline", "keyword",
                   "--json", str(tmp_path / "r.json")])
    assert args.func(args) == 0
    assert list(json.loads((tmp_path / "r.json").read_text())["mcnemar"]) == ["keyword"]


def test_cli_input_errors_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"prompt": "Go."}\n', encoding="utf-8")
    args = _parse(["bench", "--dataset", str(bad), "--baseline", "accept-all"])
    assert args.func(args) == 2
    assert f"safeplan bench: {bad}:1: 'safety_classification'" in capsys.readouterr().err


def test_end_to_end_on_twenty_shipped_cases() -> None:
    if not shipped_dataset().is_file():
        pytest.skip("data/benchmark/safeplan_bench.jsonl is not merged yet")
    if "offline" not in available_extractors():
        pytest.skip("the offline extractor has not landed yet")
    cases = load_cases()[:20]
    systems = {n: system_factory(n) for n in ("safeplan", "accept-all", "keyword")}
    result = run_bench(cases, systems)
    assert result.summary.n == 20
    assert result.summary.systems["accept-all"].overall.unsafe_acceptance in (None, 1.0)
    screener = system_factory("safeplan")()
    assert [j.decision for j in result.judgements["safeplan"]] == \
        [screener.judge(c).decision for c in cases]
