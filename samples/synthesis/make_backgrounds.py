# SPDX-License-Identifier: MIT
# Draws the two sample backgrounds (deterministic): a conveyor belt and a turntable, 640x480.
# usage: /usr/bin/python3 samples/synthesis/make_backgrounds.py samples/synthesis/backgrounds
import sys

import cv2
import numpy as np

out = sys.argv[1]
rng = np.random.default_rng(20240605)

# Conveyor: grey frame, a dark rubber belt across the middle with faint cross ribs and grain.
belt = np.full((480, 640, 3), (150, 155, 160), np.uint8)
belt[130:390] = (52, 54, 58)
for x in range(0, 640, 24):
    belt[130:390, x:x + 2] = (60, 62, 66)
belt[125:130] = belt[390:395] = (110, 115, 120)
grain = rng.normal(0, 4, (480, 640, 1))
belt = np.clip(belt + grain, 0, 255).astype(np.uint8)
cv2.imwrite(f"{out}/conveyor.jpg", belt, [cv2.IMWRITE_JPEG_QUALITY, 90])

# Turntable: a light table with a round platter, centre (320, 240), radius 220.
table = np.full((480, 640, 3), (185, 195, 200), np.uint8)
cv2.circle(table, (320, 240), 222, (90, 90, 95), -1, cv2.LINE_AA)
cv2.circle(table, (320, 240), 218, (128, 132, 136), -1, cv2.LINE_AA)
for r in range(40, 218, 30):
    cv2.circle(table, (320, 240), r, (122, 126, 130), 1, cv2.LINE_AA)
grain = rng.normal(0, 3, (480, 640, 1))
table = np.clip(table + grain, 0, 255).astype(np.uint8)
cv2.imwrite(f"{out}/turntable.jpg", table, [cv2.IMWRITE_JPEG_QUALITY, 90])
