// SPDX-License-Identifier: MIT
#include "annotate/grasps.h"

#include <string>

#include "annotate/io_support.h"
#include "formats/io.h"
#include "formats/merge.h"
#include "formats/registry.h"

namespace graspkit::annotate {

Status DeriveGraspLabels(const std::filesystem::path& path, const formats::ReadOptions& read,
                         const GraspRuleOptions& rule, const GraspsOutput& output, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(rule.Validate());
  formats::ReadOptions reading = read;
  if (!reading.format) {
    GRASPKIT_TRY(reading.format, formats::Detect(path));
  }
  const formats::Format to = output.to.value_or(*reading.format);
  const formats::FormatEntry* entry = formats::FindFormat(to);
  if (!entry || !entry->capabilities().grasps) {
    std::string holding;
    for (const formats::FormatEntry& e : formats::RegisteredFormats())
      if (e.capabilities().grasps) holding += (holding.empty() ? "" : ", ") + std::string(formats::FormatName(e.format));
    return Fail(std::string("format ") + formats::FormatName(to) + " cannot hold grasps; write one of: " +
                (holding.empty() ? std::string("(none in this build)") : holding) + " (--to)");
  }
  GRASPKIT_RETURN_IF_ERROR(output.shard.Validate());
  GRASPKIT_TRY(Dataset dataset, formats::Read(path, reading, report));
  const formats::WriteOptions write = WriteOptionsFor(to, output.images, output.overwrite, read.voc_offset);
  nlohmann::ordered_json config = formats::ToJson(write);
  config["grasps"] = {{"rule", GraspRuleName(rule.rule)},
                      {"max_opening_px", rule.max_opening_px},
                      {"clearance_px", rule.clearance_px},
                      {"jaw_px", rule.jaw_px},
                      {"replace_existing", rule.replace_existing}};
  formats::KeepShard(output.shard, dataset, config, report);
  DeriveGrasps(dataset, rule, report);
  return formats::WriteWithConfig(dataset, output.out, write, config, report);
}

}  // namespace graspkit::annotate
