"""stbn.load and stbn.save: a round trip through every format, manifests, and the command
line's files."""

import numpy as np
import pytest

import stbn

FORMATS = [f.split(" ")[0] for f in stbn.formats().split(", ")]


def dtype_of(fmt):
    if fmt in ("npy", "bin-u32"):
        return np.uint32
    if "f32" in fmt or fmt == "exr":
        return np.float32
    if "16" in fmt:
        return np.uint16
    return np.uint8


def test_every_format_is_listed():
    assert len(FORMATS) >= 20 and "ktx2" in FORMATS and "png8" in FORMATS


@pytest.mark.parametrize("fmt", FORMATS)
def test_save_then_load_round_trips_every_format(tmp, fmt):
    t = dtype_of(fmt)
    if t == np.uint32:
        mask = stbn.generate((4, 8, 16), dtype="ranks", seed=1)
    elif t == np.float32:
        mask = stbn.generate((4, 8, 16), dtype="f32", seed=1)
    elif t == np.uint16:
        mask = stbn.generate((4, 8, 16), dtype="u16", seed=1)
    else:
        mask = stbn.generate((4, 8, 16), seed=1)
    files = stbn.save(tmp / fmt, mask, fmt, manifest={"seed": 1, "algorithm": "test"})
    assert files
    back, manifest = stbn.load(tmp / fmt)
    assert back.dtype == mask.dtype, fmt
    assert back.shape == mask.shape, fmt
    assert np.array_equal(back, mask), fmt
    assert manifest["seed"] == 1 and manifest["algorithm"] == "test"
    assert manifest["format"] == fmt and manifest["files"] == files


def test_a_vector_mask_round_trips_with_its_channels(tmp):
    v = stbn.generate_vectors((4, 8, 8), space="vec3", swaps=500).values
    stbn.save(tmp / "v", v, "npy-f32", vector=True)
    back, manifest = stbn.load(tmp / "v")
    assert back.shape == (4, 8, 8, 3)
    assert np.array_equal(back, v)
    assert manifest["channels"] == 3


def test_load_reads_a_file_beside_its_manifest_and_the_cli_output(cli, tmp):
    cli("generate", "--size", "16x16x4", "--format", "ktx2", "--out", tmp, "--quiet",
        "--no-report")
    (ktx,) = tmp.glob("*.ktx2")
    a, manifest = stbn.load(ktx)
    assert manifest is not None and manifest["kind"] == "scalar"
    b, _ = stbn.load(tmp)
    assert np.array_equal(a, b)
    assert np.array_equal(a, stbn.generate((4, 16, 16)))


def test_load_normalize_maps_any_float_range(tmp):
    a = np.linspace(-5, 5, 64, dtype=np.float32).reshape(4, 4, 4)
    np.save(tmp / "wide.npy", a)
    with pytest.raises(ValueError, match="wide.npy"):
        stbn.load(tmp / "wide.npy")
    b, _ = stbn.load(tmp / "wide.npy", normalize=True)
    assert b.min() == 0 and b.max() < 1
