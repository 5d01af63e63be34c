// SPDX-License-Identifier: MIT
// Network input from a photo, as each family's own predict code makes it, and the
// mapping of the network's coordinates back to the photo.
//
// Letterbox (Ultralytics LetterBox(auto=False, scaleup=True, center=True), YOLOv5 the
// same): gain = min(H / h, W / w); the photo is resized (bilinear) to round(w * gain) x
// round(h * gain) (Python's round: half to even) and centred on a W x H canvas of value
// 114, the padding split as round(d - 0.1) before and round(d + 0.1) after. Stretch:
// resized to W x H, no padding (gain differs per axis). Blob: RGB, (pixel - mean) / std per
// channel (Ultralytics: mean 0, std 255; YOLACT: its ImageNet means and deviations),
// NCHW float32.
#pragma once

#include <array>

#include <opencv2/core/mat.hpp>

#include "core/geometry.h"

namespace graspkit::infer {

enum class Resize { kLetterbox, kStretch };

struct InputSpec {
  int width = 640, height = 640;  // the export's input size, > 0
  Resize resize = Resize::kLetterbox;
  int pad_value = 114;
  std::array<float, 3> mean{0, 0, 0};       // RGB order, in pixel units
  std::array<float, 3> std{255, 255, 255};  // RGB order, > 0
  bool swap_rb = true;                      // BGR photo -> RGB network
  // Resize the photo as float (torch's F.interpolate, as YOLACT's FastBaseTransform does)
  // instead of as 8-bit pixels (cv2.resize, as Ultralytics' letterbox does).
  bool float_resize = false;
};

// Photo <-> network input coordinates: input = photo * gain + pad.
struct LetterboxMap {
  double gain_x = 1, gain_y = 1;
  int pad_left = 0, pad_top = 0;
  int resized_width = 0, resized_height = 0;  // the photo's size inside the input
  int photo_width = 0, photo_height = 0;

  Point ToPhoto(Point input) const { return {(input.x - pad_left) / gain_x, (input.y - pad_top) / gain_y}; }
  // Ultralytics scale_boxes: unpad, divide by the gain, clip to the photo.
  Box BoxToPhoto(float x0, float y0, float x1, float y1) const;
};

LetterboxMap PlanLetterbox(int photo_width, int photo_height, const InputSpec& spec);

// Fills `blob` (1 x 3 x H x W float32, allocated when its size differs) from a BGR photo.
// `scratch` keeps the resized and padded image between calls.
LetterboxMap MakeBlob(const cv::Mat& bgr, const InputSpec& spec, cv::Mat& blob, cv::Mat& scratch);

}  // namespace graspkit::infer
