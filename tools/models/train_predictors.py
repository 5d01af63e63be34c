# SPDX-License-Identifier: MIT
"""Trains the two sample prediction networks of the moving-object paper's layouts,
bundled as samples/models/predict-net1.onnx and predict-net2.onnx (graspkit predict
--method model --layout net1|net2; motion/predict_model.h says what each takes).

    /usr/bin/python3 tools/models/train_predictors.py build/cli/graspkit /tmp/gk-pred samples/models

makes its own training sequences with graspkit (objects of the train split of
samples/tabletop; conveyor belts at 3-4.5 and 6-8 cm/s, turntables at 15-25 and 35-45
deg/s with radii 4-8 and 11-14 cm, so that samples/motion/sequences-test-*.yaml are
held out in speed, radius and object), trains both networks on CPU, exports them to ONNX
(opset 11, batch 1, the LSTM's last step taken by a positive index: what OpenCV 4.6
imports, ../shared/research/infer.md section 8), checks OpenCV DNN against torch on the
exported graphs, and writes samples/models/predict-net{1,2}.{pt,onnx} and
predict-training.json (the losses, the check and reference outputs for the C++ test);
`train_predictors.py export samples/models` makes the ONNX files again from the weights.

  net1  an LSTM over the last 3 centroids beside a CNN over the last mask -> the 5 future
        centres, as offsets from the last centroid;
  net2  a CNN applied to each of 3 masks (time-distributed) feeding two LSTM layers ->
        5 x (x, y, sin 2 theta, cos 2 theta).
Deterministic for a given torch build: seeds fixed.
"""
import json
import os
import shutil
import subprocess
import sys
import time

import cv2
import numpy as np
import torch
import torch.nn as nn

T, K, SIZE = 3, 5, 128
torch.manual_seed(0)
np.random.seed(0)
torch.set_num_threads(2)


class MaskCnn(nn.Module):
    def __init__(self, features=128):
        super().__init__()
        self.body = nn.Sequential(
            nn.Conv2d(1, 16, 5, 2, 2), nn.ReLU(),
            nn.Conv2d(16, 32, 3, 2, 1), nn.ReLU(),
            nn.Conv2d(32, 32, 3, 2, 1), nn.ReLU(),
            nn.Conv2d(32, 32, 3, 2, 1), nn.ReLU())
        self.fc = nn.Linear(32 * (SIZE // 16) ** 2, features)

    def forward(self, x):  # [N, 1, H, W]
        return torch.relu(self.fc(self.body(x).reshape(-1, 32 * (SIZE // 16) ** 2)))


class Net1(nn.Module):
    def __init__(self):
        super().__init__()
        self.lstm = nn.LSTM(2, 64, batch_first=True)
        self.cnn = MaskCnn()
        self.head = nn.Sequential(nn.Linear(64 + 128, 128), nn.ReLU(), nn.Linear(128, K * 2))

    def forward(self, centres, mask):  # [B, 1, T, 2] (4-D: OpenCV's Python binding mangles 3-D), [B, 1, H, W]
        centres = centres.reshape(-1, T, 2)  # -1, not the traced batch: the graph runs any batch
        out, _ = self.lstm(centres)
        feat = torch.cat([out[:, T - 1], self.cnn(mask)], 1)
        # The last centre repeated by concatenation, not broadcast: OpenCV 4.6 refuses
        # an Add of [B, 1, 2] to [B, K, 2].
        last = torch.cat([centres[:, T - 1]] * K, 1)
        return (last + 0.1 * self.head(feat)).reshape(-1, K, 2)


class Net2(nn.Module):
    def __init__(self):
        super().__init__()
        self.cnn = MaskCnn()
        self.lstm = nn.LSTM(128, 128, num_layers=2, batch_first=True)
        self.head = nn.Linear(128, K * 4)

    def forward(self, masks):  # [B, T, H, W]
        feat = self.cnn(masks.reshape(-1, 1, SIZE, SIZE)).reshape(-1, T, 128)
        out, _ = self.lstm(feat)
        return self.head(out[:, T - 1]).reshape(-1, K, 4)


def make_data(graspkit, work):
    """Training sequences from the train split's objects, speeds and radii around the
    held-out test ranges."""
    objects = os.path.join(work, 'objects')
    os.makedirs(objects, exist_ok=True)
    src = 'samples/tabletop/labelme'
    for name in sorted(os.listdir(src)):
        if name.endswith('.json') and '"split": "train"' in open(os.path.join(src, name)).read():
            for ext in ('.json', '.jpg'):
                shutil.copy(os.path.join(src, name[:-5] + ext), objects)
    runs = [('conveyor', 'conveyor: {direction_deg: 0, direction_jitter_deg: 0, speed_cm_s: [3, 4.5]}', 21),
            ('conveyor', 'conveyor: {direction_deg: 0, direction_jitter_deg: 0, speed_cm_s: [6, 8]}', 22),
            ('turntable', 'turntable: {centre_px: null, radius_cm: [4, 8], speed_deg_s: [15, 25], direction: either}', 23),
            ('turntable', 'turntable: {centre_px: null, radius_cm: [11, 14], speed_deg_s: [35, 45], direction: either}', 24),
            ('turntable', 'turntable: {centre_px: null, radius_cm: [4, 8], speed_deg_s: [35, 45], direction: either}', 25),
            ('turntable', 'turntable: {centre_px: null, radius_cm: [11, 14], speed_deg_s: [15, 25], direction: either}', 26)]
    folders = []
    for i, (platform, motion, seed) in enumerate(runs):
        config = os.path.join(work, 'train%d.yaml' % i)
        with open(config, 'w') as f:
            f.write('seed: %d\nplatform: %s\npx_per_cm: 3.2\nsize: [128, 128]\nframes: 3\nhorizon: 5\n'
                    'interval: 20\nfps: 40\nobject_scale: [0.15, 0.22]\n%s\n'
                    'noise: {p: 0.3, erode_dilate_px: [-1, 1], boundary_jitter_px: 0.8, holes: [0, 2], '
                    'hole_radius_px: [1, 2]}\n' % (seed, platform, motion))
        out = os.path.join(work, 'train%d' % i)
        count = 4000 if platform == 'conveyor' else 2000
        subprocess.run([graspkit, 'sequences', '--objects', objects, '--count', str(count), '--out', out,
                        '--config', config, '--overwrite', '--quiet'], check=True)
        folders.append(out)
    return folders


def load(folders):
    masks, centres, targets = [], [], []
    for folder in folders:
        for name in sorted(os.listdir(folder)):
            if not (name.startswith('shard_') and name.endswith('.json')):
                continue
            labels = json.load(open(os.path.join(folder, name)))
            array = np.load(os.path.join(folder, labels['masks']))
            for s in labels['samples']:
                m = (array[s['index']] == s['object']).astype(np.uint8)
                if m.reshape(T, -1).sum(1).min() == 0:
                    continue
                ys, xs = np.mgrid[0:SIZE, 0:SIZE]
                c = [((xs * m[t]).sum() / m[t].sum() + 0.5, (ys * m[t]).sum() / m[t].sum() + 0.5) for t in range(T)]
                masks.append(m)
                centres.append(np.array(c) / SIZE)
                targets.append([[st['x'] / SIZE, st['y'] / SIZE, st['sin2'], st['cos2']] for st in s['steps']])
    return np.stack(masks), np.array(centres, np.float32), np.array(targets, np.float32)


def train(net, inputs, targets, epochs, name, log):
    opt = torch.optim.Adam(net.parameters(), 1e-3)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, epochs)
    n = len(targets)
    for epoch in range(epochs):
        order = np.random.permutation(n)
        total, start = 0.0, time.time()
        for b in range(0, n, 64):
            idx = order[b:b + 64]
            pred = net(*[x(idx) for x in inputs])
            loss = ((pred - torch.from_numpy(targets[idx][:, :, :pred.shape[2]])) ** 2).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += loss.item() * len(idx)
        sched.step()
        log.append({'net': name, 'epoch': epoch, 'loss': total / n, 'seconds': time.time() - start})
        print('%s epoch %d loss %.6f (%.0f s)' % (name, epoch, total / n, time.time() - start), flush=True)


def export(net, args, names, path):
    """Exports for one sample, marks the file `batch: any` (its reshapes keep the batch
    open, so graspkit may re-declare it), and returns the largest difference between
    OpenCV DNN and torch, at batch 1 and at a re-declared batch of 16."""
    import onnx
    net.eval()
    torch.onnx.export(net, args, path, opset_version=11, input_names=names, output_names=['steps'])
    model = onnx.load(path)
    model.metadata_props.add(key='batch', value='any')
    onnx.save(model, path)
    worst = 0.0
    for batch in (1, 16):
        for inp in model.graph.input:
            inp.type.tensor_type.shape.dim[0].dim_value = batch
        cv_net = cv2.dnn.readNetFromONNX(np.frombuffer(model.SerializeToString(), np.uint8))
        batch_args = tuple(torch.cat([a] * batch) + 0.01 * torch.arange(batch).reshape([-1] + [1] * (a.dim() - 1))
                           for a in args)
        for arr, name in zip(batch_args, names):
            cv_net.setInput(arr.numpy(), name)
        got = cv_net.forward()
        want = net(*batch_args).detach().numpy()
        worst = max(worst, float(np.abs(got.reshape(want.shape) - want).max()))
    return worst


# A fixed input both the C++ test (tests/motion/predict_model_test.cc) and this script
# build: a 20 x 10 px rectangle moving right 6 px per frame (pixels x0..x1-1, y0..y1-1).
REFERENCE_RECTS = [[40 + 6 * t, 50, 60 + 6 * t, 60] for t in range(T)]


def reference_input():
    masks = np.zeros((1, T, SIZE, SIZE), np.float32)
    centres = np.zeros((1, 1, T, 2), np.float32)
    for t, (x0, y0, x1, y1) in enumerate(REFERENCE_RECTS):
        masks[0, t, y0:y1, x0:x1] = 1
        centres[0, 0, t] = ((x0 + x1) / 2 / SIZE, (y0 + y1) / 2 / SIZE)
    return torch.from_numpy(masks), torch.from_numpy(centres)


def export_all(net1, net2, out, centres_one, masks_one):
    """ONNX files, the OpenCV check and the reference outputs, from trained networks."""
    check = {'net1_opencv_vs_torch': export(net1, (centres_one, masks_one[:, T - 1:T]), ['centres', 'mask'],
                                            os.path.join(out, 'predict-net1.onnx')),
             'net2_opencv_vs_torch': export(net2, (masks_one,), ['masks'], os.path.join(out, 'predict-net2.onnx'))}
    ref_masks, ref_centres = reference_input()
    reference = {'rects': REFERENCE_RECTS,
                 'net1': net1(ref_centres, ref_masks[:, T - 1:T]).detach().numpy().reshape(-1).tolist(),
                 'net2': net2(ref_masks).detach().numpy().reshape(-1).tolist()}
    return check, reference


def main():
    if sys.argv[1] == 'export':  # train_predictors.py export samples/models: the ONNX files again from the weights
        out = sys.argv[2]
        net1, net2 = Net1(), Net2()
        net1.load_state_dict(torch.load(os.path.join(out, 'predict-net1.pt')))
        net2.load_state_dict(torch.load(os.path.join(out, 'predict-net2.pt')))
        masks_one, centres_one = reference_input()
        check, reference = export_all(net1, net2, out, centres_one, masks_one)
        log_path = os.path.join(out, 'predict-training.json')
        log = json.load(open(log_path))
        log.update({'check': check, 'reference': reference})
        json.dump(log, open(log_path, 'w'), indent=1)
        print(check)
        return
    graspkit, work, out = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    os.makedirs(out, exist_ok=True)
    masks, centres, targets = load(make_data(graspkit, work))
    print('training samples:', len(targets), flush=True)
    log = []
    as_float = lambda idx: torch.from_numpy(masks[idx].astype(np.float32))  # noqa: E731
    net1, net2 = Net1(), Net2()
    epochs = int(os.environ.get('EPOCHS', '12'))
    train(net1, [lambda idx: torch.from_numpy(centres[idx][:, None]), lambda idx: as_float(idx)[:, T - 1:T]], targets, epochs,
          'net1', log)
    train(net2, [as_float], targets, epochs, 'net2', log)
    torch.save(net1.state_dict(), os.path.join(out, 'predict-net1.pt'))
    torch.save(net2.state_dict(), os.path.join(out, 'predict-net2.pt'))
    sample = np.arange(1)
    check, reference = export_all(net1, net2, out, torch.from_numpy(centres[sample][:, None]), as_float(sample))
    print(check)
    json.dump({'samples': len(targets), 'epochs': epochs, 'log': log, 'check': check, 'reference': reference},
              open(os.path.join(out, 'predict-training.json'), 'w'), indent=1)


if __name__ == '__main__':
    main()
