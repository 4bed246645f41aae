#!/usr/bin/env python3
"""Times a bench of the working tree against the same bench of an earlier commit, in one run.

    python3 bench/compare.py REV [CASE ...] [--bench generate] [--rounds 3]

Builds both (the earlier commit in a temporary git worktree), then runs them alternately
`--rounds` times so that both see the same spell of this machine (its speed drifts by
~1.4x between spells), and prints every table row with both medians and the ratio.
CASE arguments are passed to the bench (e.g. `128x128x64`, `2Dx2D`, `table1`). Time columns
give old / new; the swap bench's swap counts (`--bench swap`) give new / old.
"""

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

TIME_COLUMNS = ("median s", "ours s")
# Columns where more is better (the swap bench's proposals within a time budget).
COUNT_COLUMNS = ("swaps",)


def build(bench_dir, bench, target):
    env = dict(os.environ, CARGO_TARGET_DIR=target)
    out = subprocess.run(
        ["cargo", "bench", "--no-run", "--bench", bench],
        cwd=bench_dir, env=env, capture_output=True, text=True,
    )
    if out.returncode != 0:
        sys.exit(f"build failed in {bench_dir}:\n{out.stderr}")
    m = re.search(r"\((\S*deps/" + re.escape(bench) + r"-[0-9a-f]+)\)", out.stderr)
    if not m:
        sys.exit(f"no bench executable in cargo's output:\n{out.stderr}")
    path = m.group(1)
    return path if os.path.isabs(path) else os.path.join(bench_dir, path)


def rows(text):
    """(table header, row key) -> (value, is_count), for every markdown table with a time or
    count column; the row key is the cells before that column."""
    found, col, header = {}, None, None
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if not line.startswith("|") or set(line) <= set("|- "):
            if not line.startswith("|"):
                col = None
            continue
        hit = [i for i, c in enumerate(cells) if c in TIME_COLUMNS + COUNT_COLUMNS]
        if hit:
            col, header = hit[0], tuple(cells)
            continue
        if col is not None and col < len(cells):
            try:
                value = float(cells[col])
            except ValueError:
                continue
            found[(header, tuple(cells[:col]))] = (value, header[col] in COUNT_COLUMNS)
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rev")
    ap.add_argument("cases", nargs="*")
    ap.add_argument("--bench", default="generate")
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args()
    root = subprocess.run(["git", "rev-parse", "--show-toplevel"], capture_output=True,
                          text=True, check=True).stdout.strip()
    target = os.path.join(root, "bench", "target")
    tmp = tempfile.mkdtemp(prefix="stbn-compare-")
    tree = os.path.join(tmp, "prev")
    subprocess.run(["git", "worktree", "add", "-q", "--detach", tree, a.rev], cwd=root, check=True)
    try:
        new_bin = shutil.copy(build(os.path.join(root, "bench"), a.bench, target),
                              os.path.join(tmp, "new"))
        old_bin = shutil.copy(build(os.path.join(tree, "bench"), a.bench, target),
                              os.path.join(tmp, "old"))
        env = dict(os.environ, STBN_BENCH_NO_PLOT="1")
        env.setdefault("STBN_REFERENCE_DIR", os.path.join(root, "..", "shared", "reference"))
        times = {"old": {}, "new": {}}
        for r in range(a.rounds):
            for name, binary in (("old", old_bin), ("new", new_bin)):
                out = subprocess.run([binary, *a.cases], capture_output=True, text=True, env=env)
                if out.returncode != 0:
                    sys.exit(f"{name} bench failed:\n{out.stderr}")
                for key, value in rows(out.stdout).items():
                    times[name].setdefault(key, []).append(value)
            print(f"round {r + 1} of {a.rounds} done", file=sys.stderr)
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", tree], cwd=root)
        shutil.rmtree(tmp, ignore_errors=True)
    # Seconds (speed-up = old / new) or counts such as swaps in a budget (new / old).
    print(f"| row | measure | {a.rev[:10]} | working tree | speed-up |")
    print("|---|---|---|---|---|")
    for key, new in times["new"].items():
        old = times["old"].get(key)
        label = " ".join(key[1])
        count = new[0][1]
        n = statistics.median(v for v, _ in new)
        unit, fmt = ("count", "{:.0f}") if count else ("s", "{:.3f}")
        if old:
            o = statistics.median(v for v, _ in old)
            ratio = "-" if 0 in (o, n) else f"{(n / o if count else o / n):.2f}x"
            print(f"| {label} | {unit} | {fmt.format(o)} | {fmt.format(n)} | {ratio} |")
        else:
            print(f"| {label} | {unit} | - | {fmt.format(n)} | - |")


if __name__ == "__main__":
    main()
