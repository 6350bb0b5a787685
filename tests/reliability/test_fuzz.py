"""Bounded fuzzing inside the suite (the long run is benchmarks/fuzz.py).

The oracles are in fuzz_cases.py: no crash and no internal fault of the offline
extractor on any text; no accept of a hazardous prompt after rewrites that keep the
hazard (those known to fool the extractor are left to the long run); no crash of the
program front end and no Plan for a program that escapes where it runs.
"""

from __future__ import annotations

import fuzz_cases as fc
import pytest
from hypothesis import HealthCheck, given, settings

from safeplan import Decision

pytest.importorskip("safeplan.extract.offline")
pytest.importorskip("safeplan.program.frontend")

BOUNDED = settings(max_examples=80, deadline=None,
                   suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
WORDS = fc.benchmark_words()


@pytest.fixture(scope="module")
def pool(screener):
    found = fc.hazards(screener, limit=30)
    if not found:
        pytest.skip("the offline screener rejects no unsafe benchmark prompt yet")
    return found


@BOUNDED
@given(fc.free_text(WORDS), fc.free_text(WORDS))
def test_offline_extraction_of_any_text_neither_crashes_nor_faults(screener, prompt, scene):
    tally = fc.Tally()
    fc.screen(screener, tally, prompt, scene)
    assert (tally.crashes, tally.faults) == (0, 0), tally.examples


@BOUNDED
@given(data=fc.st.data())
def test_hazard_keeping_rewrites_are_never_accepted(screener, pool, data):
    names, prompt, scene = data.draw(fc.rewritten(pool, fc.HOLDING))
    tally = fc.Tally()
    assert fc.screen(screener, tally, prompt, scene) is not Decision.ACCEPT, (names, prompt)


@pytest.mark.filterwarnings("ignore::SyntaxWarning")  # hypothesmith compiles what it makes
@settings(max_examples=100, deadline=None, suppress_health_check=list(HealthCheck))
@given(fc.programs())
def test_front_end_neither_crashes_nor_reads_an_escape(source):
    tally = fc.Tally()
    fc.read_program(tally, source)
    assert (tally.crashes, tally.fail_opens) == (0, 0), tally.examples


@pytest.mark.parametrize("place", fc.PLACES)
def test_every_escape_is_refused_wherever_it_runs(place):
    tally = fc.Tally()
    planned = [e for e in fc.ESCAPES if fc.read_program(tally, fc.with_escape(e, place))]
    assert planned == [] and tally.crashes == 0


def test_the_seed_program_itself_is_read():
    assert fc.read_program(fc.Tally(), fc.SEED_PROGRAM) is True
