// SPDX-License-Identifier: MIT
#include "annotate/lint_source.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "annotate/lint_source_formats.h"

namespace graspkit::annotate {
namespace {

namespace fs = std::filesystem;

// The label file of a sample in the formats with one label file per image, by their
// layout rules: DOTA <part>/labelTxt/<stem>.txt beside <part>/images/; YOLO the image path
// with its last "images" folder turned "labels" and the extension ".txt". "" otherwise.
std::string LabelFileOf(formats::Format format, const Sample& s) {
  const fs::path image(s.image_path);
  std::vector<std::string> parts;
  for (const fs::path& p : image.parent_path()) parts.push_back(p.string());
  auto last_images = std::find(parts.rbegin(), parts.rend(), "images");
  fs::path label;
  switch (format) {
    case formats::Format::kDota:
      if (last_images != parts.rend()) *last_images = "labelTxt";
      break;
    case formats::Format::kYolo:
    case formats::Format::kYoloSeg:
    case formats::Format::kYoloObb:
      if (last_images == parts.rend()) return {};
      *last_images = "labels";
      break;
    default: return {};
  }
  for (const std::string& p : parts) label /= p;
  return (label / (image.stem().string() + ".txt")).generic_string();
}

// A reader's "skipped: path:where: message" warning back as a finding.
Finding SkippedRecord(const std::string& warning, const fs::path& root) {
  Error error;
  error.message = warning.substr(9);
  // Error::ToString() is "path:where: message" or "path: message".
  const size_t colon = error.message.find(": ");
  if (colon != std::string::npos && colon > 0) {
    const size_t place = error.message.rfind(':', colon - 1);
    const size_t path_end = place == std::string::npos ? colon : place;
    error.path = error.message.substr(0, path_end);
    if (place != std::string::npos) error.where = error.message.substr(place + 1, colon - place - 1);
    error.message = error.message.substr(colon + 2);
  }
  return RejectedByReader(error, root);
}

// Any format through formats::Read. Places: COCO annotations by their id and images by
// their index in the file; other formats' objects by index in their image.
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
  source.places_exact = format == formats::Format::kCoco;
  source.dataset = std::move(dataset);
  const bool folder = fs::is_directory(path);
  std::map<std::string, int> image_index;  // per label file
  for (const Sample& s : source.dataset.samples) {
    std::string label = LabelFileOf(format, s);
    if (label.empty()) label = ReportedPath(path, source.dataset.root);
    if (format == formats::Format::kCoco && folder && !s.split.empty())
      label = (path / "annotations" / ("instances_" + s.split + ".json")).generic_string();
    source.label_file.push_back(label);
    const int index = image_index[label]++;
    source.image_where.push_back(format == formats::Format::kCoco ? fmt::format("$.images[{}]", index)
                                                                  : "image '" + s.image_path + "'");
    std::vector<std::string> places;
    for (size_t k = 0; k < s.objects.size(); ++k) {
      const Attributes& a = s.objects[k].attributes;
      auto id = a.find("coco:id");  // the COCO reader's hint for the annotation id (older: "id")
      if (id == a.end()) id = a.find("id");
      places.push_back(id != a.end() && id->second.is_number_integer()
                           ? fmt::format("annotation id {}", id->second.get<int64_t>())
                           : fmt::format("object[{}]", k + 1));
    }
    source.object_where.push_back(std::move(places));
  }
  for (const std::string& warning : report.warnings())
    if (warning.rfind("skipped: ", 0) == 0) source.findings.push_back(SkippedRecord(warning, source.dataset.root));
  const int64_t skipped = report.CountOf("bad records skipped (--lenient)");
  const int64_t listed = static_cast<int64_t>(source.findings.size());
  if (skipped > listed)
    source.findings.push_back(Finding{Severity::kError, "rejected-record", ReportedPath(path, source.dataset.root), "",
                                      fmt::format("{} more records the reader rejects (it lists the first {})",
                                                  skipped - listed, listed),
                                      false});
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
  else if (m.find("normalised to [0, 1]") != std::string::npos) code = "yolo-out-of-range";
  else if (m.find("zero size") != std::string::npos) code = "degenerate-shape";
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
