// SPDX-License-Identifier: MIT
// One sample in graspkit's own JSON schema, "graspkit-sample/1": all of it (image path,
// size, split, source id, attributes, every object with its category id and name,
// geometry of any kind, box, area, keypoints, grasps, flags, ids, score, attributes),
// lossless (doubles read back exactly). webdataset shards carry it as <key>.json
// (formats/webdataset.h; docs/formats.md shows an example).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/dataset.h"
#include "core/error.h"

namespace graspkit::formats {

// Attributes as the schema holds them (also dataset.json's, formats/webdataset.h).
nlohmann::ordered_json AttributesJson(const Attributes& attributes);

// The sample's JSON; `header` names its categories, `image_member` is the member its image
// is in (empty: none).
nlohmann::ordered_json SampleJson(const Sample& sample, const Dataset& header, const std::string& key,
                                  const std::string& image_member);

struct ParsedSample {
  Sample sample;
  std::vector<std::string> categories;  // the name each object gives its category
  std::string image_member;             // empty: none
};

// Parses SampleJson's text for the sample `key`; fails naming `tar`, `member` and the JSON
// path.
Result<ParsedSample> ParseSampleJson(const std::string& bytes, const std::string& tar, const std::string& member,
                                     const std::string& key);

}  // namespace graspkit::formats
