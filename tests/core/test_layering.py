"""The compiled core imports nothing from the layers above it (README, "What is inside")."""

import ast
from pathlib import Path

import tilldyn.core

CORE = Path(tilldyn.core.__file__).parent


def test_core_imports_only_the_core():
    for path in CORE.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = []
            if isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            for name in names:
                if name.startswith("tilldyn"):
                    assert name.startswith("tilldyn.core"), f"{path.name} imports {name}"
