// SPDX-License-Identifier: MIT
#include "formats/write_support.h"

#include <unordered_map>

#include <fmt/format.h>

#include "formats/image_size.h"

namespace graspkit::formats {

Result<std::vector<std::string>> OutputNames(const Dataset& dataset, bool six_digit, const WriteTarget& target) {
  std::vector<std::string> names(dataset.samples.size());
  std::unordered_map<std::string, size_t> taken;
  for (size_t i = 0; i < dataset.samples.size(); ++i) {
    const Sample& s = dataset.samples[i];
    names[i] = six_digit || s.image_path.empty() ? fmt::format("{:06d}", i + 1) : s.Stem();
    auto [it, fresh] = taken.emplace(names[i], i);
    if (!fresh)
      return Fail("samples '" + dataset.samples[it->second].image_path + "' and '" + s.image_path +
                      "' would both be written as '" + names[i] + "'",
                  target.target);
  }
  return names;
}

std::string ImageExtension(const Sample& sample) {
  std::string ext = std::filesystem::path(sample.image_path).extension().string();
  if (ext.empty()) ext = SniffImageExtension(sample.embedded_image);
  return ext.empty() ? ".jpg" : ext;
}

bool HasImage(const Sample& sample) { return !sample.image_path.empty() || !sample.embedded_image.empty(); }

}  // namespace graspkit::formats
