// SPDX-License-Identifier: MIT
// webdataset shards (formats/webdataset.h): one .tar file read as `convert` reads it (tar
// headers, pax records, member grouping, the sample JSON). Choice bit 0: lenient; bit 1:
// through the sample source (augment's reader), every sample taken.
#include "core/report.h"
#include "formats/sample_source.h"
#include "formats/webdataset.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto in = graspkit::fuzz::Split(data, size);
  const std::filesystem::path file = graspkit::fuzz::WriteInput(in.bytes, "shard.tar");
  graspkit::formats::ReadOptions options;
  options.format = graspkit::formats::Format::kWebDataset;
  options.lenient = in.choice & 1;
  graspkit::Report report;
  if (in.choice & 2) {
    auto source = graspkit::formats::OpenWebDatasetSource(file, options, report);
    if (source)
      for (size_t i = 0; i < (*source)->size(); ++i) (void)(*source)->Take(i);
  } else {
    (void)graspkit::formats::ReadWebDataset(file, options, report);
  }
  return 0;
}
