// SPDX-License-Identifier: MIT
// Writing one LabelMe file (the conventions are in formats/labelme.h).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/dataset.h"
#include "core/report.h"

namespace graspkit::formats {

struct LabelMeImage {
  std::string image_path;                 // imagePath, relative to the JSON file
  std::optional<std::string> image_data;  // imageData (base64), null when empty
};

// The LabelMe document of `sample`; losses (flags that are not booleans, keys LabelMe
// reserves, empty masks) are counted in `report`.
nlohmann::ordered_json FormatLabelMe(const Sample& sample, const Dataset& dataset, const LabelMeImage& image,
                                     Report& report);

}  // namespace graspkit::formats
