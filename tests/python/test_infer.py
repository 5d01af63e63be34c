# SPDX-License-Identifier: MIT
"""graspkit.infer: the bundled detector over the sample photos, equal to `graspkit infer`'s
COCO results for the same files."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import graspkit

SOURCE = os.environ.get('GRASPKIT_SOURCE_DIR', os.path.join(os.path.dirname(__file__), '..', '..'))
MODEL = os.path.join(SOURCE, 'samples', 'models', 'tabletop-yolov8.onnx')
IMAGES = os.path.join(SOURCE, 'samples', 'tabletop', 'labelme')


class Infer(unittest.TestCase):
    def test_the_bundled_detector_equals_the_command_line(self):
        detections, report = graspkit.infer(MODEL, IMAGES, conf=0.5)
        self.assertEqual(len(detections['samples']), 10)
        self.assertIn('images_per_s', report['result'])
        boxes = [(s['image_path'], o) for s in detections['samples'] for o in s['objects']]
        self.assertTrue(boxes)
        for _, o in boxes:
            self.assertGreater(o['score'], 0.5)
        binary = os.environ.get('GRASPKIT_BINARY', os.path.join(SOURCE, 'build', 'cli', 'graspkit'))
        if not os.path.exists(binary):
            return
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, 'det.json')
            subprocess.run([binary, 'infer', '--model', MODEL, '--images', IMAGES, '--conf', '0.5', '--out', out,
                            '--quiet'], check=True, capture_output=True)
            with open(out) as f:
                cli = json.load(f)
        self.assertEqual(len(cli), len(boxes))
        # COCO results are [x, y, w, h] from the top-left corner; graspkit's boxes are corners.
        for (_, o), c in zip(boxes, cli):
            x0, y0, x1, y1 = o['box']
            np.testing.assert_allclose([x0, y0, x1 - x0, y1 - y0], c['bbox'], atol=1e-3)
            self.assertAlmostEqual(o['score'], c['score'], places=5)

    def test_missing_model_names_it(self):
        with self.assertRaises(ValueError) as e:
            graspkit.infer(os.path.join(SOURCE, 'no-such-model.onnx'), IMAGES)
        self.assertIn('no-such-model.onnx', str(e.exception))


if __name__ == '__main__':
    unittest.main()
