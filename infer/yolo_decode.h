// SPDX-License-Identifier: MIT
// The outputs of a detection network, recognised by their shapes and decoded into
// candidates, as each family's reference decode computes them (float32, same order of
// operations): YOLOv8 / YOLO11 detect, OBB and segment, decoded ([1, 4+nc(+extra), N]) or
// raw per-level maps ([1, 4*16+nc, H, W] with the DFL bins; graspkit's cut gives these),
// and YOLOv5 ([1, N, 5+nc], objectness x class; seg: 32 coefficients after, and prototypes),
// and OpenCV's DetectionOutput layout [1, 1, N, 7] (SSD, Faster R-CNN: already suppressed). YOLACT is recognised here and decoded
// in infer/yolact.h.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/error.h"
#include "infer/nms.h"

namespace graspkit::infer {

enum class Head { kAuto, kYolov8, kYolov8Obb, kYolov8Seg, kYolov5, kYolov5Seg, kYolact, kSsd };
// auto, yolov8, yolov8-obb, yolov8-seg, yolov5, yolov5-seg, yolact, ssd
const char* HeadName(Head head);
Result<Head> ParseHead(const std::string& name);

enum class HeadKind { kDetect, kObb, kSegment, kYolact };

// What the network's outputs are, once recognised.
struct HeadLayout {
  Head head = Head::kYolov8;  // never kAuto
  bool raw = false;           // per-level maps (decoded here) rather than the decoded tensor
  int classes = 0;
  int reg_max = 16;           // DFL bins per side (raw only)
  int extra_channels = 0;     // OBB angle (1) or mask coefficients (32)
  std::vector<int> levels;    // raw: output index per level, finest first
  std::vector<int> extras;    // raw: angle / coefficient map per level
  int decoded = -1;           // decoded: the output index of [1, C, N] or [1, N, C]
  int prototypes = -1;        // segment: [1, nm, H/4, W/4]; YOLACT: [1, H/4, W/4, nm]
  int loc = -1, conf = -1, mask = -1;  // YOLACT: [1, P, 4], [1, P, 1+nc], [1, P, nm]
  bool conf_softmax = true;   // YOLACT: conf holds probabilities (else logits, softmaxed here)
  std::string description;    // what was recognised, for --check and the report

  HeadKind kind() const;
};

// Recognises the family from the outputs of one forward pass (shapes only). `requested`
// is --head (kAuto: from the shapes, `task` from the model's metadata when the shapes
// alone cannot tell detect from OBB); `classes_hint` is the class-list length (0: none).
// Fails listing the outputs found and the families tried.
Result<HeadLayout> RecognizeHead(const std::vector<cv::Mat>& outputs, const std::vector<std::string>& names,
                                 Head requested, int classes_hint, const std::string& task);

// The candidates of one image whose confidence exceeds `conf` (Ultralytics: max class
// score > conf; YOLOv5: objectness > conf and objectness x class > conf), in network-input
// pixels (axis-aligned boxes x0 y0 x1 y1; OBB centre, size, angle). Segment: the mask
// coefficients of candidate k are coefficients[k * extra_channels ...]. A raw level's
// stride is input_height over its map's height.
std::vector<Candidate> DecodeCandidates(const HeadLayout& layout, const std::vector<cv::Mat>& outputs, int input_height,
                                        float conf, std::vector<float>& coefficients);

}  // namespace graspkit::infer
