# SPDX-License-Identifier: MIT
"""graspkit.mask against pycocotools.mask's documented behaviour: the compressed strings
(hand-encoded in tests/core/rle_test.cc), COCO's crowd masks (areas and run counts
computed independently, as tests/core/coco_rle_interop_test.cc has them), the IoU rules
(crowd: over the detection's area) and frPyObjects' dispatch."""
import json
import os
import unittest

import numpy as np

from graspkit import mask as maskUtils

SHARED = os.path.join(os.environ.get('GRASPKIT_SOURCE_DIR', '../..'), '..', 'shared', 'data', 'coco-eval')


def load_json(path):
    with open(path) as f:
        return json.load(f)


class EncodeDecode(unittest.TestCase):
    def test_hand_encoded_string(self):
        # counts 0, 40, 2, 3 (no zeros, 40 ones, 2 zeros, 3 ones, column by column) on a
        # 9 x 5 mask are "0X12kN" (tests/core/rle_test.cc).
        flat = np.ones(45, np.uint8)
        flat[40:42] = 0
        m = flat.reshape((9, 5), order='F')
        rle = maskUtils.encode(np.asfortranarray(m))
        self.assertEqual(rle['size'], [9, 5])
        self.assertEqual(rle['counts'], b'0X12kN')
        self.assertEqual(maskUtils.area(rle), 43)
        np.testing.assert_array_equal(maskUtils.decode(rle), m)

    def test_stack_round_trips_and_keeps_fortran_order(self):
        rng = np.random.default_rng(3)
        masks = np.asfortranarray((rng.random((23, 17, 6)) > 0.6).astype(np.uint8))
        rles = maskUtils.encode(masks)
        self.assertEqual(len(rles), 6)
        back = maskUtils.decode(rles)
        self.assertEqual(back.shape, (23, 17, 6))
        self.assertTrue(back.flags['F_CONTIGUOUS'])
        self.assertEqual(back.dtype, np.uint8)
        np.testing.assert_array_equal(back, masks)
        np.testing.assert_array_equal(maskUtils.area(rles), masks.reshape(-1, 6, order='F').sum(0))
        self.assertEqual(maskUtils.area(rles).dtype, np.uint32)

    def test_c_order_input_gives_the_same_rle(self):
        m = np.zeros((7, 9), np.uint8)
        m[2:5, 3:8] = 1
        self.assertEqual(maskUtils.encode(np.ascontiguousarray(m)), maskUtils.encode(np.asfortranarray(m)))

    def test_str_counts_decode_as_bytes_do(self):
        self.assertEqual(maskUtils.area({'size': [9, 5], 'counts': '0X12kN'}), 43)

    def test_broken_counts_raise(self):
        with self.assertRaises(ValueError):
            maskUtils.decode({'size': [9, 5], 'counts': b'0X12'})
        with self.assertRaises(ValueError):
            maskUtils.area([{'size': [9], 'counts': b'0X12kN'}])


class Boxes(unittest.TestCase):
    def test_to_bbox(self):
        m = np.zeros((10, 12), np.uint8, order='F')
        m[2:6, 3:9] = 1
        np.testing.assert_array_equal(maskUtils.toBbox(maskUtils.encode(m)), [3, 2, 6, 4])
        self.assertEqual(maskUtils.toBbox([maskUtils.encode(m)]).shape, (1, 4))
        empty = maskUtils.encode(np.zeros((4, 4), np.uint8, order='F'))
        np.testing.assert_array_equal(maskUtils.toBbox(empty), [0, 0, 0, 0])

    def test_box_iou_and_crowd_rule(self):
        dt = np.array([[0, 0, 10, 10], [5, 5, 10, 10], [20, 20, 2, 2]], np.float64)
        gt = np.array([[0, 0, 10, 10], [5, 0, 10, 10]], np.float64)
        o = maskUtils.iou(dt, gt, [0, 1])
        self.assertEqual(o.shape, (3, 2))
        self.assertAlmostEqual(o[0, 0], 1.0)
        self.assertAlmostEqual(o[1, 0], 25 / 175)
        self.assertAlmostEqual(o[0, 1], 50 / 100)   # crowd: intersection 50 over the detection's 100
        self.assertAlmostEqual(o[1, 1], 50 / 100)
        self.assertEqual(o[2, 0], 0)
        self.assertEqual(maskUtils.iou([], gt, [0, 1]), [])
        np.testing.assert_array_equal(maskUtils.iou([[0, 0, 10, 10]], [[0, 0, 10, 10]], [0]), [[1.0]])

    def test_rle_iou_equals_box_iou_for_boxes_on_the_grid(self):
        boxes = [[1, 1, 4, 5], [3, 2, 6, 6], [10, 10, 3, 3]]
        rles = maskUtils.frPyObjects(boxes, 20, 20)
        np.testing.assert_allclose(maskUtils.iou(rles, rles, [0, 0, 1]),
                                   maskUtils.iou(np.array(boxes, float), np.array(boxes, float), [0, 0, 1]))

    def test_mixed_kinds_raise(self):
        rles = maskUtils.frPyObjects([[1, 1, 4, 5]], 20, 20)
        with self.assertRaises(Exception):
            maskUtils.iou(rles, np.array([[1, 1, 4, 5]], float), [0])


class FromPython(unittest.TestCase):
    def test_polygons_one_rle_each_then_merge(self):
        square = [2, 2, 8, 2, 8, 8, 2, 8]
        other = [10, 10, 14, 10, 14, 14, 10, 14]
        rles = maskUtils.frPyObjects([square, other], 20, 20)
        self.assertEqual(len(rles), 2)
        self.assertEqual(maskUtils.area(rles[0]), 36)  # pycocotools' frPoly: 6 x 6 pixels
        merged = maskUtils.merge(rles)
        self.assertEqual(maskUtils.area(merged), maskUtils.area(rles[0]) + maskUtils.area(rles[1]))
        self.assertEqual(maskUtils.area(maskUtils.merge(rles, intersect=1)), 0)
        self.assertEqual(maskUtils.area(maskUtils.frPyObjects(square, 20, 20)), 36)

    def test_single_box_and_uncompressed(self):
        one = maskUtils.frPyObjects([2, 3, 4, 5], 20, 20)
        self.assertIsInstance(one, dict)
        self.assertEqual(maskUtils.area(one), 20)
        uncompressed = {'size': [9, 5], 'counts': [0, 40, 2, 3]}
        self.assertEqual(maskUtils.frPyObjects(uncompressed, 9, 5)['counts'], b'0X12kN')
        self.assertEqual(maskUtils.frPyObjects([uncompressed], 9, 5)[0]['counts'], b'0X12kN')
        with self.assertRaises(Exception):
            maskUtils.frPyObjects('not a shape', 9, 5)
        with self.assertRaises(ValueError):
            maskUtils.frPyObjects({'size': [9, 5], 'counts': [0, 40]}, 9, 5)  # counts do not add up


@unittest.skipUnless(os.path.isdir(SHARED), 'the shared data (../shared/data) is not here')
class CocoCrowdMasks(unittest.TestCase):
    def test_crowd_areas_and_round_trip(self):
        gt = load_json(os.path.join(SHARED, 'instances_val2014_100.json'))
        expected = {905500000715: 38731, 900100000257: 10513, 900100000357: 6341, 900100000544: 133271,
                    900100000764: 5400, 900100000985: 6698, 900100001176: 467, 906200000564: 31490,
                    908400000632: 19830}
        seen = 0
        for ann in gt['annotations']:
            if not ann['iscrowd']:
                continue
            seen += 1
            seg = ann['segmentation']
            rle = maskUtils.frPyObjects(seg, seg['size'][0], seg['size'][1])
            self.assertEqual(maskUtils.area(rle), expected[ann['id']])
            dense = maskUtils.decode(rle)
            self.assertEqual(maskUtils.encode(dense), rle)
            x, y, w, h = ann['bbox']
            np.testing.assert_array_equal(maskUtils.toBbox(rle), [x, y, w + 1, h + 1])
        self.assertEqual(seen, 9)


if __name__ == '__main__':
    unittest.main()
