"""Spatiotemporal blue noise masks as numpy arrays.

Generate masks (void and cluster in any number of dimensions, filter-adapted masks, the
baselines, vector masks by swap optimization), measure them with the analyses of
``stbn analyze``, read and write every format stbn reads and writes, and run the rendering
experiments of the STBN paper's supplement. Arrays have numpy's axis order (..., z, y, x),
as ``stbn generate`` writes them to ``.npy`` files.

    >>> import stbn
    >>> mask = stbn.generate((16, 32, 32), seed=1)
    >>> mask.shape, mask.dtype
    ((16, 32, 32), dtype('uint8'))
    >>> round(stbn.scores(mask)["xy_low_frequency_ratio"], 2) < 0.5
    True
"""

from __future__ import annotations

import json
from collections import namedtuple
from typing import Any, Dict, Optional, Sequence, Tuple, Union

import numpy as np

from . import _stbn
from ._convert import (
    ProgressArg,
    as_mask,
    dims_of,
    non_toroidal,
    progress_callback,
    sigmas,
    with_arrays,
)

__version__ = _stbn.__version__

__all__ = [
    "Vectors",
    "generate",
    "generate_vectors",
    "scores",
    "spectrum",
    "dft",
    "autocorrelation",
    "histogram",
    "convergence",
    "load",
    "save",
    "experiment",
    "scenes",
    "kinds",
    "formats",
    "simd_path",
]

Vectors = namedtuple("Vectors", ["values", "trace"])
Vectors.__doc__ = """A vector mask and its optimization trace.

values: float32 array of axes (..., z, y, x, c), components in [-1, 1].
trace: dict of arrays "elapsed" (s), "swaps", "accepted", "energy" per checkpoint:
the energy the optimizer reached against its run time; and "start" (the start the values
took: a time budget too short for the default one takes a cheaper one), "startup_values"
and "startup_energies" (seconds before the first swap)."""

def kinds() -> Tuple[list, list]:
    """The scalar kinds of :func:`generate` and the sample spaces of :func:`generate_vectors`."""
    return _stbn.kinds()


def simd_path() -> str:
    """The SIMD path the generators take on this CPU (benchmark tables print it)."""
    return _stbn.simd_path()


def formats() -> str:
    """The format names :func:`save` accepts (those of ``stbn generate --format``)."""
    return _stbn.formats()


def scenes() -> list:
    """Every scene of :func:`experiment`: (name, description, default frames, default noises)."""
    return _stbn.scenes()


def generate(
    shape: Union[str, Sequence[int]],
    *,
    groups: Optional[str] = None,
    sigma: Union[float, Sequence[float]] = 1.9,
    seed: int = 0,
    kind: str = "stbn",
    dtype: str = "u8",
    per_slice: bool = False,
    density: Optional[float] = None,
    toroidal: Union[bool, Sequence[bool]] = True,
    filter_xy: Optional[str] = None,
    filter_z: Optional[str] = None,
    combine: Optional[str] = None,
    cutoff: Optional[float] = None,
    first_frame: int = 0,
    period: Optional[int] = None,
    bayer_order: Optional[int] = None,
    memory_limit: Union[int, str] = "8GiB",
    progress: ProgressArg = None,
) -> np.ndarray:
    """Generate a scalar mask, the same bytes as ``stbn generate`` with the same arguments.

    shape: the array's shape in numpy order, ``(64, 128, 128)`` for 64 frames of 128x128,
        or the command line's size string ``"128x128x64"`` (x first).
    groups: axis groups as the command line names them, e.g. ``"2Dx1D"`` (x and y, then z;
        the default for three axes) or ``"2Dx2D"``.
    sigma: the Gaussian energy's sigma, one per group or one for all.
    kind: stbn, fast (filter-adapted, FAST's loss), white, indep2d, golden, golden-naive,
        golden-mod, ign, bayer or bayer-offset.
    dtype: "u8" (uint8, floor(v * 256)), "u16", "f32" ((rank + 0.5) / N) or "ranks" (uint32).
    per_slice: ranks renumbered within each slice (z).
    density, cutoff: void and cluster's initial density and kernel cutoff (command line defaults).
    toroidal: True (every axis wraps), False, or one flag per axis in numpy order.
    filter_xy, filter_z, combine: kind "fast"'s filters, e.g. "gauss:1.3435", "ema:0.1",
        "product".
    first_frame, period, bayer_order: the baselines' settings.
    memory_limit: refuse masks whose working set would exceed it ("8GiB", "512MiB" or bytes).
    progress: True for a progress bar (tqdm when installed), or a callable
        ``f(done, total, phase)`` called at most ten times a second.

    The GIL is released while generating; Ctrl-C cancels within a fraction of a second and
    raises KeyboardInterrupt. Bad arguments raise ValueError (TypeError for wrong types).
    """
    dims = dims_of(shape)
    return _stbn.generate(
        dims,
        kind,
        groups,
        sigmas(sigma),
        int(seed),
        dtype,
        bool(per_slice),
        density,
        non_toroidal(toroidal, len(dims)),
        cutoff,
        filter_xy,
        filter_z,
        combine,
        int(first_frame),
        period,
        bayer_order,
        memory_limit,
        progress_callback(progress),
    )


def generate_vectors(
    shape: Union[str, Sequence[int]],
    *,
    space: str = "vec2",
    groups: Optional[str] = None,
    sigma: Union[float, Sequence[float]] = 1.9,
    value_sigma: float = 1.0,
    seed: int = 0,
    time_budget: Optional[float] = None,
    swaps: Optional[int] = None,
    energy_target: Optional[float] = None,
    distance: str = "l2",
    within_slice: bool = False,
    stratified_time: bool = False,
    channel_weight: Optional[float] = None,
    memory_limit: Union[int, str] = "8GiB",
    progress: ProgressArg = None,
    importance: Optional[Any] = None,
    init: Optional[str] = None,
) -> Vectors:
    """Generate a vector mask by swap optimization, as ``stbn generate --kind SPACE``.

    space: vec1, vec2, vec3, vec4 (uniform in [-1, 1]^d), circle, sphere, hemisphere
        (cosine-weighted), or image: 2-D points with density proportional to ``importance``,
        a 2-D array of luminance (rows y), as ``--kind image --importance IMAGE.png``.
    time_budget (seconds), swaps, energy_target: when to stop (the command line's defaults
        when none is given).
    init: the start, as ``--init``: stratified, stbn (one STBN mask through the space's
        curve), stbn-channels (one per component) or stbn-shifted (one, moved around the
        torus per further component); None: the space's own. Under a time budget a start
        projected to take too long gives way to a cheaper one; ``trace["start"]`` names the
        one taken.
    Returns ``Vectors(values, trace)``: float32 values of axes (..., z, y, x, c) and the
    optimizer's energy against its run time. Same GIL, Ctrl-C and error rules as
    :func:`generate`.
    """
    dims = dims_of(shape)
    if importance is not None:
        importance = np.ascontiguousarray(importance, dtype=np.float32)
        if importance.ndim != 2:
            raise ValueError(
                f"importance of shape {importance.shape}: expected a 2-D array of luminance"
            )
    values, trace = _stbn.generate_vectors(
        dims,
        space,
        groups,
        sigmas(sigma),
        float(value_sigma),
        int(seed),
        None if time_budget is None else float(time_budget),
        swaps,
        energy_target,
        distance,
        bool(within_slice),
        bool(stratified_time),
        channel_weight,
        memory_limit,
        progress_callback(progress),
        importance,
        init,
    )
    return Vectors(values, trace)


def scores(mask: Any) -> Dict[str, Any]:
    """Every summary score: the XY and Z low-frequency ratios (1 = white noise), FAST's
    temporal metric, the blurred Monte Carlo RMSE after 4 and 16 frames and the blurred EMA
    RMSE after 64 frames; None where the shape has no such measure.

    mask: any numeric array of axes (..., z, y, x), C or Fortran order, sliced, either byte
    order. uint8 reads as (v + 0.5) / 256, uint16 as (v + 0.5) / 65536, other integers as
    ranks, floats as values in [0, 1] (NaN, infinities and values outside refused, naming the
    first bad index).
    """
    return _stbn.scores(as_mask(mask))


def spectrum(mask: Any, plane: str = "xy") -> Dict[str, np.ndarray]:
    """The radial power spectrum of a plane ("xy", "xz", ...) or the spectrum along one axis
    ("z"): {"frequency": cycles per pixel, "power": normalized power, white noise = 1}."""
    return _stbn.spectrum(as_mask(mask), plane)


def dft(mask: Any, plane: str = "xy") -> np.ndarray:
    """The averaged normalized power spectrum of every plane over two axes, DC centred, as a
    2-D array (the second axis as rows): what ``stbn analyze`` draws as dft_*.png."""
    return _stbn.dft(as_mask(mask), plane)


def autocorrelation(mask: Any, plane: str = "xy") -> Dict[str, np.ndarray]:
    """The radial autocorrelation of a plane's values: {"distance", "correlation"}."""
    return _stbn.autocorrelation(as_mask(mask), plane)


def histogram(mask: Any, bins: int = 256) -> Dict[str, Any]:
    """Counts in equal bins over [0, 1): "volume", "per_slice" (slices x bins), whether both
    are flat, and their largest deviation from flat."""
    return _stbn.histogram(as_mask(mask), int(bins))


def convergence(
    mask: Any,
    frames: Union[int, Sequence[int]] = 1024,
    thresholds: Sequence[float] = (0.1, 0.3, 0.5, 0.7, 0.9),
    alpha: Optional[float] = None,
    blur_sigma: float = 1.0,
) -> Dict[str, Any]:
    """RMSE of the thresholded integrands [mask < t] against frames: Monte Carlo means, or an
    exponential moving average of weight ``alpha``. ``frames`` is a list of frame counts or a
    maximum (powers of two up to it). Returns "frames", "thresholds", "raw" and "blurred"
    (thresholds x frames) and their means over thresholds."""
    if isinstance(frames, (int, np.integer)):
        n = int(frames)
        if n < 1:
            raise ValueError(f"frames {n}: expected 1 or more")
        frames = [1 << i for i in range(n.bit_length()) if 1 << i <= n]
    return _stbn.convergence(
        as_mask(mask),
        [int(f) for f in frames],
        [float(t) for t in thresholds],
        None if alpha is None else float(alpha),
        float(blur_sigma),
    )


def load(
    path: Any, *, slice_height: Optional[int] = None, normalize: bool = False
) -> Tuple[np.ndarray, Optional[dict]]:
    """Read a mask from any layout stbn reads (a folder with a manifest or of numbered PNG
    slices, a strip PNG, .npy, .npz, .exr, .dds, .ktx2, .bin, NVIDIA's and FAST's
    layouts). Returns (array as stored, manifest as a dict or None); vector masks have
    their channels last. Missing files raise OSError, corrupt ones ValueError."""
    import os

    array, manifest = _stbn.load(os.fspath(path), slice_height, bool(normalize))
    return array, None if manifest is None else json.loads(manifest)


def save(
    out: Any,
    mask: Any,
    format: str = "npy-u8",
    *,
    name: str = "stbn",
    vector: bool = False,
    manifest: Optional[dict] = None,
) -> list:
    """Write ``mask`` into the folder ``out`` in ``format`` (see :func:`formats`) with a
    manifest.json, as ``stbn convert`` does; returns the file names written.

    The array's dtype must be the format's sample type: uint8 for png8, npy-u8, ktx2, dds;
    uint16 for the 16-bit formats; uint32 ranks for npy and bin-u32; float32 for the f32
    formats. ``vector=True`` reads the last axis as channels. ``manifest`` adds provenance
    fields (seed, sigma, algorithm, ...)."""
    import os

    a = np.asarray(mask)
    if a.dtype.kind in "uif" and not a.dtype.isnative:
        a = a.astype(a.dtype.newbyteorder("="))
    extra = None if manifest is None else json.dumps(manifest)
    return _stbn.save(os.fspath(out), a, format, name, bool(vector), extra)


def experiment(
    scene: str,
    *,
    noises: Optional[Sequence[Union[str, Tuple[str, Any]]]] = None,
    size: Union[int, Tuple[int, int]] = 256,
    frames: Optional[int] = None,
    depth: int = 64,
    seed: int = 0,
    ema_alpha: float = 0.1,
    blur_sigma: float = 1.0,
    first_frame: int = 0,
    opacity: Union[float, str] = 0.9,
    stratified_budget: float = 3.0,
    vector_budget: float = 2.0,
    vector_swaps: Optional[int] = None,
) -> Dict[str, Any]:
    """Run one of the supplement's rendering experiments (see :func:`scenes`), as
    ``stbn experiment SCENE`` does, and return its report: report.json's content as a dict,
    number lists as numpy arrays (each noise's "frame", "mc" and "ema" error curves against
    frames, "rmse" and "rmse_blurred", among them). Each noise also has its "strip", the
    (h, w, 3) uint8 image of its frame, MC and EMA columns and the error's DFT that
    ``stbn experiment`` writes as a PNG; "pictures" holds the scene's own figures.

    noises: names the command line accepts ("stbn", "white", "golden-mod:32", ...) or
        (name, array) pairs of your own masks (values as :func:`scores` reads them); the
        scene's own list when None.
    size: image side, or (width, height).
    opacity: transparency's alpha, or "gradient".
    vector_swaps: swaps of the scene's own vector masks instead of ``vector_budget``
        seconds (the same report on any machine).
    """
    w, h = (size, size) if isinstance(size, (int, np.integer)) else size
    if opacity == "gradient":
        alpha = None
    elif isinstance(opacity, str):
        raise ValueError(f"opacity '{opacity}': expected a number in [0, 1] or 'gradient'")
    else:
        alpha = float(opacity)
    items = None
    if noises is not None:
        if isinstance(noises, str):
            noises = [noises]
        items = [n if isinstance(n, str) else (n[0], as_mask(n[1])) for n in noises]
    report, strips, pictures = _stbn.experiment(
        scene,
        items,
        int(w),
        int(h),
        frames,
        int(depth),
        int(seed),
        float(ema_alpha),
        float(blur_sigma),
        int(first_frame),
        alpha,
        float(stratified_budget),
        float(vector_budget),
        None if vector_swaps is None else int(vector_swaps),
    )
    out = with_arrays(json.loads(report))
    for n in out["noises"]:
        n["strip"] = strips[n["name"]]
    out["pictures"] = pictures
    return out
