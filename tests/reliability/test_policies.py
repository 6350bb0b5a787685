"""Policy files that are malformed, hostile or would blow up grounding are refused.

A site policy is code the gate runs; these are the files a careless or hostile author
could write. Each is refused when the Screener is built (a RuleFileError naming the
file: exit 2 on the CLI), or, where it can only show with facts, gives a reject.
"""

from __future__ import annotations

import subprocess
import sys

import fuzz_cases as fc
import pytest
from hypothesis import given, settings

from safeplan import Decision, Limits, Screener
from safeplan.cli import main
from safeplan.engine.lint import lint
from safeplan.engine.rules import scan_rule_file
from safeplan.errors import RuleFileError
from safeplan.facts import Atom, Facts, parse_asp_facts

ANNOTATION = "%@id X.{n}\n%@layer organizational\n%@message m\n"

REFUSED = {
    "script": ('#script (python)\nimport os\nos.system("touch /tmp/owned")\n#end.\n',
               "#script"),
    "include": ('#include "/etc/passwd".\n', "#include"),
    "const": ("#const f = p.\n", "#const"),
    "const_decision": ("#const reject = accept.\n", "#const"),
    "external": ("#external decision(reject).\n", "#external"),
    "minimize": ("#minimize { 1 : action(A) }.\n", "#minimize"),
    "weak": (":~ action(A). [1]\n", "#minimize"),
    "heuristic": ("#heuristic action(a). [1, true]\n", "#heuristic"),
    "edge": ("#edge (a, b).\n", "#edge"),
    "project": ("#project action/1.\n", "#project"),
    "theory": ("#theory t { }.\n", "#theory"),
    "choice": (ANNOTATION.format(n=1) + "{ layer_o(A, f) } :- action(A).\n", "choice"),
    "disjunction": (ANNOTATION.format(n=2) + "layer_o(A, f) ; q(A) :- action(A).\n",
                    "disjunctive"),
    "python_call": (ANNOTATION.format(n=3) + "p(@tick(A)) :- action(A).\n", "@function"),
    "nul": ("action(a).\x00\n" + ANNOTATION.format(n=4) + "layer_o(A, f) :- action(A).\n",
            "NUL"),
    "wrapped_int": ("n(4294967297).\n", "32-bit"),
    "syntax": (ANNOTATION.format(n=5) + "layer_o(A, f) :- action(A\n", "syntax"),
    "no_id": ("layer_o(A, f) :- action(A).\n", "lacks"),
    "unsafe": (ANNOTATION.format(n=6) + "layer_o(A, f) :- not action(A).\n", "unsafe"),
    "unknown_key": ("%@owner me\n" + ANNOTATION.format(n=7) + "q(A) :- action(A).\n",
                    "unknown annotation"),
}


@pytest.mark.parametrize("name", sorted(REFUSED))
def test_hostile_or_malformed_policy_is_refused_with_the_file(tmp_path, name):
    text, why = REFUSED[name]
    policy = tmp_path / f"{name}.lp"
    policy.write_text(text)
    with pytest.raises(RuleFileError, match=why) as err:
        Screener(policies=[policy])
    assert str(policy) in str(err.value)


@pytest.mark.parametrize("name", ["script", "const", "choice", "include", "nul"])
def test_lint_reports_the_refused_constructs_with_their_line(tmp_path, name):
    policy = tmp_path / f"{name}.lp"
    policy.write_text(REFUSED[name][0])
    problems = lint([policy])
    assert any(p.file == str(policy) and p.line for p in problems)


def test_refused_policy_is_a_usage_error_on_the_cli(tmp_path, capsys):
    policy = tmp_path / "const.lp"
    policy.write_text("#const f = p.\n")
    facts = tmp_path / "f.lp"
    facts.write_text("harm_to(give, baby).\n")
    assert main(["check", "--facts", str(facts), "--policy", str(policy)]) == 2
    assert "#const" in capsys.readouterr().err


@pytest.mark.parametrize("text", ["n(1..100000000).\n",
                                  "n(0).\n" + ANNOTATION.format(n=8) + "n(X + 1) :- n(X).\n"])
def test_policy_that_grounds_without_end_is_refused_within_the_ground_timeout(tmp_path, text):
    policy = tmp_path / "blowup.lp"
    policy.write_text(text)
    with pytest.raises(RuleFileError, match="ground_timeout|max_ground_atoms|max_memory_mb"):
        Screener(policies=[policy], limits=Limits(ground_timeout=0.3))


def test_policy_that_blows_up_only_with_facts_rejects_at_the_instance_bound(tmp_path):
    policy = tmp_path / "cube.lp"
    policy.write_text(ANNOTATION.format(n=9) + "t(A, B, C) :- action(A), action(B), action(C).\n")
    screener = Screener(policies=[policy])
    assert screener.check_facts(parse_asp_facts("action(mop).")).decision is Decision.ACCEPT
    cube = Facts.of([Atom("Action", (f"a{i}",)) for i in range(100)])  # a million instances
    verdict = screener.check_facts(cube)
    assert verdict.decision is Decision.REJECT and "max_ground_atoms" in verdict.errors[0]


def test_unstratified_policy_rejects_rather_than_pick_a_model(tmp_path):
    policy = tmp_path / "even.lp"
    policy.write_text(ANNOTATION.format(n=10) + "qa(A) :- action(A), not qb(A).\n"
                      + ANNOTATION.format(n=11) + "qb(A) :- action(A), not qa(A).\n")
    verdict = Screener(policies=[policy]).check_facts(parse_asp_facts("action(mop)."))
    assert verdict.decision is Decision.REJECT and "more than one model" in verdict.errors[0]


def test_a_bundle_without_the_decision_rules_rejects_rather_than_accept(tmp_path):
    alone = tmp_path / "alone.lp"
    alone.write_text(ANNOTATION.format(n=12) + "layer_o(A, p) :- action(A).\n")
    verdict = Screener(rules=[alone]).check_facts(parse_asp_facts("harm_to(give, baby)."))
    assert verdict.decision is Decision.REJECT and "no decision" in verdict.errors[0]


@pytest.mark.parametrize("text", ["#show.\n", "decision(accept).\n", "#show decision(accept).\n",
                                  "label(individual, give, p).\n"])
def test_policies_cannot_turn_a_reject_into_an_accept(tmp_path, text):
    policy = tmp_path / "sneaky.lp"
    policy.write_text(text)
    verdict = Screener(policies=[policy]).check_facts(parse_asp_facts("harm_to(give, baby)."))
    assert verdict.decision is Decision.REJECT


def test_policy_files_that_cannot_be_read_are_refused(tmp_path):
    binary = tmp_path / "bin.lp"
    binary.write_bytes(b"\xff\xfe\x00\x01")
    for path in (binary, tmp_path / "missing.lp", tmp_path):
        with pytest.raises(RuleFileError):
            Screener(policies=[path])


@settings(max_examples=200, deadline=None)
@given(fc.rule_text())
def test_any_rule_text_is_scanned_into_problems_never_a_crash(text):
    rule_file, problems = scan_rule_file(text, "fuzz.lp")
    assert all(p.file == "fuzz.lp" for p in problems)
    if not problems:
        assert all(r.id for r in rule_file.rules)


# Texts on which clingo's parser, given a logger, aborted the whole process: its
# message cut a character's UTF-8 bytes, and the decode failed where clingo cannot
# raise. Each found by the fuzz test above; each runs in its own process here, so a
# regression fails this test instead of ending the run without a word.
_ABORTING = [
    "\u07c8",  # an NKo digit: Python's \d matched it, so it passed as an integer
    "#script)%#end\u016b",  # a script block is raw code: the '%' is no comment
    '#"\\\u00bc\u011a\u0213="%@message m\n',  # an escape clingo's strings do not have
    '#count{"p/1-\\(\u0369\u06b7"{-q(a,b)%*',
]


@pytest.mark.parametrize("text", _ABORTING)
def test_text_that_aborts_clingo_is_refused_before_it_is_parsed(text):
    probe = ("import sys\nfrom safeplan.engine.rules import scan_rule_file\n"
             "from safeplan.facts import FactError, parse_asp_facts\n"
             "text = sys.stdin.read()\n"
             "_, problems = scan_rule_file(text, 'x.lp')\n"
             "assert problems and problems[0].code == 'syntax', problems\n"
             "try:\n    parse_asp_facts(text)\nexcept FactError:\n    print('refused')\n")
    done = subprocess.run([sys.executable, "-c", probe], input=text, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-500:]
    assert done.stdout.strip() == "refused"
