# SPDX-License-Identifier: MIT
"""graspkit for Python: the same libraries as the graspkit command line (docs/python.md).

    from graspkit import COCO, COCOeval        # pycocotools.coco.COCO, pycocotools.cocoeval.COCOeval
    from graspkit import mask as maskUtils     # pycocotools.mask
    ds = graspkit.read('labels/')              # any format graspkit reads, as dicts and numpy arrays
    graspkit.write(ds, 'out.json', 'coco')
    graspkit.evaluate('coco', 'gt.json', 'dt.json')['result']['stats']
    detections, report = graspkit.infer('model.onnx', 'images/')
    image, objects, steps = graspkit.Augmenter('pipeline.yaml')(image, objects, key='img.jpg')
    graspkit.calibrate_hand_eye('poses/', images='photos/', board='charuco:7x5:0.04:0.03:DICT_5X5_100',
                                intrinsics='camera.yaml')['result']

Bad input raises ValueError naming the file and the place in it, as the command line
prints it; the work runs with the interpreter released.
"""
from . import mask  # noqa: F401
from ._graspkit import (Augmenter, calibrate_hand_eye, calibrate_intrinsics, convert, detect, evaluate, infer,
                        keep_freed_memory, read, register_points, write)
from .coco import COCO
from .cocoeval import COCOeval, Params

__all__ = ['COCO', 'COCOeval', 'Params', 'mask', 'read', 'write', 'detect', 'convert', 'evaluate', 'Augmenter', 'keep_freed_memory',
           'calibrate_intrinsics', 'calibrate_hand_eye', 'register_points', 'infer']
