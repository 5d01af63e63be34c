// SPDX-License-Identifier: MIT
// The keys LabelMe reserves and the model flags it carries as shape flags, shared by the
// reader and the writer (private to formats/).
#pragma once

#include <algorithm>
#include <iterator>
#include <string>

#include "core/dataset.h"

namespace graspkit::formats::labelme {

struct FlagField {
  const char* name;
  bool Object::*field;
};
inline constexpr FlagField kFlagFields[] = {{"difficult", &Object::difficult},
                                            {"truncated", &Object::truncated},
                                            {"occluded", &Object::occluded},
                                            {"iscrowd", &Object::iscrowd}};

// Shape and top-level keys with a meaning (graspkit adds score, track_id and split);
// other keys are attributes.
inline constexpr const char* kShapeKeys[] = {"label",  "points", "group_id", "description", "shape_type",
                                             "flags", "mask",   "score",    "track_id"};
inline constexpr const char* kTopKeys[] = {"version",   "flags",       "shapes",     "imagePath",
                                           "imageData", "imageHeight", "imageWidth", "split"};

template <size_t N>
bool IsOneOf(const std::string& key, const char* const (&keys)[N]) {
  return std::any_of(std::begin(keys), std::end(keys), [&](const char* k) { return key == k; });
}

}  // namespace graspkit::formats::labelme
