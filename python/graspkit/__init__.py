# SPDX-License-Identifier: MIT
"""graspkit for Python: the same libraries as the graspkit command line (docs/python.md).

    from graspkit import COCO, COCOeval        # pycocotools.coco.COCO, pycocotools.cocoeval.COCOeval
    from graspkit import mask as maskUtils     # pycocotools.mask
"""
from . import mask  # noqa: F401
from .coco import COCO
from .cocoeval import COCOeval, Params

__all__ = ['COCO', 'COCOeval', 'Params', 'mask']
