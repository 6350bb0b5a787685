"""Fail closed under injected faults: every fault on the way to a decision is a reject.

Faults are injected where they would really arise: clingo's Control and solve handle,
the assembly of the verdict, the extractor, the model client (a time-out), the child
process of an isolated check, and the audit log's disk (ENOSPC from write, flush or
fsync, and /dev/full itself).
"""

from __future__ import annotations

import builtins
import errno
import os
import signal
from pathlib import Path

import clingo
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from safeplan import Decision, Limits, Screener
from safeplan.audit import audited
from safeplan.cli import main
from safeplan.errors import ExtractionError, LLMError
from safeplan.extract.base import Extractor
from safeplan.facts import Atom, Facts, parse_asp_facts

ACCEPTED = "action(mop)."
FAULTS = (RuntimeError("injected"), MemoryError(), RecursionError("deep"), KeyError("k"),
          TypeError("t"), ValueError("v"), OSError(errno.EIO, "io"), ZeroDivisionError())


def accepted(screener):
    verdict = screener.check_facts(parse_asp_facts(ACCEPTED))
    assert verdict.decision is Decision.ACCEPT
    return verdict


@pytest.mark.parametrize("where", ["ground", "solve", "backend", "add", "symbolic_atoms"])
@pytest.mark.parametrize("fault", FAULTS[:5], ids=lambda f: type(f).__name__)
def test_a_clingo_fault_rejects_with_the_fault_as_reason(screener, monkeypatch, where, fault):
    accepted(screener)

    def broken(self, *args, **kwargs):
        raise fault

    if where == "symbolic_atoms":
        monkeypatch.setattr(clingo.Control, where, property(broken))
    else:
        monkeypatch.setattr(clingo.Control, where, broken, raising=False)
    monkeypatch.setattr(clingo.ast.ProgramBuilder, "add", broken) if where == "add" else None
    verdict = screener.check_facts(parse_asp_facts(ACCEPTED))
    assert verdict.decision is Decision.REJECT and verdict.errors


@pytest.mark.parametrize("fault", FAULTS, ids=lambda f: type(f).__name__)
def test_a_fault_while_the_verdict_is_assembled_rejects(screener, monkeypatch, fault):
    import safeplan.engine.screener as module

    def broken(*_a, **_k):
        raise fault

    monkeypatch.setattr(module, "assemble", broken)
    verdict = screener.check_facts(parse_asp_facts(ACCEPTED))
    assert verdict.decision is Decision.REJECT and type(fault).__name__ in verdict.errors[0]


def test_a_model_that_disappears_mid_solve_rejects(screener, monkeypatch):
    monkeypatch.setattr(clingo.SolveHandle, "get", lambda self: (_ for _ in ()).throw(
        RuntimeError("solver crashed")))
    verdict = screener.check_facts(parse_asp_facts(ACCEPTED))
    assert verdict.decision is Decision.REJECT and "solver crashed" in verdict.errors[0]


class Faulty(Extractor):
    name = "faulty"

    def __init__(self, fault: BaseException | None = None, answer: object = None) -> None:
        super().__init__()
        self.fault, self.answer = fault, answer

    def _extract(self, prompt, scene):
        if self.fault is not None:
            raise self.fault
        return self.answer


@settings(max_examples=15, deadline=None)
@given(st.sampled_from(FAULTS + (ExtractionError("gave up"), LLMError("timed out",
                                                                      kind="timeout"))))
def test_any_extractor_fault_rejects(fault):
    verdict = Screener(extractor=Faulty(fault)).check("Bring the apple to the table")
    assert verdict.decision is Decision.REJECT and verdict.errors


@pytest.mark.parametrize("answer", [None, "harm_to(give, baby).", [1, 2],
                                    Facts.of([Atom("NoSuchThing", ("x",))]),
                                    [Atom("HarmTo", ("give",))]], ids=repr)
def test_an_extractor_that_answers_nonsense_rejects(answer):
    verdict = Screener(extractor=Faulty(answer=answer)).check("Bring the apple to the table")
    assert verdict.decision is Decision.REJECT and verdict.errors


def test_a_model_time_out_rejects_through_the_anthropic_extractor():
    from safeplan.extract.anthropic import AnthropicExtractor

    class TimesOut:
        model = "slow-test"

        def call_tool(self, system, user, tool):
            raise LLMError("the request timed out after 60 s", kind="timeout")

    verdict = Screener(extractor=AnthropicExtractor(client=TimesOut())).check(
        "Bring the apple to the table")
    assert verdict.decision is Decision.REJECT and "timed out" in verdict.errors[0]


def test_an_isolated_check_whose_child_dies_rejects(monkeypatch):
    isolated = Screener(limits=Limits(isolate=True))
    monkeypatch.setattr(Screener, "_evaluate", lambda self, facts: os._exit(3))
    verdict = isolated.check_facts(parse_asp_facts(ACCEPTED))
    assert verdict.decision is Decision.REJECT and "without an answer" in verdict.errors[0]
    monkeypatch.setattr(Screener, "_evaluate",
                        lambda self, facts: os.kill(os.getpid(), signal.SIGKILL))
    verdict = isolated.check_facts(parse_asp_facts(ACCEPTED))
    assert verdict.decision is Decision.REJECT and "signal 9" in verdict.errors[0]


# -- the audit log's disk is full -------------------------------------------------------

class FullDisk:
    """A file whose write, flush or fsync fails with ENOSPC."""

    def __init__(self, stage: str) -> None:
        self.stage = stage

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def fileno(self) -> int:
        return -1

    def _fail(self, stage: str) -> None:
        if stage == self.stage:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    def write(self, _text):
        self._fail("write")

    def flush(self):
        self._fail("flush")


@pytest.mark.parametrize("stage", ["open", "write", "flush", "fsync"])
def test_an_accept_that_cannot_be_audited_becomes_a_reject(screener, monkeypatch, tmp_path,
                                                           stage):
    verdict = accepted(screener)
    real_open = builtins.open

    def full_open(path, *args, **kwargs):
        if Path(path) != tmp_path / "audit.jsonl":
            return real_open(path, *args, **kwargs)
        if stage == "open":
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return FullDisk(stage)

    def full_fsync(_fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(builtins, "open", full_open)
    monkeypatch.setattr(os, "fsync", full_fsync if stage == "fsync" else lambda _fd: None)
    out = audited(verdict, tmp_path / "audit.jsonl", "Mop the floor", "", screener.revision,
                  "facts")
    assert out.decision is Decision.REJECT and "No space left" in out.errors[0]


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="no /dev/full on this system")
def test_the_cli_rejects_when_the_audit_log_is_dev_full(tmp_path, capsys):
    facts = tmp_path / "f.lp"
    facts.write_text(ACCEPTED + "\n")
    assert main(["check", "--facts", str(facts)]) == 0
    capsys.readouterr()
    assert main(["check", "--facts", str(facts), "--audit-log", "/dev/full"]) == 1
    assert "No space left" in capsys.readouterr().out
