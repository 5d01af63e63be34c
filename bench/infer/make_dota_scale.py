#!/usr/bin/env python3
"""Write a DOTA-scale truth + Task1 detections pair for timing `graspkit eval --metric dota`.
usage: make_dota_scale.py OUT_DIR [images=2000] [quads_per_image=50] [dets_per_image=50] [seed=0]
OUT_DIR/gt/labelTxt/<id>.txt (rotated rectangles as quadrilaterals, 15 DOTA classes, 5 % difficult)
OUT_DIR/det/Task1_<class>.txt (60 % of detections near a truth, the rest random)."""
import math, os, random, sys

out = sys.argv[1]
n_img = int(sys.argv[2]) if len(sys.argv) > 2 else 2000
n_gt = int(sys.argv[3]) if len(sys.argv) > 3 else 50
n_dt = int(sys.argv[4]) if len(sys.argv) > 4 else 50
rng = random.Random(int(sys.argv[5]) if len(sys.argv) > 5 else 0)
classes = ["plane", "baseball-diamond", "bridge", "ground-track-field", "small-vehicle", "large-vehicle", "ship",
           "tennis-court", "basketball-court", "storage-tank", "soccer-ball-field", "roundabout", "harbor",
           "swimming-pool", "helicopter"]
os.makedirs(os.path.join(out, "gt", "labelTxt"), exist_ok=True)
os.makedirs(os.path.join(out, "det"), exist_ok=True)


def quad(cx, cy, w, h, a):
    c, s = math.cos(a), math.sin(a)
    return [(cx + c * x - s * y, cy + s * x + c * y) for x, y in ((-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2))]


def fmt(q):
    return " ".join("%.1f %.1f" % p for p in q)


dets = {c: [] for c in classes}
for i in range(n_img):
    name = "P%05d" % i
    gts, lines = [], ["imagesource:synthetic", "gsd:0.5"]
    for _ in range(n_gt):
        g = (rng.uniform(50, 974), rng.uniform(50, 974), rng.uniform(10, 80), rng.uniform(8, 40), rng.uniform(-1.5, 1.5),
             rng.choice(classes))
        gts.append(g)
        lines.append("%s %s %d" % (fmt(quad(*g[:5])), g[5], 1 if rng.random() < 0.05 else 0))
    open(os.path.join(out, "gt", "labelTxt", name + ".txt"), "w").write("\n".join(lines) + "\n")
    for _ in range(n_dt):
        if rng.random() < 0.6:
            cx, cy, w, h, a, c = rng.choice(gts)
            cx += rng.gauss(0, w * 0.1); cy += rng.gauss(0, h * 0.1); a += rng.gauss(0, 0.1)
            w *= rng.uniform(0.8, 1.2); h *= rng.uniform(0.8, 1.2)
        else:
            cx, cy, w, h, a, c = rng.uniform(50, 974), rng.uniform(50, 974), rng.uniform(10, 80), rng.uniform(8, 40), \
                rng.uniform(-1.5, 1.5), rng.choice(classes)
        dets[c].append("%s %.10f %s" % (name, rng.random(), fmt(quad(cx, cy, w, h, a))))
for c, lines in dets.items():
    open(os.path.join(out, "det", "Task1_%s.txt" % c), "w").write("\n".join(lines) + "\n")
print(n_img, "images", n_img * n_gt, "truths", n_img * n_dt, "detections")
