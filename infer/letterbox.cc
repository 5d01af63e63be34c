// SPDX-License-Identifier: MIT
#include "infer/letterbox.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace graspkit::infer {
namespace {

// Python 3's round(): half to even (std::nearbyint in the default rounding mode).
int PyRound(double v) { return static_cast<int>(std::nearbyint(v)); }

}  // namespace

Box LetterboxMap::BoxToPhoto(float x0, float y0, float x1, float y1) const {
  // In float, as Ultralytics computes on float32 tensors.
  const auto to_x = [&](float v) {
    return std::clamp((v - static_cast<float>(pad_left)) / static_cast<float>(gain_x), 0.f,
                      static_cast<float>(photo_width));
  };
  const auto to_y = [&](float v) {
    return std::clamp((v - static_cast<float>(pad_top)) / static_cast<float>(gain_y), 0.f,
                      static_cast<float>(photo_height));
  };
  return {to_x(x0), to_y(y0), to_x(x1), to_y(y1)};
}

LetterboxMap PlanLetterbox(int photo_width, int photo_height, const InputSpec& spec) {
  LetterboxMap map;
  map.photo_width = photo_width;
  map.photo_height = photo_height;
  if (spec.resize == Resize::kStretch) {
    map.gain_x = static_cast<double>(spec.width) / photo_width;
    map.gain_y = static_cast<double>(spec.height) / photo_height;
    map.resized_width = spec.width;
    map.resized_height = spec.height;
    return map;
  }
  const double gain = std::min(static_cast<double>(spec.height) / photo_height,
                               static_cast<double>(spec.width) / photo_width);
  map.gain_x = map.gain_y = gain;
  map.resized_width = PyRound(photo_width * gain);
  map.resized_height = PyRound(photo_height * gain);
  const double dw = (spec.width - map.resized_width) / 2.0, dh = (spec.height - map.resized_height) / 2.0;
  map.pad_left = PyRound(dw - 0.1);
  map.pad_top = PyRound(dh - 0.1);
  return map;
}

namespace {

// Source index and weights of torch's upsample_bilinear2d (align_corners=False) along one
// axis, in float32 as its CPU kernel computes them.
struct Taps {
  std::vector<int> i0, i1;
  std::vector<float> w0, w1;
};
Taps TorchTaps(int in, int out) {
  Taps t;
  const float scale = static_cast<float>(in) / static_cast<float>(out);
  for (int d = 0; d < out; ++d) {
    float real = scale * (static_cast<float>(d) + 0.5f) - 0.5f;
    if (real < 0) real = 0;
    const int i0 = static_cast<int>(real);
    const float l1 = std::min(std::max(real - static_cast<float>(i0), 0.f), 1.f);
    t.i0.push_back(i0);
    t.i1.push_back(i0 + (i0 < in - 1 ? 1 : 0));
    t.w0.push_back(1.f - l1);
    t.w1.push_back(l1);
  }
  return t;
}

// YOLACT's FastBaseTransform: float BGR resized as torch's F.interpolate(bilinear) does
// (OpenCV's float resize differs by up to 0.003 grey levels), normalised, to RGB.
void MakeFloatBlob(const cv::Mat& bgr, const InputSpec& spec, cv::Mat& blob) {
  const Taps xs = TorchTaps(bgr.cols, spec.width), ys = TorchTaps(bgr.rows, spec.height);
  const size_t plane = static_cast<size_t>(spec.height) * spec.width;
  for (int y = 0; y < spec.height; ++y) {
    const uint8_t* r0 = bgr.ptr<uint8_t>(ys.i0[y]);
    const uint8_t* r1 = bgr.ptr<uint8_t>(ys.i1[y]);
    for (int c = 0; c < 3; ++c) {
      const int network = spec.swap_rb ? 2 - c : c;  // photo channel c lands in this network channel
      float* out = blob.ptr<float>() + network * plane + static_cast<size_t>(y) * spec.width;
      const float mean = spec.mean[network], std = spec.std[network];
      for (int x = 0; x < spec.width; ++x) {
        const int a = 3 * xs.i0[x] + c, b = 3 * xs.i1[x] + c;
        const float t0 = static_cast<float>(r0[a]) * xs.w0[x] + static_cast<float>(r0[b]) * xs.w1[x];
        const float t1 = static_cast<float>(r1[a]) * xs.w0[x] + static_cast<float>(r1[b]) * xs.w1[x];
        out[x] = (t0 * ys.w0[y] + t1 * ys.w1[y] - mean) / std;
      }
    }
  }
}

}  // namespace

LetterboxMap MakeBlob(const cv::Mat& bgr, const InputSpec& spec, cv::Mat& blob, cv::Mat& scratch) {
  const LetterboxMap map = PlanLetterbox(bgr.cols, bgr.rows, spec);
  const int sizes[] = {1, 3, spec.height, spec.width};
  if (blob.dims != 4 || blob.size[2] != spec.height || blob.size[3] != spec.width || blob.type() != CV_32F) {
    blob.create(4, sizes, CV_32F);
  }
  if (spec.float_resize) {
    MakeFloatBlob(bgr, spec, blob);
    return map;
  }
  scratch.create(spec.height, spec.width, CV_8UC3);
  if (spec.resize == Resize::kLetterbox) scratch.setTo(cv::Scalar::all(spec.pad_value));
  cv::Mat inner = scratch(cv::Rect(map.pad_left, map.pad_top, map.resized_width, map.resized_height));
  if (bgr.cols == map.resized_width && bgr.rows == map.resized_height) {
    bgr.copyTo(inner);
  } else {
    cv::resize(bgr, inner, inner.size(), 0, 0, cv::INTER_LINEAR);
  }
  // One table per channel: (v - mean) / std, computed as torch does on float32 (v / 255.0
  // for Ultralytics) so that the input is bit-identical to the reference's.
  float table[3][256];
  for (int c = 0; c < 3; ++c) {
    for (int v = 0; v < 256; ++v) table[c][v] = (static_cast<float>(v) - spec.mean[c]) / spec.std[c];
  }
  const size_t plane = static_cast<size_t>(spec.height) * spec.width;
  float* out[3];
  for (int c = 0; c < 3; ++c) {
    // Network channel c reads photo channel 2 - c (BGR -> RGB) when swapping.
    const int source = spec.swap_rb ? 2 - c : c;
    out[source] = blob.ptr<float>() + c * plane;
  }
  for (int y = 0; y < spec.height; ++y) {
    const uint8_t* row = scratch.ptr<uint8_t>(y);
    const size_t offset = static_cast<size_t>(y) * spec.width;
    float* o0 = out[0] + offset;
    float* o1 = out[1] + offset;
    float* o2 = out[2] + offset;
    const int t0 = spec.swap_rb ? 2 : 0, t2 = spec.swap_rb ? 0 : 2;
    for (int x = 0; x < spec.width; ++x) {
      o0[x] = table[t0][row[3 * x]];
      o1[x] = table[1][row[3 * x + 1]];
      o2[x] = table[t2][row[3 * x + 2]];
    }
  }
  return map;
}

}  // namespace graspkit::infer
