"""The resistance models of the paper and beyond, in one registry keyed by scenario name.

Each model reads its table of a scenario file (``[[resistance]]``, ``model = "<name>"``) and
yields one :class:`~tilldyn.models.terms.Term`.
"""

from __future__ import annotations

import re
from typing import Annotated, ClassVar

from pydantic import field_validator, model_validator

from tilldyn import units
from tilldyn.fields import Quantity, Section, check_bounds
from tilldyn.models.terms import Term
from tilldyn.models.variants import known_variant


_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")

RESERVED_NAMES = frozenset({"t", "x", "v", "a", "traction", "resistance", "residual"})
"""Names a term may not take: the trajectory's columns, and ``residual`` (``energy_residual``)."""


class ResistanceModel(Section):
    """Fields every resistance table may carry.

    Attributes
    ----------
    name : str, optional
        A label for this term in results; the model's name by default.
    variant : str, optional
        A variant for this term alone, overriding the scenario's.
    smooth_speed : float, optional
        ``v_s`` of the ``smooth`` variant for this term [m/s].
    """

    key: ClassVar[str]
    model: str
    name: str | None = None
    variant: str | None = None
    smooth_speed: Quantity(units.SPEED, gt=0.0, optional=True) = None

    _known_variant = field_validator("variant")(known_variant)

    @field_validator("name")
    @classmethod
    def _usable_name(cls, value):
        if value is not None:
            if not _NAME.fullmatch(value):
                raise ValueError(f"{value!r} cannot label a term; use letters, digits and _, "
                                 "starting with a letter, such as 'plough'")
            if value in RESERVED_NAMES:
                raise ValueError(f"{value!r} is already an output column or metric; "
                                 "choose another, such as 'plough'")
        return value

    def term(self, M: float, m: float, g: float) -> Term:
        """The term this table describes, for tractor mass `M`, implement mass `m` [kg], `g` [m/s^2]."""
        C, dynamic = self.parts(M, m, g)
        return Term(self.name or self.key, C, tuple(dynamic), self.variant, self.smooth_speed)

    def parts(self, M, m, g):  # pragma: no cover - every model defines it
        raise NotImplementedError


class TyreFriction(ResistanceModel):
    """Tyre-ground friction of tractor and implement, ``(M + m) g phi`` (paper eqs. 4, 5).

    Attributes
    ----------
    phi : float
        Coefficient of friction between tyres and ground [-].
    """

    key = "tyre_friction"
    phi: Quantity(units.NUMBER, ge=0.0)

    def parts(self, M, m, g):
        return (M + m) * g * self.phi, []


class Goriachkin(ResistanceModel):
    """Goriachkin's draft of the implement, ``mu m g + (k + eps v^2) S`` (paper eqs. 6, 7).

    Attributes
    ----------
    mu : float
        Coefficient of friction of the implement on the soil [-].
    k : float
        Specific soil resistance [Pa].
    eps : float
        Speed-squared coefficient [N s^2/m^4 = kg/m^3] (the paper's ``rho``, docs/physics.md reading 3).
    S : float
        Working cross-section of the implement [m^2].
    """

    key = "goriachkin"
    mu: Quantity(units.NUMBER, ge=0.0)
    k: Quantity(units.PRESSURE, ge=0.0)
    eps: Quantity(units.DRAG_DENSITY, ge=0.0)
    S: Quantity(units.AREA, ge=0.0)

    def parts(self, M, m, g):
        return self.mu * m * g + self.k * self.S, [(self.eps * self.S, 2.0)]


class Polynomial(ResistanceModel):
    """A polynomial in speed, ``c_0 + c_1 v + c_2 v^2 + ...`` (paper eqs. 9, 10 are one).

    Attributes
    ----------
    coefficients : list of float
        ``c_j`` in ``N (s/m)^j``: ``c_0`` [N] is the static part, ``c_0 >= 0``; the others
        may take either sign, as a least-squares fit gives them.
    """

    key = "polynomial"
    coefficients: list[float]

    @field_validator("coefficients", mode="before")
    @classmethod
    def _with_units(cls, values):
        if not isinstance(values, list) or not values:
            raise ValueError("expected a list such as ['952.589 N', '3281.445 N*s/m']")
        out = []
        for j, value in enumerate(values):
            dim = units.per_speed(j)
            try:
                number = units.to_si(value, dim)
                out.append(check_bounds(number, value, dim, ge=0.0) if j == 0 else number)
            except ValueError as error:
                raise ValueError(f"coefficient {j}: {error}") from None
        return out

    def parts(self, M, m, g):
        c = self.coefficients
        return c[0], [(c[j], float(j)) for j in range(1, len(c)) if c[j] != 0.0]


class Power(ResistanceModel):
    """A power of speed, ``a + b v^p`` with any ``p > 0`` (the paper's abstract proposes it).

    Attributes
    ----------
    a : float
        Static part [N], ``a >= 0``.
    b : float
        Coefficient [N (s/m)^p], ``b >= 0``, written with that unit (``"2000 N*(s/m)**1.5"``).
    p : float
        Power [-], ``p > 0``, integer or not.
    """

    key = "power"
    a: Quantity(units.FORCE, ge=0.0)
    p: Quantity(units.NUMBER, gt=0.0)
    b: Annotated[float, units.POWER_COEFFICIENT]

    @model_validator(mode="before")
    @classmethod
    def _b_in_units_of_p(cls, data):
        # b's unit depends on p; when p itself is wrong, its own message is the one to show.
        if not isinstance(data, dict) or "b" not in data:
            return data
        try:
            p = units.to_si(data.get("p"), units.NUMBER)
        except ValueError:
            return data
        if p <= 0:
            return data
        dim = units.per_speed(p)
        try:
            return {**data, "b": check_bounds(units.to_si(data["b"], dim), data["b"], dim, ge=0.0)}
        except ValueError as error:
            raise ValueError(f"b: {error}") from None

    def parts(self, M, m, g):
        return self.a, [(self.b, self.p)]


MODELS: dict[str, type[ResistanceModel]] = {
    cls.key: cls for cls in (TyreFriction, Goriachkin, Polynomial, Power)
}
