"""Outputs written whole or not at all, and never over a user's file unless asked."""

from __future__ import annotations

import io
import json
import os
import shutil
import tempfile
from pathlib import Path

import numpy as np

from tilldyn.errors import InputError


def _umask() -> int:
    """The process's file-creation mask (reading it means setting it, so set it back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _replace_atomically(path: Path, write) -> None:
    """Write `path` through a temporary file beside it, renamed into place when complete."""
    handle, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(handle, "wb") as stream:
            write(stream)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes files private; outputs are not
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_csv(path: Path, columns: dict[str, np.ndarray]) -> None:
    """Write equal-length columns as CSV with a one-line header of their names."""
    buffer = io.StringIO()
    np.savetxt(buffer, np.column_stack(list(columns.values())), fmt="%.10g", delimiter=",",
               header=",".join(columns), comments="")
    _replace_atomically(path, lambda stream: stream.write(buffer.getvalue().encode()))


def write_csv_rows(path: Path, header: list[str], rows: list[list]) -> None:
    """Write rows of mixed cells as CSV; ``None`` as an empty cell."""
    import csv

    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    for row in rows:
        writer.writerow(["" if cell is None else (f"{cell:.10g}" if isinstance(cell, float)
                                                   else cell) for cell in row])
    _replace_atomically(path, lambda stream: stream.write(buffer.getvalue().encode()))


def write_json(path: Path, data) -> None:
    """Write `data` as indented JSON (``None`` as ``null``)."""
    text = json.dumps(data, indent=2, allow_nan=False) + "\n"
    _replace_atomically(path, lambda stream: stream.write(text.encode()))


def write_figure(path: Path, figure) -> None:
    """Save a matplotlib figure as PNG."""
    _replace_atomically(path, lambda stream: figure.savefig(stream, format="png", dpi=120))


class Outputs:
    """A command's output files, staged together and moved into `out` only if all succeed.

    Parameters
    ----------
    out : Path
        The output folder; created, with any missing parents, if missing (and removed again
        if the command fails).
    names : iterable of str
        The file names the command will write.
    force : bool
        Whether existing files of those names may be replaced. Other files are never touched.

    Raises
    ------
    InputError
        If `out` is not a folder, or one of the files exists and `force` is not set; checked
        before anything is written.
    """

    def __init__(self, out: Path, names, force: bool = False):
        self.out = Path(out)
        self.names = list(names)
        if self.out.exists() and not self.out.is_dir():
            raise InputError(f"--out {self.out}: exists and is not a folder; name a folder")
        taken = [name for name in self.names if (self.out / name).exists()]
        if taken and not force:
            raise InputError(f"--out {self.out}: {taken[0]} exists; pass --force to replace "
                             "tilldyn's files there, or choose another folder")
        self._created: Path | None = None
        self._staging: Path | None = None

    def path(self, name: str) -> Path:
        """Where to write output `name` while the command runs."""
        if name not in self.names:
            raise KeyError(name)
        return self._staging / name

    def __enter__(self) -> "Outputs":
        try:
            # The outermost folder this creates, to remove again if the command fails.
            missing = [p for p in (self.out, *self.out.parents) if not p.exists()]
            self._created = missing[-1] if missing else None
            self.out.mkdir(parents=True, exist_ok=True)
            self._staging = Path(tempfile.mkdtemp(prefix=".tilldyn-", dir=self.out))
        except OSError as error:
            raise InputError(f"--out {self.out}: cannot write there ({error.strerror})") from None
        return self

    def __exit__(self, kind, error, trace) -> None:
        try:
            if kind is None:
                for name in self.names:
                    os.replace(self._staging / name, self.out / name)
        finally:
            shutil.rmtree(self._staging, ignore_errors=True)
            if kind is not None and self._created is not None:
                shutil.rmtree(self._created, ignore_errors=True)
