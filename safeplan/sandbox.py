"""Run a piece of work in a forked child, bounded in time and address space.

clingo cannot be interrupted from outside while it grounds, and a grounding that runs
away can take the whole machine's memory with it. A child process can be killed: the
work runs there, under ``RLIMIT_AS``, and the parent waits at most ``timeout`` seconds
for its answer, then kills it. Every way the child can fail (a time-out, running out of
memory, a crash, a signal, a fault in the work) comes back as a typed error, so a
caller that turns errors into rejects fails closed.

The child is a fork: it inherits the prepared rule bundle, so nothing is pickled but
the answer. Forking a process in which other threads run clingo is allowed but may,
rarely, leave the child waiting for a lock one of them held; it then ends as a
time-out, a spurious reject rather than a wrong accept.
"""

from __future__ import annotations

import contextlib
import faulthandler
import os
import pickle
import resource
import select
import signal
import time
from collections.abc import Callable
from typing import TypeVar

from . import errors
from .errors import BoundExceeded, SafeplanError

T = TypeVar("T")

AVAILABLE = hasattr(os, "fork")
# Seconds a caller adds to a time bound for what is not the work: forking, answering.
FORK_SLACK = 1.0


class SandboxError(SafeplanError):
    """The child ended without an answer (crash, signal, unexpected exit)."""


def run_bounded(work: Callable[[], T], timeout: float, memory_mb: int, what: str) -> T:
    """``work()`` computed in a child process; its answer must pickle.

    Raises
    ------
    BoundExceeded
        The child took longer than ``timeout`` seconds or ran out of its
        ``memory_mb`` megabytes of address space (above what it inherited).
    SafeplanError
        The error ``work`` raised (its class and data are kept), or
        :class:`SandboxError` when the child died without an answer.
    """
    if not AVAILABLE:
        raise SandboxError(f"{what}: this platform cannot fork a bounded child process")
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: never returns
        os.close(read_end)
        _child(work, write_end, memory_mb)
    os.close(write_end)
    try:
        payload = _read(read_end, pid, timeout, what)
    finally:
        os.close(read_end)
    status = _reap(pid)
    if not payload:
        raise SandboxError(f"{what}: the child process ended without an answer ({status})")
    return _answer(pickle.loads(payload), what, memory_mb)


def _child(work: Callable[[], object], out: int, memory_mb: int) -> None:
    code = 0
    try:
        faulthandler.disable()  # the parent reports how the child ended
        _limit_memory(memory_mb)
        try:
            answer: tuple = ("ok", work())
        except MemoryError:
            answer = ("memory",)
        except SafeplanError as exc:
            answer = ("error", type(exc).__name__, exc.message, exc.data)
        except RuntimeError as exc:  # clingo reports std::bad_alloc as a RuntimeError
            answer = ("memory",) if "bad_alloc" in str(exc) else ("fault", _name(exc))
        except Exception as exc:  # noqa: BLE001 - reported to the parent, which fails closed
            answer = ("fault", _name(exc))
        data = pickle.dumps(answer)
        view = memoryview(data)
        while view:
            view = view[os.write(out, view):]
    except BaseException:  # noqa: BLE001 - a child must end here, whatever happened
        code = 70
    finally:
        os._exit(code)


def _limit_memory(memory_mb: int) -> None:
    """Cap the child's address space at what it inherited plus ``memory_mb``."""
    try:
        with open("/proc/self/statm", encoding="ascii") as fh:
            inherited = int(fh.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        inherited = 0
    cap = inherited + memory_mb * 2**20
    _soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        cap = min(cap, hard)
    resource.setrlimit(resource.RLIMIT_AS, (cap, hard))


def _read(fd: int, pid: int, timeout: float, what: str) -> bytes:
    chunks: list[bytes] = []
    deadline = time.monotonic() + timeout
    while True:
        left = deadline - time.monotonic()
        ready = select.select([fd], [], [], max(left, 0))[0] if left > 0 else []
        if not ready:
            _kill(pid)
            raise BoundExceeded(f"{what} took longer than {timeout:g} s (ground_timeout)",
                                bound="ground_timeout")
        chunk = os.read(fd, 1 << 16)
        if not chunk:
            return b"".join(chunks)
        chunks.append(chunk)


def _kill(pid: int) -> None:
    with contextlib.suppress(ProcessLookupError):
        os.kill(pid, signal.SIGKILL)
    _reap(pid)


def _reap(pid: int) -> str:
    try:
        _, status = os.waitpid(pid, 0)
    except ChildProcessError:
        return "already reaped"
    if os.WIFSIGNALED(status):
        return f"killed by signal {os.WTERMSIG(status)}"
    return f"exit status {os.WEXITSTATUS(status)}"


def _answer(answer: tuple, what: str, memory_mb: int) -> object:
    kind = answer[0]
    if kind == "ok":
        return answer[1]
    if kind == "memory":
        raise BoundExceeded(f"{what} needed more than {memory_mb} MB (max_memory_mb)",
                            bound="max_memory_mb")
    if kind == "error":
        cls = getattr(errors, answer[1], None)
        if not (isinstance(cls, type) and issubclass(cls, SafeplanError)):
            cls = SafeplanError
        raise cls(answer[2], **answer[3])
    raise SandboxError(f"{what} failed: {answer[1]}")


def _name(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"
