// SPDX-License-Identifier: MIT
#include "formats/stream_writer.h"

#include "formats/io.h"
#include "formats/sample_sink.h"
#include "formats/write_support.h"

namespace graspkit::formats {

Result<std::unique_ptr<StreamWriter>> StreamWriter::Open(const Dataset& header,
                                                         const std::vector<std::string>& image_paths,
                                                         const fs::path& out, const WriteOptions& options,
                                                         nlohmann::ordered_json config) {
  GRASPKIT_TRY(const FormatEntry* entry, EntryFor(options.format, "write"));
  std::error_code ec;
  if (options.overwrite == Overwrite::kNo && fs::exists(out, ec))
    return Fail("the output exists (use --overwrite to replace it)", out);
  std::unique_ptr<StreamWriter> writer(new StreamWriter());
  writer->out_ = out;
  writer->options_ = options;
  writer->config_ = std::move(config);
  writer->caps_ = entry->capabilities();
  if (!entry->open_sink) {
    writer->header_ = HeaderOf(header);
    writer->held_.resize(image_paths.size());
    return writer;
  }
  writer->header_ = PrepareHeader(header, writer->caps_, options.format, writer->report_);
  GRASPKIT_TRY(writer->names_, (entry->names ? entry->names : static_cast<NamesFn>(OutputNames))(image_paths, options.six_digit_names, out));
  GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(out, options.overwrite));
  writer->output_.emplace(std::move(output));
  GRASPKIT_TRY(writer->sink_, entry->open_sink(writer->header_, image_paths.size(),
                                               WriteTarget{writer->output_->staging(), out}, options));
  return writer;
}

StreamWriter::~StreamWriter() = default;

Status StreamWriter::Add(size_t index, Sample sample) {
  GRASPKIT_RETURN_IF_ERROR(CheckSplitName(sample, index));
  if (!sink_) {
    if (index >= held_.size()) return Fail("sample index " + std::to_string(index) + " beyond the image paths given");
    held_[index] = std::move(sample);
    return {};
  }
  if (index >= names_.size()) return Fail("sample index " + std::to_string(index) + " beyond the image paths given");
  const ImageMode images = options_.images;
  if (images != ImageMode::kNone) GRASPKIT_RETURN_IF_ERROR(CheckImageExists(ImageSource(header_.root, sample), sample));
  Report local;
  const Sample prepared = PrepareSample(sample, caps_, options_.format, local);
  GRASPKIT_TRY(const std::optional<fs::path> dest, sink_->Add(index, prepared, names_[index], local));
  if (dest && images != ImageMode::kNone) {
    // Asked before placing: a moved image is no longer at its source.
    const bool from_labels = ImageFromLabels(ImageSource(header_.root, prepared));
    GRASPKIT_RETURN_IF_ERROR(PlaceImage(ImageSource(header_.root, prepared), prepared, output_->staging() / *dest, images));
    CountPlacedImages(images, from_labels ? 0 : 1, from_labels ? 1 : 0, local);
  }
  samples_written_ += 1;
  objects_written_ += static_cast<int64_t>(prepared.objects.size());
  const std::lock_guard<std::mutex> lock(report_mutex_);
  report_.Merge(local);
  return {};
}

Status StreamWriter::Finish(Report& report) {
  if (!sink_) {
    Dataset dataset = std::move(header_);
    for (std::optional<Sample>& sample : held_)
      if (sample) dataset.samples.push_back(std::move(*sample));
    held_.clear();
    return WriteWithConfig(dataset, out_, options_, config_, report);
  }
  GRASPKIT_RETURN_IF_ERROR(sink_->Finish(report_));
  GRASPKIT_TRY(AtomicOutput config_output, AtomicOutput::Create(ConfigPathFor(out_), Overwrite::kYes));
  GRASPKIT_RETURN_IF_ERROR(WriteFile(config_output.staging(), config_.dump(2) + "\n"));
  GRASPKIT_RETURN_IF_ERROR(output_->Commit());
  GRASPKIT_RETURN_IF_ERROR(config_output.Commit());
  report.figures()["output"] = out_.string();
  report.figures()["to"] = FormatName(options_.format);
  report.figures()["samples_written"] = samples_written_.load();
  report.figures()["objects_written"] = objects_written_.load();
  report.Merge(report_);
  return {};
}

}  // namespace graspkit::formats
