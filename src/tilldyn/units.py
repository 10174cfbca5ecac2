"""Quantities with units, as scenario files write them, converted once to SI floats.

Scenario files carry a unit on every dimensional value (``"3200 kg"``, ``"6 km/h"``,
``"40 kPa"``); everything below this module works in plain SI floats.
"""

from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass

_NUMBER = re.compile(r"^\s*[-+]?(\d|\.\d|nan|inf)", re.IGNORECASE)


@functools.cache
def registry():
    """The package's one pint unit registry, built on first use (it costs a few tenths of a second)."""
    import pint

    return pint.UnitRegistry()


@dataclass(frozen=True)
class Dim:
    """A physical dimension as a scenario field expects it.

    Parameters
    ----------
    label : str
        What the value is, for messages (``"mass"``).
    si : str
        The SI unit the value is converted to (``"kg"``); ``""`` for a pure number.
    example : str
        A valid value to quote in messages (``"3200 kg"``).
    """

    label: str
    si: str
    example: str

    @property
    def dimensionless(self) -> bool:
        return self.si == ""

    @property
    def article(self) -> str:
        """``a`` or ``an``, as the label needs (``an acceleration``)."""
        return "an" if self.label[0] in "aeiou" else "a"


NUMBER = Dim("pure number", "", "0.35")
MASS = Dim("mass", "kg", "3200 kg")
LENGTH = Dim("length", "m", "8 m")
TIME = Dim("time", "s", "14 s")
SPEED = Dim("speed", "m/s", "6 km/h")
ACCELERATION = Dim("acceleration", "m/s^2", "9.81 m/s^2")
FORCE = Dim("force", "N", "10.9872 kN")
PRESSURE = Dim("pressure", "Pa", "40 kPa")
AREA = Dim("area", "m^2", "0.083 m^2")
FREQUENCY = Dim("frequency", "1/s", "0.5 Hz")
RATE = Dim("rate", "1/s", "2 1/s")
DRAG_DENSITY = Dim("speed-squared draft coefficient", "kg/m^3", "2000 kg/m^3")
POWER_COEFFICIENT = Dim("force per speed^p", "N*(s/m)**p", "3281.445 N*(s/m)**1.5")
"""The coefficient of ``b v^p``; its SI unit depends on p (see :func:`per_speed`)."""


def toml_repr(value) -> str:
    """`value` as a scenario file writes it (``true``, ``3200``, ``'3200 kg'``)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value)


def per_speed(p: float) -> Dim:
    """The dimension of a coefficient ``c`` in ``c * v**p`` that gives a force [N (s/m)^p]."""
    if p == 0:
        return FORCE
    power = f"{p:g}"
    si = f"N*(s/m)**{power}" if p != 1 else "N*s/m"
    example = f"3281.445 {si}"
    return Dim(f"force per (speed^{power})", si, example)


def to_si(value, dim: Dim) -> float:
    """Convert a scenario value to a float in the SI unit of `dim`.

    Parameters
    ----------
    value : str or int or float
        ``"3200 kg"``-style text, or a bare number for a pure number.
    dim : Dim
        The expected dimension.

    Returns
    -------
    float
        The value in ``dim.si``; finite.

    Raises
    ------
    ValueError
        With one line saying what is wrong and what would be right.
    """
    expect = f"expected {dim.article} {dim.label} such as '{dim.example}'"
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise ValueError(f"{toml_repr(value)} is not a value; {expect}")
    if isinstance(value, (int, float)):
        if not dim.dimensionless:
            raise ValueError(f"{value!r} has no unit; {expect}")
        number = float(value)
    else:
        if not _NUMBER.match(value):
            raise ValueError(f"'{value}' does not start with a number; {expect}")
        ureg = registry()
        try:
            quantity = ureg.Quantity(value)
        except Exception:
            raise ValueError(f"cannot read '{value}' as a quantity; {expect}") from None
        target = ureg.Quantity(1, dim.si or "")
        if "radian" in str(quantity.to_base_units().units):
            # pint counts angles as pure numbers: "30 rpm" would be 3.14 1/s, not 0.5 Hz.
            raise ValueError(f"'{value}' has an angle in its unit, which is ambiguous here; "
                             f"{expect}")
        if quantity.dimensionality != target.dimensionality:
            if quantity.dimensionless:
                raise ValueError(f"'{value}' has no unit; {expect}")
            raise ValueError(f"'{value}' has the wrong unit; {expect}")
        number = float(quantity.to(dim.si or "").magnitude)
    if not math.isfinite(number):
        raise ValueError(f"'{value}' is not a finite number; {expect}")
    return number


def format_si(number: float, dim: Dim) -> str:
    """Write an SI float back as scenario text (``"3200 kg"``)."""
    return f"{number:g} {dim.si}".strip() if not dim.dimensionless else f"{number:g}"
