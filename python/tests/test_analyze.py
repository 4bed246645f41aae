"""stbn.scores and the other analyses: the command line's numbers, every array layout, and
slow numpy references."""

import json

import numpy as np
import pytest

import stbn
from conftest import npy_of


def cli_report(cli, tmp, mask_path, *parts):
    out = tmp / "analysis"
    only = [a for p in parts for a in ("--only", p)]
    cli("analyze", mask_path, "--out", out, *only)
    return json.loads((out / "report.json").read_text())


def check_scores_equal_the_cli(cli, tmp, mask_path, mask):
    s = stbn.scores(mask)
    r = cli_report(cli, tmp, mask_path, "scores", "temporal", "mc", "ema")
    assert s["xy_low_frequency_ratio"] == r["scores"]["xy_low_frequency_ratio"]
    assert s["z_low_frequency_ratio"] == r["scores"]["z_low_frequency_ratio"]
    assert list(s["xy_low_frequency_ratio_per_slice"]) == r["scores"]["xy_low_frequency_ratio_per_slice"]
    assert s["temporal"] == r["temporal"]["last32_mean"]
    mc = r["mc"]
    t = mc["thresholds"].index(0.5)
    assert s["mc_k4"] == mc["blurred"][t][mc["frames"].index(4)]
    assert s["mc_k16"] == mc["blurred"][t][mc["frames"].index(16)]
    ema = r["ema"]
    assert s["ema_k64"] == ema["mean_blurred"][ema["frames"].index(64)]


def test_scores_equal_the_cli_report_for_nvidias_mask(cli, tmp, reference_dir):
    path = reference_dir / "nvidia_stbn_128x128x64_strip.png"
    mask, _ = stbn.load(path)
    assert mask.shape == (64, 128, 128) and mask.dtype == np.uint8
    check_scores_equal_the_cli(cli, tmp, path, mask)


def test_scores_equal_the_cli_report_for_our_mask(cli, tmp):
    cli("generate", "--size", "32x32x32", "--format", "npy-u8", "--out", tmp / "m", "--quiet",
        "--no-report")
    mask = npy_of(tmp / "m")
    assert np.array_equal(mask, stbn.generate((32, 32, 32)))
    check_scores_equal_the_cli(cli, tmp, next((tmp / "m").glob("*.npy")), mask)


@pytest.fixture(scope="module")
def mask_u8():
    return stbn.generate((16, 32, 32), seed=5)


@pytest.mark.parametrize(
    "layout",
    ["f64", "f32", "fortran", "sliced", "big-endian-f64", "big-endian-u16", "int64-ranks"],
)
def test_every_layout_scores_as_its_c_order_copy(mask_u8, layout):
    a = mask_u8
    want = stbn.scores(np.ascontiguousarray(a))
    values = (a.astype(np.float64) + 0.5) / 256  # how u8 reads: exact in binary
    if layout == "f64":
        b = values
    elif layout == "f32":
        b = values.astype(np.float32)
    elif layout == "fortran":
        b = np.asfortranarray(a)
    elif layout == "sliced":
        big = np.zeros((16, 32, 64), np.uint8)
        big[:, :, ::2] = a
        b = big[:, :, ::2]
        assert not b.flags.c_contiguous
    elif layout == "big-endian-f64":
        b = values.astype(">f8")
    elif layout == "big-endian-u16":
        # u16 reads as (v + 0.5)/65536: v = 256·u8 + 127.5 is not an integer, so compare
        # against the same values as u16 in native order instead.
        native = (a.astype(np.uint16) << 8) | 0x80
        want = stbn.scores(native)
        b = native.astype(">u2")
    else:  # other integer types read as ranks, as u32 does
        ranks = stbn.generate((16, 32, 32), seed=5, dtype="ranks")
        want = stbn.scores(ranks)
        b = ranks.astype(np.int64)
    got = stbn.scores(b)
    for k, v in want.items():
        if isinstance(v, np.ndarray):
            assert np.array_equal(got[k], v), k
        else:
            assert got[k] == v, k


def test_blue_noise_scores_beat_white_noise(mask_u8):
    white = stbn.generate((16, 32, 32), kind="white")
    s, w = stbn.scores(mask_u8), stbn.scores(white)
    assert s["xy_low_frequency_ratio"] < 0.5 * w["xy_low_frequency_ratio"]
    assert s["z_low_frequency_ratio"] < 0.5 * w["z_low_frequency_ratio"]
    assert s["mc_k16"] < w["mc_k16"]


def test_a_2d_mask_has_no_temporal_scores():
    s = stbn.scores(stbn.generate((32, 32)))
    assert s["xy_low_frequency_ratio"] is not None
    assert s["temporal"] is None and s["z_low_frequency_ratio"] is None


def test_white_noise_spectrum_is_flat_and_blue_noise_rises():
    white = np.random.default_rng(0).random((64, 64, 64))
    sw = stbn.spectrum(white)
    assert sw["frequency"].shape == sw["power"].shape
    assert abs(np.mean(sw["power"]) - 1) < 0.05
    sb = stbn.spectrum(stbn.generate((8, 64, 64)))
    low, high = sb["power"][: len(sb["power"]) // 4], sb["power"][len(sb["power"]) // 2 :]
    assert low.mean() < 0.3 < 1.0 < high.mean() * 1.5
    sz = stbn.spectrum(stbn.generate((16, 16, 16)), "z")
    assert len(sz["power"]) >= 8


def test_dft_matches_numpys_fft_of_one_slice():
    rng = np.random.default_rng(1)
    a = rng.random((1, 16, 32))
    d = stbn.dft(a.astype(np.float32), "xy")
    assert d.shape == (16, 32)
    x = a[0].astype(np.float32).astype(np.float64)
    x = x - x.mean()
    p = np.abs(np.fft.fft2(x)) ** 2 / (x.size * x.var())
    assert np.allclose(d, np.fft.fftshift(p), rtol=1e-4, atol=1e-6)


def test_autocorrelation_of_white_noise_is_one_at_zero_and_near_zero_beyond():
    a = np.random.default_rng(2).random((4, 64, 64))
    r = stbn.autocorrelation(a, "xy")
    assert r["distance"][0] == 0
    assert abs(r["correlation"][0] - 1) < 1e-6
    assert np.all(np.abs(r["correlation"][1:6]) < 0.05)


def test_histogram_of_a_void_and_cluster_mask_is_flat():
    h = stbn.histogram(stbn.generate((4, 16, 16)), bins=256)
    assert h["volume"].sum() == 4 * 16 * 16
    assert h["per_slice"].shape == (4, 256)
    assert h["volume_flat"]


def test_monte_carlo_convergence_equals_a_numpy_reference():
    m = stbn.generate((8, 16, 16), dtype="f32", seed=4).astype(np.float64)
    c = stbn.convergence(m.astype(np.float32), frames=[1, 2, 4, 8], thresholds=[0.25, 0.5])
    assert c["raw"].shape == (2, 4)
    for i, t in enumerate([0.25, 0.5]):
        for j, k in enumerate([1, 2, 4, 8]):
            mean = (m[:k] < t).mean(axis=0)
            want = np.sqrt(np.mean((mean - t) ** 2))
            assert abs(c["raw"][i, j] - want) < 1e-9, (t, k)
    assert np.all(c["blurred"] <= c["raw"] + 1e-12)


def test_ema_convergence_equals_a_numpy_reference_for_alpha_near_0_and_1():
    m = stbn.generate((8, 16, 16), dtype="f32", seed=6).astype(np.float64)
    for alpha in (1e-3, 0.999):
        c = stbn.convergence(m.astype(np.float32), frames=[1, 4, 16], thresholds=[0.5], alpha=alpha)
        acc = None
        want = {}
        for f in range(16):
            x = (m[f % 8] < 0.5).astype(np.float64)
            acc = x if acc is None else (1 - alpha) * acc + alpha * x
            if f + 1 in (1, 4, 16):
                want[f + 1] = np.sqrt(np.mean((acc - 0.5) ** 2))
        for j, k in enumerate([1, 4, 16]):
            assert abs(c["raw"][0, j] - want[k]) < 1e-6, (alpha, k)
