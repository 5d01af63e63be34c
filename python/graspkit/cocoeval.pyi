# SPDX-License-Identifier: MIT
from typing import Any, Optional

import numpy as np
import numpy.typing as npt

from .coco import COCO

class Params:
    imgIds: list[int]
    catIds: list[int]
    iouThrs: npt.NDArray[np.float64]
    recThrs: npt.NDArray[np.float64]
    maxDets: list[int]
    areaRng: list[list[float]]
    areaRngLbl: list[str]
    useCats: int
    iouType: str
    useSegm: Optional[int]
    def __init__(self, iouType: str = 'segm') -> None: ...
    def setDetParams(self) -> None: ...
    def setKpParams(self) -> None: ...

class COCOeval:
    cocoGt: Optional[COCO]
    cocoDt: Optional[COCO]
    params: Params
    eval: dict[str, Any]   # 'params', 'counts', 'date', 'precision' [T,R,K,A,M], 'recall' [T,K,A,M], 'scores'
    stats: npt.NDArray[np.float64]
    threads: int
    @property
    def evalImgs(self) -> list[Optional[dict[str, Any]]]: ...
    def __init__(self, cocoGt: Optional[COCO] = None, cocoDt: Optional[COCO] = None, iouType: str = 'segm') -> None: ...
    def evaluate(self) -> None: ...
    def accumulate(self, p: Optional[Params] = None) -> None: ...
    def summarize(self) -> None: ...
