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

// Samples parsed again when taken.
class RereadSource : public SampleSource {
 public:
  RereadSource(Format format, Dataset header, std::vector<std::string> image_paths,
               std::function<Result<Sample>(size_t)> reread)
      : reread_(std::move(reread)) {
    format_ = format;
    header_ = std::move(header);
    image_paths_ = std::move(image_paths);
  }

  Result<Sample> Take(size_t index) override {
    if (index >= image_paths_.size()) return Fail("no sample " + std::to_string(index));
    GRASPKIT_TRY(Sample sample, reread_(index));
    if (sample.image_path != image_paths_[index])
      return Fail("a label file changed while it was being read (its image is not the one first read: '" +
                  sample.image_path + "')");
    return sample;
  }

  bool streams() const override { return true; }

 private:
  std::function<Result<Sample>(size_t)> reread_;
};

}  // namespace

std::unique_ptr<SampleSource> MakeWholeSource(Format format, Dataset dataset) {
  return std::make_unique<WholeSource>(format, std::move(dataset));
}

std::unique_ptr<SampleSource> MakeRereadSource(Format format, Dataset header, std::vector<std::string> image_paths,
                                               std::function<Result<Sample>(size_t index)> reread) {
  return std::make_unique<RereadSource>(format, std::move(header), std::move(image_paths), std::move(reread));
}

Result<std::unique_ptr<SampleSource>> SampleSource::Open(const std::filesystem::path& path, const ReadOptions& options,
                                                         Report& report) {
  GRASPKIT_TRY(const FormatEntry* entry, ReaderFor(path, options));
  if (entry->open_source) return entry->open_source(path, options, report);
  GRASPKIT_TRY(Dataset dataset, entry->read(path, options, report));
  return MakeWholeSource(entry->format, std::move(dataset));
}

}  // namespace graspkit::formats
