// SPDX-License-Identifier: MIT
#include "motion/prediction_file.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "formats/text_numbers.h"

namespace graspkit::motion {

void AppendPredictionSample(std::string& out, const std::string& id, const std::string& class_name,
                            const std::vector<PredictedStep>& steps) {
  if (!out.empty()) out += ",\n";
  out += "{\"id\": " + nlohmann::json(id).dump() + ", \"class\": " + nlohmann::json(class_name).dump() + ", \"steps\": [";
  for (size_t k = 0; k < steps.size(); ++k) {
    out += k ? ", {\"x\": " : "{\"x\": ";
    formats::AppendNumber(out, steps[k].p.x);
    out += ", \"y\": ";
    formats::AppendNumber(out, steps[k].p.y);
    if (!std::isnan(steps[k].angle_rad)) {
      out += ", \"angle_deg\": ";
      formats::AppendNumber(out, steps[k].angle_rad * 180 / M_PI);
    }
    out += "}";
  }
  out += "]}";
}

Status WritePredictionFile(const std::filesystem::path& path, const std::string& header, const std::vector<std::string>& samples,
                           Overwrite overwrite) {
  GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(path, overwrite));
  std::vector<std::string> parts = {"{" + header + ", \"samples\": [\n"};
  for (const std::string& part : samples) {
    if (part.empty()) continue;
    if (parts.size() > 1) parts.push_back(",\n");
    parts.push_back(part);
  }
  parts.push_back("\n]}\n");
  GRASPKIT_RETURN_IF_ERROR(WriteFileParts(output.staging(), parts));
  return output.Commit();
}

}  // namespace graspkit::motion
