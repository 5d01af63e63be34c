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
