// SPDX-License-Identifier: MIT
// LabelMe folders read for lint: one read and one formats::ParseLabelMe per file.
#include <tbb/parallel_for.h>

#include "annotate/lint_source_formats.h"
#include "core/files.h"
#include "formats/labelme.h"

namespace graspkit::annotate {

namespace fs = std::filesystem;

Result<LintSource> ReadLabelMeForLint(const fs::path& path) {
  LintSource source;
  source.format = formats::Format::kLabelMe;
  source.path = path;
  Dataset& dataset = source.dataset;
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    dataset.root = path;
    GRASPKIT_TRY(files, ListFiles(path, {".json"}));
    if (files.empty()) return Fail("no .json label files", path);
  } else {
    dataset.root = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    files = {path};
  }

  std::vector<Result<formats::ParsedLabelMe>> parsed(files.size(), Fail("not read"));
  std::vector<Report> reports(files.size());
  tbb::parallel_for(size_t{0}, files.size(), [&](size_t i) {
    Result<std::string> bytes = ReadFile(files[i]);
    // The image folder is given so that imageData and the image file are checked; in
    // lenient mode the label's own imageWidth/imageHeight are kept for lint to compare.
    parsed[i] = bytes ? formats::ParseLabelMe(*bytes, files[i].string(), files[i].parent_path(), /*lenient=*/true,
                                              reports[i])
                      : Result<formats::ParsedLabelMe>(tl::unexpected(bytes.error()));
  });

  for (size_t i = 0; i < files.size(); ++i) {
    if (!parsed[i]) {
      source.findings.push_back(RejectedByReader(parsed[i].error(), dataset.root));
      continue;
    }
    for (const Error& e : parsed[i]->skipped) source.findings.push_back(RejectedByReader(e, dataset.root));
    Sample sample = std::move(parsed[i]->sample);
    // Category ids in first-seen order, as the reader gives them.
    for (size_t k = 0; k < sample.objects.size(); ++k)
      sample.objects[k].category_id = dataset.AddCategory(parsed[i]->class_names[k]);
    std::vector<std::string> places = std::move(parsed[i]->wheres);
    source.label_file.push_back(ReportedPath(files[i], dataset.root));
    source.image_where.push_back("$.imagePath");
    source.object_where.push_back(std::move(places));
    dataset.samples.push_back(std::move(sample));
  }
  return source;
}

}  // namespace graspkit::annotate
