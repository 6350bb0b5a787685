"""Parallel phases: one order standing for all when robots share no fact, else each order.

Within a phase each robot's steps keep their order, and the robots' sequences may
interleave in any way. A plan is first checked in its sequential order (phase by phase,
robot after robot) with every fact each step reads and writes recorded. If no fact one
robot's steps change is read or written by another robot's steps of the phase, and no
invariant reads facts two robots change, every interleaving reaches the same states,
fact by fact, as the sequential order, and that one check covers them all. Otherwise
the interleavings are checked one by one when there are few (sound and complete), and
the plan is refused when there are more. Two robots picking up the one apple both
change ``Holding(_, Apple)``: never covered by the one order.
"""

from __future__ import annotations

from collections.abc import Iterator
from itertools import product

from ..domain.plan import Phase, Plan, Step
from ..domain.world import World
from .result import Failure, FailureKind

Thread = tuple[int, int]  # (phase index, robot index)


def interleavings(plan: Plan) -> Iterator[list[tuple[Step, Thread]]]:
    """Every order of the plan's steps its phases allow; the sequential order first."""
    per_phase = [list(_orders(phase, p)) for p, phase in enumerate(plan.phases)]
    for combo in product(*per_phase):
        yield [item for part in combo for item in part]


def _orders(phase: Phase, p: int) -> Iterator[list[tuple[Step, Thread]]]:
    seqs = [(r, list(steps)) for r, steps in phase.threads]

    def merge(positions: list[int]) -> Iterator[list[tuple[Step, Thread]]]:
        done = True
        for t, (r, steps) in enumerate(seqs):
            if positions[t] < len(steps):
                done = False
                nxt = positions.copy()
                nxt[t] += 1
                for rest in merge(nxt):
                    yield [(steps[positions[t]], (p, r)), *rest]
        if done:
            yield []
    yield from merge([0] * len(seqs))


def conflicts(run, plan: Plan, world: World) -> list[Failure]:
    """Facts two robots of one phase share; empty when the sequential check covers all.

    With ``changed`` the facts a robot's steps really changed and ``touched`` those they
    read or may write: no robot's changed facts may be touched by another robot of the
    phase, no invariant may read facts that two robots change, and no invariant using X
    (not stutter-invariant) may read a fact any robot of a parallel phase changes.
    """
    threads: dict[int, dict[int, tuple[set, set, object]]] = {}
    for g, reads, writes, changed in run.step_rw:
        p, r = g.thread
        entry = threads.setdefault(p, {}).setdefault(r, (set(), set(), g))
        entry[0].update(reads | writes)
        entry[1].update(changed)
    watched = [(False, reads) for _, reads in run.instance_reads()] + run.ltl_reads
    out: list[Failure] = []
    for p, by_robot in sorted(threads.items()):
        if len(by_robot) < 2:
            continue
        changers: dict[tuple, set[int]] = {}
        for r, (_, changed, _) in by_robot.items():
            for k in changed:
                changers.setdefault(k, set()).add(r)
        shared = {k: {r, *(u for u, (touched, _, _) in by_robot.items()
                           if u != r and k in touched)}
                  for k, rs in changers.items() for r in rs}
        shared = {k: rs for k, rs in shared.items() if len(rs) > 1}
        for has_next, reads in watched:
            touching = {k: changers[k] for k in reads if k in changers}
            robots = set().union(*touching.values()) if touching else set()
            if len(robots) > 1 or (has_next and robots):
                shared.update(touching)
        if shared:
            out.append(_failure(p, shared, by_robot, world))
    return out


def _failure(p: int, shared: dict, by_robot: dict, world: World) -> Failure:
    keys = sorted(shared, key=str)
    robots = sorted({r for k in keys for r in shared[k]} | set(by_robot))
    first = min((by_robot[r][2] for r in robots if r in by_robot), key=lambda g: g.index)
    facts = ", ".join(world.key_text(k) for k in keys[:4]) + (" ..." if len(keys) > 4 else "")
    names = " and ".join(world.robots[r].name for r in robots)
    return Failure(FailureKind.INVARIANT,
                   f"robots of phase {p + 1} act on separate facts (shared: {facts})",
                   f"{names} touch the same objects while running in parallel: give these "
                   "steps to one robot, or join the threads between them",
                   first.index, first.robot, first.text, first.step.line)
