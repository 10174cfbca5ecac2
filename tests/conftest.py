"""Shared helpers: scenario files written from the presets with edits."""

from __future__ import annotations

import pytest
from hypothesis import settings

from tilldyn import loads, presets

# Property tests: a few examples in the suite; `pytest --hypothesis-profile thorough` for more.
settings.register_profile("default", max_examples=20, deadline=None)
settings.register_profile("thorough", max_examples=400, deadline=None)
settings.load_profile("default")


def edited(preset: str, *edits: tuple[str, str]) -> str:
    """Preset `preset`'s TOML with each ``(old, new)`` replaced once (each must be present)."""
    text = presets.text(preset)
    for old, new in edits:
        assert old in text, f"{old!r} is not in preset {preset}"
        text = text.replace(old, new, 1)
    return text


MINIMAL = """
title = "test aggregate"
[aggregate]
M = "1000 kg"
{resistance}
[traction]
{traction}
[simulation]
variant = "{variant}"
steps = {steps}
t_end = "{t_end} s"
"""


def minimal(resistance: str, traction: str, variant="modified", steps=1000, t_end=10.0):
    """A scenario of a 1000 kg aggregate with the given TOML blocks."""
    return loads(MINIMAL.format(resistance=resistance, traction=traction, variant=variant,
                                steps=steps, t_end=t_end))


@pytest.fixture
def write(tmp_path):
    """Write text to a file under a temporary folder and return its path."""

    def _write(name: str, text: str):
        path = tmp_path / name
        path.write_text(text)
        return path

    return _write
