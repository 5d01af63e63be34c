// SPDX-License-Identifier: MIT
#include "formats/write_support.h"

#include <unordered_map>

#include <fmt/format.h>

#include "core/files.h"
#include "core/image_codecs.h"
#include "formats/image_size.h"

namespace graspkit::formats {

Result<std::vector<std::string>> OutputNames(const std::vector<std::string>& image_paths, bool six_digit,
                                             const std::filesystem::path& out) {
  std::vector<std::string> names(image_paths.size());
  std::unordered_map<std::string, size_t> taken;  // by FoldCase(name)
  for (size_t i = 0; i < image_paths.size(); ++i) {
    std::string name = six_digit ? "" : PortableStem(image_paths[i]);
    if (name.empty() || name == "." || name == "..") name = fmt::format("{:06d}", i + 1);
    if (const std::string why = UnsafeFileNameReason(name); !why.empty())
      return Fail(fmt::format("sample {} ('{}') cannot be written under its image's name: {} (use --six-digit-names)",
                              i + 1, Printable(image_paths[i]), why),
                  out);
    auto [it, fresh] = taken.emplace(FoldCase(name), i);
    if (!fresh) {
      const std::string& other = names[it->second];
      const std::string as = other == name ? "both be written as '" + name + "'"
                                           : "be written as '" + other + "' and '" + name +
                                                 "', one file on case-insensitive file systems";
      return Fail("samples '" + Printable(image_paths[it->second]) + "' and '" + Printable(image_paths[i]) +
                      "' would " + as + " (use --six-digit-names)",
                  out);
    }
    names[i] = std::move(name);
  }
  return names;
}

Status CheckSplitName(const Sample& sample, size_t index) {
  if (sample.split.empty()) return {};
  if (const std::string why = UnsafeFileNameReason(sample.split); !why.empty())
    return Fail(fmt::format("sample {} ('{}'): split '{}' cannot be a folder name: {}", index + 1,
                            Printable(sample.image_path), Printable(sample.split), why));
  return {};
}

Result<std::vector<std::string>> OutputNames(const Dataset& dataset, bool six_digit, const WriteTarget& target) {
  std::vector<std::string> paths;
  paths.reserve(dataset.samples.size());
  for (const Sample& s : dataset.samples) paths.push_back(s.image_path);
  return OutputNames(paths, six_digit, target.target);
}

std::string ImageExtension(const Sample& sample) {
  std::string ext = std::filesystem::path(sample.image_path).extension().string();
  if (ext.empty()) ext = SniffImageExtension(sample.embedded_image);
  return ext.empty() ? ".jpg" : ext;
}

bool HasImage(const Sample& sample) { return !sample.image_path.empty() || !sample.embedded_image.empty(); }

fs::path ImageSource(const fs::path& root, const Sample& sample) {
  if (sample.image_path.empty()) return {};
  return root / sample.image_path;
}

bool ImageFromLabels(const fs::path& source) {
  std::error_code ec;
  return source.empty() || !fs::is_regular_file(source, ec);
}

void CountPlacedImages(ImageMode mode, int64_t from_files, int64_t from_labels, Report& report) {
  report.Count("images written from the data embedded in their labels", from_labels);
  report.Count(mode == ImageMode::kLink ? "images linked" : mode == ImageMode::kMove ? "images written" : "images copied",
               from_files);
}

Status CheckImageExists(const fs::path& source, const Sample& sample) {
  if (!sample.embedded_image.empty() || source.empty()) return {};
  std::error_code ec;
  if (!fs::is_regular_file(source, ec))
    return Fail("image not found (use --images none to convert the labels only)", source);
  return {};
}

Status PlaceImage(const fs::path& source, const Sample& sample, const fs::path& dest, ImageMode mode) {
  std::error_code ec;
  fs::create_directories(dest.parent_path(), ec);
  const bool on_disk = !source.empty() && fs::is_regular_file(source, ec);
  if (!on_disk) return WriteFile(dest, sample.embedded_image);
  if (mode == ImageMode::kLink) {
    fs::create_symlink(fs::absolute(source).lexically_normal(), dest, ec);
    if (ec) return Fail("cannot link image: " + ec.message(), dest);
    return {};
  }
  if (mode == ImageMode::kMove) {
    fs::rename(source, dest, ec);
    if (!ec) return {};
    ec.clear();  // another file system: copy
  }
  fs::copy_file(source, dest, fs::copy_options::overwrite_existing, ec);
  if (ec) return Fail("cannot copy image " + source.string() + " here: " + ec.message(), dest);
  return {};
}

}  // namespace graspkit::formats
