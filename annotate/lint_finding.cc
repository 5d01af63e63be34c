// SPDX-License-Identifier: MIT
#include "annotate/lint_finding.h"

#include <algorithm>
#include <cctype>
#include <tuple>

namespace graspkit::annotate {
namespace {

// Splits text into runs of digits and non-digits so "object[10]" sorts after "object[9]".
std::vector<std::pair<std::string, long long>> NaturalKey(const std::string& text) {
  std::vector<std::pair<std::string, long long>> key;
  size_t i = 0;
  while (i < text.size()) {
    size_t j = i;
    std::string word;
    while (j < text.size() && !std::isdigit(static_cast<unsigned char>(text[j]))) word += text[j++];
    long long number = -1;
    if (j < text.size()) {
      number = 0;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])) && number < (1LL << 58))
        number = number * 10 + (text[j++] - '0');
    }
    key.emplace_back(std::move(word), number);
    i = j;
  }
  return key;
}

}  // namespace

const char* SeverityName(Severity severity) { return severity == Severity::kError ? "error" : "warning"; }

std::string ToText(const Finding& f) {
  std::string place = f.file;
  if (!f.where.empty()) place += (place.empty() ? "" : ":") + f.where;
  if (!place.empty()) place += ": ";
  return place + SeverityName(f.severity) + ": " + f.message + " [" + f.code + (f.fixable ? ", fixable]" : "]");
}

nlohmann::ordered_json ToJson(const Finding& f) {
  nlohmann::ordered_json j;
  j["severity"] = SeverityName(f.severity);
  j["code"] = f.code;
  j["file"] = f.file;
  j["where"] = f.where;
  j["message"] = f.message;
  j["fixable"] = f.fixable;
  return j;
}

void SortFindings(std::vector<Finding>& findings) {
  std::vector<std::pair<std::tuple<decltype(NaturalKey("")), decltype(NaturalKey("")), std::string, std::string>, Finding>>
      keyed;
  keyed.reserve(findings.size());
  for (Finding& f : findings)
    keyed.push_back({{NaturalKey(f.file), NaturalKey(f.where), f.code, f.message}, std::move(f)});
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  findings.clear();
  for (auto& [key, f] : keyed)
    if (findings.empty() || !(findings.back() == f)) findings.push_back(std::move(f));
}

}  // namespace graspkit::annotate
