"""Fixtures: the stbn command line (to compare bytes and reports with), NVIDIA's published
mask, and a scratch folder."""

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _cli() -> Path:
    """The command line binary: $STBN_CLI, else the workspace's newest build (release or
    debug), built if there is none."""
    env = os.environ.get("STBN_CLI")
    if env:
        return Path(env)
    built = [ROOT / "target" / p / "stbn" for p in ("release", "debug")]
    built = [p for p in built if p.exists()]
    if built:
        return max(built, key=lambda p: p.stat().st_mtime)
    subprocess.run(["cargo", "build", "-q", "-p", "stbn-cli"], cwd=ROOT, check=True)
    return ROOT / "target" / "debug" / "stbn"


@pytest.fixture(scope="session")
def cli():
    path = _cli()

    def run(*args, cwd=None):
        r = subprocess.run(
            [str(path), *map(str, args)], cwd=cwd, capture_output=True, text=True
        )
        assert r.returncode == 0, f"stbn {' '.join(map(str, args))} failed:\n{r.stderr}"
        return r

    return run


@pytest.fixture(scope="session")
def reference_dir():
    env = os.environ.get("STBN_REFERENCE_DIR")
    d = Path(env) if env else ROOT.parent / "shared" / "reference"
    if not (d / "nvidia_stbn_128x128x64_strip.png").exists():
        if os.environ.get("CI") == "true":
            pytest.fail(f"NVIDIA's reference mask is missing from {d} (CI needs it)")
        pytest.skip("NVIDIA's reference mask is not here (set STBN_REFERENCE_DIR)")
    return d


@pytest.fixture
def tmp(tmp_path):
    yield tmp_path
    shutil.rmtree(tmp_path, ignore_errors=True)


def npy_of(folder: Path) -> np.ndarray:
    """The one .npy file the command line wrote into `folder`."""
    files = sorted(folder.glob("*.npy"))
    assert len(files) == 1, files
    return np.load(files[0])
