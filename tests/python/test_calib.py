# SPDX-License-Identifier: MIT
"""graspkit.calibrate_hand_eye / calibrate_intrinsics / register_points: the calib runs of
the command line, from Python, on the bundled eye-in-hand sample (truth known)."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import graspkit

SOURCE = os.environ.get('GRASPKIT_SOURCE_DIR', os.path.join(os.path.dirname(__file__), '..', '..'))
SAMPLE = os.path.join(SOURCE, 'samples', 'calib', 'eye-in-hand-charuco')
BOARD = 'charuco:7x5:0.04:0.03:DICT_5X5_100'


class HandEye(unittest.TestCase):
    def run_sample(self, **options):
        return graspkit.calibrate_hand_eye(os.path.join(SAMPLE, 'poses'), corners=os.path.join(SAMPLE, 'corners.json'),
                                           intrinsics=os.path.join(SAMPLE, 'camera.yaml'), **options)

    def test_equals_the_command_line(self):
        result = self.run_sample()['result']
        binary = os.environ.get('GRASPKIT_BINARY', os.path.join(SOURCE, 'build', 'cli', 'graspkit'))
        if os.path.exists(binary):
            cli = json.loads(subprocess.run(
                [binary, 'calib', 'hand-eye', '--setup', 'eye-in-hand', '--poses', os.path.join(SAMPLE, 'poses'),
                 '--corners', os.path.join(SAMPLE, 'corners.json'), '--intrinsics', os.path.join(SAMPLE, 'camera.yaml'),
                 '--json'], check=True, capture_output=True, text=True).stdout)['result']
            self.assertEqual(cli['gripper_from_camera'], result['gripper_from_camera'])
        self.assertLess(result['poses_used'], result['poses'])  # pose 3's gross error is dropped

    def test_robot_noise_models_and_output_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, 'hand_eye.yaml')
            auto = self.run_sample(robot_noise='auto', output=out)
            self.assertTrue(os.path.exists(out))
            given = self.run_sample(robot_noise=(0.1, 1.0))
            self.assertIn('gripper_from_camera', auto['result'])
            self.assertIn('gripper_from_camera', given['result'])
            with self.assertRaises(ValueError):  # exists: needs overwrite, as the command line
                self.run_sample(output=out)

    def test_bad_arguments_raise(self):
        with self.assertRaises(ValueError):
            self.run_sample(setup='on-the-table')
        with self.assertRaises(ValueError):
            self.run_sample(robot_noise='sometimes')
        with self.assertRaises(ValueError) as e:
            graspkit.calibrate_hand_eye(os.path.join(SAMPLE, 'no-poses'), corners=os.path.join(SAMPLE, 'corners.json'),
                                        intrinsics=os.path.join(SAMPLE, 'camera.yaml'))
        self.assertIn('no-poses', str(e.exception))


class Intrinsics(unittest.TestCase):
    def test_focal_length_of_the_rendered_photos(self):
        r = graspkit.calibrate_intrinsics(os.path.join(SAMPLE, 'images'), BOARD, fix_k3=True)['result']
        self.assertEqual(r['images_with_board'], 10)
        self.assertAlmostEqual(r['camera']['fx'], 1000, delta=1)  # rendered with f = 1000 px
        self.assertAlmostEqual(r['camera']['fy'], 1000, delta=1)
        self.assertLess(r['rms_reprojection_px'], 0.1)


class Points(unittest.TestCase):
    def test_a_known_transform_is_recovered(self):
        rng = np.random.default_rng(1)
        camera = rng.uniform(-0.3, 0.3, (12, 3)) + [0, 0, 0.8]
        angle = np.radians(30)
        rotation = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]])
        base = camera @ rotation.T + [0.4, -0.1, 0.2]
        with tempfile.TemporaryDirectory() as tmp:
            for name, points in (('camera.json', camera), ('base.json', base)):
                with open(os.path.join(tmp, name), 'w') as f:
                    json.dump(points.tolist(), f)
            r = graspkit.register_points(os.path.join(tmp, 'camera.json'), os.path.join(tmp, 'base.json'))['result']
        self.assertEqual(r['transform'], 'base_from_camera')
        matrix = np.array(r['base_from_camera']['matrix'])
        np.testing.assert_allclose(matrix[:3, :3], rotation, atol=1e-9)
        np.testing.assert_allclose(matrix[:3, 3], [0.4, -0.1, 0.2], atol=1e-9)
        self.assertEqual(r['points'], 12)


if __name__ == '__main__':
    unittest.main()
