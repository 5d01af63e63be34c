// SPDX-License-Identifier: MIT
// graspkit predict: future grasp points of every object of `graspkit sequences` output,
// by a physics baseline (motion/predict.h) or a trained network (motion/predict_model.h),
// written in the schema `graspkit eval --metric prediction` reads.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "motion/predict.h"

namespace graspkit::motion {

// What the predictor sees at the input frames.
enum class Observe {
  kMasks,   // each object's centroid and second-moment grasp angle from its (noisy) masks
  kLabels,  // the true grasps at the input frames (no mask noise): an upper bound
};

struct PredictRunOptions {
  std::filesystem::path sequences;  // a graspkit sequences folder (shard_*.npy + shard_*.json)
  std::filesystem::path out;        // predictions .json
  std::string method = "cv";        // cv | ca | kalman | circle | model
  PredictOptions physics;
  std::filesystem::path model;      // method model: the ONNX file
  std::string layout = "net2";      // model: net1 | net2 (motion/predict_model.h)
  Observe observe = Observe::kMasks;
  std::filesystem::path draw;       // optional: a contact sheet of the first 16 samples (motion/predict_draw.h)
  int threads = 0;
  Overwrite overwrite = Overwrite::kNo;
};

Status RunPredict(const PredictRunOptions& options, Report& report);

}  // namespace graspkit::motion
