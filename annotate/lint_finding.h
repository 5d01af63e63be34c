// SPDX-License-Identifier: MIT
// One thing `graspkit lint` found: how bad, what kind (a stable code for CI filters),
// where (the file and the place in it, as the readers name places), and what it is.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace graspkit::annotate {

enum class Severity { kWarning, kError };

const char* SeverityName(Severity severity);  // "warning", "error"

struct Finding {
  Severity severity = Severity::kError;
  std::string code;     // "outside-image", "unknown-class", ... (docs/annotate.md lists them)
  std::string file;     // the label, image or list file, relative to the dataset when inside it
  std::string where;    // place in the file: "annotation/object[2] (line 20)", "$.shapes[3]", "line 7"
  std::string message;
  bool fixable = false;  // `lint --fix` has a safe repair for it

  bool operator==(const Finding&) const = default;
};

// "file:where: error: message [code]" ("[code, fixable]" when --fix repairs it).
std::string ToText(const Finding& finding);
nlohmann::ordered_json ToJson(const Finding& finding);

// Orders findings by file, then place in the file (line numbers numerically), then code;
// removes exact repeats (two checks reaching the same conclusion).
void SortFindings(std::vector<Finding>& findings);

}  // namespace graspkit::annotate
