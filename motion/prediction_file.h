// SPDX-License-Identifier: MIT
// Writing predictions in the schema eval --metric prediction reads (infer/prediction_eval.h):
//   {"method": ..., "observe": ..., "samples": [{"id", "class", "steps": [{"x", "y", "angle_deg"}]}]}
// built as text, sample by sample (200,000 samples: a DOM of them cost more than the work).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "motion/predict.h"

namespace graspkit::motion {

// Appends one sample (after ",\n" unless `out` is empty); a NaN angle is left out.
void AppendPredictionSample(std::string& out, const std::string& id, const std::string& class_name,
                            const std::vector<PredictedStep>& steps);

// Writes `path` atomically: the header's members (`header`: `"method": "cv", ...` JSON text
// without braces), then the samples (each part a run of AppendPredictionSample output).
Status WritePredictionFile(const std::filesystem::path& path, const std::string& header, const std::vector<std::string>& samples,
                           Overwrite overwrite);

}  // namespace graspkit::motion
