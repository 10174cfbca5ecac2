"""The traction laws, in one registry keyed by scenario name (``[traction] law = "<name>"``).

Each law reads its table of a scenario file and compiles to what the core needs: an integer
code, a parameter vector in SI units and, for a measured series, its knots.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import ClassVar

import numpy as np
from pydantic import PrivateAttr, ValidationInfo, model_validator

from tilldyn import units
from tilldyn.core import codes
from tilldyn.errors import InputError
from tilldyn.fields import Quantity, Section

# The core's series arguments need arrays even for laws without knots.
_NO_KNOTS = np.zeros(1)


class TractionLaw(Section):
    """A traction law F_t(t, x, v) [N]."""

    key: ClassVar[str]
    code: ClassVar[int]
    law: str

    def parameters(self) -> list[float]:
        """The parameters in the order ``core.forces.law_force`` reads them (SI)."""
        raise NotImplementedError  # pragma: no cover - every law defines it

    def branch_times(self) -> list[float]:
        """Times at which the law changes branch [s], where an event solver must stop."""
        return []

    def time_scale(self) -> float:
        """The period of the law's fastest oscillation [s]; infinite if it has none."""
        return math.inf

    def knots(self) -> tuple[np.ndarray, np.ndarray]:
        """Knot times [s] and forces [N] of a measured series; a placeholder for other laws."""
        return _NO_KNOTS, _NO_KNOTS

    def compile(self) -> tuple[int, np.ndarray, np.ndarray, np.ndarray]:
        """``(code, q, series_t, series_f)`` for the compiled core."""
        series_t, series_f = self.knots()
        q = np.zeros(codes.LAW_PARAMETERS)
        q[: len(self.parameters())] = self.parameters()
        return self.code, q, series_t, series_f


class Relay(TractionLaw):
    """The paper's relay law (eqs. 11-12).

    ``F_t = 0`` once ``x > L``; otherwise ``alpha R_s t`` while ``v <= v_min``,
    ``(1 + beta sin(2 pi gamma t)) R_s`` while ``v > v_min`` and ``t < c t_max``, and 0 after.

    Attributes
    ----------
    alpha : float
        Rate of the start ramp [1/s] (with ``R_s`` in N, docs/physics.md reading 4).
    beta : float
        Relative amplitude of the cruise oscillation [-], in ``[0, 1]`` so traction stays >= 0.
    gamma : float
        Frequency of the cruise oscillation [1/s].
    v_min : float
        Speed at which the driver switches from the ramp to cruise [m/s].
    t_max : float
        Reference time [s]; cruise traction ends at ``c t_max``.
    c : float
        Fraction of ``t_max`` at which cruise traction ends [-].
    L : float
        Position beyond which traction is zero [m], > 0.
    R_s : float
        Static resistance the law is scaled by, ``M g phi`` in the paper [N].
    """

    key = "relay"
    code = codes.RELAY
    alpha: Quantity(units.RATE, ge=0.0)
    beta: Quantity(units.NUMBER, ge=0.0, le=1.0)
    gamma: Quantity(units.FREQUENCY, ge=0.0)
    v_min: Quantity(units.SPEED, ge=0.0)
    t_max: Quantity(units.TIME, ge=0.0)
    c: Quantity(units.NUMBER, ge=0.0)
    L: Quantity(units.LENGTH, gt=0.0)
    R_s: Quantity(units.FORCE, ge=0.0)

    def parameters(self):
        return [self.alpha, self.beta, self.gamma, self.v_min, self.t_max, self.c, self.L, self.R_s]

    def branch_times(self):
        return [self.c * self.t_max]

    def time_scale(self):
        return 1.0 / self.gamma if self.gamma > 0 else math.inf


class Constant(TractionLaw):
    """A constant force, ``F_t = F`` until `until`, then 0.

    Attributes
    ----------
    F : float
        The force [N], >= 0 (traction pulls; braking is not modelled).
    until : float
        Time the force is cut off [s]; never by default.
    """

    key = "constant"
    code = codes.CONSTANT
    F: Quantity(units.FORCE, ge=0.0)
    until: Quantity(units.TIME, gt=0.0) = math.inf

    def parameters(self):
        return [self.F, self.until]

    def branch_times(self):
        return [self.until]


class Ramp(TractionLaw):
    """A linear ramp from 0 at ``t = 0`` to `hold` at ``t = ramp_time``, held until `until`.

    Attributes
    ----------
    hold : float
        The force held after the ramp [N], >= 0.
    ramp_time : float
        Duration of the ramp [s], > 0.
    until : float
        Time the force is cut off [s]; never by default.
    """

    key = "ramp"
    code = codes.RAMP
    hold: Quantity(units.FORCE, ge=0.0)
    ramp_time: Quantity(units.TIME, gt=0.0)
    until: Quantity(units.TIME, gt=0.0) = math.inf

    def parameters(self):
        return [self.hold, self.ramp_time, self.until]

    def branch_times(self):
        return [self.ramp_time, self.until]


class Series(TractionLaw):
    """A measured time series of traction, linearly interpolated between its knots.

    Before the first knot and after the last the end values hold.

    Attributes
    ----------
    file : str
        A CSV file, relative to the scenario file, whose header names each column with its
        unit in brackets (``t [s],F_t [kN]``).
    time_column, force_column : str, optional
        The columns to read; the first and second by default.
    """

    key = "series"
    code = codes.SERIES
    file: str
    time_column: str | None = None
    force_column: str | None = None
    _t: np.ndarray = PrivateAttr()
    _F: np.ndarray = PrivateAttr()

    @model_validator(mode="after")
    def _read(self, info: ValidationInfo):
        from tilldyn.io.table import read_series

        base = Path((info.context or {}).get("base", "."))
        path = Path(self.file) if Path(self.file).is_absolute() else base / self.file
        try:
            self._t, self._F = read_series(path, self.time_column, self.force_column)
        except InputError as error:
            raise ValueError(f"file: {error}") from None
        return self

    def parameters(self):
        return []

    def branch_times(self):
        return list(self._t)

    def knots(self):
        return self._t, self._F


LAWS: dict[str, type[TractionLaw]] = {cls.key: cls for cls in (Relay, Constant, Ramp, Series)}
