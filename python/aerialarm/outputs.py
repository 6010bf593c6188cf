"""Output directories checked before anything is computed: a read-only directory or an
`--out` that is a file must be reported in a line at once, not as a traceback after minutes
of runs whose results then have nowhere to go."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from .errors import UserError


class OutputError(UserError, OSError):
    """An output path that cannot be written; the message names it and says why."""


def writable_directory(path: Path, what: str = "output directory") -> Path:
    """Creates `path` (and parents) if needed and proves it writable by creating and
    removing a file in it."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputError(f"{what} {path} exists and is not a directory")
    try:
        path.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=path, prefix=".aerialarm-probe-")
        os.close(fd)
        os.unlink(probe)
    except OSError as error:
        raise OutputError(f"{what} {path} cannot be written: "
                          f"{error.strerror or error}") from None
    return path


def inside(root: Path, name: str) -> Path:
    """`root`/`name`, refused unless it stays inside `root` (scenario names are checked to
    be one plain path component; this holds whatever reached here)."""
    root = Path(root).resolve()
    target = (root / name).resolve()
    if target.parent != root:
        raise OutputError(f"{name!r} would be written outside {root}")
    return root / name


def prepare_outputs(out: Path, names: list[str]) -> None:
    """`out` and `out`/<name> for every study, created and writable, or OutputError."""
    writable_directory(out)
    for name in names:
        writable_directory(inside(out, name), "study directory")
