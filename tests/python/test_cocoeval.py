# SPDX-License-Identifier: MIT
"""graspkit.COCO and graspkit.COCOeval as drop-ins for pycocotools': stats, and
eval['precision'], ['recall'] and ['scores'] equal to what pycocotools' logic makes
(tools/cocoeval_reference.py, a numpy port sharing no code with graspkit) on the fixtures
of make_coco_fixtures.py and on COCO's own fake results (shared data)."""
import contextlib
import copy
import io
import json
import os
import sys
import tempfile
import unittest

import numpy as np

from graspkit import COCO, COCOeval

SOURCE = os.environ.get('GRASPKIT_SOURCE_DIR', os.path.join(os.path.dirname(__file__), '..', '..'))
DATA = os.path.join(SOURCE, 'tests', 'python', 'data')
SHARED = os.path.join(SOURCE, '..', 'shared', 'data', 'coco-eval')
sys.path.insert(0, os.path.join(SOURCE, 'tools'))
import cocoeval_reference as reference  # noqa: E402


def load_json(path):
    with open(path) as f:
        return json.load(f)


def quiet(function, *args):
    with contextlib.redirect_stdout(io.StringIO()):
        return function(*args)


def run(gt_file, results, iou_type, setup=None):
    """evaluate + accumulate (pycocotools' prints swallowed); `results` as loadRes takes it."""
    def go():
        gt = COCO(gt_file)
        dt = gt.loadRes(results)
        E = COCOeval(gt, dt, iou_type)
        if setup:
            setup(E.params)
        E.evaluate()
        E.accumulate()
        return E
    return quiet(go)


class Arrays(unittest.TestCase):
    def assertArraysEqual(self, E, expected):
        for key in ('precision', 'recall', 'scores'):
            self.assertEqual(E.eval[key].shape, expected[key].shape, key)
            np.testing.assert_allclose(E.eval[key], expected[key], rtol=0, atol=1e-10, err_msg=key)

    def test_fixtures_equal_the_reference(self):
        gt = os.path.join(DATA, 'small_gt.json')
        for name, results, iou_type, max_dets in [
                ('small_bbox', 'small_bbox_results.json', 'bbox', [1, 10, 100]),
                ('small_bbox_maxdets_1_5_10', 'small_bbox_results.json', 'bbox', [1, 5, 10]),
                ('small_segm', 'small_segm_results.json', 'segm', [1, 10, 100]),
                ('small_segm_box_area', 'small_segm_box_results.json', 'segm', [1, 10, 100])]:
            with self.subTest(name):
                def setup(p, m=max_dets):
                    p.maxDets = m
                E = run(gt, os.path.join(DATA, results), iou_type, setup)
                self.assertArraysEqual(E, np.load(os.path.join(DATA, name + '.npz')))
                self.assertEqual(E.eval['counts'], [10, 101, 4, 4, 3])
                self.assertTrue((E.eval['precision'][:, :, 3] == -1).all())  # category 7 has no truths

    def test_use_cats_0_pools_every_category(self):
        gt = load_json(os.path.join(DATA, 'small_gt.json'))
        results = load_json(os.path.join(DATA, 'small_bbox_results.json'))
        pooled_gt = dict(gt, categories=[{'id': 1, 'name': 'all'}],
                         annotations=[dict(a, category_id=1) for a in gt['annotations']])
        expected = dict(zip(('precision', 'recall', 'scores'),
                            reference.evaluate(pooled_gt, [dict(r, category_id=1) for r in results], 'bbox')))

        def setup(p):
            p.useCats = 0
        E = run(os.path.join(DATA, 'small_gt.json'), copy.deepcopy(results), 'bbox', setup)
        self.assertArraysEqual(E, expected)

    def test_img_ids_subset_and_accumulate_over_fewer_categories(self):
        gt = load_json(os.path.join(DATA, 'small_gt.json'))
        results = load_json(os.path.join(DATA, 'small_bbox_results.json'))
        keep = {1, 2, 3, 5, 6, 9}
        sub_gt = dict(gt, images=[i for i in gt['images'] if i['id'] in keep],
                      annotations=[a for a in gt['annotations'] if a['image_id'] in keep])
        expected = reference.evaluate(sub_gt, [r for r in results if r['image_id'] in keep], 'bbox')

        def setup(p):
            p.imgIds = sorted(keep)
        E = run(os.path.join(DATA, 'small_gt.json'), copy.deepcopy(results), 'bbox', setup)
        self.assertArraysEqual(E, dict(zip(('precision', 'recall', 'scores'), expected)))
        # accumulate(p) over two of the categories: those categories' slices.
        p = copy.deepcopy(E.params)
        p.catIds = [2, 5]
        quiet(E.accumulate, p)
        np.testing.assert_allclose(E.eval['precision'], expected[0][:, :, 1:3], atol=1e-10)
        self.assertEqual(E.eval['counts'][2], 2)

    def test_fewer_area_ranges_and_max_dets(self):
        gt = load_json(os.path.join(DATA, 'small_gt.json'))
        results = load_json(os.path.join(DATA, 'small_bbox_results.json'))
        area_rng = [[0, 1e10], [32 ** 2, 1e10]]
        expected = reference.evaluate(gt, copy.deepcopy(results), 'bbox', (4, 10), area_rng)

        def setup(p):
            p.areaRng, p.areaRngLbl, p.maxDets = area_rng, ['all', 'not small'], [4, 10]
        E = run(os.path.join(DATA, 'small_gt.json'), copy.deepcopy(results), 'bbox', setup)
        self.assertEqual(E.eval['precision'].shape, (10, 101, 4, 2, 2))
        self.assertArraysEqual(E, dict(zip(('precision', 'recall', 'scores'), expected)))

    def test_iou_and_recall_thresholds_among_the_defaults(self):
        gt_file = os.path.join(DATA, 'small_gt.json')
        full = run(gt_file, os.path.join(DATA, 'small_bbox_results.json'), 'bbox')

        def setup(p):
            p.iouThrs = p.iouThrs[[0, 5]]
            p.recThrs = p.recThrs[::10]
        E = run(gt_file, os.path.join(DATA, 'small_bbox_results.json'), 'bbox', setup)
        self.assertEqual(E.eval['counts'][:2], [2, 11])
        np.testing.assert_array_equal(E.eval['precision'], full.eval['precision'][[0, 5]][:, ::10])
        np.testing.assert_array_equal(E.eval['recall'], full.eval['recall'][[0, 5]])
        quiet(E.summarize)
        self.assertEqual(E.stats[1], np.mean(E.eval['precision'][0, :, :, 0, 2][E.eval['precision'][0, :, :, 0, 2] > -1]))


    def test_any_iou_and_recall_thresholds(self):
        # Twelve thresholds (two runs of the engine's ten), some outside the defaults, one
        # twice, out of order; eleven recall points out of order: pycocotools' arrays.
        gt = load_json(os.path.join(DATA, 'small_gt.json'))
        iou_thrs = np.array([0.3, 0.52, 0.5, 0.58, 0.1, 0.66, 0.72, 0.8, 0.85, 0.9, 0.97, 0.52])
        rec_thrs = np.linspace(0, 1, 11)[[3, 0, 1, 2, 10, 4, 5, 6, 7, 8, 9]]
        for iou_type, results_file in (('bbox', 'small_bbox_results.json'), ('segm', 'small_segm_results.json')):
            with self.subTest(iou_type):
                results = load_json(os.path.join(DATA, results_file))
                expected = reference.evaluate(gt, copy.deepcopy(results), iou_type, iou_thrs=iou_thrs,
                                              rec_thrs=rec_thrs, with_images=True)

                def setup(p):
                    p.iouThrs, p.recThrs = iou_thrs, rec_thrs
                E = run(os.path.join(DATA, 'small_gt.json'), copy.deepcopy(results), iou_type, setup)
                self.assertEqual(E.eval['precision'].shape, (12, 11, 4, 4, 3))
                self.assertArraysEqual(E, dict(zip(('precision', 'recall', 'scores'), expected[:3])))
                EvalImgs.assertRecordsEqual(self, E.evalImgs, expected[3])

    def test_keypoints_oks_as_pycocotools(self):
        # tests/infer/eval_cli_test.cc's case, worked by hand there: OKS 0.7344 matches at
        # five of the ten thresholds; the truth without labelled keypoints is ignored.
        gt = {'images': [{'id': 1, 'file_name': 'a.jpg', 'width': 100, 'height': 100}],
              'categories': [{'id': 1, 'name': 'person', 'keypoints': ['a', 'b']}],
              'annotations': [{'id': 1, 'image_id': 1, 'category_id': 1, 'iscrowd': 0, 'area': 2000,
                               'bbox': [10, 10, 40, 50], 'num_keypoints': 2, 'keypoints': [10, 10, 2, 20, 20, 2]},
                              {'id': 2, 'image_id': 1, 'category_id': 1, 'iscrowd': 0, 'area': 500,
                               'bbox': [60, 60, 20, 25], 'num_keypoints': 0, 'keypoints': [0, 0, 0, 0, 0, 0]}]}
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, 'gt.json')
            with open(path, 'w') as f:
                json.dump(gt, f)

            def setup(p):
                p.kpt_oks_sigmas = np.array([0.1, 0.1])
            E = run(path, [{'image_id': 1, 'category_id': 1, 'score': 0.9, 'keypoints': [16, 10, 1, 20, 28, 1]}],
                    'keypoints', setup)
        self.assertEqual(E.eval['precision'].shape, (10, 101, 1, 3, 1))
        quiet(E.summarize)
        np.testing.assert_allclose(E.stats, [0.5, 1, 0, 0.5, -1, 0.5, 1, 0, 0.5, -1], atol=1e-12)

    @unittest.skipUnless(os.path.isdir(SHARED), 'the shared data (../shared/data) is not here')
    def test_coco_fake_results_equal_the_reference_and_pycocotools_stats(self):
        gt_file = os.path.join(SHARED, 'instances_val2014_100.json')
        res_file = os.path.join(SHARED, 'instances_val2014_fakebbox100_results.json')
        E = run(gt_file, res_file, 'bbox')
        expected = reference.evaluate(load_json(gt_file), load_json(res_file), 'bbox')
        self.assertArraysEqual(E, dict(zip(('precision', 'recall', 'scores'), expected)))
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            E.summarize()
        # cocoapi results/val2014_fake_eval_res.txt (shared/data/README.md)
        np.testing.assert_allclose(E.stats, [0.5045806987, 0.6969727247, 0.5729816670, 0.5856257209, 0.5193996948,
                                             0.5013978986, 0.3868127796, 0.5936795763, 0.5953529829, 0.6398109626,
                                             0.5664205979, 0.5642905983], atol=1e-10)
        lines = out.getvalue().splitlines()
        self.assertEqual(len(lines), 12)
        self.assertEqual(lines[0], ' Average Precision  (AP) @[ IoU=0.50:0.95 | area=   all | maxDets=100 ] = 0.505')
        self.assertEqual(lines[6], ' Average Recall     (AR) @[ IoU=0.50:0.95 | area=   all | maxDets=  1 ] = 0.387')


class LoadRes(unittest.TestCase):
    def setUp(self):
        self.gt = quiet(COCO, os.path.join(DATA, 'small_gt.json'))
        self.results = load_json(os.path.join(DATA, 'small_bbox_results.json'))

    def test_file_list_and_array_give_the_same_evaluation(self):
        def stats(res):
            E = COCOeval(self.gt, quiet(self.gt.loadRes, res), 'bbox')
            quiet(E.evaluate)
            quiet(E.accumulate)
            quiet(E.summarize)
            return E.stats
        from_file = stats(os.path.join(DATA, 'small_bbox_results.json'))
        from_list = stats(copy.deepcopy(self.results))
        array = np.array([[r['image_id']] + r['bbox'] + [r['score'], r['category_id']] for r in self.results])
        from_array = stats(array)
        np.testing.assert_array_equal(from_file, from_list)
        np.testing.assert_array_equal(from_file, from_array)

    def test_pycocotools_rules(self):
        res = quiet(self.gt.loadRes, copy.deepcopy(self.results))
        first = res.anns[1]
        self.assertEqual(first['iscrowd'], 0)
        self.assertEqual(first['area'], first['bbox'][2] * first['bbox'][3])
        x, y, w, h = first['bbox']
        self.assertEqual(first['segmentation'], [[x, y, x, y + h, x + w, y + h, x + w, y]])
        self.assertEqual(sorted(res.anns), list(range(1, len(self.results) + 1)))
        segm = quiet(self.gt.loadRes, os.path.join(DATA, 'small_segm_results.json'))
        ann = segm.anns[1]
        self.assertEqual(len(ann['bbox']), 4)
        self.assertGreater(ann['area'], 0)

    def test_python_arithmetic_on_the_boxes_own_numbers(self):
        res = quiet(self.gt.loadRes, [{'image_id': 1, 'category_id': 1, 'bbox': (2, 3, 4, 5), 'score': 0.5},
                                      {'image_id': 2, 'category_id': 2, 'bbox': [1.5, 2, 3, 4], 'score': 0.25}])
        self.assertEqual(res.anns[1]['area'], 20)
        self.assertIsInstance(res.anns[1]['area'], int)  # as pycocotools' bb[2] * bb[3]
        self.assertEqual(res.anns[1]['segmentation'], [[2, 3, 2, 8, 6, 8, 6, 3]])
        self.assertEqual(res.anns[2]['area'], 12.0)
        self.assertEqual(res.imgToAnns[2][0]['id'], 2)
        with self.assertRaises(ValueError):
            quiet(self.gt.loadRes, [{'image_id': 1, 'category_id': 1, 'bbox': [2, 3, 4, 5], 'score': 0.5},
                                    {'image_id': 1, 'category_id': 1, 'score': 0.5}])

    def test_results_index_is_built_when_first_used(self):
        results = copy.deepcopy(self.results)
        res = quiet(self.gt.loadRes, results)
        self.assertEqual(res.__dict__['_anns'], {})  # deferred: COCOeval does not need it
        self.assertIs(res.anns[1], results[0])
        self.assertEqual(sum(len(v) for v in res.imgToAnns.values()), len(results))
        self.assertEqual(sorted(set(res.catToImgs)), sorted(set(r['category_id'] for r in results)))
        # A value set before first use stays; createIndex() rebuilds from dataset as ever.
        other = quiet(self.gt.loadRes, copy.deepcopy(self.results))
        other.imgToAnns = {}
        self.assertEqual(other.imgToAnns, {})
        self.assertEqual(len(other.anns), len(results))
        quiet(other.createIndex)
        self.assertEqual(sum(len(v) for v in other.imgToAnns.values()), len(results))

    def test_results_for_unknown_images_are_refused(self):
        with self.assertRaises(AssertionError):
            quiet(self.gt.loadRes, [{'image_id': 999, 'category_id': 1, 'bbox': [0, 0, 1, 1], 'score': 0.5}])

    def test_index_queries(self):
        self.assertEqual(sorted(self.gt.getCatIds()), [1, 2, 5, 7])
        self.assertEqual(self.gt.getCatIds(catNms=['c2']), [2])
        self.assertEqual(sorted(self.gt.getImgIds()), list(range(1, 13)))
        ids = self.gt.getAnnIds(imgIds=[1], iscrowd=None)
        self.assertTrue(all(a['image_id'] == 1 for a in self.gt.loadAnns(ids)))
        self.assertEqual(set(self.gt.getImgIds(catIds=[2])), set(self.gt.catToImgs[2]))
        ann = self.gt.loadAnns(ids)[0]
        m = self.gt.annToMask(ann)
        self.assertEqual(m.shape, (120, 160))
        self.assertEqual(m.sum(), ann['area'])


class EvalImgs(unittest.TestCase):
    def assertRecordsEqual(self, mine, theirs):
        self.assertEqual(len(mine), len(theirs))
        for n, (a, b) in enumerate(zip(mine, theirs)):
            if b is None:
                self.assertIsNone(a, n)
                continue
            self.assertIsNotNone(a, n)
            for key in ('image_id', 'category_id', 'maxDet', 'dtIds', 'gtIds', 'dtScores'):
                self.assertEqual(a[key], b[key], (n, key))
            self.assertEqual(list(a['aRng']), list(b['aRng']))
            for key in ('dtMatches', 'gtMatches', 'gtIgnore', 'dtIgnore'):
                np.testing.assert_array_equal(np.asarray(a[key]), np.asarray(b[key]), err_msg='%d %s' % (n, key))

    def test_records_equal_the_reference(self):
        gt_file = os.path.join(DATA, 'small_gt.json')
        for results, iou_type in (('small_bbox_results.json', 'bbox'), ('small_segm_results.json', 'segm')):
            with self.subTest(iou_type):
                E = run(gt_file, os.path.join(DATA, results), iou_type)
                theirs = reference.evaluate(load_json(gt_file), load_json(os.path.join(DATA, results)), iou_type,
                                            with_images=True)[3]
                self.assertEqual(len(E.evalImgs), 4 * 4 * 12)
                self.assertRecordsEqual(E.evalImgs, theirs)

    def test_empty_before_evaluate(self):
        gt = quiet(COCO, os.path.join(DATA, 'small_gt.json'))
        dt = quiet(gt.loadRes, os.path.join(DATA, 'small_bbox_results.json'))
        self.assertEqual(COCOeval(gt, dt, 'bbox').evalImgs, [])


class Scores(unittest.TestCase):
    def test_any_finite_score_as_pycocotools_which_only_sorts_them(self):
        results = load_json(os.path.join(DATA, 'small_bbox_results.json'))
        logits = [dict(r, score=r['score'] * 10 - 3) for r in results]  # the same order, outside [0, 1]
        plain = run(os.path.join(DATA, 'small_gt.json'), copy.deepcopy(results), 'bbox')
        shifted = run(os.path.join(DATA, 'small_gt.json'), logits, 'bbox')
        np.testing.assert_array_equal(plain.eval['precision'], shifted.eval['precision'])
        np.testing.assert_array_equal(plain.eval['recall'], shifted.eval['recall'])


class Refusals(unittest.TestCase):
    def test_bad_results_name_the_result(self):
        gt = os.path.join(DATA, 'small_gt.json')
        for bad, says in [({'score': float('nan')}, 'not a finite number'), ({'bbox': [1, 2, -3, 4]}, 'negative size'),
                          ({'bbox': [float('nan'), 2, 3, 4]}, 'non-finite'), ({'bbox': ['a', 2, 3, 4]}, 'result 1'),
                          ({'score': 'high'}, 'result 1')]:
            result = dict({'image_id': 1, 'category_id': 1, 'bbox': [1, 2, 3, 4], 'score': 0.5}, **bad)
            with self.subTest(bad):
                with self.assertRaises(ValueError) as e:
                    run(gt, [result], 'bbox')
                self.assertIn(says, str(e.exception))

    def test_unsupported_settings_say_so(self):
        gt = quiet(COCO, os.path.join(DATA, 'small_gt.json'))
        dt = quiet(gt.loadRes, os.path.join(DATA, 'small_bbox_results.json'))
        E = COCOeval(gt, dt, 'bbox')
        E.params.areaRng = E.params.areaRng * 2
        with self.assertRaises(NotImplementedError):
            quiet(E.evaluate)
        with self.assertRaises(Exception):
            COCOeval(gt, dt, 'nonsense')
        E = COCOeval(gt, dt, 'bbox')
        with self.assertRaises(Exception):
            E.summarize()  # before accumulate, as pycocotools


if __name__ == '__main__':
    unittest.main()
