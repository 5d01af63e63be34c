// SPDX-License-Identifier: MIT
#include "formats/sample_source.h"

#include "formats/registry.h"

namespace graspkit::formats {
namespace {

// A dataset read whole, its samples handed out.
class WholeSource : public SampleSource {
 public:
  WholeSource(Format format, Dataset dataset) {
    format_ = format;
    samples_ = std::move(dataset.samples);
    header_ = std::move(dataset);
    header_.samples.clear();
    image_paths_.reserve(samples_.size());
    for (const Sample& s : samples_) image_paths_.push_back(s.image_path);
  }

  Result<Sample> Take(size_t index) override {
    if (index >= samples_.size()) return Fail("no sample " + std::to_string(index));
    return std::exchange(samples_[index], Sample{});
  }

  bool streams() const override { return false; }

 private:
  std::vector<Sample> samples_;
};

}  // namespace

Result<std::unique_ptr<SampleSource>> SampleSource::Open(const std::filesystem::path& path, const ReadOptions& options,
                                                         Report& report) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Fail("no such file or folder", path);
  Format format;
  if (options.format) {
    format = *options.format;
  } else {
    GRASPKIT_TRY(format, Detect(path));
  }
  const FormatEntry* entry = FindFormat(format);
  if (!entry) return Fail(std::string("this build cannot read format '") + FormatName(format) + "'");
  if (entry->open_source) return entry->open_source(path, options, report);
  GRASPKIT_TRY(Dataset dataset, entry->read(path, options, report));
  return std::unique_ptr<SampleSource>(new WholeSource(format, std::move(dataset)));
}

}  // namespace graspkit::formats
