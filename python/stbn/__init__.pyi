"""Type stubs of the stbn package (signatures of stbn/__init__.py)."""

from typing import Any, Callable, Dict, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

__version__: str

class Vectors(NamedTuple):
    values: np.ndarray
    trace: Dict[str, Any]

ProgressArg = Union[None, bool, Callable[[int, int, Optional[str]], Any]]

def kinds() -> Tuple[list, list]:
    ...

def simd_path() -> str:
    ...

def formats() -> str:
    ...

def scenes() -> list:
    ...

def generate(shape: Union[str, Sequence[int]], *, groups: Optional[str]=None, sigma: Union[float, Sequence[float]]=1.9, seed: int=0, kind: str='stbn', dtype: str='u8', per_slice: bool=False, density: Optional[float]=None, toroidal: Union[bool, Sequence[bool]]=True, filter_xy: Optional[str]=None, filter_z: Optional[str]=None, combine: Optional[str]=None, cutoff: Optional[float]=None, first_frame: int=0, period: Optional[int]=None, bayer_order: Optional[int]=None, memory_limit: Union[int, str]='8GiB', progress: ProgressArg=None) -> np.ndarray:
    ...

def generate_vectors(shape: Union[str, Sequence[int]], *, space: str='vec2', groups: Optional[str]=None, sigma: Union[float, Sequence[float]]=1.9, value_sigma: float=1.0, seed: int=0, time_budget: Optional[float]=None, swaps: Optional[int]=None, energy_target: Optional[float]=None, distance: str='l2', within_slice: bool=False, stratified_time: bool=False, channel_weight: Optional[float]=None, memory_limit: Union[int, str]='8GiB', progress: ProgressArg=None, importance: Optional[Any]=None, init: Optional[str]=None) -> Vectors:
    ...

def scores(mask: Any) -> Dict[str, Any]:
    ...

def spectrum(mask: Any, plane: str='xy') -> Dict[str, np.ndarray]:
    ...

def dft(mask: Any, plane: str='xy') -> np.ndarray:
    ...

def autocorrelation(mask: Any, plane: str='xy') -> Dict[str, np.ndarray]:
    ...

def histogram(mask: Any, bins: int=256) -> Dict[str, Any]:
    ...

def convergence(mask: Any, frames: Union[int, Sequence[int]]=1024, thresholds: Sequence[float]=(0.1, 0.3, 0.5, 0.7, 0.9), alpha: Optional[float]=None, blur_sigma: float=1.0) -> Dict[str, Any]:
    ...

def load(path: Any, *, slice_height: Optional[int]=None, normalize: bool=False) -> Tuple[np.ndarray, Optional[dict]]:
    ...

def save(out: Any, mask: Any, format: str='npy-u8', *, name: str='stbn', vector: bool=False, manifest: Optional[dict]=None) -> list:
    ...

def experiment(scene: str, *, noises: Optional[Sequence[Union[str, Tuple[str, Any]]]]=None, size: Union[int, Tuple[int, int]]=256, frames: Optional[int]=None, depth: int=64, seed: int=0, ema_alpha: float=0.1, blur_sigma: float=1.0, first_frame: int=0, opacity: Union[float, str]=0.9, stratified_budget: float=3.0, vector_budget: float=2.0, vector_swaps: Optional[int]=None) -> Dict[str, Any]:
    ...
