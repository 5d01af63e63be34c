// SPDX-License-Identifier: MIT
#include "formats/convert.h"

#include <set>

#include <fmt/format.h>

#include "formats/io.h"
#include "formats/merge.h"

namespace graspkit::formats {
namespace {

Status ValidateClassNames(const std::vector<std::string>& names) {
  std::set<std::string> seen;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty())
      return Fail(fmt::format("read.class_names[{}] = '': class names must not be empty", i));
    if (!seen.insert(names[i]).second)
      return Fail(fmt::format("read.class_names[{}] = '{}': class names must be distinct", i, names[i]));
  }
  return {};
}

Result<Format> SourceFormat(const std::filesystem::path& source, const ReadOptions& options) {
  if (options.format) return *options.format;
  return Detect(source);
}

}  // namespace

Status ConvertOptions::Validate() const {
  GRASPKIT_RETURN_IF_ERROR(ValidateClassNames(read.class_names));
  GRASPKIT_RETURN_IF_ERROR(shard.Validate());
  const Format to = write.format;
  if (write.six_digit_names && to != Format::kVoc && to != Format::kRoLabelImg && to != Format::kLabelMe)
    return Fail(std::string("write.six_digit_names = true: only voc, rolabelimg and labelme outputs rename "
                            "images (the output format is ") +
                FormatName(to) + ")");
  if (write.recompute_area && to != Format::kCoco)
    return Fail(std::string("write.recompute_area = true: only coco outputs write areas (the output format is ") +
                FormatName(to) + ")");
  if (write.coco_rle != CocoRle::kAsCoco && to != Format::kCoco)
    return Fail(std::string("write.coco_rle = ") + CocoRleName(write.coco_rle) +
                ": only coco outputs write run lengths (the output format is " + FormatName(to) + ")");
  if (write.embed_image_data && to != Format::kLabelMe)
    return Fail(std::string("write.embed_image_data = true: only labelme outputs embed images (the output "
                            "format is ") +
                FormatName(to) + ")");
  return {};
}

Status Convert(const std::filesystem::path& source, const std::filesystem::path& destination,
               const ConvertOptions& options, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  std::error_code ec;
  if (fs::exists(destination, ec) && fs::equivalent(source, destination, ec))
    return Fail("the output is the input (write to another path)", destination);
  ReadOptions read = options.read;
  GRASPKIT_TRY(read.format, SourceFormat(source, read));
  Report local;
  GRASPKIT_TRY(Dataset dataset, Read(source, read, local));
  nlohmann::ordered_json config;
  config["command"] = "convert";
  config["source"] = source.string();
  config["read"] = ToJson(read);
  config["write"] = ToJson(options.write);
  KeepShard(options.shard, dataset, config, report);
  Report written;
  GRASPKIT_RETURN_IF_ERROR(WriteWithConfig(dataset, destination, options.write, config, written));

  report.figures()["source"] = source.string();
  report.figures()["from"] = FormatName(*read.format);
  report.figures()["samples_read"] = dataset.samples.size();
  report.figures()["objects_read"] = dataset.ObjectCount();
  report.Merge(local);
  report.Merge(written);
  report.text() += fmt::format("converted {} samples ({} objects) from {} to {}: {}\n", dataset.samples.size(),
                               dataset.ObjectCount(), FormatName(*read.format), FormatName(options.write.format),
                               destination.string());
  return {};
}

}  // namespace graspkit::formats
