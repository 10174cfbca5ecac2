"""Typed scenario fields: quantities with units, checked and converted to SI at load.

Each scenario section is a pydantic model whose dimensional fields are declared with
:func:`Quantity`; the field keeps its :class:`~tilldyn.units.Dim` so that a message about a
missing value can show a valid one.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import BaseModel, BeforeValidator, ConfigDict

from tilldyn.units import Dim, format_si, to_si, toml_repr


class Section(BaseModel):
    """A table of a scenario file: unknown fields are errors, values are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    @classmethod
    def dims(cls) -> dict[str, Dim]:
        """The dimension of each quantity field, by field name."""
        found = {}
        for name, field in cls.model_fields.items():
            for meta in field.metadata:
                if isinstance(meta, Dim):
                    found[name] = meta
        return found


def check_bounds(number: float, value: Any, dim: Dim, gt=None, ge=None, le=None) -> float:
    """Return `number` if it lies within the bounds, else raise a one-line ValueError."""
    if gt is not None and not number > gt:
        raise ValueError(f"must be greater than {format_si(gt, dim)}, got {toml_repr(value)}")
    if ge is not None and not number >= ge:
        raise ValueError(f"must be at least {format_si(ge, dim)}, got {toml_repr(value)}")
    if le is not None and not number <= le:
        raise ValueError(f"must be at most {format_si(le, dim)}, got {toml_repr(value)}")
    return number


def Quantity(dim: Dim, *, gt: float | None = None, ge: float | None = None,
             le: float | None = None, optional=False):
    """A float field read from ``"<number> <unit>"`` text and stored in the SI unit of `dim`.

    Parameters
    ----------
    dim : Dim
        The expected dimension; a pure number (``units.NUMBER``) is written without a unit.
    gt, ge, le : float, optional
        Exclusive or inclusive lower bound, inclusive upper bound, in SI.
    optional : bool
        Whether the field may be left out (it is then ``None`` unless a default is given).
    """

    def parse(value):
        if value is None and optional:
            return None
        return check_bounds(to_si(value, dim), value, dim, gt, ge, le)

    return Annotated[float | None if optional else float, BeforeValidator(parse), dim]
