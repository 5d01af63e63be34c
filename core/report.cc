// SPDX-License-Identifier: MIT
#include "core/report.h"

namespace graspkit {

void Report::Count(const std::string& what, int64_t n) {
  if (n != 0) counts_[what] += n;
}

void Report::Warn(std::string message) { warnings_.push_back(std::move(message)); }

void Report::Merge(const Report& other) {
  for (const auto& [what, n] : other.counts_) counts_[what] += n;
  warnings_.insert(warnings_.end(), other.warnings_.begin(), other.warnings_.end());
  for (const auto& [key, value] : other.figures_.items()) figures_[key] = value;
  text_ += other.text_;
}

int64_t Report::CountOf(const std::string& what) const {
  auto it = counts_.find(what);
  return it == counts_.end() ? 0 : it->second;
}

std::string Report::ToText() const {
  std::string out = text_;
  if (!out.empty() && out.back() != '\n') out += '\n';
  for (const auto& [what, n] : counts_) out += std::to_string(n) + " " + what + "\n";
  for (const std::string& w : warnings_) out += "warning: " + w + "\n";
  return out;
}

nlohmann::ordered_json Report::ToJson() const {
  nlohmann::ordered_json out;
  out["result"] = figures_;
  out["counts"] = nlohmann::ordered_json::object();
  for (const auto& [what, n] : counts_) out["counts"][what] = n;
  out["warnings"] = warnings_;
  return out;
}

}  // namespace graspkit
