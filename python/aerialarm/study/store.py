"""The results of a study on disk, written as runs complete so that nothing is lost.

    <out>/<scenario>/study.json   what the study is: scenario, base seed, bounds, FMU and
                                  code hashes (identity.py)
    <out>/<scenario>/runs.csv     one row per finished run, appended and fsync'ed
    <out>/<scenario>/.lock        held (flock) by the one process writing the study

A row is one line (text values never contain a newline), so a study killed mid-write
leaves at most one partial last line, which the next open drops. Re-running a study skips
the (index, variant) pairs already in runs.csv. Refused rather than mixed in, each with the
file (and line) named: a study.json that does not match the study being run (another seed,
an edited scenario, other FMUs or code); rows without a study.json; a second writer while
the first holds the lock; a row stored twice or one that is not a row of this study (a
second header, a value that does not parse, a draw that is not this study's).
"""

from __future__ import annotations

import csv
import fcntl
import io
import json
import math
import os
from pathlib import Path
from typing import Callable

from ..errors import UserError
from ..outputs import writable_directory

RUNS = "runs.csv"
MANIFEST = "study.json"
LOCK = ".lock"

TEXT_COLUMNS = {"variant", "verdict", "study", "run", "not_applied"}
BOOL_COLUMNS = {"success", "within_limits", "limits_enforced"}
INT_COLUMNS = {"index", "noise_seed"}


class StudyMismatch(UserError, RuntimeError):
    """The output directory holds another study's results, or rows that are not sound."""


class StudyLocked(StudyMismatch):
    """Another process is writing this study directory."""


def _cell(value) -> str:
    if isinstance(value, bool):
        return "True" if value else "False"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)  # round-trips exactly
    return " ".join(str(value).split())  # one row, one line


def _parse(column: str, text: str):
    if column in TEXT_COLUMNS:
        return text
    if column in BOOL_COLUMNS:
        if text not in ("True", "False"):
            raise ValueError(f"{column} = {text!r} is not True or False")
        return text == "True"
    if column in INT_COLUMNS:
        return int(text)
    return float(text) if text else math.nan


def read_numbered(path: Path) -> list[tuple[int, dict]]:
    """(line number, row) of every complete row of a runs.csv (a partial last line is
    ignored); StudyMismatch naming the file and line of a row that does not parse, has the
    wrong number of cells, or repeats an (index, variant) already stored."""
    if not path.exists():
        return []
    text = path.read_text()
    if not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    lines = list(csv.reader(io.StringIO(text)))
    if not lines:
        return []
    header, out, first = lines[0], [], {}
    for number, cells in enumerate(lines[1:], start=2):
        if len(cells) != len(header):
            raise StudyMismatch(f"{path}:{number}: {len(cells)} cells where the header has "
                                f"{len(header)}: not a row of this study")
        try:
            row = {k: _parse(k, v) for k, v in zip(header, cells)}
        except ValueError as error:
            raise StudyMismatch(f"{path}:{number}: not a row of this study ({error})") from None
        key = (row.get("index"), row.get("variant"))
        if key in first:
            raise StudyMismatch(f"{path}:{number}: run {key[0]} of {key[1]!r} is stored twice "
                                f"(also line {first[key]}); remove one, or --fresh")
        first[key] = number
        out.append((number, row))
    return out


def read_rows(path: Path) -> list[dict]:
    """The complete rows of a runs.csv (see read_numbered)."""
    return [row for _, row in read_numbered(path)]


def _write_json_atomically(path: Path, data) -> None:
    tmp = path.with_suffix(".tmp")
    with tmp.open("w") as f:
        json.dump(data, f, indent=2)
        f.write("\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


class RunStore:
    """The runs.csv and study.json of one study directory, owned by this object (a lock)
    until `close`. `check_row(row)` returns why a stored row is not this study's, or None.
    """

    def __init__(self, directory: Path, identity: dict, *, fresh: bool = False,
                 check_row: Callable[[dict], str | None] | None = None):
        self.directory = Path(directory)
        self.runs_path = self.directory / RUNS
        self.manifest_path = self.directory / MANIFEST
        writable_directory(self.directory, "study directory")
        self._lock = self._acquire()
        try:
            self._open(identity, fresh, check_row)
        except BaseException:
            self.close()
            raise

    def _acquire(self):
        path = self.directory / LOCK
        handle = path.open("a+")
        try:
            fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.seek(0)
            owner = handle.read().strip() or "?"
            handle.close()
            raise StudyLocked(f"{self.directory} is being written by another study (process "
                              f"{owner}): wait for it to finish, or use another --out") from None
        handle.seek(0)
        handle.truncate()
        handle.write(f"{os.getpid()}\n")
        handle.flush()
        return handle

    def close(self) -> None:
        """Releases the directory for the next writer."""
        if self._lock is not None:
            self._lock.close()  # closing the file releases the flock
            self._lock = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def _open(self, identity: dict, fresh: bool, check_row) -> None:
        if fresh:
            self.runs_path.unlink(missing_ok=True)
            self.manifest_path.unlink(missing_ok=True)
        if self.manifest_path.exists():
            try:
                stored = json.loads(self.manifest_path.read_text())
            except ValueError as error:
                raise StudyMismatch(f"{self.manifest_path}: not readable ({error}): use "
                                    "--fresh to discard the study, or another --out") from None
            differ = sorted(k for k in set(stored) | set(identity)
                            if stored.get(k) != identity.get(k))
            if differ:
                raise StudyMismatch(
                    f"{self.directory} holds another study (differs in {', '.join(differ)}): "
                    "use --fresh to discard it, or another --out")
        else:
            self._drop_partial_line()
            if read_numbered(self.runs_path):
                raise StudyMismatch(f"{self.runs_path} holds runs but {self.manifest_path} is "
                                    "missing, so nothing says which study they belong to: use "
                                    "--fresh to discard them, or another --out")
            _write_json_atomically(self.manifest_path, identity)
        self._drop_partial_line()
        numbered = read_numbered(self.runs_path)
        for number, row in numbered:
            problem = check_row(row) if check_row else None
            if problem:
                raise StudyMismatch(f"{self.runs_path}:{number}: {problem}: rows of another "
                                    "study? (--fresh discards them)")
        rows = [row for _, row in numbered]
        self.header = list(rows[0]) if rows else None
        if self.header is None and self.runs_path.exists():
            self.header = next(csv.reader(io.StringIO(self.runs_path.read_text())), None)
        self.done = {(r["index"], r["variant"]) for r in rows}

    def _drop_partial_line(self) -> None:
        if not self.runs_path.exists():
            return
        data = self.runs_path.read_bytes()
        if data and not data.endswith(b"\n"):
            with self.runs_path.open("r+b") as f:
                f.truncate(data.rfind(b"\n") + 1)

    def append(self, row: dict) -> bool:
        """Stores one finished run, durably before returning; False if it was there."""
        key = (row["index"], row["variant"])
        if key in self.done:
            return False
        if self.header is None:
            self.header = list(row)
            self._write_line(self.header)
        if list(row) != self.header:
            raise ValueError(f"run {key}: columns {list(row)} differ from the study's "
                             f"{self.header}")
        self._write_line([_cell(row[k]) for k in self.header])
        self.done.add(key)
        return True

    def _write_line(self, cells: list[str]) -> None:
        buffer = io.StringIO()
        csv.writer(buffer, lineterminator="\n").writerow(cells)
        with self.runs_path.open("a") as f:
            f.write(buffer.getvalue())
            f.flush()
            os.fsync(f.fileno())

    def rows(self) -> list[dict]:
        return read_rows(self.runs_path)
