"""How the public functions' arguments become what the native module takes: shapes x first,
sigma lists, toroidal axes, progress callbacks, mask arrays in a dtype it reads, and
reports with number lists as arrays."""

from __future__ import annotations

import sys
from typing import Any, Callable, Optional, Sequence, Union

import numpy as np

ProgressArg = Union[None, bool, Callable[[int, int, Optional[str]], Any]]


def dims_of(shape: Union[str, Sequence[int]]) -> list:
    """Axis sizes, x first, from a numpy-order shape or a size string such as '128x128x64'."""
    if isinstance(shape, str):
        parts = shape.strip().lower().split("x")
        try:
            dims = [int(p) for p in parts]
        except ValueError:
            raise ValueError(
                f"shape '{shape}' is not a size; expected one like 128x128x64 (x first) "
                "or a tuple in numpy order such as (64, 128, 128)"
            ) from None
        return dims
    if isinstance(shape, (int, np.integer)):
        shape = (int(shape),)
    try:
        dims = [int(size_of(s)) for s in shape]
    except TypeError:
        raise TypeError(
            f"shape {shape!r}: expected a tuple of ints in numpy order or a size string"
        ) from None
    return dims[::-1]


def size_of(v: Any) -> int:
    """An int from an int-like value (refuses floats such as 64.0)."""
    import operator

    i = operator.index(v)
    if i < 0:
        raise ValueError(f"shape size {i} is negative; expected sizes of 1 or more")
    return i


def sigmas(sigma: Union[float, Sequence[float]]) -> list:
    if isinstance(sigma, (int, float, np.floating, np.integer)):
        return [float(sigma)]
    return [float(s) for s in sigma]


def non_toroidal(toroidal: Union[bool, Sequence[bool]], ndim: int) -> list:
    """Axis indices (x first) that do not wrap around."""
    if isinstance(toroidal, (bool, np.bool_)):
        return [] if toroidal else list(range(ndim))
    flags = [bool(t) for t in toroidal]
    if len(flags) != ndim:
        raise ValueError(
            f"toroidal has {len(flags)} flags for a {ndim}-axis shape; expected one per axis "
            "in numpy order, or True/False"
        )
    return [ndim - 1 - i for i, t in enumerate(flags) if not t]


def progress_callback(progress: ProgressArg) -> Optional[Callable]:
    """The callback for a progress argument: a tqdm bar for True (a plain line without tqdm)."""
    if progress is None or progress is False:
        return None
    if callable(progress):
        return progress
    if progress is not True:
        raise TypeError(f"progress={progress!r}: expected None, True or a callable")
    try:
        from tqdm import tqdm
    except ImportError:
        tqdm = None
    if tqdm is not None:
        bar = tqdm(unit="cell", unit_scale=True, leave=False)

        def update(done: int, total: int, phase: Optional[str]) -> None:
            if total and bar.total != total:
                bar.reset(total=total)
            bar.n = done
            if phase:
                bar.set_description(phase, refresh=False)
            bar.refresh()
            if phase == "done":
                bar.close()

        return update

    def line(done: int, total: int, phase: Optional[str]) -> None:
        pct = 100.0 * done / total if total else 0.0
        end = "\n" if phase == "done" else ""
        sys.stderr.write(f"\r{phase or ''} {done}/{total} ({pct:5.1f} %)" + end)
        sys.stderr.flush()

    return line


def as_mask(mask: Any) -> np.ndarray:
    """An array the native module reads without converting again: u8, u16, u32 (ranks),
    float32 or float64 in native byte order; other integers as ranks, float16 as float32."""
    if isinstance(mask, (str, bytes)) or mask is None:
        raise TypeError(f"mask of type {type(mask).__name__}: expected a numpy array of numbers")
    a = np.asarray(mask)
    k = a.dtype.kind
    if k not in "uif":
        raise TypeError(
            f"mask of dtype {a.dtype}: expected a numeric numpy array (integers or floats)"
        )
    if not a.dtype.isnative:
        a = a.astype(a.dtype.newbyteorder("="))
    if a.dtype in (np.uint8, np.uint16, np.uint32, np.float32, np.float64):
        return a
    if k == "f":
        return a.astype(np.float32)
    if a.size and (a.min() < 0 or a.max() > np.iinfo(np.uint32).max):
        raise ValueError(
            f"mask of dtype {a.dtype} has values from {a.min()} to {a.max()}; "
            "expected ranks in [0, 2^32) (or floats in [0, 1])"
        )
    return a.astype(np.uint32)


def with_arrays(v: Any) -> Any:
    """Number lists as numpy arrays, recursively (strings and dicts kept)."""
    if isinstance(v, dict):
        return {k: with_arrays(x) for k, x in v.items()}
    if isinstance(v, list):
        if v and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v):
            return np.asarray(v)
        return [with_arrays(x) for x in v]
    return v
