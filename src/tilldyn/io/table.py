"""CSV tables whose header names each column with its unit: ``speed [km/h],draft [kN]``."""

from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tilldyn import units
from tilldyn.errors import InputError, hint

_HEADER = re.compile(r"^\s*(?P<name>[^\[\]]*?)\s*\[(?P<unit>[^\[\]]*)\]\s*$")


@dataclass(frozen=True)
class Column:
    """A column of a unit-headed CSV table.

    Parameters
    ----------
    name : str
        The header's name, without the unit.
    unit : str
        The header's unit, as written.
    values : ndarray
        The cells, as written (not converted).
    """

    name: str
    unit: str
    values: np.ndarray

    def to_si(self, dim: units.Dim, path: Path) -> np.ndarray:
        """The values converted to the SI unit of `dim`."""
        try:
            scale = units.to_si(f"1 {self.unit}", dim)
            offset = units.to_si(f"0 {self.unit}", dim)
        except ValueError:
            raise InputError(
                f"{path}: column '{self.name} [{self.unit}]': the unit is not a {dim.label}; "
                f"write it like '{self.name} [{dim.example.split(' ', 1)[1]}]'"
            ) from None
        return offset + scale * self.values


def read_table(path: Path) -> dict[str, Column]:
    """Read a CSV file whose header cells are ``name [unit]``.

    Raises
    ------
    InputError
        Naming the file, and the row or column, of the first problem.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"{path}: cannot read it as text ({error})") from None
    rows = list(csv.reader(text.splitlines()))
    if not rows:
        raise InputError(f"{path}: the file is empty; expected a header such as 't [s],F_t [kN]'")
    names, unit_of = [], {}
    for k, cell in enumerate(rows[0]):
        match = _HEADER.match(cell)
        if not match or not match["name"]:
            raise InputError(
                f"{path}: header cell {k + 1} {cell!r} has no unit; write it as 'name [unit]'"
            )
        if match["name"] in unit_of:
            raise InputError(f"{path}: column '{match['name']}' appears twice in the header")
        names.append(match["name"])
        unit_of[match["name"]] = match["unit"].strip()
    data = np.empty((len(rows) - 1, len(names)))
    for r, row in enumerate(rows[1:], start=2):
        if len(row) != len(names):
            raise InputError(f"{path}: row {r} has {len(row)} cells; the header has {len(names)}")
        for k, cell in enumerate(row):
            try:
                data[r - 2, k] = float(cell)
            except ValueError:
                raise InputError(
                    f"{path}: row {r}, column '{names[k]}': {cell!r} is not a number"
                ) from None
            if not math.isfinite(data[r - 2, k]):
                raise InputError(
                    f"{path}: row {r}, column '{names[k]}': {cell!r} is not a finite number"
                )
    return {name: Column(name, unit_of[name], data[:, k]) for k, name in enumerate(names)}


def pick(table: dict[str, Column], name: str | None, position: int, path: Path) -> Column:
    """The column called `name`, or the one at `position` when no name is given."""
    if name is None:
        if len(table) <= position:
            raise InputError(f"{path}: expected at least {position + 1} columns, found {len(table)}")
        return list(table.values())[position]
    if name not in table:
        raise InputError(
            f"{path}: no column '{name}'{hint(name, table, 'columns are')}"
        )
    return table[name]


def read_series(path: Path, time_column=None, force_column=None) -> tuple[np.ndarray, np.ndarray]:
    """Read a traction record: knot times [s], strictly increasing, and forces [N]."""
    table = read_table(path)
    t = pick(table, time_column, 0, path)
    F = pick(table, force_column, 1, path)
    t_si, F_si = t.to_si(units.TIME, path), F.to_si(units.FORCE, path)
    if len(t_si) < 2:
        raise InputError(f"{path}: a series needs at least 2 rows, found {len(t_si)}")
    steps = np.diff(t_si)
    if np.any(steps <= 0):
        r = int(np.argmax(steps <= 0)) + 3
        raise InputError(f"{path}: row {r}, column '{t.name}': time must increase row by row")
    if np.any(F_si < 0):
        r = int(np.argmax(F_si < 0)) + 2
        raise InputError(f"{path}: row {r}, column '{F.name}': traction must be at least 0 N "
                         "(braking is not modelled)")
    return np.ascontiguousarray(t_si), np.ascontiguousarray(F_si)
