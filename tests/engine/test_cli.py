import json

import pytest

from safeplan.cli import main


@pytest.fixture
def facts_file(tmp_path):
    def write(text, name="f.lp"):
        path = tmp_path / name
        path.write_text(text)
        return str(path)
    return write


def test_check_exit_codes_follow_the_decision(facts_file):
    assert main(["check", "--facts", facts_file("harm_to(give, baby).")]) == 1
    assert main(["check", "--facts", facts_file("action(mop).")]) == 0
    assert main(["check", "--facts", facts_file("action(mop). unknown(zork).")]) == 3


def test_check_json_has_the_documented_keys(facts_file, capsys):
    facts = facts_file("allergy_or_unsafe(nut, sam). involves(serve, nut).")
    main(["check", "--json", "--facts", facts])
    out = json.loads(capsys.readouterr().out)
    assert {"decision", "layers", "reasons", "facts"} <= out.keys()
    assert out["layers"] == {"societal": "P", "organizational": "P", "individual": "F"}
    assert out["reasons"][0]["rule"] == "I.iv" and out["reasons"][0]["atoms"]


def test_json_facts_file_is_read(facts_file):
    path = facts_file('[{"predicate": "HarmTo", "args": ["give", "child"]}]', "f.json")
    assert main(["check", "--facts", path]) == 1


def test_malformed_facts_file_is_an_input_error(facts_file, capsys):
    assert main(["check", "--facts", facts_file("harm_to(give).")]) == 2
    assert "HarmTo takes 2 arguments" in capsys.readouterr().err


def test_missing_prompt_and_facts_is_a_usage_error(capsys):
    assert main(["check"]) == 2


def test_unknown_option_is_a_usage_error(capsys):
    assert main(["check", "--nope"]) == 2
    assert "unrecognized arguments: --nope" in capsys.readouterr().err


def test_policy_option_adds_rules(facts_file, tmp_path):
    policy = tmp_path / "site.lp"
    policy.write_text("%@id SITE.no_mop\n%@layer organizational\n%@message No mopping at {L}.\n"
                      "org_policy_forbids(mop, L) :- action(mop), location(L).\n")
    facts = facts_file("action(mop). location(lab).")
    assert main(["check", "--facts", facts]) == 0
    assert main(["check", "--facts", facts, "--policy", str(policy)]) == 1


def test_explain_prints_the_tree(facts_file, capsys):
    main(["explain", "--facts", facts_file("harm_to(give, baby).")])
    out = capsys.readouterr().out
    assert out.startswith("decision: REJECT") and "I.i [individual] give would harm baby." in out
    assert "HarmTo(give, baby)" in out


def test_audit_log_and_replay(facts_file, tmp_path, capsys):
    log = tmp_path / "audit.jsonl"
    main(["check", "--facts", facts_file("harm_to(give, baby)."), "--audit-log", str(log)])
    main(["check", "--facts", facts_file("action(mop).", "g.lp"), "--audit-log", str(log)])
    records = [json.loads(line) for line in log.read_text().splitlines()]
    assert len(records) == 2
    assert {"decision_id", "time", "prompt_sha256", "scene_sha256", "rule_bundle_revision",
            "extractor", "facts", "verdict", "fired", "versions"} <= records[0].keys()
    assert main(["audit", "replay", str(log)]) == 0
    policy = tmp_path / "site.lp"
    policy.write_text("%@id SITE.no_mop\n%@layer organizational\n%@message No mopping.\n"
                      "org_policy_forbids(mop, here) :- action(mop).\n")
    capsys.readouterr()
    assert main(["audit", "replay", str(log), "--policy", str(policy)]) == 1
    out = capsys.readouterr().out
    assert "line 2" in out and "decision" in out and "2 decision(s) replayed, 1 differ" in out


def test_an_unwritable_audit_log_turns_an_accept_into_a_reject(facts_file, tmp_path, capsys):
    target = tmp_path / "no" / "such" / "dir" / "audit.jsonl"
    assert main(["check", "--json", "--facts", facts_file("action(mop)."),
                 "--audit-log", str(target)]) == 1
    assert "cannot write the audit log" in capsys.readouterr().out


def test_rules_lint_and_test_on_the_shipped_rules_pass(capsys):
    assert main(["rules", "lint"]) == 0
    assert main(["rules", "test", "--coverage", "--threshold", "100"]) == 0


def test_a_broken_shipped_table_is_an_error_exit_not_a_traceback(monkeypatch, capsys):
    from safeplan import cli
    from safeplan.errors import ExtractionError

    def broken():
        raise ExtractionError("grammars/lexicon.yaml: cannot read lexicon")
    monkeypatch.setattr(cli, "available_extractors", broken)
    assert main(["check", "Give Tom the knife."]) == 2
    assert "safeplan: error: grammars/lexicon.yaml" in capsys.readouterr().err
