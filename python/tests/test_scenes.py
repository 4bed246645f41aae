"""stbn.experiment: the scenes' reports as dicts of numpy arrays, with named noises and
arrays of one's own."""

import numpy as np
import pytest

import stbn


def test_scenes_lists_the_registry():
    names = [s[0] for s in stbn.scenes()]
    assert {"albedo", "ao", "curves", "pointsets"} <= set(names)


@pytest.fixture(scope="module")
def albedo():
    return stbn.experiment("albedo", noises=["white", "stbn"], size=32, frames=16, depth=16)


def test_an_experiment_reports_error_against_frames_as_arrays(albedo):
    r = albedo
    assert r["scene"] == "albedo" and r["frames"] == 16
    names = [n["name"] for n in r["noises"]]
    assert names == ["white", "stbn"]
    for n in r["noises"]:
        for curve in ("frame", "mc", "ema"):
            for key in ("rmse", "rmse_blurred"):
                c = n[curve][key]
                assert isinstance(c, np.ndarray) and c.shape == (16,), (curve, key)
                assert np.all(np.isfinite(c)) and np.all(c >= 0)
        assert n["strip"].dtype == np.uint8 and n["strip"].ndim == 3 and n["strip"].shape[2] == 3
    assert isinstance(r["pictures"], dict)


def test_blue_noise_converges_faster_than_white_in_the_albedo_scene(albedo):
    def last_ema(n):
        return n["ema"]["rmse_blurred"][-1]

    white, blue = albedo["noises"]
    assert last_ema(blue) < last_ema(white)


def test_an_array_of_ones_own_is_a_noise():
    mine = stbn.generate((16, 32, 32), seed=9)
    e = stbn.experiment("albedo", noises=[("mine", mine), "white"], size=32, frames=8, depth=16)
    assert [n["name"] for n in e["noises"]] == ["mine", "white"]


def test_vector_swaps_make_a_vector_noise_reproducible():
    run = lambda: stbn.experiment("ao", noises=["hemisphere"], size=16, frames=4, depth=4,
                                  vector_swaps=3000)
    a, b = run(), run()
    assert np.array_equal(a["noises"][0]["ema"]["rmse"], b["noises"][0]["ema"]["rmse"])
