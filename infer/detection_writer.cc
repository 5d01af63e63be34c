// SPDX-License-Identifier: MIT
#include "infer/detection_writer.h"

#include <fmt/format.h>

#include "formats/coco.h"
#include "formats/dota.h"
#include "formats/io.h"
#include "formats/voc_detections.h"

namespace graspkit::infer {
namespace fs = std::filesystem;
namespace {

// The CSV eval --metric latency reads; an image name with a comma or quote is quoted.
std::string TimingCsv(const std::vector<TimingRow>& rows) {
  std::string csv = "image,stage,milliseconds,class\n";
  for (const TimingRow& row : rows) {
    std::string image = row.image;
    if (image.find_first_of(",\"") != std::string::npos) {
      std::string quoted = "\"";
      for (char c : image) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
      image = quoted + "\"";
    }
    csv += fmt::format("{},{},{:.4f},{}\n", image, row.stage, row.milliseconds, row.class_name);
  }
  return csv;
}

}  // namespace

Status ValidateOutput(const DetectionOutput& output) {
  if (output.out.empty()) return Fail("no output given (--out)");
  std::error_code ec;
  for (const fs::path& p : {output.out, output.timings}) {
    if (!p.empty() && output.overwrite == Overwrite::kNo && fs::exists(p, ec)) {
      return Fail("exists; give --overwrite to replace it", p);
    }
  }
  if (output.to == "coco-results" || output.to == "dota-task1" || output.to == "voc-det") return {};
  auto format = formats::ParseFormat(output.to);
  if (!format) {
    return Fail(fmt::format("--to '{}': not coco-results, dota-task1, voc-det or a dataset format ({})", output.to,
                            format.error().message));
  }
  return {};
}

Result<std::unique_ptr<DetectionWriter>> DetectionWriter::Open(const DetectionOutput& output, const Dataset& images) {
  GRASPKIT_RETURN_IF_ERROR(ValidateOutput(output));
  std::unique_ptr<DetectionWriter> writer(new DetectionWriter());
  writer->output_ = output;
  if (output.to == "coco-results") {
    writer->image_ids_ = formats::CocoImageIds(images);
    GRASPKIT_TRY(AtomicOutput staged, AtomicOutput::Create(output.out, output.overwrite));
    writer->streamed_.emplace(std::move(staged));
    writer->file_ = std::fopen(writer->streamed_->staging().c_str(), "wb");
    if (!writer->file_) return Fail("cannot create the file", writer->streamed_->staging());
    writer->buffer_.push_back('[');
  }
  return writer;
}

DetectionWriter::~DetectionWriter() {
  if (file_) std::fclose(file_);
}

DetectionStream DetectionWriter::Stream(Report& report) {
  if (!file_) return {};
  streaming_ = true;
  return [this, &report](size_t index, const Sample& sample) -> Status {
    formats::AppendCocoResults(sample, image_ids_[index], buffer_, first_, report);
    if (buffer_.size() >= (1u << 20)) {
      if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
        return Fail("writing failed (disk full?)", streamed_->staging());
      }
      buffer_.clear();
    }
    return {};
  };
}

Status DetectionWriter::Finish(const InferRun& run, Report& report) {
  std::optional<AtomicOutput> timings;
  if (!output_.timings.empty()) {
    GRASPKIT_TRY(AtomicOutput staged, AtomicOutput::Create(output_.timings, output_.overwrite));
    timings.emplace(std::move(staged));
    GRASPKIT_RETURN_IF_ERROR(WriteFile(timings->staging(), TimingCsv(run.timings)));
  }
  // The configuration of the kinds formats::Write does not record (it does its own).
  std::optional<AtomicOutput> config;
  const bool dataset_kind = output_.to != "coco-results" && output_.to != "dota-task1" && output_.to != "voc-det";
  if (!output_.config.is_null() && !dataset_kind) {
    GRASPKIT_TRY(AtomicOutput staged, AtomicOutput::Create(formats::ConfigPathFor(output_.out), Overwrite::kYes));
    config.emplace(std::move(staged));
    GRASPKIT_RETURN_IF_ERROR(WriteFile(config->staging(), output_.config.dump(2) + "\n"));
  }
  if (file_) {
    if (!streaming_) {
      for (size_t i = 0; i < run.detections.samples.size(); ++i) {
        formats::AppendCocoResults(run.detections.samples[i], image_ids_[i], buffer_, first_, report);
      }
    }
    buffer_ += "]\n";
    const bool written = std::fwrite(buffer_.data(), 1, buffer_.size(), file_) == buffer_.size();
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!written || !closed) return Fail("writing failed (disk full?)", streamed_->staging());
    GRASPKIT_RETURN_IF_ERROR(streamed_->Commit());
  } else if (output_.to == "dota-task1" || output_.to == "voc-det") {
    GRASPKIT_TRY(AtomicOutput out, AtomicOutput::Create(output_.out, output_.overwrite));
    GRASPKIT_RETURN_IF_ERROR(out.MakeDirectory());
    GRASPKIT_RETURN_IF_ERROR(output_.to == "voc-det"
                                 ? formats::WriteVocDetections(run.detections, out.staging(),
                                                               formats::VocOffset::kOneBased, report)
                                 : formats::WriteDotaTask1(run.detections, out.staging(), report));
    GRASPKIT_RETURN_IF_ERROR(out.Commit());
  } else {
    formats::WriteOptions write;
    GRASPKIT_TRY(write.format, formats::ParseFormat(output_.to));
    write.images = formats::ImageMode::kNone;
    write.overwrite = output_.overwrite;
    if (output_.config.is_null()) {
      GRASPKIT_RETURN_IF_ERROR(formats::Write(run.detections, output_.out, write, report));
    } else {
      nlohmann::ordered_json recorded = output_.config;
      recorded["write"] = formats::ToJson(write);
      GRASPKIT_RETURN_IF_ERROR(formats::WriteWithConfig(run.detections, output_.out, write, recorded, report));
    }
  }
  if (config) GRASPKIT_RETURN_IF_ERROR(config->Commit());
  if (timings) GRASPKIT_RETURN_IF_ERROR(timings->Commit());
  return {};
}

}  // namespace graspkit::infer
