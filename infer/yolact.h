// SPDX-License-Identifier: MIT
// YOLACT (dbolya/yolact, yolact_base_config) exported without its Detect step, as the
// ONNX files OpenCV runs are made: loc [1, P, 4], conf [1, P, 1+nc] (background first;
// softmax, or logits that graspkit turns into it), mask coefficients [1, P, nm] and
// prototypes [1, S/4, S/4, nm] (channels last). What follows the network is YOLACT's own
// eval path, redone here:
//  - priors: five levels whose sizes halve (ceil) from S/8 (69, 35, 18, 9, 5 at S = 550),
//    three per cell for aspect ratios 1, 1/2, 2, scales 24, 48, 96, 192, 384 px of 550
//    (scaled to S otherwise, truncated), w = scale * sqrt(ar) / S and h = w (YOLACT's
//    square-anchor quirk), centres at ((i + 0.5) / conv, (j + 0.5) / conv);
//  - boxes: variances 0.1 and 0.2 on centre-size priors, in [0, 1] coordinates;
//  - Fast NMS (the YOLACT paper): per class, every prior whose best class score exceeds
//    conf, ranked by that class's score, the best 200; a box is dropped when a better one
//    of its class overlaps it by more than iou, even one itself dropped; the best max_det
//    over all classes;
//  - masks: sigmoid(proto . coefficients), cropped to the box widened by 1 prototype pixel,
//    resized bilinearly to the photo, > 0.5; boxes scaled to the photo and truncated to
//    whole pixels, as YOLACT's postprocess does.
#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/dataset.h"
#include "infer/yolo_decode.h"

namespace graspkit::infer {

// Priors (cx, cy, w, h in [0, 1]) for a square input of `size` pixels.
std::vector<float> YolactPriors(int size);

struct YolactSettings {
  float conf = 0.05f;   // YOLACT's conf_thresh
  float iou = 0.5f;     // nms_thresh
  int top_k = 200;      // per class, before Fast NMS
  int max_det = 100;    // max_num_detections
};

// Detections of one photo (photo_width x photo_height) from the network's outputs; each
// object's category_id is category_ids[class index], geometry its Mask, bbox its box.
std::vector<Object> YolactDetect(const HeadLayout& layout, const std::vector<cv::Mat>& outputs,
                                 const std::vector<float>& priors, const YolactSettings& settings, int photo_width,
                                 int photo_height, const std::vector<int>& category_ids);

}  // namespace graspkit::infer
