// SPDX-License-Identifier: MIT
#include "annotate/lint_source.h"

#include <fmt/format.h>

#include "annotate/lint_source_formats.h"

namespace graspkit::annotate {
namespace {

namespace fs = std::filesystem;

// Any format through formats::Read: objects are placed by index only, and what the
// reader skipped is known from its report's reasons.
Result<LintSource> ReadGenericForLint(const fs::path& path, formats::Format format, formats::VocOffset offset) {
  formats::ReadOptions options;
  options.format = format;
  options.voc_offset = offset;
  options.lenient = true;
  Report report;
  GRASPKIT_TRY(Dataset dataset, formats::Read(path, options, report));
  LintSource source;
  source.format = format;
  source.path = path;
  source.places_exact = false;
  source.dataset = std::move(dataset);
  for (const Sample& s : source.dataset.samples) {
    source.label_file.push_back(ReportedPath(path, source.dataset.root));
    source.image_where.push_back("image '" + s.image_path + "'");
    std::vector<std::string> places;
    for (size_t k = 0; k < s.objects.size(); ++k) places.push_back(fmt::format("image '{}' object[{}]", s.image_path, k + 1));
    source.object_where.push_back(std::move(places));
  }
  for (const std::string& warning : report.warnings())
    if (warning.rfind("skipped: ", 0) == 0)
      source.findings.push_back(Finding{Severity::kError, "rejected-record", ReportedPath(path, source.dataset.root), "",
                                        warning.substr(9), false});
  return source;
}

}  // namespace

std::string ReportedPath(const fs::path& file, const fs::path& root) {
  if (root.empty()) return file.generic_string();
  const fs::path relative = file.lexically_normal().lexically_relative(root.lexically_normal());
  if (relative.empty() || *relative.begin() == "..") return file.generic_string();
  return relative.generic_string();
}

Finding RejectedByReader(const Error& error, const fs::path& root) {
  const std::string& m = error.message;
  std::string code = "rejected-record";
  if (m.find("not a finite number") != std::string::npos) code = "not-finite";
  else if (m.find("no area") != std::string::npos) code = "degenerate-shape";
  else if (m.find(" needs ") != std::string::npos && m.find("point") != std::string::npos) code = "too-few-points";
  return Finding{Severity::kError, code, error.path.empty() ? std::string() : ReportedPath(error.path, root), error.where,
                 "the reader rejects this record: " + m, code != "rejected-record"};
}

Result<LintSource> ReadForLint(const fs::path& path, formats::Format format, formats::VocOffset offset) {
  switch (format) {
    case formats::Format::kVoc:
    case formats::Format::kRoLabelImg: return ReadXmlForLint(path, format, offset);
    case formats::Format::kLabelMe: return ReadLabelMeForLint(path);
    default: return ReadGenericForLint(path, format, offset);
  }
}

}  // namespace graspkit::annotate
