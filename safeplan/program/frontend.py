"""SMART-LLM-style robot Python -> Plan, by reading the program's ``ast``, never running it.

What is understood: skill calls whose first argument is ``robots[i]``, a robot
parameter or a list of robots (each robot then does the skill, one after another);
helper functions called with robots and object names; assignments and loops over
values known before the run (literal lists, ``range`` of constants); ``threading.Thread``
with ``start`` and ``join``; ``time.sleep`` and ``print`` (no effect on the world);
``if __name__ == "__main__":``. Threads started while others run belong to one
parallel phase, closed when no thread is left running; each robot's steps in a phase
form one sequence. A phase built this way allows at least the interleavings Python
allows, so checking it is sound.

Everything else is refused with a ProgramError at its line and column: loops with
bounds known only at run time, conditions, eval/exec, imports other than threading
and time, attribute access beyond ``threading.Thread``, ``time.sleep`` and a thread's
``start``/``join``, unknown functions. Nothing is skipped silently.
"""

from __future__ import annotations

import ast
from collections.abc import Callable
from dataclasses import dataclass, field

from ..domain.plan import SKILLS, Phase, Plan, Step
from ..errors import ProgramError

ALLOWED_IMPORTS = {"threading": {"Thread"}, "time": {"sleep"}}
FORBIDDEN_CALLS = {"eval", "exec", "compile", "__import__", "getattr", "setattr", "globals",
                   "locals", "vars", "open", "input", "breakpoint", "delattr"}
FORBIDDEN_MODULES = {"os", "sys", "subprocess", "shutil", "socket", "pathlib", "importlib"}
NO_EFFECT = {"print", "sleep"}
MAX_DEPTH = 32
MAX_STEPS = 100_000


@dataclass(frozen=True)
class RobotRef:
    index: int


@dataclass(frozen=True)
class RobotList:
    indices: tuple[int, ...] | None  # None: the whole list, length not known


@dataclass(frozen=True)
class Module:
    name: str


@dataclass(frozen=True)
class Builtin:
    name: str  # Thread, sleep, print, range


@dataclass(frozen=True)
class Function:
    node: ast.FunctionDef
    scope: dict = field(compare=False, hash=False)


@dataclass
class Thread:
    target: Function
    args: tuple
    kwargs: dict
    line: int
    started: bool = False
    joined: bool = False
    steps: list[Step] = field(default_factory=list)


@dataclass(frozen=True)
class Method:
    thread: Thread
    name: str


class _Return(Exception):  # noqa: N818 - control flow of the interpreted program
    """A ``return`` in an interpreted helper function."""


def parse_program(source: str, n_robots: int | None = None,
                  filename: str = "<program>") -> Plan:
    """The Plan a robot program describes; ``n_robots`` bounds ``robots[i]`` when known."""
    try:
        tree = ast.parse(source, filename=filename)
    except SyntaxError as exc:
        raise ProgramError(f"not Python: {exc.msg}", file=filename, line=exc.lineno,
                           column=exc.offset) from exc
    except ValueError as exc:  # text that is not valid Unicode (lone surrogates)
        raise ProgramError(f"not Python: {exc}", file=filename) from exc
    except (RecursionError, MemoryError) as exc:
        raise ProgramError("not Python that can be read: nested too deeply",
                           file=filename) from exc
    reader = _Reader(filename, n_robots)
    try:
        reader.block(tree.body, reader.globals)
        reader.close_phase(tree)
    except RecursionError as exc:
        raise ProgramError("the program nests expressions too deeply to be read",
                           file=filename) from exc
    return Plan(tuple(reader.phases), source=source)


class _Reader:
    def __init__(self, filename: str, n_robots: int | None) -> None:
        self.filename = filename
        self.n_robots = n_robots
        all_robots = tuple(range(n_robots)) if n_robots is not None else None
        self.globals: dict = {"robots": RobotList(all_robots), "range": Builtin("range"),
                              "print": Builtin("print"), "__name__": "__main__"}
        self.phases: list[Phase] = []
        self.running: list[Thread] = []
        self.sink: Callable[[Step], None] | None = None
        self.depth = 0
        self.count = 0

    def error(self, node: ast.AST, message: str) -> ProgramError:
        return ProgramError(message, file=self.filename, line=getattr(node, "lineno", None),
                            column=getattr(node, "col_offset", -1) + 1 or None)

    # ------------------------------------------------------------ statements
    def block(self, body: list[ast.stmt], scope: dict) -> None:
        for stmt in body:
            self.statement(stmt, scope)

    def statement(self, node: ast.stmt, scope: dict) -> None:
        if isinstance(node, ast.Import | ast.ImportFrom):
            self.imports(node, scope)
        elif isinstance(node, ast.FunctionDef):
            if node.decorator_list:
                raise self.error(node, f"decorators on {node.name} are not interpreted")
            scope[node.name] = Function(node, scope)
        elif isinstance(node, ast.Expr):
            if not (isinstance(node.value, ast.Constant) and isinstance(node.value.value, str)):
                self.value(node.value, scope)
        elif isinstance(node, ast.Assign):
            self.assign(node, scope)
        elif isinstance(node, ast.For):
            self.loop(node, scope)
        elif isinstance(node, ast.If):
            if not _is_main_guard(node.test):
                raise self.error(node, "a condition is known only when the program runs; "
                                       "only `if __name__ == \"__main__\":` is interpreted")
            self.block(node.body, scope)
        elif isinstance(node, ast.Return):
            if node.value is not None:
                self.value(node.value, scope)
            raise _Return()
        elif not isinstance(node, ast.Pass):
            raise self.error(node, f"{type(node).__name__} statements are not interpreted")

    def imports(self, node: ast.Import | ast.ImportFrom, scope: dict) -> None:
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name not in ALLOWED_IMPORTS:
                    raise self.error(node, f"import of {alias.name}: only threading and "
                                           "time may be imported")
                scope[alias.asname or alias.name] = Module(alias.name)
            return
        allowed = ALLOWED_IMPORTS.get(node.module or "")
        for alias in node.names:
            if allowed is None or alias.name not in allowed:
                raise self.error(node, f"from {node.module} import {alias.name}: only "
                                       "threading.Thread and time.sleep may be imported")
            scope[alias.asname or alias.name] = Builtin(alias.name)

    def assign(self, node: ast.Assign, scope: dict) -> None:
        value = self.value(node.value, scope)
        for target in node.targets:
            self.bind(target, value, scope)

    def bind(self, target: ast.expr, value, scope: dict) -> None:
        if isinstance(target, ast.Name):
            scope[target.id] = value
        elif isinstance(target, ast.Tuple | ast.List) and isinstance(value, tuple | list):
            if len(target.elts) != len(value):
                raise self.error(target, "unpacking needs as many names as values")
            for t, v in zip(target.elts, value, strict=True):
                self.bind(t, v, scope)
        else:
            raise self.error(target, "only names can be assigned")

    def loop(self, node: ast.For, scope: dict) -> None:
        if node.orelse:
            raise self.error(node, "for-else is not interpreted")
        items = self.value(node.iter, scope)
        if isinstance(items, RobotList):
            items = [RobotRef(i) for i in self.indices(items, node)]
        if not isinstance(items, list | tuple | range):
            raise self.error(node.iter, "a loop's bounds must be known before the run: a "
                                        "literal list or range() of constants")
        for item in items:
            self.bind(node.target, item, scope)
            for stmt in node.body:
                if isinstance(stmt, ast.Break | ast.Continue):
                    raise self.error(stmt, "break and continue are not interpreted")
                self.statement(stmt, scope)

    # ------------------------------------------------------------ expressions
    def value(self, node: ast.expr, scope: dict):
        if isinstance(node, ast.Constant):
            return node.value
        if isinstance(node, ast.Name):
            return self.lookup(node, scope)
        if isinstance(node, ast.Tuple | ast.List):
            return [self.value(e, scope) for e in node.elts] if isinstance(node, ast.List) \
                else tuple(self.value(e, scope) for e in node.elts)
        if isinstance(node, ast.Subscript):
            return self.subscript(node, scope)
        if isinstance(node, ast.Attribute):
            return self.attribute(node, scope)
        if isinstance(node, ast.Call):
            return self.call(node, scope)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            inner = self.value(node.operand, scope)
            if isinstance(inner, int | float) and not isinstance(inner, bool):
                return -inner
        raise self.error(node, f"{type(node).__name__} expressions are not interpreted")

    def lookup(self, node: ast.Name, scope: dict):
        for where in (scope, self.globals):
            if node.id in where:
                return where[node.id]
        if node.id in SKILLS:
            return Builtin(node.id)
        if node.id in FORBIDDEN_CALLS:
            raise self.error(node, f"{node.id} is refused: the program must be readable "
                                   "without running it")
        if node.id in FORBIDDEN_MODULES:
            raise self.error(node, f"{node.id} is not available to robot programs")
        raise self.error(node, f"unknown name {node.id}")

    def subscript(self, node: ast.Subscript, scope: dict):
        base = self.value(node.value, scope)
        index = self.value(node.slice, scope)
        if not isinstance(index, int) or isinstance(index, bool):
            raise self.error(node, "an index must be an integer known before the run")
        if isinstance(base, RobotList):
            indices = base.indices
            if indices is None:
                if index < 0:
                    raise self.error(node, "negative robot index without a robot list")
                return RobotRef(index)
            if not -len(indices) <= index < len(indices):
                raise self.error(node, f"robot index {index} out of range: "
                                       f"{len(indices)} robots")
            return RobotRef(indices[index])
        if isinstance(base, list | tuple) and -len(base) <= index < len(base):
            return base[index]
        raise self.error(node, "only robot lists and literal lists can be indexed")

    def attribute(self, node: ast.Attribute, scope: dict):
        base = self.value(node.value, scope)
        if isinstance(base, Module) and node.attr in ALLOWED_IMPORTS[base.name]:
            return Builtin(node.attr)
        if isinstance(base, Thread) and node.attr in ("start", "join"):
            return Method(base, node.attr)
        raise self.error(node, f"attribute {node.attr} is not interpreted; only "
                               "threading.Thread, time.sleep, start() and join()")

    def indices(self, robots: RobotList, node: ast.AST) -> tuple[int, ...]:
        if robots.indices is None:
            raise self.error(node, "the whole robot list is used, but its length is unknown")
        return robots.indices

    # ------------------------------------------------------------ calls
    def call(self, node: ast.Call, scope: dict):
        func = self.value(node.func, scope)
        if isinstance(func, Method):
            return self.method(func, node)
        if isinstance(func, Function):
            args = [self.value(a, scope) for a in node.args]
            kwargs = {k.arg: self.value(k.value, scope) for k in node.keywords if k.arg}
            return self.invoke(func, args, kwargs, node)
        if not isinstance(func, Builtin):
            raise self.error(node, "only skills, helper functions and threading are called")
        if func.name in SKILLS:
            return self.skill(func.name, node, scope)
        if func.name == "Thread":
            return self.thread(node, scope)
        args = [self.value(a, scope) for a in node.args]
        if func.name == "range":
            if not args or not all(isinstance(a, int) for a in args):
                raise self.error(node, "range() needs integer constants")
            return range(*args)
        if func.name in NO_EFFECT:
            return None
        raise self.error(node, f"unknown function {func.name}")

    def invoke(self, func: Function, args: list, kwargs: dict, node: ast.AST) -> None:
        if self.depth >= MAX_DEPTH:
            raise self.error(node, f"helper calls nest deeper than {MAX_DEPTH}")
        local = dict(func.scope)
        local.update(self.arguments(func.node, args, kwargs, node))
        self.depth += 1
        try:
            self.block(func.node.body, local)
        except _Return:
            pass
        finally:
            self.depth -= 1

    def arguments(self, fn: ast.FunctionDef, args: list, kwargs: dict, node: ast.AST) -> dict:
        spec = fn.args
        if spec.vararg or spec.kwarg or spec.kwonlyargs or spec.posonlyargs:
            raise self.error(fn, f"{fn.name}: only plain parameters are interpreted")
        names = [a.arg for a in spec.args]
        if len(args) > len(names):
            raise self.error(node, f"{fn.name} takes {len(names)} arguments")
        bound = dict(zip(names, args, strict=False))
        defaults = dict(zip(names[len(names) - len(spec.defaults):], spec.defaults,
                            strict=True))
        for name in names[len(args):]:
            if name in kwargs:
                bound[name] = kwargs.pop(name)
            elif name in defaults:
                bound[name] = self.value(defaults[name], self.globals)
            else:
                raise self.error(node, f"{fn.name}: no value for parameter {name}")
        if kwargs:
            raise self.error(node, f"{fn.name}: unknown parameters {sorted(kwargs)}")
        return bound

    def skill(self, name: str, node: ast.Call, scope: dict) -> None:
        if node.keywords:
            raise self.error(node, f"{name} takes positional arguments")
        if not node.args:
            raise self.error(node, f"{name} needs a robot")
        who = self.value(node.args[0], scope)
        objects = [self.value(a, scope) for a in node.args[1:]]
        arity = 2 if name == "PutObject" else 1
        if len(objects) != arity or not all(isinstance(o, str) for o in objects):
            raise self.error(node, f"{name} takes a robot and {arity} object name"
                                   f"{'s' if arity > 1 else ''}")
        if isinstance(who, RobotRef):
            robots: tuple[int, ...] = (who.index,)
        elif isinstance(who, RobotList):
            robots = self.indices(who, node)
        elif isinstance(who, list) and who and all(isinstance(r, RobotRef) for r in who):
            robots = tuple(r.index for r in who)
        else:
            raise self.error(node.args[0], f"{name}: the first argument must be a robot")
        for r in robots:
            self.emit(Step(r, name, tuple(objects), node.lineno), node)

    def emit(self, step: Step, node: ast.AST) -> None:
        self.count += 1
        if self.count > MAX_STEPS:
            raise self.error(node, f"more than {MAX_STEPS} steps")
        if self.sink is not None:
            self.sink(step)
            return
        if self.running:
            raise self.error(node, "a skill runs in the main program while threads run; "
                                   "join the threads first")
        self.phases.append(Phase(((step.robot, (step,)),)))

    # ------------------------------------------------------------ threads
    def thread(self, node: ast.Call, scope: dict) -> Thread:
        if node.args:
            raise self.error(node, "threading.Thread takes target= and args= keywords")
        kw = {k.arg: k.value for k in node.keywords}
        unknown = set(kw) - {"target", "args", "kwargs"}
        if unknown or "target" not in kw:
            raise self.error(node, "threading.Thread(target=f, args=(...)) is interpreted")
        target = self.value(kw["target"], scope)
        if not isinstance(target, Function):
            raise self.error(node, "a thread's target must be a helper function")
        args = self.value(kw["args"], scope) if "args" in kw else ()
        kwargs = self.value(kw["kwargs"], scope) if "kwargs" in kw else {}
        if not isinstance(args, tuple | list):
            raise self.error(node, "args= must be a tuple")
        return Thread(target, tuple(args), dict(kwargs or {}), node.lineno)

    def method(self, m: Method, node: ast.Call) -> None:
        t = m.thread
        if m.name == "start":
            if t.started:
                raise self.error(node, "a thread is started twice")
            if self.sink is not None:
                raise self.error(node, "threads started inside threads are not interpreted")
            t.started = True
            self.sink = t.steps.append
            try:
                self.invoke(t.target, list(t.args), dict(t.kwargs), node)
            finally:
                self.sink = None
            self.running.append(t)
            return
        if not t.started:
            raise self.error(node, "join() of a thread that was never started")
        t.joined = True
        if all(r.joined for r in self.running):
            self.close_phase(node)

    def close_phase(self, node: ast.AST) -> None:
        """Every thread started since the last phase runs alongside the others."""
        if not self.running:
            return
        per_robot: dict[int, list[Step]] = {}
        owner: dict[int, Thread] = {}
        for t in self.running:
            for s in t.steps:
                first = owner.setdefault(s.robot, t)
                if first is not t:
                    raise self.error(node, f"robots[{s.robot}] runs in two threads at once "
                                           f"(made at lines {first.line} and {t.line})")
                per_robot.setdefault(s.robot, []).append(s)
        self.running = []
        if per_robot:
            self.phases.append(Phase(tuple((r, tuple(ss)) for r, ss in per_robot.items())))


def _is_main_guard(test: ast.expr) -> bool:
    return (isinstance(test, ast.Compare) and isinstance(test.left, ast.Name)
            and test.left.id == "__name__" and len(test.comparators) == 1
            and isinstance(test.comparators[0], ast.Constant)
            and test.comparators[0].value == "__main__")
