// SPDX-License-Identifier: MIT
#include "formats/image_folder.h"

#include <system_error>

#include "core/files.h"
#include "formats/image_size.h"

namespace graspkit::formats {

ImageFolder::ImageFolder(const std::filesystem::path& dir) {
  auto names = ListNames(dir, {});
  if (!names) return;
  for (const std::string& name : *names) {
    const std::filesystem::path file(name);
    if (IsImageExtension(LowerExtension(file))) by_stem_.emplace(file.stem().string(), name);
  }
}

ImageNames::ImageNames(const std::filesystem::path& dir) {
  if (Result<std::vector<std::string>> names = ListNames(dir, {}))
    for (std::string& name : *names)
      if (IsImageExtension(LowerExtension(std::filesystem::path(name)))) names_.insert(std::move(name));
}

ImageNames::Found ImageNames::Resolve(const std::string& filename, const std::string& label_stem) const {
  const std::string name = std::filesystem::path(filename).filename().string();
  if (!name.empty() && names_.count(name)) return {name, true};
  std::call_once(stems_indexed_, [this] {
    for (const std::string& n : names_) by_stem_[std::filesystem::path(n).stem().string()].insert(n);
  });
  for (const std::string& stem : {std::filesystem::path(name).stem().string(), label_stem}) {
    auto it = by_stem_.find(stem);
    if (!stem.empty() && it != by_stem_.end()) return {*it->second.begin(), true};
  }
  return {name.empty() ? label_stem : name, false};
}

std::optional<std::string> ImageFolder::Find(const std::string& stem) const {
  const auto it = by_stem_.find(stem);
  if (it == by_stem_.end()) return std::nullopt;
  return it->second;
}

Status FillImageSize(Sample& sample, const std::filesystem::path& image, Report& report) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(image, ec)) {
    report.Count("image sizes unknown (no image file)");
    return {};
  }
  GRASPKIT_TRY(const ImageSize size, ReadImageSize(image));
  sample.width = size.width;
  sample.height = size.height;
  sample.channels = size.channels;
  return {};
}

}  // namespace graspkit::formats
