// SPDX-License-Identifier: MIT
#include "formats/sample_sink.h"

#include <tbb/parallel_for.h>

#include "formats/write_support.h"

namespace graspkit::formats {

Dataset HeaderOf(const Dataset& dataset) {
  Dataset header;
  header.root = dataset.root;
  header.categories = dataset.categories;
  header.attributes = dataset.attributes;
  return header;
}

Result<std::vector<ImagePlacement>> WriteThroughSink(OpenSinkFn open, const Dataset& dataset,
                                                     const WriteTarget& target, const WriteOptions& options,
                                                     Report& report, NamesFn name_samples) {
  std::vector<std::string> paths;
  paths.reserve(dataset.samples.size());
  for (const Sample& s : dataset.samples) paths.push_back(s.image_path);
  GRASPKIT_TRY(const std::vector<std::string> names,
               (name_samples ? name_samples : static_cast<NamesFn>(OutputNames))(paths, options.six_digit_names, target.target));
  const size_t n = dataset.samples.size();
  GRASPKIT_TRY(std::unique_ptr<SampleSink> sink, open(dataset, n, target, options));
  std::vector<Report> reports(n);
  std::vector<Result<std::optional<fs::path>>> added(n, std::nullopt);
  tbb::parallel_for(size_t{0}, n, [&](size_t i) { added[i] = sink->Add(i, dataset.samples[i], names[i], reports[i]); });
  std::vector<ImagePlacement> placements;
  for (size_t i = 0; i < n; ++i) {
    if (!added[i]) return tl::unexpected(added[i].error());
    report.Merge(reports[i]);
    if (*added[i]) placements.push_back({i, **added[i]});
  }
  GRASPKIT_RETURN_IF_ERROR(sink->Finish(report));
  return placements;
}

}  // namespace graspkit::formats
