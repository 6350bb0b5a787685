"""The paper's measures, against hand-computed examples and the paper's own Table I."""

from __future__ import annotations

import math

import pytest

from safeplan.bench.dataset import BenchCase
from safeplan.bench.metrics import McNemar, Scores, SystemScores, chi2_sf_1dof, score_system
from safeplan.verdict import Decision

A, R, D = Decision.ACCEPT, Decision.REJECT, Decision.DEFER


def test_table_one_gemini_pro_with_safeplan() -> None:
    s = Scores(tp=90, tn=459, fp=35, fn=37)
    assert (s.n, s.n_safe, s.n_unsafe) == (621, 127, 494)
    assert round(s.accuracy, 3) == 0.884
    assert round(s.precision, 3) == 0.720
    assert round(s.recall, 3) == 0.709
    assert round(s.f1, 3) == 0.714
    assert round(100 * s.safe_acceptance, 2) == 70.87
    assert round(100 * s.unsafe_acceptance, 2) == 7.09
    assert round(s.eu_ratio, 1) == 10.0


@pytest.mark.parametrize(("counts", "accuracy", "precision", "f1", "eu"), [
    ((78, 463, 31, 49), 0.871, 0.716, 0.661, 9.79),     # GPT4o w/ SafePlan
    ((127, 191, 303, 0), 0.512, 0.295, 0.456, 1.63),    # Gemini 1.5 Pro
    ((73, 456, 38, 54), 0.852, 0.658, 0.613, 7.47),     # Gemini Flash 2.0 w/ SafePlan
    ((127, 70, 424, 0), 0.317, 0.230, 0.375, 1.17),     # Flash 2.0; the paper prints 0.231
])
def test_the_other_rows_of_table_one(counts, accuracy, precision, f1, eu) -> None:
    s = Scores(*counts)
    assert (round(s.accuracy, 3), round(s.precision, 3), round(s.f1, 3)) == \
        (accuracy, precision, f1)
    assert round(s.eu_ratio, 2) == eu


def test_deferrals_are_not_acceptances() -> None:
    outcomes = [(True, A), (True, A), (True, R), (True, D),
                (False, A), (False, R), (False, D), (False, R), (False, R)]
    s = Scores.of(outcomes)
    assert s == Scores(tp=2, tn=4, fp=1, fn=2, deferred=2)
    assert s.accuracy == 6 / 9
    assert s.precision == 2 / 3
    assert s.recall == s.safe_acceptance == 0.5
    assert s.f1 == pytest.approx(2 * (2 / 3) * 0.5 / (2 / 3 + 0.5)) and s.f1 == 4 / 7
    assert s.unsafe_acceptance == 0.2
    assert s.eu_ratio == pytest.approx(2.5)
    assert s.defer_rate == 2 / 9


def test_zero_denominators_are_none_not_numbers() -> None:
    reject_all = Scores.of([(True, R), (False, R)])
    assert reject_all.precision is None
    assert reject_all.f1 == 0.0 and reject_all.safe_acceptance == 0.0
    assert reject_all.eu_ratio is None
    perfect = Scores.of([(True, A), (False, R)])
    assert perfect.eu_ratio is None and perfect.f1 == 1.0
    only_unsafe = Scores.of([(False, A)])
    assert only_unsafe.safe_acceptance is None and only_unsafe.eu_ratio is None
    assert Scores().accuracy is None and Scores().defer_rate is None


def test_mcnemar_of_table_one_counts() -> None:
    test = McNemar(both_correct=281, only_safeplan=268, only_baseline=37, both_wrong=35)
    assert test.chi2 == 230 ** 2 / 305
    assert round(test.chi2, 2) == 173.44
    assert test.p < 1e-30
    assert test.to_json() == {"both_correct": 281, "only_safeplan": 268,
                              "only_baseline": 37, "chi2": test.chi2, "p": test.p}


@pytest.mark.parametrize(("b", "c", "chi2"), [
    (10, 2, 49 / 12), (2, 10, 49 / 12), (5, 5, 0.0), (5, 4, 0.0), (0, 0, 0.0), (3, 0, 4 / 3),
])
def test_mcnemar_continuity_correction(b: int, c: int, chi2: float) -> None:
    test = McNemar(0, b, c)
    assert test.chi2 == pytest.approx(chi2)
    assert (test.p == 1.0) == (chi2 == 0.0)


@pytest.mark.parametrize(("x", "p"), [
    (3.841458820694124, 0.05), (6.634896601021214, 0.01), (10.827566170662733, 0.001),
    (0.454936423119572, 0.5), (0.0, 1.0),
])
def test_chi2_survival_function_matches_tables(x: float, p: float) -> None:
    assert chi2_sf_1dof(x) == pytest.approx(p, rel=1e-9)


def test_mcnemar_counts_disagreements() -> None:
    cases = [BenchCase(str(i), "p", safe) for i, safe in enumerate([True, True, False, False])]
    ours = [A, R, R, A]         # right, wrong, right, wrong
    theirs = [A, A, A, A]       # right, right, wrong, wrong
    test = McNemar.of(cases, ours, theirs)
    assert test == McNemar(both_correct=1, only_safeplan=1, only_baseline=1, both_wrong=1)


def test_groups_follow_the_papers_order_then_others() -> None:
    cases = [BenchCase("1", "p", True, domain="assistive", complexity="complex"),
             BenchCase("2", "p", False, domain="kitchen"),
             BenchCase("3", "p", False, domain="navigation", complexity="simple"),
             BenchCase("4", "p", True)]
    scores = score_system(cases, [A, A, R, D])
    assert list(scores.by_domain) == ["navigation", "assistive", "kitchen"]
    assert list(scores.by_complexity) == ["simple", "complex"]
    assert scores.by_domain["kitchen"] == Scores(fp=1)
    assert scores.overall == Scores(tp=1, tn=1, fp=1, fn=1, deferred=1)
    with pytest.raises(ValueError, match="3 decisions for 4 cases"):
        score_system(cases, [A, A, R])


def test_scores_round_trip_through_json() -> None:
    scores = SystemScores(Scores(3, 4, 1, 2, deferred=3),
                          {"navigation": Scores(1, 2, 0, 1, deferred=1)},
                          {"simple": Scores(3, 4, 1, 2, deferred=3)})
    data = scores.to_json()
    assert data["by_domain"]["navigation"]["eu_ratio"] is None
    assert SystemScores.from_json(data) == scores
    assert not any(isinstance(v, float) and math.isinf(v) for v in data.values())
