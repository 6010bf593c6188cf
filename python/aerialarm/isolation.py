"""Running one closed loop in a child process, so that an FMU that crashes (a segfault in
its native code, an abort) ends that run, not the command or the study.

The project's own FMUs are trusted to run in the calling process (they are tested through
their C ABI for exactly that); any other FMU — a user's controller, built by a tool nobody
here controls — runs each closed-loop run in a forked child that sends its result back
through a pipe. Forking keeps the cost near zero (no interpreter start, FMPy already
imported, the FMU already unpacked by the parent); the child leaves with `os._exit`, so it
never runs the parent's exit handlers (which remove the unpacked FMUs).
"""

from __future__ import annotations

import faulthandler
import os
import pickle
import signal

from .errors import UserError


class FmuCrashed(UserError, RuntimeError):
    """The child process running an FMU died instead of returning."""

    def __init__(self, how: str):
        super().__init__(how)
        self.how = how


def _portable(error: BaseException, why: Exception) -> BaseException:
    """An error that crosses the pipe in place of one pickle refused: an FMU's error stays
    an FmuError with its message and status (what callers catch); anything else becomes a
    RuntimeError that says what it was and why it could not be sent as it was."""
    from .fmu import FmuError

    if isinstance(error, FmuError):
        return FmuError(str(error), getattr(error, "status", None))
    return RuntimeError(f"{type(error).__name__}: {error} (not picklable: {why})")


def _describe(status: int) -> str:
    if os.WIFSIGNALED(status):
        number = os.WTERMSIG(status)
        try:
            name = f" ({signal.Signals(number).name})"
        except ValueError:
            name = ""
        return f"signal {number}{name}"
    return f"exit status {os.waitstatus_to_exitcode(status)} without a result"


def run_in_child(function, *args):
    """`function(*args)` computed in a forked child: its return value, or the exception it
    raised, re-raised here; FmuCrashed if the child died without answering."""
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child
        os.close(read_end)
        # A crash is reported by the parent as a verdict; a Python traceback dump of the
        # child (pytest, -X faulthandler) would only repeat it as noise.
        faulthandler.disable()
        try:
            try:
                payload = pickle.dumps((True, function(*args)))
            except BaseException as error:  # noqa: BLE001 - everything goes to the parent
                try:
                    payload = pickle.dumps((False, error))
                except Exception as why:  # noqa: BLE001 - the parent still gets the error
                    payload = pickle.dumps((False, _portable(error, why)))
            with os.fdopen(write_end, "wb") as pipe:
                pipe.write(payload)
        finally:
            os._exit(0)
    os.close(write_end)
    with os.fdopen(read_end, "rb") as pipe:
        data = pipe.read()  # to EOF: the child has written everything or died
    _, status = os.waitpid(pid, 0)
    if not data:
        raise FmuCrashed(_describe(status))
    ok, value = pickle.loads(data)
    if ok:
        return value
    raise value
