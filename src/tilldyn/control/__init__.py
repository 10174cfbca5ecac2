"""Traction laws: the force the driver (or an automatic system) commands at the wheels."""

from tilldyn.control.laws import LAWS, TractionLaw

__all__ = ["LAWS", "TractionLaw"]
