"""Resistance models: what opposes the aggregate, as terms of static and dynamic parts."""

from tilldyn.models.resistance import MODELS, ResistanceModel
from tilldyn.models.terms import Term
from tilldyn.models.variants import VARIANTS, Variant, get_variant

__all__ = ["MODELS", "ResistanceModel", "Term", "VARIANTS", "Variant", "get_variant"]
