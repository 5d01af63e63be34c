# SPDX-License-Identifier: MIT
"""pycocotools.coco.COCO, method for method: the annotation file as dicts (dataset, anns,
imgs, cats, imgToAnns, catToImgs), the id queries, loadRes and the mask helpers, with the
same messages. Masks come from graspkit.mask (graspkit's core/rle.h).

    from graspkit import COCO          # instead of: from pycocotools.coco import COCO
"""
import contextlib
import copy
import gc
import json
import time
from collections import defaultdict

import numpy as np

from . import _graspkit as _g
from . import mask as maskUtils

__all__ = ['COCO']


def _is_array_like(obj):
    return hasattr(obj, '__iter__') and hasattr(obj, '__len__')


@contextlib.contextmanager
def _collector_paused():
    """Indexing and loadRes make a container or two per annotation, which would run the
    cyclic collector over the whole heap again and again; they make no cycles."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def _index_part(name):
    """One of createIndex's dicts; a results COCO (loadRes) builds them on first use."""
    def get(self):
        if self._index_deferred:
            self._index_deferred = False
            with _collector_paused():
                self._build_index()
        return self.__dict__['_' + name]

    def set(self, value):
        if self._index_deferred:
            get(self)  # a deferred index first, so that it cannot replace the value later
        self.__dict__['_' + name] = value
    return property(get, set)


class COCO:
    anns, imgs, cats = _index_part('anns'), _index_part('imgs'), _index_part('cats')
    imgToAnns, catToImgs = _index_part('imgToAnns'), _index_part('catToImgs')

    def __init__(self, annotation_file=None):
        """Loads a COCO annotation file (a path) and indexes it."""
        self._index_deferred = False
        self.dataset, self.anns, self.cats, self.imgs = dict(), dict(), dict(), dict()
        self.imgToAnns, self.catToImgs = defaultdict(list), defaultdict(list)
        # Where the results came from (loadRes): pycocotools takes every result's area from
        # its bbox when the first result had one; graspkit.COCOeval needs to know.
        self._first_result_has_bbox = None
        self._box_columns = None  # loadRes of box results: (image ids, category ids, scores, boxes)
        if annotation_file is not None:
            print('loading annotations into memory...')
            tic = time.time()
            with open(annotation_file, 'r') as f, _collector_paused():
                dataset = json.load(f)
            assert type(dataset) == dict, 'annotation file format {} not supported'.format(type(dataset))
            print('Done (t={:0.2f}s)'.format(time.time() - tic))
            self.dataset = dataset
            self.createIndex()

    def createIndex(self):
        print('creating index...')
        self._index_deferred = False
        with _collector_paused():
            self._build_index()
        print('index created!')

    def _defer_index(self):
        """createIndex's messages, its dicts built when first used: 500,000 results make
        30 MB of them that COCOeval does not need (it evaluates loadRes' columns)."""
        print('creating index...')
        self._index_deferred = True
        print('index created!')

    def _build_index(self):
        anns, cats, imgs = {}, {}, {}
        imgToAnns, catToImgs = defaultdict(list), defaultdict(list)
        if 'annotations' in self.dataset and type(self.dataset['annotations']) == list:
            _g.coco_index_annotations(self.dataset['annotations'], anns, imgToAnns, catToImgs,
                                      'categories' in self.dataset)
        elif 'annotations' in self.dataset:
            for ann in self.dataset['annotations']:
                imgToAnns[ann['image_id']].append(ann)
                anns[ann['id']] = ann
        if 'images' in self.dataset:
            for img in self.dataset['images']:
                imgs[img['id']] = img
        if 'categories' in self.dataset:
            for cat in self.dataset['categories']:
                cats[cat['id']] = cat
        if 'annotations' in self.dataset and 'categories' in self.dataset and type(self.dataset['annotations']) != list:
            for ann in self.dataset['annotations']:
                catToImgs[ann['category_id']].append(ann['image_id'])
        self.anns, self.imgToAnns, self.catToImgs, self.imgs, self.cats = anns, imgToAnns, catToImgs, imgs, cats

    def info(self):
        for key, value in self.dataset['info'].items():
            print('{}: {}'.format(key, value))

    def getAnnIds(self, imgIds=[], catIds=[], areaRng=[], iscrowd=None):
        """Ids of the annotations on imgIds, of catIds, with area in areaRng (each filter
        skipped when empty), and crowd flag iscrowd when given."""
        imgIds = imgIds if _is_array_like(imgIds) else [imgIds]
        catIds = catIds if _is_array_like(catIds) else [catIds]
        if len(imgIds) == len(catIds) == len(areaRng) == 0:
            anns = self.dataset['annotations']
        else:
            if not len(imgIds) == 0:
                lists = [self.imgToAnns[imgId] for imgId in imgIds if imgId in self.imgToAnns]
                anns = [a for lst in lists for a in lst]
            else:
                anns = self.dataset['annotations']
            anns = anns if len(catIds) == 0 else [a for a in anns if a['category_id'] in catIds]
            anns = anns if len(areaRng) == 0 else [a for a in anns if areaRng[0] < a['area'] < areaRng[1]]
        if iscrowd is not None:
            return [a['id'] for a in anns if a['iscrowd'] == iscrowd]
        return [a['id'] for a in anns]

    def getCatIds(self, catNms=[], supNms=[], catIds=[]):
        catNms = catNms if _is_array_like(catNms) else [catNms]
        supNms = supNms if _is_array_like(supNms) else [supNms]
        catIds = catIds if _is_array_like(catIds) else [catIds]
        if len(catNms) == len(supNms) == len(catIds) == 0:
            cats = self.dataset['categories']
        else:
            cats = self.dataset['categories']
            cats = cats if len(catNms) == 0 else [c for c in cats if c['name'] in catNms]
            cats = cats if len(supNms) == 0 else [c for c in cats if c['supercategory'] in supNms]
            cats = cats if len(catIds) == 0 else [c for c in cats if c['id'] in catIds]
        return [c['id'] for c in cats]

    def getImgIds(self, imgIds=[], catIds=[]):
        imgIds = imgIds if _is_array_like(imgIds) else [imgIds]
        catIds = catIds if _is_array_like(catIds) else [catIds]
        if len(imgIds) == len(catIds) == 0:
            ids = self.imgs.keys()
        else:
            ids = set(imgIds)
            for i, catId in enumerate(catIds):
                if i == 0 and len(ids) == 0:
                    ids = set(self.catToImgs[catId])
                else:
                    ids &= set(self.catToImgs[catId])
        return list(ids)

    def loadAnns(self, ids=[]):
        if _is_array_like(ids):
            return [self.anns[i] for i in ids]
        if type(ids) == int:
            return [self.anns[ids]]

    def loadCats(self, ids=[]):
        if _is_array_like(ids):
            return [self.cats[i] for i in ids]
        if type(ids) == int:
            return [self.cats[ids]]

    def loadImgs(self, ids=[]):
        if _is_array_like(ids):
            return [self.imgs[i] for i in ids]
        if type(ids) == int:
            return [self.imgs[ids]]

    def loadRes(self, resFile):
        """A COCO of results: a results file (path), a list of result dicts, or an N x 7
        array [image_id, x, y, w, h, score, category_id]; pycocotools' rules: ids 1..N,
        iscrowd 0, a bbox result's area w * h (and its box as the segmentation), a
        segmentation result's area its pixel count (and its bbox from the mask). The
        result dicts are changed in place, as pycocotools changes them."""
        with _collector_paused():
            return self._load_res(resFile)

    def _load_res(self, resFile):
        res = COCO()
        res.dataset['images'] = [img for img in self.dataset['images']]
        print('Loading and preparing results...')
        tic = time.time()
        if type(resFile) == str:
            with open(resFile) as f:
                anns = json.load(f)
        elif type(resFile) == np.ndarray:
            anns = self.loadNumpyAnnotations(resFile)
        else:
            anns = resFile
        assert type(anns) == list, 'results in not an array of objects'
        annsImgIds = [ann['image_id'] for ann in anns]
        assert set(annsImgIds) == (set(annsImgIds) & set(self.getImgIds())), \
            'Results do not correspond to current coco set'
        res._first_result_has_bbox = bool(anns) and 'bbox' in anns[0] and not anns[0]['bbox'] == []
        if res._first_result_has_bbox and 'caption' not in anns[0]:
            # Box results: the same pass in C++, keeping the columns COCOeval evaluates.
            res.dataset['categories'] = copy.deepcopy(self.dataset['categories'])
            res._box_columns = _g.coco_prepare_box_results(anns)
        elif len(anns) and 'caption' in anns[0]:
            imgIds = set([img['id'] for img in res.dataset['images']]) & set([ann['image_id'] for ann in anns])
            res.dataset['images'] = [img for img in res.dataset['images'] if img['id'] in imgIds]
            for id, ann in enumerate(anns):
                ann['id'] = id + 1
        elif len(anns) and 'segmentation' in anns[0]:
            res.dataset['categories'] = copy.deepcopy(self.dataset['categories'])
            for id, ann in enumerate(anns):
                # Only compressed RLEs as segmentation results, as pycocotools.
                ann['area'] = maskUtils.area(ann['segmentation'])
                if 'bbox' not in ann:
                    ann['bbox'] = maskUtils.toBbox(ann['segmentation'])
                ann['id'] = id + 1
                ann['iscrowd'] = 0
        elif len(anns) and 'keypoints' in anns[0]:
            res.dataset['categories'] = copy.deepcopy(self.dataset['categories'])
            for id, ann in enumerate(anns):
                s = ann['keypoints']
                x = s[0::3]
                y = s[1::3]
                x0, x1, y0, y1 = np.min(x), np.max(x), np.min(y), np.max(y)
                ann['area'] = (x1 - x0) * (y1 - y0)
                ann['id'] = id + 1
                ann['bbox'] = [x0, y0, x1 - x0, y1 - y0]
        else:
            res.dataset['categories'] = copy.deepcopy(self.dataset.get('categories', []))
        print('DONE (t={:0.2f}s)'.format(time.time() - tic))
        res.dataset['annotations'] = anns
        res._defer_index()
        return res

    def loadNumpyAnnotations(self, data):
        """Result dicts from an N x 7 array [image_id, x, y, w, h, score, category_id]."""
        print('Converting ndarray to lists...')
        assert type(data) == np.ndarray
        print(data.shape)
        assert data.shape[1] == 7
        N = data.shape[0]
        ann = []
        for i in range(N):
            if i % 1000000 == 0:
                print('{}/{}'.format(i, N))
            ann += [{'image_id': int(data[i, 0]), 'bbox': [data[i, 1], data[i, 2], data[i, 3], data[i, 4]],
                     'score': data[i, 5], 'category_id': int(data[i, 6])}]
        return ann

    def annToRLE(self, ann):
        """The annotation's segmentation as one RLE (polygons merged, uncompressed RLE
        compressed) at its image's size."""
        t = self.imgs[ann['image_id']]
        h, w = t['height'], t['width']
        segm = ann['segmentation']
        if type(segm) == list:
            rles = maskUtils.frPyObjects(segm, h, w)
            return maskUtils.merge(rles)
        if type(segm['counts']) == list:
            return maskUtils.frPyObjects(segm, h, w)
        return segm

    def annToMask(self, ann):
        """The annotation's segmentation as an h x w uint8 mask."""
        return maskUtils.decode(self.annToRLE(ann))
