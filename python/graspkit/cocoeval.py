# SPDX-License-Identifier: MIT
"""pycocotools.cocoeval.COCOeval and Params, attribute for attribute: params (imgIds,
catIds, iouThrs, recThrs, maxDets, areaRng, areaRngLbl, useCats, iouType), evaluate(),
accumulate(), summarize(), stats, and eval['precision'] / ['recall'] / ['scores'] shaped
[T, R, K, A, M] as pycocotools makes them. The matching and the curves are graspkit's
evaluator (infer/coco_eval.h, the one `graspkit eval --metric coco` runs), in C++ with
the interpreter released; summarize() is pycocotools' own arithmetic on those arrays.

    from graspkit import COCOeval      # instead of: from pycocotools.cocoeval import COCOeval

What this version evaluates: iouType 'bbox', 'segm' and 'keypoints' (kpt_oks_sigmas), any
iouThrs and recThrs (the defaults in one run of the evaluator, others in groups of ten
thresholds and 101 recall points), one to four area ranges and one to three maxDets (any
values). Other settings raise NotImplementedError. evalImgs (evaluateImg's records) are
built on first access.
"""
import copy
import datetime
import json
import time

import numpy as np

from . import _graspkit as _g

__all__ = ['COCOeval', 'Params']

# What the engine (infer/coco_eval.h) evaluates in one run.
_ENGINE_THRESHOLDS, _ENGINE_RECALL_POINTS = 10, 101


class Params:
    """Evaluation settings, as pycocotools.cocoeval.Params."""

    def setDetParams(self):
        self.imgIds = []
        self.catIds = []
        self.iouThrs = np.linspace(.5, 0.95, int(np.round((0.95 - .5) / .05)) + 1, endpoint=True)
        self.recThrs = np.linspace(.0, 1.00, int(np.round((1.00 - .0) / .01)) + 1, endpoint=True)
        self.maxDets = [1, 10, 100]
        self.areaRng = [[0 ** 2, 1e5 ** 2], [0 ** 2, 32 ** 2], [32 ** 2, 96 ** 2], [96 ** 2, 1e5 ** 2]]
        self.areaRngLbl = ['all', 'small', 'medium', 'large']
        self.useCats = 1

    def setKpParams(self):
        self.imgIds = []
        self.catIds = []
        self.iouThrs = np.linspace(.5, 0.95, int(np.round((0.95 - .5) / .05)) + 1, endpoint=True)
        self.recThrs = np.linspace(.0, 1.00, int(np.round((1.00 - .0) / .01)) + 1, endpoint=True)
        self.maxDets = [20]
        self.areaRng = [[0 ** 2, 1e5 ** 2], [32 ** 2, 96 ** 2], [96 ** 2, 1e5 ** 2]]
        self.areaRngLbl = ['all', 'medium', 'large']
        self.useCats = 1
        self.kpt_oks_sigmas = np.array([.26, .25, .25, .35, .35, .79, .79, .72, .72, .62, .62, 1.07, 1.07, .87, .87,
                                        .89, .89]) / 10.0

    def __init__(self, iouType='segm'):
        if iouType == 'segm' or iouType == 'bbox':
            self.setDetParams()
        elif iouType == 'keypoints':
            self.setKpParams()
        else:
            raise Exception('iouType not supported')
        self.iouType = iouType
        # useSegm is deprecated
        self.useSegm = None


def _json_default(value):
    """What json cannot write but results carry after loadRes: arrays, numpy scalars,
    RLE counts as bytes."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    if isinstance(value, bytes):
        return value.decode('ascii')
    raise TypeError('cannot write {} as JSON'.format(type(value).__name__))


class COCOeval:
    def __init__(self, cocoGt=None, cocoDt=None, iouType='segm'):
        if not iouType:
            print('iouType not specified. use default iouType segm')
        self.cocoGt = cocoGt
        self.cocoDt = cocoDt
        self.eval = {}
        self.params = Params(iouType=iouType)
        self._paramsEval = {}
        self.stats = []
        self.ious = {}
        self.threads = 0  # graspkit: worker threads (0: one per core); results do not depend on it
        self._curves = None
        self._eval_imgs = None
        if cocoGt is not None:
            self.params.imgIds = sorted(cocoGt.getImgIds())
            self.params.catIds = sorted(cocoGt.getCatIds())

    @property
    def evalImgs(self):
        """evaluateImg's records, as pycocotools lists them (for each category, area range and
        image: None, or a dict with image_id, category_id, aRng, maxDet, dtIds, gtIds,
        dtMatches, gtMatches, dtScores, gtIgnore, dtIgnore). Built on first access (the
        evaluation is run again keeping its matches); [] before evaluate()."""
        if self._curves is None:
            return []
        if self._eval_imgs is None:
            self._eval_imgs = self._build_eval_imgs()
        return self._eval_imgs

    def _build_eval_imgs(self):
        p = self._paramsEval
        thresholds = [float(v) for v in np.asarray(p.iouThrs, dtype=float).ravel()]
        groups = [self._run_engine(p, matches=True, thresholds=thresholds[t0:t0 + _ENGINE_THRESHOLDS])
                  for t0 in range(0, len(thresholds), _ENGINE_THRESHOLDS)] or [self._run_engine(p, matches=True)]
        engine, gt_anns, dt_ids = groups[0]
        # Threshold ti of p: slot ti % 10 of group ti // 10.
        rows = [(groups[ti // _ENGINE_THRESHOLDS][0], ti % _ENGINE_THRESHOLDS) for ti in range(len(thresholds))]
        # The evaluator's truths: by image (its order, sorted ids), then in the order given.
        by_image = {}
        for ann in gt_anns:
            by_image.setdefault(ann['image_id'], []).append(ann)
        truths = [ann for img in engine['image_ids'] for ann in by_image.get(img, [])]
        if len(truths) != len(engine['gt_image']):
            raise RuntimeError('graspkit.COCOeval: the evaluator read {} truths of {}'.format(
                len(engine['gt_image']), len(truths)))
        image_index = {int(img): i for i, img in enumerate(engine['image_ids'])}
        gts, dts = {}, {}
        for g, key in enumerate(zip(engine['gt_image'].tolist(), engine['gt_category'].tolist())):
            gts.setdefault(key, []).append(g)
        ranks = engine['det_rank'].tolist()
        for d, key in enumerate(zip(engine['det_image'].tolist(), engine['det_category'].tolist())):
            if ranks[d] >= 0:
                dts.setdefault(key, []).append(d)
        for key in dts:
            dts[key].sort(key=lambda d: ranks[d])
        ignore = engine['gt_ignore']
        inputs, scores = engine['det_input'].tolist(), engine['det_score'].tolist()
        categories = p.catIds if p.useCats else [-1]
        max_det = p.maxDets[-1]
        records = []
        for k, category in enumerate(categories):
            for a, area in enumerate(p.areaRng):
                for img in p.imgIds:
                    i = image_index.get(int(img))
                    g_list = gts.get((i, k), []) if i is not None else []
                    d_list = dts.get((i, k), []) if i is not None else []
                    if not g_list and not d_list:
                        records.append(None)
                        continue
                    g_list = sorted(g_list, key=lambda g: ignore[g, a])  # not ignored first, stable
                    place = {g: j for j, g in enumerate(g_list)}
                    dt_id = [dt_ids[inputs[d]] for d in d_list]
                    dtm = np.zeros((len(rows), len(d_list)))
                    gtm = np.zeros((len(rows), len(g_list)))
                    dt_ignore = np.zeros((len(rows), len(d_list)), dtype=bool)
                    for j, d in enumerate(d_list):
                        for ti, (group, t) in enumerate(rows):
                            g = group['det_match'][d, a, t]
                            if g >= 0:
                                dtm[ti, j] = truths[g]['id']
                                gtm[ti, place[g]] = dt_id[j]
                            dt_ignore[ti, j] = bool((group['det_flags'][d, a] >> (16 + t)) & 1)
                    records.append({'image_id': img, 'category_id': category, 'aRng': area, 'maxDet': max_det,
                                    'dtIds': dt_id, 'gtIds': [truths[g]['id'] for g in g_list],
                                    'dtMatches': dtm, 'gtMatches': gtm, 'dtScores': [scores[d] for d in d_list],
                                    'gtIgnore': np.array([int(ignore[g, a]) for g in g_list]),
                                    'dtIgnore': dt_ignore})
        return records

    def _check_supported(self, p):
        if p.iouType not in ('bbox', 'segm', 'keypoints'):
            raise Exception('iouType not supported')
        if not 1 <= len(p.areaRng) <= 4 or not 1 <= len(p.maxDets) <= 3:
            raise NotImplementedError('graspkit.COCOeval evaluates one to four areaRng and one to three maxDets')

    def _run(self, p):
        """The curves for p. The engine takes ten thresholds and 101 ascending recall points
        at a time (each threshold is matched on its own, each recall point read on its own),
        so p's iouThrs and recThrs, any number in any order, are evaluated in groups of those
        sizes and put back in p's order; the defaults take one run."""
        self._check_supported(p)
        thresholds = [float(v) for v in np.asarray(p.iouThrs, dtype=float).ravel()]
        points = np.asarray(p.recThrs, dtype=float).ravel()
        order = np.argsort(points, kind='stable')
        sorted_points = [float(v) for v in points[order]]
        precision, scores, recall = [], [], []
        for t0 in range(0, max(len(thresholds), 1), _ENGINE_THRESHOLDS):
            rows_p, rows_s = [], []
            for r0 in range(0, max(len(sorted_points), 1), _ENGINE_RECALL_POINTS):
                curves = self._run_engine(p, thresholds=thresholds[t0:t0 + _ENGINE_THRESHOLDS],
                                          recall_points=sorted_points[r0:r0 + _ENGINE_RECALL_POINTS])[0]
                rows_p.append(curves['precision'])
                rows_s.append(curves['scores'])
            precision.append(np.concatenate(rows_p, axis=1))
            scores.append(np.concatenate(rows_s, axis=1))
            recall.append(curves['recall'])
        T, R = len(thresholds), len(sorted_points)  # an empty list ran the defaults: none of it kept
        curves = dict(curves, precision=np.concatenate(precision, axis=0)[:T, :R],
                      scores=np.concatenate(scores, axis=0)[:T, :R], recall=np.concatenate(recall, axis=0)[:T])
        if len(points) and not np.array_equal(order, np.arange(len(points))):
            back = np.empty_like(order)
            back[order] = np.arange(len(order))
            precision, scores = curves['precision'][:, back], curves['scores'][:, back]
            # pycocotools reads the points in the given order and stops at the first one the
            # curve does not reach (its caught IndexError), so every later point stays 0.
            unreached = points[None, :, None, None, None] > curves['recall'][:, None]
            stopped = np.logical_or.accumulate(unreached, axis=1) & (precision != -1)
            precision[stopped], scores[stopped] = 0, 0
            curves['precision'], curves['scores'] = precision, scores
        return curves

    def _run_engine(self, p, matches=False, thresholds=(), recall_points=()):
        """The engine over p's images and categories: gt and results restricted to them (all
        categories as one when useCats is 0), with up to ten IoU thresholds and 101 ascending
        recall points (empty: COCO's). Returns its figures, the ground-truth annotations it
        was given (in order) and the ids of the results it was given."""
        img_ids = set(int(i) for i in p.imgIds)
        cat_ids = set(int(c) for c in p.catIds)

        def keep_ann(ann):
            return ann['image_id'] in img_ids and (not p.useCats or ann['category_id'] in cat_ids)

        def pooled(anns):
            if p.useCats:
                return anns
            out = []
            for ann in anns:
                ann = dict(ann)
                ann['category_id'] = 1
                out.append(ann)
            return out

        gt = self.cocoGt.dataset
        images = [img for img in gt['images'] if img['id'] in img_ids]
        if p.useCats:
            categories = [c for c in gt['categories'] if c['id'] in cat_ids]
        else:
            categories = [{'id': 1, 'name': 'all', 'supercategory': 'all'}]
        gt_annotations = pooled([a for a in gt['annotations'] if keep_ann(a)])
        gt_json = json.dumps({'images': images, 'categories': categories, 'annotations': gt_annotations},
                             default=_json_default)
        area_ranges = [list(map(float, r)) for r in p.areaRng]
        max_dets = sorted(int(m) for m in p.maxDets)
        columns = self.cocoDt._box_columns
        if columns is not None and p.iouType == 'bbox':
            # Box results as loadRes kept them: selected and pooled as columns.
            image_ids, category_ids, scores, boxes = columns
            keep = np.isin(image_ids, np.array(sorted(img_ids), dtype=np.int64))
            if p.useCats:
                keep &= np.isin(category_ids, np.array(sorted(cat_ids), dtype=np.int64))
            if not keep.all():  # a selection: copies of its rows (else the columns themselves)
                image_ids, category_ids, scores, boxes = image_ids[keep], category_ids[keep], scores[keep], boxes[keep]
            if not p.useCats:
                category_ids = np.ones(len(scores), dtype=np.int64)
            figures = _g.coco_evaluate_boxes(gt_json, image_ids, category_ids, scores, boxes, p.iouType, area_ranges,
                                             max_dets, int(self.threads), matches, list(thresholds), list(recall_points))
            return figures, gt_annotations, (np.nonzero(keep)[0] + 1).tolist()  # loadRes' ids: 1..N in order
        dt_annotations = pooled([a for a in self.cocoDt.dataset['annotations'] if keep_ann(a)])
        dt_json = json.dumps(dt_annotations, default=_json_default)
        first_has_bbox = self.cocoDt._first_result_has_bbox
        if first_has_bbox is None:  # a results COCO not made by loadRes: as its first annotation says
            anns = self.cocoDt.dataset.get('annotations', [])
            first_has_bbox = bool(anns) and 'bbox' in anns[0] and not anns[0]['bbox'] == []
        sigmas = [float(v) for v in p.kpt_oks_sigmas] if p.iouType == 'keypoints' else []
        figures = _g.coco_evaluate(gt_json, dt_json, first_has_bbox, p.iouType, area_ranges, max_dets, sigmas,
                                   int(self.threads), matches, list(thresholds), list(recall_points))
        return figures, gt_annotations, [a['id'] for a in dt_annotations]

    def evaluate(self):
        """Matches every image's results to its ground truth (pycocotools' evaluateImg
        rules) and builds the curves accumulate() hands out."""
        tic = time.time()
        print('Running per image evaluation...')
        p = self.params
        if p.useSegm is not None:
            p.iouType = 'segm' if p.useSegm == 1 else 'bbox'
            print('useSegm (deprecated) is not None. Running {} evaluation'.format(p.iouType))
        print('Evaluate annotation type *{}*'.format(p.iouType))
        p.imgIds = list(np.unique(p.imgIds))
        if p.useCats:
            p.catIds = list(np.unique(p.catIds))
        p.maxDets = sorted(p.maxDets)
        self.params = p
        self._curves = self._run(p)
        self._eval_imgs = None
        self._paramsEval = copy.deepcopy(self.params)
        print('DONE (t={:0.2f}s).'.format(time.time() - tic))

    def accumulate(self, p=None):
        """eval: precision and scores [T, R, K, A, M], recall [T, K, A, M] (-1 where a
        category has no ground truth), as pycocotools' accumulate."""
        print('Accumulating evaluation results...')
        tic = time.time()
        if self._curves is None:
            print('Please run evaluate() first')
        if p is None:
            p = self.params
        p.catIds = p.catIds if p.useCats == 1 else [-1]
        curves = self._curves
        same = (list(p.imgIds) == list(self._paramsEval.imgIds) and list(p.catIds) == list(self._paramsEval.catIds
                if self._paramsEval.useCats else [-1]) and list(p.maxDets) == list(self._paramsEval.maxDets) and
                [list(r) for r in p.areaRng] == [list(r) for r in self._paramsEval.areaRng])
        if not same:  # another selection: the same matching over it (pycocotools' subsets)
            q = copy.deepcopy(p)
            q.useCats = self._paramsEval.useCats
            if not q.useCats:
                q.catIds = self._paramsEval.catIds
            curves = self._run(q)
        T, R, K = len(p.iouThrs), len(p.recThrs), curves['precision'].shape[2]
        A, M = len(p.areaRng), len(p.maxDets)
        self.eval = {
            'params': p,
            'counts': [T, R, K, A, M],
            'date': datetime.datetime.now().strftime('%Y-%m-%d %H:%M:%S'),
            'precision': curves['precision'],
            'recall': curves['recall'],
            'scores': curves['scores'],
        }
        print('DONE (t={:0.2f}s).'.format(time.time() - tic))

    def summarize(self):
        """Prints the twelve lines and sets stats, with pycocotools' own arithmetic."""
        def _summarize(ap=1, iouThr=None, areaRng='all', maxDets=100):
            p = self.params
            iStr = ' {:<18} {} @[ IoU={:<9} | area={:>6s} | maxDets={:>3d} ] = {:0.3f}'
            titleStr = 'Average Precision' if ap == 1 else 'Average Recall'
            typeStr = '(AP)' if ap == 1 else '(AR)'
            iouStr = '{:0.2f}:{:0.2f}'.format(p.iouThrs[0], p.iouThrs[-1]) if iouThr is None else '{:0.2f}'.format(iouThr)
            aind = [i for i, aRng in enumerate(p.areaRngLbl) if aRng == areaRng]
            mind = [i for i, mDet in enumerate(p.maxDets) if mDet == maxDets]
            if ap == 1:
                s = self.eval['precision']
                if iouThr is not None:
                    t = np.where(iouThr == p.iouThrs)[0]
                    s = s[t]
                s = s[:, :, :, aind, mind]
            else:
                s = self.eval['recall']
                if iouThr is not None:
                    t = np.where(iouThr == p.iouThrs)[0]
                    s = s[t]
                s = s[:, :, aind, mind]
            if len(s[s > -1]) == 0:
                mean_s = -1
            else:
                mean_s = np.mean(s[s > -1])
            print(iStr.format(titleStr, typeStr, iouStr, areaRng, maxDets, mean_s))
            return mean_s

        def _summarizeDets():
            stats = np.zeros((12,))
            stats[0] = _summarize(1)
            stats[1] = _summarize(1, iouThr=.5, maxDets=self.params.maxDets[2])
            stats[2] = _summarize(1, iouThr=.75, maxDets=self.params.maxDets[2])
            stats[3] = _summarize(1, areaRng='small', maxDets=self.params.maxDets[2])
            stats[4] = _summarize(1, areaRng='medium', maxDets=self.params.maxDets[2])
            stats[5] = _summarize(1, areaRng='large', maxDets=self.params.maxDets[2])
            stats[6] = _summarize(0, maxDets=self.params.maxDets[0])
            stats[7] = _summarize(0, maxDets=self.params.maxDets[1])
            stats[8] = _summarize(0, maxDets=self.params.maxDets[2])
            stats[9] = _summarize(0, areaRng='small', maxDets=self.params.maxDets[2])
            stats[10] = _summarize(0, areaRng='medium', maxDets=self.params.maxDets[2])
            stats[11] = _summarize(0, areaRng='large', maxDets=self.params.maxDets[2])
            return stats

        def _summarizeKps():
            stats = np.zeros((10,))
            stats[0] = _summarize(1, maxDets=20)
            stats[1] = _summarize(1, maxDets=20, iouThr=.5)
            stats[2] = _summarize(1, maxDets=20, iouThr=.75)
            stats[3] = _summarize(1, maxDets=20, areaRng='medium')
            stats[4] = _summarize(1, maxDets=20, areaRng='large')
            stats[5] = _summarize(0, maxDets=20)
            stats[6] = _summarize(0, maxDets=20, iouThr=.5)
            stats[7] = _summarize(0, maxDets=20, iouThr=.75)
            stats[8] = _summarize(0, maxDets=20, areaRng='medium')
            stats[9] = _summarize(0, maxDets=20, areaRng='large')
            return stats

        if not self.eval:
            raise Exception('Please run accumulate() first')
        iouType = self.params.iouType
        if iouType == 'segm' or iouType == 'bbox':
            summarize = _summarizeDets
        elif iouType == 'keypoints':
            summarize = _summarizeKps
        self.stats = summarize()

    def __str__(self):
        self.summarize()
        return ''
