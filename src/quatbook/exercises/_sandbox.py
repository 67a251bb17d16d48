"""Running a student's function in a child process, under a hard time limit for the whole check.

A checker that tests a student's function forks a child process once per
check (:class:`StudentFunction`). The child holds the function (a fork copies
it, so notebook functions and lambdas work, nothing is pickled), calls it on the
inputs the parent sends, and sends back each result as a plain tree
(:func:`quatbook.exercises._plain.describe`) in JSON. The parent never runs the
student's code: it parses and validates the JSON, builds float arrays itself and
computes the verdict with its own modules, so a function that monkeypatches
numpy, quatbook or the checker changes only the child's copies. The parent
waits with a deadline (:data:`CALL_TIME_LIMIT` per call, :data:`TIME_LIMIT` for
the whole check) and then kills the child's process group with SIGKILL, which no
``except:`` in the student's loop can catch. The child's printed output is
captured and shown after the verdict; its file descriptors 0-2 point to
/dev/null; its address space is limited to :data:`MEMORY_LIMIT` more than the
parent's (Linux) and its CPU time to the time limit.

:func:`run_limited` runs the checker's own symbolic work (sympy, on an
expression rebuilt from allowed nodes) in a child under the same deadline.

Platforms: fork is used wherever ``os.fork`` exists (Linux, macOS, the BSDs).
``spawn`` cannot be used, because it must pickle the function and a function
defined in a notebook cannot be pickled. Where there is no fork (Windows), or
with the environment variable ``QUATBOOK_SANDBOX=thread`` (for example if fork
misbehaves on a macOS system library), the function runs in a worker thread of
the notebook's own process, with the same deadlines: the verdict still comes
in time, but a function that never returns keeps running in the background
until the kernel is restarted, and it is not isolated from the checker's
modules.

Threat model: the answer and the function under test must not influence the
verdict other than through the values the function returns. Code the student
runs in the notebook *before* calling a checker (say, replacing the checker)
is outside it: that only fools the student.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import queue
import select
import signal
import sys
import threading
import time
import warnings

import numpy as np

from ..i18n import translator
from ._plain import Garbled, Plain, describe, validate

_ = translator("exercises")

__all__ = ["TIME_LIMIT", "CALL_TIME_LIMIT", "MEMORY_LIMIT", "METHOD", "SandboxError", "TimeLimit",
           "StudentFunction", "session", "run_limited", "remaining"]

#: Seconds one whole check may spend running the student's code and the symbolic proofs.
TIME_LIMIT = 10.0
#: Seconds one call of the student's function may take.
CALL_TIME_LIMIT = 5.0
#: Bytes of address space the child may take beyond the parent's (Linux; 0 for no limit).
MEMORY_LIMIT = 2 * 2**30
#: "fork" or "thread", see the module docstring.
METHOD = os.environ.get("QUATBOOK_SANDBOX") or ("fork" if hasattr(os, "fork") else "thread")
_MAX_RESPONSE = 4 * 2**20
_MAX_PRINTED = 2000


class SandboxError(Exception):
    """The student's function hung, crashed, ended its process or garbled its output."""


class TimeLimit(Exception):
    """The checker's own work in :func:`run_limited` did not finish in time."""


class _Session:
    def __init__(self, time_limit):
        self.deadline = time.monotonic() + time_limit
        self.time_limit = time_limit
        self.functions = []
        self.printed = []

    def close(self):
        for function in self.functions:
            function.close()
        return "".join(self.printed)


_local = threading.local()


@contextlib.contextmanager
def session(time_limit=None):
    """One check: a deadline shared by every student call and proof inside; closes the children at the end.

    Yields
    ------
    list
        Receives the text the student's code printed, once the session is over.

    Examples
    --------
    >>> with session(2.0) as printed:
    ...     remaining() <= 2.0
    True
    """
    outer = getattr(_local, "session", None)
    if outer is not None:  # a checker that calls another checker shares its session
        yield []
        return
    current = _Session(TIME_LIMIT if time_limit is None else time_limit)
    _local.session = current
    printed = []
    try:
        yield printed
    finally:
        _local.session = None
        printed.append(current.close())


def _current():
    return getattr(_local, "session", None)


def remaining():
    """Seconds left in the current check (:data:`TIME_LIMIT` outside a check)."""
    current = _current()
    return TIME_LIMIT if current is None else current.deadline - time.monotonic()


def _limit_resources(seconds):
    try:
        import resource
    except ImportError:  # not on this platform
        return
    with contextlib.suppress(ValueError, OSError, AttributeError):
        cpu = int(math.ceil(seconds)) + 1
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    if MEMORY_LIMIT and sys.platform.startswith("linux"):
        with contextlib.suppress(ValueError, OSError, AttributeError):
            with open("/proc/self/statm") as statm:
                pages = int(statm.read().split()[0])
            limit = pages * os.sysconf("SC_PAGE_SIZE") + MEMORY_LIMIT
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def _become_child(seconds, keep):
    """In a freshly forked child: own process group, no terminal output, no signals from the notebook.

    Every inherited file descriptor but the pipes in `keep` is closed, so that
    the student's code cannot write into the notebook's sockets.
    """
    with contextlib.suppress(OSError):
        os.setpgid(0, 0)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    devnull = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(devnull, fd)
    low = 3
    for fd in sorted(keep):
        os.closerange(low, fd)
        low = fd + 1
    os.closerange(low, 1 << 16)
    captured = io.StringIO()
    sys.stdout = sys.stderr = captured
    sys.stdin = io.StringIO()
    warnings.simplefilter("ignore")
    _limit_resources(seconds)
    return captured


def _fork():
    with warnings.catch_warnings():  # Python 3.12 warns about fork in a multi-threaded process
        warnings.simplefilter("ignore", DeprecationWarning)
        return os.fork()


def _kill(pid):
    for kill in (lambda: os.killpg(pid, signal.SIGKILL), lambda: os.kill(pid, signal.SIGKILL)):
        with contextlib.suppress(OSError):
            kill()
    with contextlib.suppress(ChildProcessError, OSError):
        os.waitpid(pid, 0)


def _encode_args(args):
    return [{"array": a.tolist()} if isinstance(a, np.ndarray) else float(a) for a in args]


def _decode_args(args):
    return [np.array(a["array"], dtype=float) if isinstance(a, dict) else float(a) for a in args]


def _answer(function, args):
    """In the child: call the function, describe what it returned or what it raised."""
    try:
        with np.errstate(all="ignore"):
            value = function(*args)
        return ["ok", describe(value)]
    except BaseException as error:  # everything the student's code raises, SystemExit included
        try:
            name = type.__dict__["__name__"].__get__(type(error), type)
            message = str(error)
        except BaseException:  # a hostile exception whose __str__ raises
            name, message = "an exception", ""
        return ["raised", name[:60], message[:200]]


class _Sender:
    """In the child: results are written in batches, by a thread every few milliseconds and after each request.

    One write per result would wake the parent thousands of times per check,
    which on a loaded machine costs far more than the work. A result is still
    sent within milliseconds, so that the input of a call that hangs is known.
    """

    def __init__(self, fd, period=0.005):
        self.fd, self.lines, self.lock = fd, [], threading.Lock()
        threading.Thread(target=self._run, args=(period,), daemon=True).start()

    def put(self, line):
        with self.lock:
            self.lines.append(line + "\n")

    def flush(self):
        with self.lock:
            data, self.lines = "".join(self.lines).encode(), []
            while data:
                data = data[os.write(self.fd, data):]

    def _run(self, period):
        while True:
            time.sleep(period)
            self.flush()


def _serve(function, receive, send, captured, flush=None):
    """The child's loop: for each request (a list of argument lists), answer every call in turn."""
    sent = 0
    while True:
        if flush is not None:
            flush()
        request = receive()
        if request is None:
            return
        for args in request:
            response = _answer(function, _decode_args(args))
            printed = ""
            if captured is not None:
                text = captured.getvalue()
                printed, sent = text[sent:_MAX_PRINTED], max(sent, min(len(text), _MAX_PRINTED))
            response.append(printed)
            try:
                line = json.dumps(response)
            except (ValueError, TypeError, RecursionError):
                line = json.dumps(["raised", "an unreadable result", "", ""])
            send(line)


class StudentFunction:
    """A student's function, called in a child process; the results come back as :class:`Plain` trees.

    Parameters
    ----------
    function : callable
        The student's function (a fork copies it to the child).

    Examples
    --------
    >>> f = StudentFunction(lambda x: [x, 2 * x])
    >>> f.call(1.5).tree
    ['List', ['Float', 1.5], ['Float', 3.0]]
    >>> f.close()
    """

    def __init__(self, function):
        self.function = function
        self.pid = None
        self.dead = None
        self.calls = 0
        self._buffer = b""
        self._thread = None
        current = _current()
        self._own_deadline = None if current is not None else time.monotonic() + TIME_LIMIT
        if current is not None:
            current.functions.append(self)

    def _deadline(self):
        current = _current()
        return current.deadline if current is not None else self._own_deadline

    def _limit(self):
        current = _current()
        return current.time_limit if current is not None else TIME_LIMIT

    def _start(self):
        if METHOD == "thread":
            self._requests, self._responses = queue.Queue(), queue.Queue()
            self._thread = threading.Thread(
                target=_serve, args=(self.function, self._requests.get, self._responses.put, None), daemon=True)
            self._thread.start()
            return
        from_parent, to_child = os.pipe()
        from_child, to_parent = os.pipe()
        pid = _fork()
        if pid == 0:  # the child: never returns
            try:
                os.close(to_child)
                os.close(from_child)
                captured = _become_child(self._limit(), keep=(from_parent, to_parent))
                reader = os.fdopen(from_parent, "rb")

                def receive():
                    line = reader.readline()
                    return json.loads(line) if line else None

                sender = _Sender(to_parent)
                _serve(self.function, receive, sender.put, captured, flush=sender.flush)
            finally:
                os._exit(0)
        with contextlib.suppress(OSError):
            os.setpgid(pid, pid)
        os.close(from_parent)
        os.close(to_parent)
        self.pid, self._to_child, self._from_child = pid, to_child, from_child

    def _send(self, request):
        line = json.dumps(request)
        if METHOD == "thread":
            self._requests.put(json.loads(line))
            return
        data = (line + "\n").encode()
        try:
            while data:
                ready = select.select([], [self._to_child], [], max(0.0, self._deadline() - time.monotonic()))[1]
                if not ready:
                    raise _Timeout
                data = data[os.write(self._to_child, data[:65536]):]
        except (BrokenPipeError, OSError):
            raise _Died from None

    def _receive(self, deadline):
        if METHOD == "thread":
            try:
                return self._responses.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                raise _Timeout from None
        while b"\n" not in self._buffer:
            wait = deadline - time.monotonic()
            if wait <= 0:
                raise _Timeout
            if not select.select([self._from_child], [], [], wait)[0]:
                raise _Timeout
            chunk = os.read(self._from_child, 65536)
            if not chunk:
                raise _Died
            self._buffer += chunk
            if len(self._buffer) > _MAX_RESPONSE:
                raise _Garbled
        line, self._buffer = self._buffer.split(b"\n", 1)
        return line.decode("utf-8", "replace")

    def map(self, argument_lists, show=None):
        """Call the function on each argument list; return the results as Plain trees.

        Parameters
        ----------
        argument_lists : list of tuple
            Each tuple holds floats and float arrays.
        show : callable, optional
            ``show(args)``: how to name an input in a message.

        Returns
        -------
        list of Plain or tuple
            A Plain tree per call, or ``("raised", type name, message)`` for a call that raised.

        Raises
        ------
        SandboxError
            If a call does not return in time, the process ends or the output cannot be read.
        """
        show = show or _show
        if self.dead:
            raise SandboxError(self.dead)
        argument_lists = [tuple(args) for args in argument_lists]
        if not argument_lists:
            return []
        results = []
        try:
            if time.monotonic() >= self._deadline():
                raise _Timeout
            if self.pid is None and self._thread is None:
                self._start()
            self._send([_encode_args(args) for args in argument_lists])
            started = time.monotonic()
            for args in argument_lists:
                deadline = min(self._deadline(), started + CALL_TIME_LIMIT)
                text = self._receive(deadline)
                started = time.monotonic()
                self.calls += 1
                results.append(self._parse(text))
        except _Timeout:
            pending = show(argument_lists[len(results)])
            if self._deadline() - time.monotonic() <= 0.01:
                message = (_("Your function used up the {limit:g} s that one check may take: it was called {calls} "
                             "times and had not returned for the input {pending}.").format(
                               limit=self._limit(), calls=self.calls, pending=pending))
            else:
                message = (_("Your function did not return within {limit:g} s for the input {pending}. Is there a "
                  "loop that never ends?").format(limit=CALL_TIME_LIMIT, pending=pending))
            self._stop(message)
        except _Died:
            self._stop(_("Your function ended the checker's process for the input {input}{how}. Does it call "
              "exit() or os._exit()?").format(input=show(argument_lists[len(results)]), how=self._how_it_ended()))
        except _Garbled:
            self._stop(_("Your function's results could not be read back (it wrote into the checker's pipe)."))
        return results

    def call(self, *args):
        """Call the function once: a Plain tree, or raise SandboxError (or return a ``raised`` tuple)."""
        return self.map([args])[0]

    def _parse(self, text):
        try:
            response = json.loads(text)
            if type(response) is not list or len(response) < 2 or response[0] not in ("ok", "raised"):
                raise _Garbled
            printed = response[-1]
            if type(printed) is str and printed:
                current = _current()
                if current is not None:
                    current.printed.append(printed)
            if response[0] == "raised":
                if len(response) != 4 or not all(type(v) is str for v in response[1:3]):
                    raise _Garbled
                return ("raised", response[1], response[2])
            if len(response) != 3:
                raise _Garbled
            validate(response[1])
            return Plain(response[1])
        except (ValueError, RecursionError, Garbled):
            raise _Garbled from None

    def _how_it_ended(self):
        if self.pid is None:
            return ""
        try:
            pid, status = os.waitpid(self.pid, 0)
        except ChildProcessError:
            return ""
        self.pid = None
        if os.WIFSIGNALED(status):
            return _(" (it was killed by signal {signal})").format(signal=os.WTERMSIG(status))
        if os.WIFEXITED(status):
            return _(" (with exit code {code})").format(code=os.WEXITSTATUS(status))
        return ""

    def _stop(self, message):
        self.dead = message
        self.close()
        raise SandboxError(message)

    def close(self):
        """Kill the child (or abandon the worker thread)."""
        if self.pid is not None:
            for fd in (self._to_child, self._from_child):
                with contextlib.suppress(OSError):
                    os.close(fd)
            _kill(self.pid)
            self.pid = None
        if self._thread is not None:
            self._requests.put(None)
            self._thread = None
        self.dead = self.dead or _("The function's process was closed.")


class _Timeout(Exception):
    pass


class _Died(Exception):
    pass


class _Garbled(Exception):
    pass


def _show(args):
    return ", ".join(np.array2string(a, precision=4, separator=", ", suppress_small=True)
                     if isinstance(a, np.ndarray) else f"{a:.4g}" for a in args)


def run_limited(function, *args, time_limit=None):
    """Run the checker's own `function(*args)` in a child, within the check's deadline; return its JSON result.

    For symbolic work (sympy's simplify can take minutes on a large
    expression). The result must be JSON data (numbers, strings, lists).

    Raises
    ------
    TimeLimit
        If it does not finish in time (the child is killed) or fails.

    Examples
    --------
    >>> run_limited(lambda n: sum(range(n)), 10)
    45
    """
    seconds = remaining() if time_limit is None else min(time_limit, remaining())
    if seconds <= 0:
        raise TimeLimit("no time left")
    if METHOD == "thread":
        results = queue.Queue()

        def work():
            try:
                results.put(("ok", json.loads(json.dumps(function(*args)))))
            except BaseException as error:  # reported to the caller as TimeLimit
                results.put(("error", repr(error)))

        threading.Thread(target=work, daemon=True).start()
        try:
            kind, value = results.get(timeout=seconds)
        except queue.Empty:
            raise TimeLimit(f"did not finish within {seconds:.3g} s") from None
        if kind != "ok":
            raise TimeLimit(value)
        return value
    reader, writer = os.pipe()
    pid = _fork()
    if pid == 0:
        try:
            os.close(reader)
            _become_child(seconds, keep=(writer,))
            try:
                text = json.dumps(["ok", function(*args)])
            except BaseException as error:  # reported to the parent
                text = json.dumps(["error", repr(error)[:200]])
            data = text.encode()
            while data:
                data = data[os.write(writer, data):]
        finally:
            os._exit(0)
    with contextlib.suppress(OSError):
        os.setpgid(pid, pid)
    os.close(writer)
    deadline = time.monotonic() + seconds
    chunks = []
    try:
        while True:
            wait = deadline - time.monotonic()
            if wait <= 0 or not select.select([reader], [], [], wait)[0]:
                raise TimeLimit(f"did not finish within {seconds:.3g} s")
            chunk = os.read(reader, 65536)
            if not chunk:
                break
            chunks.append(chunk)
    finally:
        os.close(reader)
        _kill(pid)
    try:
        kind, value = json.loads(b"".join(chunks))
    except (ValueError, TypeError):
        raise TimeLimit("the child ended without a result") from None
    if kind != "ok":
        raise TimeLimit(value)
    return value
