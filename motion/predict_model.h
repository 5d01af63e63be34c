// SPDX-License-Identifier: MIT
// The moving-object paper's two prediction networks, run through OpenCV DNN from ONNX
// files (made by tools/train_predictors.py; samples/models/README.md):
//   net1  inputs "centres" [1, 1, T, 2] (the last T centroids, x / width and y / height) and
//         "mask" [1, 1, H, W] (the last frame's mask, 0 / 1); output [1, K, 2], the K
//         future centres in the same units (an LSTM over the centres beside a CNN over
//         the mask).
//   net2  input "masks" [1, T, H, W] (T consecutive masks, 0 / 1); output [1, K, 4]:
//         x / width, y / height, sin 2 theta, cos 2 theta per step (a CNN applied to each
//         mask feeding two LSTM layers); theta = atan2(sin, cos) / 2.
// T, H and W are the data's (the model fixes them); K is read from the output.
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

class PredictModel {
 public:
  // Fails naming the file when OpenCV cannot load it or its inputs do not fit the layout.
  static Result<PredictModel> Load(const std::filesystem::path& onnx, PredictLayout layout);
  PredictModel(PredictModel&&) noexcept;
  PredictModel& operator=(PredictModel&&) noexcept;
  ~PredictModel();

  PredictLayout layout() const;

  // `masks`: T binary masks (CV_8U, 255 = the object, 0 elsewhere: what cv::compare gives); `centres`: the T
  // observed centroids in pixels. One forward pass; not thread-safe (one model per thread).
  std::vector<PredictedStep> Predict(const std::vector<cv::Mat>& masks, const std::vector<Point>& centres);

 private:
  struct Impl;
  explicit PredictModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspkit::motion
