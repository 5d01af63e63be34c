// SPDX-License-Identifier: MIT
// Pictures of predictions (graspkit predict --draw): for each sample, its input masks
// (older ones fainter), the observed centres (blue), the predicted steps (red, with the
// grasp direction) and, when known, where the object really went (green), 16 samples to a
// contact sheet.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/error.h"
#include "motion/predict.h"

namespace graspkit::motion {

struct DrawnPrediction {
  std::string id;
  std::vector<cv::Mat> frames;  // CV_8U, the object where pixel == label
  int label = 255;
  std::vector<Point> observed;
  std::vector<PredictedStep> predicted, truth;  // truth may be empty
};

// Writes DIR/sheet_0001.png, ... (4 x 4 tiles, each view scaled to 256 px). Returns the
// number of sheets.
Result<int> DrawPredictions(const std::vector<DrawnPrediction>& samples, const std::filesystem::path& dir);

}  // namespace graspkit::motion
