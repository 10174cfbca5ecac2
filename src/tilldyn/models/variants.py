"""How the static part of a resistance term acts: the variants of docs/physics.md, by name."""

from __future__ import annotations

from dataclasses import dataclass

from tilldyn.core import codes
from tilldyn.errors import hint


@dataclass(frozen=True)
class Variant:
    """A way for the static parts of the resistances to act.

    Parameters
    ----------
    name : str
        Its name in scenario files and on the command line.
    code : int
        Its code in the compiled core.
    odd : bool
        Whether dynamic parts oppose motion (``sign(v) |v|^p``) rather than stand as written.
    summary : str
        One line for listings and the docs.
    """

    name: str
    code: int
    odd: bool
    summary: str


VARIANTS: dict[str, Variant] = {
    v.name: v
    for v in (
        Variant("classic", codes.CLASSIC, False,
                "static parts always act, as the paper's eqs. (4), (6), (9) write them"),
        Variant("modified", codes.MODIFIED, False,
                "static parts gated by H(v), H(0) = 0: the paper's eqs. (5), (7), (10)"),
        Variant("smooth", codes.SMOOTH, True,
                "static parts scaled by tanh(v / v_s); dynamic parts oppose motion"),
        Variant("exact", codes.EXACT, True,
                "Coulomb: at rest the static parts hold up to their full value (stick), "
                "moving they oppose motion; exact with solver = events"),
    )
}


def get_variant(name: str) -> Variant:
    """The variant called `name`; a ValueError naming the valid ones otherwise."""
    try:
        return VARIANTS[name]
    except (KeyError, TypeError):
        raise ValueError(
            f"unknown variant {name!r}{hint(name, VARIANTS)}"
        ) from None


def known_variant(value: str | None) -> str | None:
    """A field validator: `value` unchanged if it names a variant (or is None), else an error."""
    if value is not None:
        get_variant(value)
    return value
