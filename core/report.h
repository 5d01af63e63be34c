// SPDX-License-Identifier: MIT
// What a command did, as every command prints it: its figures, what it derived or could
// not carry (counted, never silent), and warnings. Libraries fill a Report; the CLI only
// prints it, as text or as JSON.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace graspkit {

class Report {
 public:
  // Counts an event worth telling the user, phrased to follow a number:
  // Count("polygons written as boxes (enclosing)", 31) prints "31 polygons written as ...".
  void Count(const std::string& what, int64_t n = 1);
  void Warn(std::string message);
  // Adds counts, warnings, and (shallowly) figures of `other`; for per-thread reports.
  void Merge(const Report& other);

  // Figures, in insertion order; what --json prints under "result".
  nlohmann::ordered_json& figures() { return figures_; }
  const nlohmann::ordered_json& figures() const { return figures_; }
  // Human-readable body (tables); printed before the counts and warnings.
  std::string& text() { return text_; }
  const std::string& text() const { return text_; }

  const std::map<std::string, int64_t>& counts() const { return counts_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  int64_t CountOf(const std::string& what) const;

  // text, then one line per count ("31 polygons ..."), then "warning: ..." lines.
  std::string ToText() const;
  // {"result": figures, "counts": {...}, "warnings": [...]}.
  nlohmann::ordered_json ToJson() const;

 private:
  nlohmann::ordered_json figures_ = nlohmann::ordered_json::object();
  std::string text_;
  std::map<std::string, int64_t> counts_;
  std::vector<std::string> warnings_;
};

}  // namespace graspkit
