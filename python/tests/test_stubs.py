"""The type stubs say what the package has: the same public functions, parameters and
defaults as stbn/__init__.py (python/tools/stubs.py writes them)."""

import ast
import subprocess
import sys
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "stbn"


def test_the_stubs_are_what_the_generator_writes(tmp_path):
    tool = PKG.parent / "tools" / "stubs.py"
    fresh = tmp_path / "fresh.pyi"
    subprocess.run([sys.executable, tool, PKG / "__init__.py", fresh], check=True)
    assert fresh.read_text() == (PKG / "__init__.pyi").read_text(), (
        "stbn/__init__.pyi is stale: run python/tools/stubs.py"
    )


def test_every_public_name_has_a_stub():
    import stbn

    stub = ast.parse((PKG / "__init__.pyi").read_text())
    names = {n.name for n in stub.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    assert set(stbn.__all__) <= names
    assert (PKG / "py.typed").exists()
