// SPDX-License-Identifier: MIT
#include "annotate/lint.h"

#include <set>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "annotate/image_header.h"
#include "annotate/io_support.h"
#include "annotate/lint_dataset.h"
#include "annotate/lint_geometry.h"
#include "annotate/lint_images.h"
#include "annotate/lint_source.h"

namespace graspkit::annotate {
namespace {

namespace fs = std::filesystem;

ShapeContext ContextFor(formats::Format format, const LintOptions& options, int width, int height) {
  ShapeContext c;
  c.width = width;
  c.height = height;
  c.clockwise_quadrilaterals = format == formats::Format::kDota;
  c.voc_one_based = (format == formats::Format::kVoc || format == formats::Format::kRoLabelImg) &&
                    options.voc_offset == formats::VocOffset::kOneBased;
  return c;
}

struct Linted {
  LintSource source;
  LintResult result;
  std::vector<ImageFacts> images;
};

Result<Linted> LintWithSource(const fs::path& path, const LintOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  formats::Format format;
  if (options.format) {
    format = *options.format;
  } else {
    GRASPKIT_TRY(format, formats::Detect(path));
  }
  Linted linted;
  GRASPKIT_TRY(linted.source, ReadForLint(path, format, options.voc_offset));
  const LintSource& source = linted.source;
  std::vector<Finding> findings = source.findings;
  linted.images = CheckImages(source, options.decode_images, findings);
  CheckDuplicateImages(source, linted.images, findings);

  const size_t n = source.dataset.samples.size();
  std::vector<std::pair<int, int>> sizes(n);
  std::vector<std::vector<Finding>> per_sample(n);
  tbb::parallel_for(size_t{0}, n, [&](size_t i) {
    sizes[i] = {linted.images[i].width, linted.images[i].height};
    const ShapeContext context = ContextFor(format, options, sizes[i].first, sizes[i].second);
    const Sample& s = source.dataset.samples[i];
    for (size_t k = 0; k < s.objects.size(); ++k)
      CheckObject(s.objects[k], context, Place{source.label_file[i], source.object_where[i][k]}, per_sample[i]);
  });
  for (auto& f : per_sample) findings.insert(findings.end(), f.begin(), f.end());
  CheckDataset(source, DatasetCheckOptions{options.class_names, options.min_instances, options.duplicate_iou}, sizes,
               findings);

  SortFindings(findings);
  LintResult& result = linted.result;
  result.format = format;
  result.samples = static_cast<int64_t>(n);
  result.objects = static_cast<int64_t>(source.dataset.ObjectCount());
  for (const Finding& f : findings) {
    (f.severity == Severity::kError ? result.errors : result.warnings) += 1;
    result.fixable += f.fixable ? 1 : 0;
  }
  result.findings = std::move(findings);
  return linted;
}

// Whether the formats reader's dataset lists the same samples and objects as lint's
// reading, so that lint's places name the reader's objects.
bool Aligned(const Dataset& a, const Dataset& b) {
  if (a.samples.size() != b.samples.size()) return false;
  for (size_t i = 0; i < a.samples.size(); ++i)
    if (a.samples[i].image_path != b.samples[i].image_path || a.samples[i].objects.size() != b.samples[i].objects.size())
      return false;
  return true;
}

// Repairs every object of `dataset` in place; one line per change.
void RepairDataset(Dataset& dataset, const Linted& linted, const LintOptions& options, std::vector<std::string>& changes) {
  const bool aligned = Aligned(dataset, linted.source.dataset);
  for (size_t i = 0; i < dataset.samples.size(); ++i) {
    Sample& s = dataset.samples[i];
    int width = s.width, height = s.height;
    if (aligned) {
      width = linted.images[i].width;
      height = linted.images[i].height;
    } else if (width <= 0 || height <= 0) {
      if (Result<ImageHeader> h = ReadImageHeader(dataset.root / s.image_path)) {
        width = h->DisplayedWidth();
        height = h->DisplayedHeight();
      }
    }
    const ShapeContext context = ContextFor(linted.result.format, options, width, height);
    auto place = [&](size_t k) {
      return aligned ? linted.source.label_file[i] + ":" + linted.source.object_where[i][k]
                     : fmt::format("image '{}' object[{}]", s.image_path, k + 1);
    };
    std::vector<Object> kept;
    std::vector<size_t> kept_index;
    for (size_t k = 0; k < s.objects.size(); ++k) {
      std::vector<std::string> what;
      const bool keep = RepairObject(s.objects[k], context, what);
      for (const std::string& w : what) changes.push_back(place(k) + ": " + w);
      if (!keep) continue;
      kept.push_back(std::move(s.objects[k]));
      kept_index.push_back(k);
    }
    std::vector<size_t> earlier;
    const std::vector<size_t> duplicates = DuplicateObjects(kept, options.duplicate_iou, width, height, &earlier);
    std::set<size_t> drop(duplicates.begin(), duplicates.end());
    for (size_t n = 0; n < duplicates.size(); ++n)
      changes.push_back(place(kept_index[duplicates[n]]) + ": dropped the duplicate of " + place(kept_index[earlier[n]]));
    s.objects.clear();
    for (size_t k = 0; k < kept.size(); ++k)
      if (!drop.count(k)) s.objects.push_back(std::move(kept[k]));
  }
}

}  // namespace

Status LintOptions::Validate() const {
  if (min_instances < 0)
    return Fail(fmt::format("lint options: min_instances = {} must be >= 0 (0 = off)", min_instances));
  if (!(duplicate_iou > 0 && duplicate_iou <= 1))
    return Fail(fmt::format("lint options: duplicate_iou = {} must be in (0, 1]", duplicate_iou));
  std::set<std::string> seen;
  for (const std::string& name : class_names) {
    if (name.empty()) return Fail("lint options: class_names holds an empty name");
    if (!seen.insert(name).second) return Fail("lint options: class_names lists '" + name + "' twice");
  }
  return {};
}

Result<LintResult> Lint(const fs::path& path, const LintOptions& options) {
  GRASPKIT_TRY(Linted linted, LintWithSource(path, options));
  return std::move(linted.result);
}

void DescribeLint(const LintResult& result, Report& report) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Finding& f : result.findings) {
    report.text() += ToText(f) + "\n";
    list.push_back(ToJson(f));
  }
  report.text() += fmt::format("{} samples, {} objects ({}): {} errors, {} warnings, {} fixable\n", result.samples,
                               result.objects, formats::FormatName(result.format), result.errors, result.warnings,
                               result.fixable);
  auto& figures = report.figures();
  figures["format"] = formats::FormatName(result.format);
  figures["samples"] = result.samples;
  figures["objects"] = result.objects;
  figures["errors"] = result.errors;
  figures["warnings"] = result.warnings;
  figures["fixable"] = result.fixable;
  figures["findings"] = list;
}

Result<FixResult> LintAndFix(const fs::path& path, const LintOptions& options, const FixOptions& fix, Report& report) {
  if (fix.out.empty()) return Fail("lint --fix needs an output path (--out)");
  GRASPKIT_TRY(Linted linted, LintWithSource(path, options));
  FixResult result;
  result.before = linted.result;

  formats::ReadOptions read;
  read.format = linted.result.format;
  read.voc_offset = options.voc_offset;
  read.lenient = true;  // what the reader rejects is dropped: listed below
  Report read_report;
  GRASPKIT_TRY(Dataset dataset, formats::Read(path, read, read_report));
  for (const Finding& f : linted.result.findings) {
    const std::string place = f.file + (f.where.empty() ? "" : ":" + f.where);
    if (f.message.rfind("the reader rejects this record", 0) == 0)
      result.changes.push_back(place + ": dropped (" + f.message + ")");
    else if (f.code == "xml-bom" || f.code == "xml-declaration")
      result.changes.push_back(place + ": rewritten without " + (f.code == "xml-bom" ? "the byte order mark" : "the XML declaration"));
  }
  RepairDataset(dataset, linted, options, result.changes);

  const formats::WriteOptions write = WriteOptionsFor(linted.result.format, fix.images, fix.overwrite, options.voc_offset);
  GRASPKIT_RETURN_IF_ERROR(formats::Write(dataset, fix.out, write, report));

  LintOptions again = options;
  again.format = linted.result.format;
  GRASPKIT_TRY(result.after, Lint(fix.out, again));
  return result;
}

}  // namespace graspkit::annotate
