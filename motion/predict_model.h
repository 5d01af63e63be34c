// SPDX-License-Identifier: MIT
// The moving-object paper's two prediction networks, run through OpenCV DNN from ONNX
// files (made by tools/models/train_predictors.py; samples/models/README.md):
//   net1  inputs "centres" [B, 1, T, 2] (the last T centroids, x / width and y / height)
//         and "mask" [B, 1, H, W] (the last frame's mask, 0 / 1); output [B, K, 2], the K
//         future centres in the same units (an LSTM over the centres beside a CNN over
//         the mask).
//   net2  input "masks" [B, T, H, W] (T consecutive masks, 0 / 1); output [B, K, 4]:
//         x / width, y / height, sin 2 theta, cos 2 theta per step (a CNN applied to each
//         mask feeding two LSTM layers); theta = atan2(sin, cos) / 2.
// T, H and W are read from the file's input shapes. A file exported for one sample whose
// metadata says `batch: any` (its reshapes keep the batch open, as train_predictors.py
// exports and checks) gets its batch re-declared (infer::OnnxGraph::SetBatch) so that one
// forward pass runs `batch` samples, the last batch padded; any other file runs one at a
// time.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/error.h"
#include "motion/predict.h"

namespace graspkit::motion {

enum class PredictLayout { kNet1, kNet2 };
Result<PredictLayout> ParsePredictLayout(const std::string& name);  // net1 | net2

// One sample: T images (CV_8U) of the model's size in which the object is the pixels equal
// to `label` (255 for a mask from cv::compare; a sequence frame and the object's id need
// no copy), and the T observed centroids in pixels.
struct ModelInput {
  std::vector<cv::Mat> masks;
  int label = 255;
  std::vector<Point> centres;
};

class PredictModel {
 public:
  // Fails naming the file when it cannot be read or imported, or when its inputs are not
  // the layout's (names and shapes).
  static Result<PredictModel> Load(const std::filesystem::path& onnx, PredictLayout layout, int batch = 16);
  PredictModel(PredictModel&&) noexcept;
  PredictModel& operator=(PredictModel&&) noexcept;
  ~PredictModel();

  int batch() const;  // what Load was asked for, or 1 for a file that does not declare `batch: any`
  int frames() const;     // T
  cv::Size size() const;  // W x H

  // Up to batch() samples in one forward pass; the steps of each. Not thread-safe (one
  // model per thread). A sample of the wrong size or frame count is a broken precondition.
  std::vector<std::vector<PredictedStep>> Predict(const std::vector<ModelInput>& samples);

 private:
  struct Impl;
  explicit PredictModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspkit::motion
