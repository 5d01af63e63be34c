# SPDX-License-Identifier: MIT
"""graspkit for Python: the same libraries as the graspkit command line (docs/python.md).

    from graspkit import COCO, COCOeval        # pycocotools.coco.COCO, pycocotools.cocoeval.COCOeval
    from graspkit import mask as maskUtils     # pycocotools.mask
    ds = graspkit.read('labels/')              # any format graspkit reads, as dicts and numpy arrays
    graspkit.write(ds, 'out.json', 'coco')
    graspkit.evaluate('coco', 'gt.json', 'dt.json')['result']['stats']
    image, objects, steps = graspkit.Augmenter('pipeline.yaml')(image, objects, key='img.jpg')

Bad input raises ValueError naming the file and the place in it, as the command line
prints it; the work runs with the interpreter released.
"""
from . import mask  # noqa: F401
from ._graspkit import Augmenter, convert, detect, evaluate, keep_freed_memory, read, write
from .coco import COCO
from .cocoeval import COCOeval, Params

__all__ = ['COCO', 'COCOeval', 'Params', 'mask', 'read', 'write', 'detect', 'convert', 'evaluate', 'Augmenter', 'keep_freed_memory']
