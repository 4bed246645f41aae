"""Bad input: the right exception with one line naming the value, and nothing written."""

import numpy as np
import pytest

import stbn


def one_line(excinfo):
    msg = str(excinfo.value)
    assert msg and "\n" not in msg, msg
    return msg


@pytest.mark.parametrize(
    "call, exc, names",
    [
        (lambda: stbn.generate((0, 16, 16)), ValueError, "0"),
        (lambda: stbn.generate((4, -16, 16)), ValueError, "-16"),
        (lambda: stbn.generate("16x16xq"), ValueError, "16x16xq"),
        (lambda: stbn.generate((4, 16.0, 16)), TypeError, "shape"),
        (lambda: stbn.generate((4, 16, 16), sigma=0), ValueError, "sigma"),
        (lambda: stbn.generate((4, 16, 16), sigma=float("nan")), ValueError, "sigma"),
        (lambda: stbn.generate((4, 16, 16), sigma=-1), ValueError, "sigma"),
        (lambda: stbn.generate((4, 16, 16), kind="purple"), ValueError, "purple"),
        (lambda: stbn.generate((4, 16, 16), dtype="u64"), ValueError, "u64"),
        (lambda: stbn.generate((4, 16, 16), groups="3Dx9D"), ValueError, "3Dx9D"),
        (lambda: stbn.generate((4, 16, 16), toroidal=(True, False)), ValueError, "toroidal"),
        (lambda: stbn.generate((4, 16, 16), kind="white", dtype="ranks"), ValueError, "ranks"),
        (lambda: stbn.generate((4, 16, 16), kind="ign", per_slice=True), ValueError, "per_slice"),
        (lambda: stbn.generate((4, 16, 16), kind="golden", toroidal=False), ValueError, "toroidal"),
        (lambda: stbn.generate((4, 16, 16), kind="fast", filter_xy="box:zz"), ValueError, "box:zz"),
        (lambda: stbn.generate((4096, 4096, 2), dtype="f32"), ValueError, "f32"),
        (lambda: stbn.generate((64, 1024, 1024), memory_limit="1MiB"), ValueError, "limit"),
        (lambda: stbn.generate((4, 16, 16), memory_limit="lots"), ValueError, "lots"),
        (lambda: stbn.generate((4, 16, 16), progress="yes"), TypeError, "progress"),
        (lambda: stbn.generate_vectors((4, 16, 16), space="cube"), ValueError, "cube"),
        (lambda: stbn.generate_vectors((4, 16, 16), space="image"), ValueError, "importance"),
        (lambda: stbn.generate_vectors((4, 8, 8), space="image", importance=np.zeros((4, 4))),
         ValueError, "black"),
        (lambda: stbn.generate_vectors((4, 8, 8), space="image", importance=np.ones(4)),
         ValueError, "2-D"),
        (lambda: stbn.generate_vectors((4, 16, 16), time_budget=-1), ValueError, "-1"),
        (lambda: stbn.scores(np.full((4, 8, 8), np.nan)), ValueError, "[0, 0, 0]"),
        (lambda: stbn.scores(np.array([[0.5, np.inf]] * 4)), ValueError, "inf"),
        (lambda: stbn.scores(np.full((2, 8, 8), 1.5)), ValueError, "1.5"),
        (lambda: stbn.scores(np.zeros((4, 4), complex)), TypeError, "complex"),
        (lambda: stbn.scores("mask.png"), TypeError, "str"),
        (lambda: stbn.scores(np.zeros((4, 0, 4), np.uint8)), ValueError, "0"),
        (lambda: stbn.scores(np.full((4, 4), -3, np.int32)), ValueError, "-3"),
        (lambda: stbn.spectrum(np.zeros((4, 4), np.uint8), "xq"), ValueError, "q"),
        (lambda: stbn.histogram(np.zeros((4, 4), np.uint8), bins=0), ValueError, "0"),
        (lambda: stbn.convergence(np.zeros((4, 4, 4), np.uint8), frames=0), ValueError, "0"),
        (lambda: stbn.experiment("nowhere"), ValueError, "nowhere"),
        (lambda: stbn.experiment("albedo", noises=["stbn", "sparkly"]), ValueError, "sparkly"),
    ],
)
def test_bad_arguments_raise_one_line_naming_the_value(call, exc, names):
    with pytest.raises(exc) as e:
        call()
    assert names.lower() in one_line(e).lower()


def test_a_missing_file_raises_oserror(tmp):
    with pytest.raises(OSError) as e:
        stbn.load(tmp / "nothing.npy")
    assert "nothing.npy" in one_line(e)


@pytest.mark.parametrize(
    "name, content",
    [
        ("broken.png", b"\x89PNG\r\n\x1a\nthis is not a png"),
        ("short.npy", b"\x93NUMPY\x01\x00\x76\x00{'descr': '<u1', 'fortran_order': False, 'shape': (64, 64), }"),
        ("escape.npy", b"\x93NUMPY\x01\x00\x20\x00{'descr': '\x1b[31m<u1', 'shape': (4,)}\n"),
        ("lying.ktx2", b"\xabKTX 20\xbb\r\n\x1a\n" + b"\x00" * 40),
    ],
)
def test_corrupt_files_raise_valueerror_in_one_line(tmp, name, content):
    (tmp / name).write_bytes(content)
    with pytest.raises(ValueError) as e:
        stbn.load(tmp / name)
    msg = one_line(e)
    assert name in msg and "\x1b" not in msg


def test_a_format_that_cannot_hold_the_array_writes_nothing(tmp):
    with pytest.raises(ValueError) as e:
        stbn.save(tmp / "out", np.zeros((4, 8, 8), np.float32), "png8")
    assert "png8" in one_line(e)
    with pytest.raises(ValueError) as e:
        stbn.save(tmp / "out", np.zeros((4, 8, 8), np.uint8), "ktx9")
    assert "ktx9" in one_line(e)
    assert not (tmp / "out").exists()
