# SPDX-License-Identifier: MIT
"""graspkit.read / write / detect / convert / evaluate and Augmenter: the library the
command line runs, from Python, on the bundled samples."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import graspkit

SOURCE = os.environ.get('GRASPKIT_SOURCE_DIR', os.path.join(os.path.dirname(__file__), '..', '..'))
LABELME = os.path.join(SOURCE, 'samples', 'tabletop', 'labelme')
SHARED = os.path.join(SOURCE, '..', 'shared', 'data', 'coco-eval')


class Datasets(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_read_gives_dicts_and_arrays(self):
        ds = graspkit.read(LABELME)
        self.assertEqual(graspkit.detect(LABELME), 'labelme')
        self.assertEqual(len(ds['samples']), 10)
        names = {c['name'] for c in ds['categories']}
        self.assertGreater(len(names), 1)
        objects = [o for s in ds['samples'] for o in s['objects']]
        self.assertTrue(objects)
        kinds = {k for o in objects for k in ('box', 'rbox', 'polygon', 'mask', 'points', 'polyline', 'circle', 'grasp')
                 if k in o}
        self.assertIn('polygon', kinds)
        polygon = next(o['polygon'] for o in objects if 'polygon' in o)
        self.assertEqual(polygon[0].shape[1], 2)

    def test_write_then_read_keeps_every_object(self):
        ds = graspkit.read(LABELME)
        out = os.path.join(self.tmp, 'coco.json')
        graspkit.write(ds, out, 'coco', images='none')
        back = graspkit.read(out)
        self.assertEqual(sum(len(s['objects']) for s in back['samples']),
                         sum(len(s['objects']) for s in ds['samples']))
        # A dataset made in Python: one box.
        made = {'categories': [{'id': 1, 'name': 'cup'}],
                'samples': [{'image_path': 'a.jpg', 'width': 64, 'height': 48,
                             'objects': [{'category_id': 1, 'box': [2, 3, 20, 30]}]}]}
        graspkit.write(made, os.path.join(self.tmp, 'made'), 'voc', images='none')
        again = graspkit.read(os.path.join(self.tmp, 'made'))
        np.testing.assert_allclose(again['samples'][0]['objects'][0]['box'], [2, 3, 20, 30])

    def test_convert_matches_the_command_line(self):
        out = os.path.join(self.tmp, 'voc')
        report = graspkit.convert(LABELME, out, 'voc', images='none')
        self.assertIn('result', report)
        self.assertEqual(graspkit.detect(out), 'voc')
        with self.assertRaises(ValueError):  # exists: needs overwrite, as the command line
            graspkit.convert(LABELME, out, 'voc', images='none')
        graspkit.convert(LABELME, out, 'voc', images='none', overwrite=True)

    def test_bad_input_names_the_file_and_place(self):
        with self.assertRaises(ValueError) as e:
            graspkit.read(os.path.join(self.tmp, 'missing'))
        self.assertIn('missing', str(e.exception))
        broken = os.path.join(self.tmp, 'broken.json')
        with open(broken, 'w') as f:
            f.write('{"images": [{"id": 1, "file_name": "a.jpg", "width": "wide", "height": 4}], '
                    '"annotations": [], "categories": []}')
        with self.assertRaises(ValueError) as e:
            graspkit.read(broken, format='coco')
        self.assertIn('broken.json', str(e.exception))
        with self.assertRaises(ValueError) as e:
            graspkit.write({'samples': [{'image_path': 'a.jpg', 'objects': [{'category_id': 1}]}]},
                           os.path.join(self.tmp, 'x.json'), 'coco', images='none')
        self.assertIn('samples[0].objects[0]', str(e.exception))
        self.assertFalse(os.path.exists(os.path.join(self.tmp, 'x.json')))


@unittest.skipUnless(os.path.isdir(SHARED), 'the shared data (../shared/data) is not here')
class Evaluate(unittest.TestCase):
    def test_coco_equals_pycocotools_and_the_command_line(self):
        gt = os.path.join(SHARED, 'instances_val2014_100.json')
        det = os.path.join(SHARED, 'instances_val2014_fakebbox100_results.json')
        figures = graspkit.evaluate('coco', gt, det)
        self.assertAlmostEqual(figures['result']['stats']['AP'], 0.5045806987, places=9)
        self.assertIn('Average Precision', figures['text'])
        binary = os.environ.get('GRASPKIT_BINARY', os.path.join(SOURCE, 'build', 'cli', 'graspkit'))
        if os.path.exists(binary):
            cli = json.loads(subprocess.run([binary, 'eval', '--metric', 'coco', '--gt', gt, '--det', det, '--json'],
                                            check=True, capture_output=True, text=True).stdout)
            self.assertEqual(cli['result']['stats'], figures['result']['stats'])
        with self.assertRaises(ValueError):
            graspkit.evaluate('nonsense', gt, det)


class Augment(unittest.TestCase):
    def test_a_flip_moves_the_box_with_the_pixels(self):
        augmenter = graspkit.Augmenter('seed: 3\ntransforms:\n  - {type: hflip, p: 1}\n')
        image = np.zeros((40, 60, 3), np.uint8)
        image[5:15, 10:20] = 255
        objects = [{'category_id': 1, 'box': [10, 5, 20, 15]}]
        out, moved, steps = augmenter(image, objects, key='a.jpg')
        self.assertEqual(out.shape, (40, 60, 3))
        np.testing.assert_allclose(moved[0]['box'], [40, 5, 50, 15])
        self.assertEqual(out[5:15, 40:50].min(), 255)
        self.assertEqual(len(steps), 1)
        self.assertEqual(image[5:15, 10:20].min(), 255)  # the input is not changed

    def test_same_key_and_copy_same_draw(self):
        augmenter = graspkit.Augmenter(os.path.join(SOURCE, 'samples', 'sorting_paper.yaml'))
        rng = np.random.default_rng(0)
        image = rng.integers(0, 255, (48, 64, 3), dtype=np.uint8)
        objects = [{'category_id': 1, 'polygon': [np.array([[5, 5], [30, 6], [28, 30], [6, 28]], float)]}]
        a = augmenter(image, objects, key='x.jpg', copy=1)
        b = augmenter(image, objects, key='x.jpg', copy=1)
        np.testing.assert_array_equal(a[0], b[0])
        self.assertEqual(a[2], b[2])
        draws = {tuple(augmenter(image, objects, key='x.jpg', copy=c)[2]) for c in range(8)}
        self.assertGreater(len(draws), 1)

    def test_bad_config_and_objects_raise(self):
        with self.assertRaises(ValueError):
            graspkit.Augmenter('transforms:\n  - {type: nosuch, p: 1}\n')
        augmenter = graspkit.Augmenter('transforms:\n  - {type: hflip, p: 1}\n')
        with self.assertRaises(ValueError):
            augmenter(np.zeros((4, 4), np.uint8), [{'category_id': 1, 'box': [1, 2]}])


if __name__ == '__main__':
    unittest.main()
