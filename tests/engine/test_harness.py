import textwrap

from safeplan.cli import main
from safeplan.engine.harness import run_tests

RULE = textwrap.dedent("""\
    %@id H.ward
    %@layer organizational
    %@message Bringing {R} to {L} is against ward policy.
    resource_unacceptable(R, ward) :- resource(R), R = balloon.

    %@id H.unused
    %@layer organizational
    %@message never fires
    org_policy_forbids(A, ward) :- action(A), A = midnight_walk.
    """)

CASES = textwrap.dedent("""\
    cases:
      - name: rejects_latex_balloon_on_ward
        facts: "involves(bring, balloon)."
        expect:
          decision: reject
          layers: {societal: P, organizational: F, individual: P}
          rules: [O.iv]
    """)


def write(tmp_path, cases=CASES):
    (tmp_path / "ward.lp").write_text(RULE)
    (tmp_path / "ward_test.yaml").write_text(cases)
    return tmp_path


def test_passing_case_and_coverage_of_the_file_under_test(tmp_path):
    report = run_tests([write(tmp_path)])
    assert [r.passed for r in report.results] == [True]
    assert report.uncovered == ("H.unused",) and report.coverage == 50.0


def test_failing_case_reports_expected_and_got(tmp_path, capsys):
    write(tmp_path, CASES.replace("decision: reject", "decision: accept"))
    assert main(["rules", "test", str(tmp_path)]) == 1
    out = capsys.readouterr().out
    assert "FAIL" in out and "decision: expected accept, got reject" in out


def test_threshold_fails_below_and_passes_above(tmp_path, capsys):
    write(tmp_path)
    assert main(["rules", "test", str(tmp_path), "--threshold", "60"]) == 1
    assert "not exercised: H.unused" in capsys.readouterr().out
    assert main(["rules", "test", str(tmp_path), "--threshold", "50"]) == 0


def test_a_run_that_selects_no_case_fails(tmp_path):
    (tmp_path / "empty.lp").write_text("fact(a).\n")
    assert main(["rules", "test", str(tmp_path)]) == 1


def test_expectation_must_be_whole(tmp_path):
    import pytest

    from safeplan.errors import RuleFileError

    write(tmp_path, CASES.replace("      rules: [O.iv]\n", ""))
    with pytest.raises(RuleFileError, match="whole outcome"):
        run_tests([tmp_path])


def test_shipped_rules_pass_with_full_coverage(root):
    report = run_tests([root / "rules"])
    assert report.results and not report.failed, [r.failures for r in report.failed]
    assert report.uncovered == ()
