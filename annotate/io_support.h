// SPDX-License-Identifier: MIT
// Small file and output helpers the annotate commands share. Private to annotate/.
#pragma once

#include <filesystem>

#include "core/files.h"
#include "formats/format.h"

namespace graspkit::annotate {

inline bool IsDir(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_directory(p, ec);
}

// What a command writes a dataset with: its format, images, overwrite and VOC offset.
inline formats::WriteOptions WriteOptionsFor(formats::Format format, formats::ImageMode images, Overwrite overwrite,
                                             formats::VocOffset voc_offset) {
  formats::WriteOptions write;
  write.format = format;
  write.images = images;
  write.overwrite = overwrite;
  write.voc_offset = voc_offset;
  return write;
}

}  // namespace graspkit::annotate
