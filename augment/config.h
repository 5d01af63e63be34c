// SPDX-License-Identifier: MIT
// Pipeline configurations in YAML (docs/augment.md lists every key):
//
//   seed: 7
//   copies: 2
//   min_visibility: 0.3
//   transforms:
//     - {type: hflip, p: 0.5}
//     - {type: rotate, p: 1.0, degrees: [-10, 10], expand: false}
//     - {type: one_of, p: 0.3, transforms: [{type: gaussian_blur, sigma: [0.5, 1.5]},
//                                           {type: motion_blur, length: [3, 9]}]}
//
// Unknown keys, wrong types and out-of-range values fail with the file, the line and the
// key path: "pipeline.yaml:line 5, transforms[1].degrees: both ends must be within
// [-360, 360], got [-400, 10]".
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "augment/pipeline.h"
#include "core/error.h"

namespace graspkit::augment {

// `path` names the source in errors only.
Result<PipelineConfig> ParseConfig(const std::string& yaml, const std::string& path);
Result<PipelineConfig> ReadConfig(const std::filesystem::path& path);

// The effective configuration: every key with its value, defaults included, in a form
// ParseConfig reads back to the same configuration.
std::string WriteConfig(const PipelineConfig& config);
// The same as JSON (YAML is a superset of JSON: ParseConfig reads its dump too).
nlohmann::ordered_json ConfigJson(const PipelineConfig& config);

}  // namespace graspkit::augment
