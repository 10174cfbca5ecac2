"""The built-in scenarios: one TOML file each, shipped in the package, citing their source."""

from __future__ import annotations

from importlib import resources


def names() -> list[str]:
    """The preset names, sorted (``paper-vehicle``, ...)."""
    files = resources.files(__name__).iterdir()
    return sorted(f.name.removesuffix(".toml") for f in files if f.name.endswith(".toml"))


def text(name: str) -> str:
    """The TOML text of preset `name`, ready to copy and edit."""
    return resources.files(__name__).joinpath(f"{name}.toml").read_text(encoding="utf-8")
