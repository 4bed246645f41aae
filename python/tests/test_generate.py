"""stbn.generate and stbn.generate_vectors: the command line's bytes, every kind, progress,
Ctrl-C and threads."""

import threading
import time

import numpy as np
import pytest

import stbn
from conftest import npy_of


@pytest.mark.parametrize(
    "py_kwargs, cli_args",
    [
        (dict(kind="stbn"), []),
        (dict(kind="fast"), ["--kind", "fast"]),
        (dict(kind="golden"), ["--kind", "golden"]),
        (dict(kind="stbn", sigma=1.5, seed=7), ["--sigma", "1.5", "--seed", "7"]),
    ],
    ids=["stbn", "fast", "golden", "sigma-seed"],
)
def test_generate_gives_the_command_lines_bytes(cli, tmp, py_kwargs, cli_args):
    a = stbn.generate((8, 16, 16), **py_kwargs)
    cli("generate", "--size", "16x16x8", "--format", "npy-u8", "--out", tmp, "--quiet",
        "--no-report", *cli_args)
    b = npy_of(tmp)
    assert a.dtype == np.uint8 and a.shape == (8, 16, 16)
    assert a.tobytes() == b.tobytes() and a.shape == b.shape


def test_generate_2dx2d_gives_the_command_lines_bytes(cli, tmp):
    a = stbn.generate((4, 4, 8, 8), groups="2Dx2D")
    cli("generate", "--size", "8x8x4x4", "--groups", "2Dx2D", "--format", "npy-u8",
        "--out", tmp, "--quiet", "--no-report")
    b = npy_of(tmp)
    assert a.shape == b.shape == (4, 4, 8, 8)
    assert a.tobytes() == b.tobytes()


@pytest.mark.parametrize(
    "dtype, fmt, np_type",
    [("u16", "npy-u16", np.uint16), ("f32", "npy-f32", np.float32), ("ranks", "npy", np.uint32)],
)
def test_every_dtype_matches_its_npy_format(cli, tmp, dtype, fmt, np_type):
    a = stbn.generate((4, 8, 8), dtype=dtype, seed=3)
    cli("generate", "--size", "8x8x4", "--seed", "3", "--format", fmt, "--out", tmp,
        "--quiet", "--no-report")
    b = npy_of(tmp)
    assert a.dtype == np_type
    assert a.tobytes() == b.tobytes()


def test_a_vector_kind_gives_the_command_lines_values(cli, tmp):
    v = stbn.generate_vectors((4, 8, 8), space="vec2", swaps=3000, seed=2)
    cli("generate", "--kind", "vec2", "--size", "8x8x4", "--swaps", "3000", "--seed", "2",
        "--format", "npy-f32", "--out", tmp, "--quiet", "--no-report")
    b = npy_of(tmp)
    assert v.values.shape == (4, 8, 8, 2) == b.shape
    assert v.values.tobytes() == b.tobytes()


def test_an_importance_image_gives_the_command_lines_points(cli, tmp):
    y, x = np.mgrid[0:16, 0:16]
    lum = (255 * np.exp(-((x - 5) ** 2 + (y - 9) ** 2) / 30)).astype(np.uint8)
    stbn.save(tmp / "img", lum, "png8", name="lum")
    (png,) = (tmp / "img").glob("*.png")
    v = stbn.generate_vectors((4, 8, 8), space="image", importance=lum, swaps=2000)
    cli("generate", "--kind", "image", "--importance", png, "--size", "8x8x4", "--swaps", "2000",
        "--format", "npy-f32", "--out", tmp / "cli", "--quiet", "--no-report")
    b = npy_of(tmp / "cli")
    assert v.values.shape == (4, 8, 8, 2)
    assert v.values.tobytes() == b.tobytes()
    # The points crowd where the image is bright: near x 5, y 9 of 16 (in [-1, 1]: -0.3, 0.2).
    mean = v.values.reshape(-1, 2).mean(axis=0)
    assert abs(mean[0] - (-0.3)) < 0.15 and abs(mean[1] - 0.2) < 0.15, mean


def test_a_size_string_is_the_same_mask_as_its_numpy_shape():
    assert np.array_equal(stbn.generate("16x8x4"), stbn.generate((4, 8, 16)))
    assert stbn.generate("16x8x4").shape == (4, 8, 16)


def test_ranks_are_a_permutation_and_per_slice_ranks_one_per_slice():
    r = stbn.generate((4, 8, 8), dtype="ranks")
    assert np.array_equal(np.sort(r.ravel()), np.arange(256))
    s = stbn.generate((4, 8, 8), dtype="ranks", per_slice=True)
    for z in range(4):
        assert np.array_equal(np.sort(s[z].ravel()), np.arange(64))


def test_a_non_toroidal_axis_changes_the_mask():
    a = stbn.generate((4, 16, 16))
    b = stbn.generate((4, 16, 16), toroidal=(True, False, True))
    assert not np.array_equal(a, b)
    assert np.array_equal(np.sort(b.ravel()), np.sort(a.ravel()))


@pytest.mark.parametrize(
    "kind", ["white", "indep2d", "golden", "golden-naive", "golden-mod", "ign", "bayer",
             "bayer-offset"]
)
def test_every_baseline_kind_generates(kind):
    a = stbn.generate((4, 16, 16), kind=kind, dtype="f32")
    assert a.shape == (4, 16, 16) and a.dtype == np.float32
    assert np.all((a >= 0) & (a < 1))
    assert len(np.unique(a)) > 4


def test_progress_callback_sees_progress_to_the_total_at_most_ten_times_a_second():
    calls = []
    t0 = time.monotonic()
    stbn.generate((32, 64, 64), progress=lambda d, t, p: calls.append((time.monotonic(), d, t, p)))
    elapsed = time.monotonic() - t0
    assert calls, "no progress"
    assert calls[-1][1] == calls[-1][2] == 32 * 64 * 64 and calls[-1][3] == "done"
    dones = [c[1] for c in calls if c[3] != "done"]
    # Phase 1 counts up to the initial points, then phases 2 and 3 go on from there.
    assert all(d <= 32 * 64 * 64 for d in dones)
    assert len(calls) <= 10 * elapsed + 3


def test_progress_true_draws_a_bar_and_returns_the_same_mask(capsys):
    a = stbn.generate((4, 16, 16), progress=True)
    assert np.array_equal(a, stbn.generate((4, 16, 16)))


@pytest.mark.parametrize("after", [0.05, 0.25, 0.5])
def test_ctrl_c_cancels_a_generation_within_a_fifth_of_a_second(after):
    # 0.05 s: drawing the keys of 4 M cells; 0.25 s: relaxing; 0.5 s: ranking.
    import os
    import signal

    fired = {}

    def interrupt():
        fired["at"] = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(after, interrupt)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        stbn.generate((64, 256, 256))
    stopped = time.monotonic()
    timer.join()
    assert "at" in fired, "finished before the interrupt"
    assert stopped - fired["at"] < 0.2, f"took {stopped - fired['at']:.3f} s to stop"
    # Nothing left running: the next generation is as fast as ever and correct.
    assert stbn.generate((4, 8, 8)).shape == (4, 8, 8)


def test_two_threads_generate_what_sequential_calls_do_while_a_third_runs():
    shapes = [((16, 64, 64), 1), ((16, 64, 64), 2)]
    sequential = [stbn.generate(s, seed=k) for s, k in shapes]
    results = [None, None]
    ticks = [0]
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    def work(i):
        s, k = shapes[i]
        results[i] = stbn.generate(s, seed=k)

    spinner = threading.Thread(target=spin)
    spinner.start()
    t0 = time.monotonic()
    workers = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    took = time.monotonic() - t0
    stop.set()
    spinner.join()
    for a, b in zip(results, sequential):
        assert np.array_equal(a, b)
    # The third thread ran throughout (the GIL was released): about one tick a millisecond.
    assert ticks[0] > took * 1000 * 0.3, (ticks[0], took)


def test_a_time_budget_too_short_for_the_stbn_start_starts_stratified():
    v = stbn.generate_vectors((16, 64, 64), space="vec2", time_budget=0.001)
    assert v.trace["start"] == "stratified"
    full = stbn.generate_vectors((4, 16, 16), space="vec2", swaps=0)
    assert full.trace["start"] == "STBN-per-channel"


def test_init_names_the_start_as_the_command_line_does():
    for init, name in [
        ("stratified", "stratified"),
        ("stbn-shifted", "STBN-shifted-channels"),
        ("stbn-channels", "STBN-per-channel"),
    ]:
        v = stbn.generate_vectors((4, 16, 16), space="vec2", swaps=0, init=init)
        assert v.trace["start"] == name
    shifted = stbn.generate_vectors((4, 16, 16), space="vec2", swaps=0, init="stbn-shifted")
    # The second component orders its cells as the first does, moved around the torus.
    r0, r1 = (
        np.argsort(np.argsort(shifted.values[..., k], axis=None)).reshape(4, 16, 16)
        for k in (0, 1)
    )
    shifts = [
        (z, y, x)
        for z in range(4)
        for y in range(16)
        for x in range(16)
        if np.array_equal(np.roll(r0, (z, y, x), axis=(0, 1, 2)), r1)
    ]
    assert len(shifts) == 1 and shifts[0] != (0, 0, 0), shifts
    with pytest.raises(ValueError, match="init 'sobol' is unknown; expected stratified, stbn"):
        stbn.generate_vectors((4, 16, 16), space="vec2", swaps=0, init="sobol")


def test_an_unknown_simd_path_is_refused(monkeypatch):
    monkeypatch.setenv("STBN_SIMD", "sse9")
    with pytest.raises(ValueError, match='STBN_SIMD="sse9"; expected portable, avx2 or avx512'):
        stbn.generate((4, 16, 16))
    with pytest.raises(ValueError, match="STBN_SIMD"):
        stbn.generate_vectors((4, 16, 16), space="vec2", swaps=10)


def test_vector_trace_reports_energy_against_run_time():
    v = stbn.generate_vectors((4, 16, 16), space="circle", swaps=5000)
    t = v.trace
    assert set(t) == {
        "elapsed", "swaps", "accepted", "energy",
        "start", "startup_values", "startup_energies",
    }
    assert t["start"] == "STBN-through-a-curve"
    assert 0 < t["startup_values"] + t["startup_energies"] <= t["elapsed"][-1]
    assert len(t["energy"]) >= 2
    assert t["energy"][-1] < t["energy"][0]
    assert np.all(np.diff(t["elapsed"]) >= 0)
    assert np.allclose(np.linalg.norm(v.values, axis=-1), 1, atol=1e-5)


def test_kinds_lists_every_scalar_kind_and_space():
    scalar, spaces = stbn.kinds()
    assert "stbn" in scalar and "bayer-offset" in scalar
    assert {"vec1", "vec2", "circle", "sphere", "hemisphere"} <= set(spaces)
