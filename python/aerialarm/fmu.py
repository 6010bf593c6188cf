"""A thin, name-based handle on one FMU instance, over FMPy's `FMU2Slave`.

FMPy's slave class speaks value references; scripts and tests want names, typed setters and
one call that reads many outputs. Extraction is cached per archive *content* (a file replaced
at the same path is a new FMU), so that tests and parameter studies can instantiate the same
FMU thousands of times cheaply; the unpacked copies are removed when the process ends.

Every failing FMI call outside the stepping loop raises `FmuError`, whose message carries
what the FMU itself logged (its reason), not only FMPy's "fmi2SetReal failed with status 3".
"""

from __future__ import annotations

import atexit
import hashlib
import os
import shutil
import threading
from ctypes import byref
from pathlib import Path
from typing import Iterable

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.logging import addLoggerProxy

from .errors import UserError


class FmuError(UserError, FMICallException, RuntimeError):
    """An FMI call that failed, with the FMU's own log messages of that call. Still an
    FMPy FMICallException (with its `status`), for callers that catch those."""

    def __init__(self, message: str, status: int | None = None):
        Exception.__init__(self, message)
        self.message, self.status = message, status

    def __str__(self) -> str:
        return self.message

    def __reduce__(self):  # crosses the pipe from an isolated run intact
        return (type(self), (self.message, self.status))


#: {sha256 of the archive: (model description, unpacked directory)}, for this process.
_UNPACKED: dict[str, tuple[object, str]] = {}
#: Directories this process unpacked, removed at its exit (a forked child inherits the list
#: but leaves with os._exit, so it never removes what its parent still uses).
_OWNED: list[tuple[int, str]] = []
_LOCK = threading.Lock()


def digest(path: Path | str) -> str:
    """The SHA-256 of an FMU archive: what identifies it, wherever it lies."""
    try:
        data = Path(path).read_bytes()
    except OSError as error:
        raise FmuError(f"cannot read the FMU {path}: {error.strerror or error}") from None
    return hashlib.sha256(data).hexdigest()


def unpacked(path: Path | str) -> tuple[object, str]:
    """(model description, unpacked directory) of the FMU at `path`, cached by content."""
    key = digest(path)
    with _LOCK:
        if key not in _UNPACKED:
            try:
                description = read_model_description(str(path))
            except Exception as error:
                raise FmuError(f"{path}: not a readable FMU ({error})") from None
            directory = extract(str(path))
            _OWNED.append((os.getpid(), str(directory)))
            _UNPACKED[key] = (description, str(directory))
        return _UNPACKED[key]


def describe(path: Path | str):
    """The model description of the FMU at `path` (cached by content)."""
    return unpacked(path)[0]


@atexit.register
def _remove_unpacked() -> None:
    for pid, directory in _OWNED:
        if pid == os.getpid():
            shutil.rmtree(directory, ignore_errors=True)


def _unpacked(path: str):
    """Kept for callers of the former path-keyed cache."""
    return unpacked(path)


class Fmu:
    """One instantiated co-simulation FMU, initialized and ready to step."""

    def __init__(self, path: Path | str, start_values: dict | None = None, *,
                 start_time: float = 0.0, stop_time: float | None = None,
                 instance_name: str = "instance", logger=None, initialize: bool = True):
        """With `initialize` false the instance is left in initialization mode, so that a
        master can set inputs from other FMUs' initial outputs before `exit_initialization`.
        """
        description, directory = unpacked(path)
        self.description = description
        self.variables = {v.name: v for v in description.modelVariables}
        if description.coSimulation is None:
            raise FmuError(f"{path}: {description.modelName} is not a Co-Simulation FMU")
        self.slave = FMU2Slave(guid=description.guid, unzipDirectory=directory,
                               modelIdentifier=description.coSimulation.modelIdentifier,
                               instanceName=instance_name)
        self.messages: list[tuple[int, str, str]] = []
        self._callbacks = self._capturing_callbacks(logger)
        self._instantiated = False
        try:
            self._call("fmi2Instantiate", lambda: self.slave.instantiate(
                loggingOn=False, callbacks=self._callbacks))
        except BaseException:
            self._unload()
            raise
        self._instantiated = True
        # From here on an instance exists: whatever fails before the caller holds this
        # object must free it, or every failing setup leaks one instance.
        try:
            self._call("fmi2SetupExperiment", lambda: self.slave.setupExperiment(
                startTime=start_time, stopTime=stop_time))
            self.time = start_time
            self.set(**(start_values or {}))
            self._call("fmi2EnterInitializationMode", self.slave.enterInitializationMode)
            if initialize:
                self.exit_initialization()
        except BaseException:
            self.free()
            raise

    def exit_initialization(self) -> None:
        self._call("fmi2ExitInitializationMode", self.slave.exitInitializationMode)

    def _call(self, what: str, call):
        """Runs one FMI call; on failure raises FmuError with what the FMU logged meanwhile
        (its reason), the model's name and the call."""
        before = len(self.messages)
        try:
            return call()
        except FMICallException as error:
            reason, status = error, getattr(error, "status", None)
        except Exception as error:  # FMPy raises plain Exceptions, e.g. a NULL instance
            reason, status = error, None
        logged = "; ".join(m for _, _, m in self.messages[before:] if m)
        if logged:
            raise FmuError(f"{self.description.modelName}: {what} failed: {logged}", status)
        raise FmuError(f"{self.description.modelName}: {what} failed ({reason}); the FMU "
                       "logged no reason", status)

    def _unload(self) -> None:
        try:
            self.slave.freeLibrary()
        except Exception:
            pass

    def _capturing_callbacks(self, forward):
        """Callbacks whose logger records (status, category, message) in `self.messages`
        (and forwards them to `forward` if given). FMPy's native proxy formats the variadic
        message before it reaches Python."""

        def log(_env, _instance, status, category, message):
            entry = (int(status), category.decode(errors="replace"),
                     message.decode(errors="replace"))
            self.messages.append(entry)
            if forward is not None:
                forward(*entry)

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(callbacks))
        return callbacks

    def vr(self, name: str) -> int:
        try:
            return self.variables[name].valueReference
        except KeyError:
            raise FmuError(f"{self.description.modelName} has no variable {name!r}") from None

    def set(self, **values) -> None:
        for name, value in values.items():
            kind = self.variables[name].type if name in self.variables else None
            if kind is None:
                raise FmuError(f"{self.description.modelName} has no variable {name!r}")
            vr = [self.vr(name)]
            if kind == "Real":
                self._call(f"fmi2SetReal({name} = {float(value)!r})",
                           lambda: self.slave.setReal(vr, [float(value)]))
            elif kind == "Integer":
                self._call(f"fmi2SetInteger({name} = {int(value)})",
                           lambda: self.slave.setInteger(vr, [int(value)]))
            elif kind == "Boolean":
                self._call(f"fmi2SetBoolean({name} = {bool(value)})",
                           lambda: self.slave.setBoolean(vr, [bool(value)]))
            else:
                raise FmuError(f"{self.description.modelName}: {name} has the unsupported "
                               f"type {kind}")

    def reals(self, names: Iterable[str]) -> np.ndarray:
        vrs = [self.vr(n) for n in names]
        return np.array(self._call("fmi2GetReal", lambda: self.slave.getReal(vrs)))

    def real(self, name: str) -> float:
        vr = [self.vr(name)]
        return float(self._call(f"fmi2GetReal({name})", lambda: self.slave.getReal(vr))[0])

    def boolean(self, name: str) -> bool:
        vr = [self.vr(name)]
        return bool(self._call(f"fmi2GetBoolean({name})",
                               lambda: self.slave.getBoolean(vr))[0])

    def step(self, h: float) -> None:
        self._call(f"fmi2DoStep(t = {self.time:g} s, h = {h:g} s)",
                   lambda: self.slave.doStep(currentCommunicationPoint=self.time,
                                             communicationStepSize=h))
        self.time += h

    def free(self) -> None:
        """Terminates (when the state machine allows it) and frees the instance; a second
        call does nothing."""
        if not self._instantiated:
            return
        self._instantiated = False
        try:
            self.slave.terminate()
        except FMICallException:
            pass  # e.g. after an fmi2Error, where only freeing is allowed
        self.slave.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()
        return False
