"""The one client through which safeplan asks a language model anything.

Extraction, the invariant reasoner and program generation ask a model the same kind of
question: a system prompt, some user content, and one tool whose JSON input is the
answer. :class:`LLMClient` sends exactly that through the anthropic SDK with the tool
forced, and returns the tool input or raises :class:`~safeplan.errors.LLMError`; it
never returns prose, so no caller has to parse free text.

Every answer is stored in a content-addressed SQLite cache (:class:`ResponseCache`),
keyed by the model, the system prompt, the user content and the tool's schema digest.
The same question is then answered from the cache, without the network, which is what
makes a decision replayable offline (``offline=True`` never reaches the API at all).

The anthropic SDK 2.x speaks API version 2026-10-21, which has no sampling parameters:
there is no temperature to set. Reproducibility comes from the cache instead: a recorded
answer is the answer, however often it is asked again. The SDK is imported on the first
call that needs the network (it takes a second to import), so the offline paths and the
extractor registry stay fast.
"""

from __future__ import annotations

import hashlib
import json
import os
import sqlite3
import threading
import time
from collections.abc import Iterator
from contextlib import closing
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .errors import LLMError
from .resources import bundle_path

if TYPE_CHECKING:
    import anthropic
    import httpx2

DEFAULT_MODEL = "claude-sonnet-5-5"
DEFAULT_TIMEOUT = 60.0
DEFAULT_MAX_RETRIES = 2
DEFAULT_MAX_TOKENS = 4096

_TABLE = ("CREATE TABLE IF NOT EXISTS responses (key TEXT PRIMARY KEY, model TEXT, tool TEXT,"
          " schema TEXT, system_sha TEXT, user TEXT, answer TEXT, created REAL)")


def load_prompt(name: str) -> str:
    """A system prompt shipped as ``data/prompts/<name>.md``: prompts are data, not code."""
    path = bundle_path("data", "prompts", f"{name}.md")
    try:
        return path.read_text(encoding="utf-8")
    except OSError as exc:
        raise LLMError(f"cannot read the prompt {path}: {exc}", kind="config",
                       file=str(path)) from exc


def default_cache_path() -> Path:
    """``$SAFEPLAN_CACHE``, else ``$XDG_CACHE_HOME/safeplan/responses.sqlite`` (~/.cache)."""
    explicit = os.environ.get("SAFEPLAN_CACHE")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "safeplan" / "responses.sqlite"


def _sha256(data: object) -> str:
    text = json.dumps(data, sort_keys=True, ensure_ascii=False, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


@dataclass(frozen=True)
class Tool:
    """The one tool of a question: its input is the answer.

    ``version`` names the schema for people (a replay miss quotes it); the cache key uses
    :attr:`digest`, so any change to the schema or its description is a new question.
    """

    name: str
    description: str
    input_schema: dict[str, Any] = field(hash=False)
    version: str = "1"

    @property
    def digest(self) -> str:
        return _sha256([self.name, self.description, self.input_schema])

    def to_param(self) -> dict[str, Any]:
        return {"name": self.name, "description": self.description,
                "input_schema": self.input_schema}


@dataclass(frozen=True)
class CacheEntry:
    """What the cache knows about one recorded answer (for listing and replay messages)."""

    key: str
    model: str
    tool: str
    schema: str
    created: float


class ResponseCache:
    """Recorded tool inputs in one SQLite file, keyed by :func:`cache_key`.

    Each operation opens its own connection, so one cache serves several threads and
    processes (SQLite locks the file); only successful answers are stored, so a failure
    is retried the next time rather than replayed.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)

    def _connect(self) -> sqlite3.Connection:
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            conn = sqlite3.connect(self.path, timeout=30)
            conn.execute(_TABLE)
        except (OSError, sqlite3.Error) as exc:
            raise LLMError(f"cannot open the response cache {self.path}: {exc}",
                           kind="cache", file=str(self.path)) from exc
        return conn

    def get(self, key: str) -> dict[str, Any] | None:
        if not self.path.exists():
            return None
        try:
            with closing(self._connect()) as conn:
                row = conn.execute("SELECT answer FROM responses WHERE key = ?",
                                   (key,)).fetchone()
        except sqlite3.Error as exc:
            raise LLMError(f"cannot read the response cache {self.path}: {exc}",
                           kind="cache", file=str(self.path)) from exc
        if row is None:
            return None
        try:
            return json.loads(row[0])
        except ValueError as exc:
            raise LLMError(f"the recorded answer {key[:16]} in {self.path} is not JSON",
                           kind="cache", file=str(self.path)) from exc

    def put(self, key: str, answer: dict[str, Any], *, model: str, tool: Tool, system: str,
            user: str) -> None:
        row = (key, model, tool.name, tool.version, _sha256(system), user,
               json.dumps(answer, ensure_ascii=False, sort_keys=True), time.time())
        try:
            with closing(self._connect()) as conn, conn:
                conn.execute("INSERT OR REPLACE INTO responses VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                             row)
        except sqlite3.Error as exc:
            raise LLMError(f"cannot write the response cache {self.path}: {exc}",
                           kind="cache", file=str(self.path)) from exc

    def entries(self) -> Iterator[CacheEntry]:
        if not self.path.exists():
            return
        with closing(self._connect()) as conn:
            rows = conn.execute("SELECT key, model, tool, schema, created FROM responses"
                                " ORDER BY created").fetchall()
        for row in rows:
            yield CacheEntry(*row)

    def __len__(self) -> int:
        return sum(1 for _ in self.entries())


def cache_key(model: str, system: str, user: str, tool: Tool) -> str:
    """The content address of one question: sha256 over everything that shapes the answer."""
    return _sha256({"model": model, "system": system, "user": user, "tool": tool.name,
                    "schema": tool.digest})


class LLMClient:
    """One configured model, asked questions that are answered through one forced tool.

    Parameters
    ----------
    model:
        The Anthropic model name; ``$SAFEPLAN_MODEL``, else :data:`DEFAULT_MODEL`, when
        omitted (so that a command line run picks its model without a flag).
    api_key:
        The key; ``ANTHROPIC_API_KEY`` when omitted. Only a cache miss needs one.
    timeout, max_retries:
        Per request, in seconds, and how often the SDK retries a time-out, a connection
        error, 408, 409, 429 or 5xx (529 overloaded included) before giving up.
    http_client:
        An ``httpx2.Client`` for the SDK (tests pass one with a ``MockTransport``).
    cache:
        ``True`` for :func:`default_cache_path`, a path or :class:`ResponseCache`, or
        ``False`` for none.
    offline:
        Answer from the cache only; a miss is an :class:`LLMError` of kind ``cache_miss``.
    """

    def __init__(
        self,
        model: str | None = None,
        *,
        api_key: str | None = None,
        timeout: float = DEFAULT_TIMEOUT,
        max_retries: int = DEFAULT_MAX_RETRIES,
        max_tokens: int = DEFAULT_MAX_TOKENS,
        http_client: httpx2.Client | None = None,
        cache: ResponseCache | str | Path | bool = True,
        offline: bool = False,
    ) -> None:
        if model is None:
            model = os.environ.get("SAFEPLAN_MODEL") or DEFAULT_MODEL
        if not isinstance(model, str) or not model:
            raise LLMError("the model name must be a non-empty string", kind="config")
        self.model = model
        self.timeout = float(timeout)
        self.max_retries = int(max_retries)
        self.max_tokens = int(max_tokens)
        self.offline = offline
        self.cache = _as_cache(cache)
        if offline and self.cache is None:
            raise LLMError("an offline client needs a response cache", kind="config")
        self._api_key = api_key
        self._http_client = http_client
        self._sdk: anthropic.Anthropic | None = None
        self._lock = threading.Lock()

    def key(self, system: str, user: str, tool: Tool) -> str:
        return cache_key(self.model, system, user, tool)

    def call_tool(self, system: str, user: str, tool: Tool) -> dict[str, Any]:
        """The tool input the model answers ``user`` with, under ``system``.

        Raises
        ------
        LLMError
            On an API error, a time-out, a refusal, an answer without the tool call or
            with a tool input that is not a JSON object, and on a miss when offline.
        """
        key = self.key(system, user, tool)
        if self.cache is not None:
            hit = self.cache.get(key)
            if hit is not None:
                return hit
        if self.offline:
            raise LLMError(
                f"no recorded answer of {self.model} for this question (key {key[:16]}, "
                f"tool {tool.name} version {tool.version}) in {self.cache.path}; record it "
                "once with the anthropic extractor and an API key",
                kind="cache_miss", model=self.model, key=key)
        answer = tool_input(self._create(system, user, tool), tool, self.model)
        if self.cache is not None:
            self.cache.put(key, answer, model=self.model, tool=tool, system=system, user=user)
        return answer

    def _client(self) -> anthropic.Anthropic:
        import anthropic

        with self._lock:
            if self._sdk is None:
                key = self._api_key or os.environ.get("ANTHROPIC_API_KEY")
                if not key:
                    raise LLMError(f"no API key for {self.model}: set ANTHROPIC_API_KEY or "
                                   "pass api_key (or replay recorded answers offline)",
                                   kind="no_key", model=self.model)
                self._sdk = anthropic.Anthropic(api_key=key, timeout=self.timeout,
                                                max_retries=self.max_retries,
                                                http_client=self._http_client)
            return self._sdk

    def _create(self, system: str, user: str, tool: Tool) -> object:
        import anthropic

        m = self.model
        try:
            return self._client().messages.create(
                model=m,
                max_tokens=self.max_tokens,
                system=system,
                messages=[{"role": "user", "content": user}],
                tools=[tool.to_param()],
                tool_choice={"type": "tool", "name": tool.name, "disable_parallel_tool_use": True},
            )
        except anthropic.APITimeoutError as exc:
            raise LLMError(f"{m} did not answer within {self.timeout:g} s "
                           f"({self.max_retries} retries)", kind="timeout", model=m) from exc
        except anthropic.APIConnectionError as exc:
            raise LLMError(f"cannot reach the API for {m}: {exc}", kind="connection",
                           model=m) from exc
        except anthropic.APIStatusError as exc:
            kind = {401: "auth", 403: "auth", 429: "rate_limit",
                    529: "overloaded"}.get(exc.status_code, "status")
            raise LLMError(f"the API refused the request to {m} with HTTP {exc.status_code}: "
                           f"{exc.message}", kind=kind, status=exc.status_code, model=m) from exc
        except (anthropic.AnthropicError, ValueError) as exc:
            raise LLMError(f"the API answer for {m} could not be read: "
                           f"{type(exc).__name__}: {exc}", kind="bad_response", model=m) from exc


def tool_input(message: object, tool: Tool, model: str) -> dict[str, Any]:
    """The input of the one call to ``tool`` in ``message``; anything else is an LLMError."""
    from anthropic.types import Message

    if not isinstance(message, Message) or message.content is None:
        raise LLMError(f"the API answer for {model} is not a message", kind="bad_response",
                       model=model)
    if message.stop_reason == "refusal":
        raise LLMError(f"{model} refused to answer", kind="refusal", model=model)
    if message.stop_reason == "max_tokens":
        raise LLMError(f"the answer of {model} was cut off at max_tokens", kind="truncated",
                       model=model)
    calls = [b for b in message.content if getattr(b, "type", None) == "tool_use"
             and getattr(b, "name", None) == tool.name]
    if not calls:
        text = " ".join(getattr(b, "text", "") for b in message.content).strip()
        said = f": {text[:200]!r}" if text else ""
        raise LLMError(f"{model} answered without calling the tool {tool.name}{said}",
                       kind="no_tool_call", model=model)
    if len(calls) > 1:
        raise LLMError(f"{model} called {tool.name} {len(calls)} times; one answer expected",
                       kind="bad_tool_input", model=model)
    value = calls[0].input
    if not isinstance(value, dict):
        raise LLMError(f"the input of {tool.name} from {model} is not a JSON object",
                       kind="bad_tool_input", model=model)
    return value


def _as_cache(cache: ResponseCache | str | Path | bool) -> ResponseCache | None:
    if isinstance(cache, ResponseCache):
        return cache
    if cache is True:
        return ResponseCache(default_cache_path())
    if cache is False or cache is None:
        return None
    return ResponseCache(cache)
