#!/usr/bin/env python3
"""What watching a generation costs: the inspector against the command line, in one run.

    python3 bench/inspector.py [--rounds 3] [--size 256x256x64:2Dx1D ...] [--idle 10]

Builds `stbn` and `stbn-inspector` (release), starts its own Xvfb at 1280x800 (software
OpenGL), then for every size runs `stbn generate` and `stbn-inspector --generate SIZE
--exit-when-done` alternately `--rounds` times, each inspector with fresh settings (every
tile open). Prints the CPU and SIMD path, the time of day and one row per size: the
generator's own time in both (medians), the ratio, the UI thread's CPU share, the worst
frame, frames per second, the live analyses finished and the longest wait for new live
results (of all rounds). Then opens a mask, lets its
analyses finish and measures the whole process's CPU over `--idle` seconds.
Needs Xvfb (Debian: xvfb) and the inspector's run-time libraries (see docs/inspector.md).
"""

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def cpu_line():
    model, flags = "unknown CPU", set()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name") and model == "unknown CPU":
                    model = line.split(":", 1)[1].strip()
                if line.startswith("flags"):
                    flags = set(line.split(":", 1)[1].split())
                    break
    except OSError:
        pass
    simd = "AVX-512" if "avx512f" in flags else "AVX2" if "avx2" in flags else "portable"
    return f"{model}, {os.cpu_count()} cores, SIMD path {simd}"


def start_xvfb():
    for n in range(90, 110):
        if os.path.exists(f"/tmp/.X11-unix/X{n}") or os.path.exists(f"/tmp/.X{n}-lock"):
            continue
        p = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(50):
            if os.path.exists(f"/tmp/.X11-unix/X{n}"):
                return p, f":{n}"
            time.sleep(0.1)
        p.kill()
    sys.exit("could not start Xvfb (Debian: apt-get install xvfb)")


def env_for(display, tmp):
    data = tempfile.mkdtemp(dir=tmp)
    rt = tempfile.mkdtemp(dir=tmp)
    os.chmod(rt, 0o700)
    return dict(os.environ, DISPLAY=display, XDG_DATA_HOME=data, XDG_RUNTIME_DIR=rt,
                WAYLAND_DISPLAY="")


def cli(bin_dir, size, groups, out):
    r = subprocess.run([os.path.join(bin_dir, "stbn"), "generate", "--size", size,
                        "--groups", groups, "--out", out], capture_output=True, text=True)
    m = re.search(r"in ([0-9.]+) s", r.stdout)
    if r.returncode != 0 or not m:
        sys.exit(f"stbn generate failed:\n{r.stdout}{r.stderr}")
    return float(m.group(1))


REPORT = re.compile(
    r"generated (\S+) in ([0-9.]+) s\nUI thread ([0-9.]+) % CPU, worst frame ([0-9]+) ms, "
    r"(\d+) frames \(([0-9.]+)/s\), (\d+) live analyses \([0-9.]+ s CPU\), at most ([0-9.]+) s apart")


def inspector(bin_dir, size, groups, env):
    r = subprocess.run([os.path.join(bin_dir, "stbn-inspector"), "--generate", size,
                        "--groups", groups, "--exit-when-done"],
                       capture_output=True, text=True, env=env, timeout=600)
    m = REPORT.search(r.stdout)
    if r.returncode != 0 or not m:
        sys.exit(f"stbn-inspector failed:\n{r.stdout}{r.stderr[-2000:]}")
    secs = float(m.group(2))
    return {"time": secs, "ui": float(m.group(3)), "worst": int(m.group(4)),
            "fps": float(m.group(6)), "live": int(m.group(7)), "gap": float(m.group(8))}


def ticks(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])


def idle(bin_dir, env, tmp, seconds):
    mask = os.path.join(tmp, "idle-mask")
    cli(bin_dir, "128x128x64", "2Dx1D", mask)
    p = subprocess.Popen([os.path.join(bin_dir, "stbn-inspector"), mask], env=env,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(12)  # loading and every view's analyses
        t0, c0 = time.time(), ticks(p.pid)
        time.sleep(seconds)
        t1, c1 = time.time(), ticks(p.pid)
        hz = os.sysconf("SC_CLK_TCK")
        return (c1 - c0) / hz / (t1 - t0), c1 - c0
    finally:
        p.kill()
        p.wait()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--size", action="append",
                    help="SIZE:GROUPS (default 256x256x64:2Dx1D and 64x64x16x16:2Dx2D)")
    ap.add_argument("--idle", type=float, default=10.0, help="seconds of idle measurement")
    ap.add_argument("--no-build", action="store_true")
    args = ap.parse_args()
    sizes = args.size or ["256x256x64:2Dx1D", "64x64x16x16:2Dx2D"]
    if not shutil.which("Xvfb"):
        sys.exit("Xvfb not found (Debian: apt-get install xvfb)")
    if not args.no_build:
        subprocess.run(["cargo", "build", "--release", "-p", "stbn-cli", "-p", "stbn-inspector"],
                       cwd=ROOT, check=True)
    bin_dir = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")),
                           "release")
    tmp = tempfile.mkdtemp(prefix="stbn-inspector-bench-")
    xvfb, display = start_xvfb()
    try:
        print(f"# inspector bench, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")
        print(f"# {cpu_line()}; Xvfb 1280x800, software OpenGL; {args.rounds} rounds, medians")
        print()
        print("| size | groups | CLI s | inspector s | ratio | UI thread CPU | worst frame ms "
              "| frames/s | live refreshes | longest wait s |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for spec in sizes:
            size, groups = spec.split(":")
            c, i = [], []
            for _ in range(args.rounds):
                c.append(cli(bin_dir, size, groups, os.path.join(tmp, "cli")))
                i.append(inspector(bin_dir, size, groups, env_for(display, tmp)))
            med = lambda k: statistics.median(r[k] for r in i)
            ci, ii = statistics.median(c), med("time")
            print(f"| {size} | {groups} | {ci:.3f} | {ii:.3f} | {ii / ci:.2f} | "
                  f"{med('ui'):.1f} % | {max(r['worst'] for r in i)} | {med('fps'):.1f} | "
                  f"{med('live'):.0f} | {max(r['gap'] for r in i):.2f} |", flush=True)
        share, t = idle(bin_dir, env_for(display, tmp), tmp, args.idle)
        print()
        print(f"idle, a 128x128x64 mask open: {100 * share:.2f} % CPU ({t} ticks in "
              f"{args.idle:.0f} s)")
    finally:
        xvfb.kill()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
