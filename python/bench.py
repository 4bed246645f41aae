#!/usr/bin/env python3
"""What the Python package costs over the command line, in one run.

    .venv/bin/python python/bench.py [--rounds 5] [--cli target/release/stbn]

Needs the package installed in release mode (`pip install ./python`) and a release `stbn`
(built here with `cargo build --release -p stbn-cli` when --cli is not given). Runs, in
alternation, `stbn.generate((64, 128, 128))` and `stbn generate --size 128x128x64 --format
npy-u8` (the whole process: start, generate, write one .npy), then `stbn.scores` on that
mask and `stbn analyze --only scores` (XY and Z ratios only) and `--only
scores,temporal,mc,ema` (what `stbn.scores` computes, though mc and ema measure 1024
frames there, 64 in `stbn.scores`). Prints the CPU and SIMD path, the time of day, medians
and each ratio, and checks that both generations made the same bytes.
"""

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import stbn

ROOT = Path(__file__).resolve().parents[1]


def cpu_line() -> str:
    model = platform.processor() or "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores, SIMD path {stbn.simd_path()}"


def timed(f):
    t = time.perf_counter()
    out = f()
    return time.perf_counter() - t, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--cli", type=Path)
    args = ap.parse_args()
    cli = args.cli
    if cli is None:
        subprocess.run(["cargo", "build", "-q", "--release", "-p", "stbn-cli"], cwd=ROOT, check=True)
        cli = ROOT / "target" / "release" / "stbn"
    work = Path(tempfile.mkdtemp(prefix="stbn-bench-"))
    py_gen, cli_gen, py_sc, cli_sc, cli_all = [], [], [], [], []
    mask = None
    for r in range(args.rounds):
        t, mask = timed(lambda: stbn.generate((64, 128, 128)))
        py_gen.append(t)
        out = work / f"g{r}"
        t, _ = timed(lambda: subprocess.run(
            [cli, "generate", "--size", "128x128x64", "--format", "npy-u8", "--out", out,
             "--quiet", "--no-report"], check=True, capture_output=True))
        cli_gen.append(t)
        (npy,) = out.glob("*.npy")
        assert np.array_equal(np.load(npy), mask), "different bytes"
        t, _ = timed(lambda: stbn.scores(mask))
        py_sc.append(t)
        t, _ = timed(lambda: subprocess.run(
            [cli, "analyze", npy, "--only", "scores", "--out", work / f"a{r}"],
            check=True, capture_output=True))
        cli_sc.append(t)
        t, _ = timed(lambda: subprocess.run(
            [cli, "analyze", npy, "--only", "scores,temporal,mc,ema", "--out", work / f"b{r}"],
            check=True, capture_output=True))
        cli_all.append(t)
    med = statistics.median
    print(f"{cpu_line()}; {time.strftime('%Y-%m-%d %H:%M %Z')}; {args.rounds} rounds, medians")
    print(f"Python {sys.version.split()[0]}, stbn {stbn.__version__}")
    print("| what | Python | command line | ratio |")
    print("|---|---|---|---|")
    print(f"| generate 128x128x64 2Dx1D (CLI: whole process) | {med(py_gen):.3f} s | "
          f"{med(cli_gen):.3f} s | {med(py_gen) / med(cli_gen):.3f} |")
    print(f"| scores (CLI: analyze --only scores) | {med(py_sc):.3f} s | {med(cli_sc):.3f} s | "
          f"{med(py_sc) / med(cli_sc):.3f} |")
    print(f"| scores (CLI: --only scores,temporal,mc,ema) | {med(py_sc):.3f} s | "
          f"{med(cli_all):.3f} s | {med(py_sc) / med(cli_all):.3f} |")
    s = stbn.scores(mask)
    print("quality bought:", ", ".join(f"{k} {v:.4f}" for k, v in s.items() if isinstance(v, float)))


if __name__ == "__main__":
    main()
