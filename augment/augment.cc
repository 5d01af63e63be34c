// SPDX-License-Identifier: MIT
#include "augment/augment.h"

#include <atomic>

#include <fmt/format.h>

#include "augment/config.h"
#include "augment/preview.h"
#include "augment/scratch_folder.h"
#include "core/files.h"
#include "core/image_codecs.h"
#include "formats/io.h"
#include "formats/merge.h"
#include "formats/sample_source.h"
#include "formats/stream_writer.h"

namespace graspkit::augment {

Status AugmentOptions::Validate() const {
  if (config.empty()) return Fail("config: a pipeline configuration file is needed");
  if (copies && (*copies < 0 || *copies > 10000)) return Fail(fmt::format("copies must be within [0, 10000], got {}", *copies));
  if (threads < 0 || threads > 1024) return Fail(fmt::format("threads must be within [0, 1024], got {}", threads));
  if (preview < 0) return Fail(fmt::format("preview must be at least 0, got {}", preview));
  GRASPKIT_RETURN_IF_ERROR(shard.Validate());
  if (write.images == formats::ImageMode::kNone) return Fail("write.images = none: augment writes the images it makes");
  return {};
}

fs::path PreviewPathFor(const fs::path& destination) { return formats::PathBeside(destination, ".preview"); }

Status Augment(const fs::path& source, const fs::path& destination, const AugmentOptions& options, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  std::error_code ec;
  if (fs::exists(destination, ec) && options.write.overwrite == Overwrite::kNo)
    return Fail("the output exists (use --overwrite to replace it)", destination);
  if (fs::exists(destination, ec) && fs::equivalent(source, destination, ec))
    return Fail("the output is the input (write to another path)", destination);

  GRASPKIT_TRY(PipelineConfig config, ReadConfig(options.config));
  if (options.seed) config.seed = *options.seed;
  if (options.copies) config.copies = *options.copies;
  Result<Pipeline> created = Pipeline::Create(std::move(config));
  if (!created) {
    Error e = created.error();
    e.path = options.config.string();  // an override broke a rule: name the file it changes
    return Fail(std::move(e));
  }
  const Pipeline& pipeline = *created;

  formats::ReadOptions read = options.read;
  if (!read.format) {
    GRASPKIT_TRY(read.format, formats::Detect(source));
  }
  Report read_report;
  GRASPKIT_TRY(std::unique_ptr<formats::SampleSource> input, formats::SampleSource::Open(source, read, read_report));
  report.Merge(read_report);

  GRASPKIT_TRY(const fs::path scratch_path, ScratchPathBeside(destination, "augment"));
  const ScratchFolder scratch(scratch_path);
  fs::create_directories(scratch.path(), ec);
  if (ec) return Fail("cannot create a temporary folder: " + ec.message(), scratch.path());
  std::optional<AtomicOutput> previews;
  if (options.preview > 0) {
    GRASPKIT_TRY(AtomicOutput out, AtomicOutput::Create(PreviewPathFor(destination), Overwrite::kYes));
    GRASPKIT_RETURN_IF_ERROR(out.MakeDirectory());
    previews.emplace(std::move(out));
  }

  formats::WriteOptions write = options.write;
  write.format = options.to.value_or(*read.format);
  write.images = formats::ImageMode::kMove;  // the scratch folder's own files
  nlohmann::ordered_json effective;
  effective["command"] = "augment";
  effective["source"] = source.string();
  effective["read"] = formats::ToJson(read);
  effective["write"] = formats::ToJson(write);
  effective["threads"] = options.threads;
  effective["pipeline"] = ConfigJson(pipeline.config());
  Dataset header = input->header();
  header.root = scratch.path();
  const std::vector<size_t> inputs = options.shard.Select(input->image_paths());
  const std::vector<std::string> output_paths = OutputImagePaths(input->image_paths(), pipeline.config());
  if (!options.shard.whole()) {
    const size_t per_input = OutputsPerInput(pipeline.config());
    std::vector<std::pair<size_t, std::string>> items;
    for (size_t i : inputs)
      for (size_t o = i * per_input; o < (i + 1) * per_input; ++o) items.emplace_back(o, output_paths[o]);
    effective["shard"] = formats::PartShardRecord(options.shard, effective, items, header);
  }
  // Labels go to the output as each image is done (formats/stream_writer.h).
  GRASPKIT_TRY(std::unique_ptr<formats::StreamWriter> output,
               formats::StreamWriter::Open(header, output_paths, destination, write, effective));

  const fs::path input_root = input->header().root;
  StreamIo io;
  io.read = [&](const Sample& sample) -> Result<std::string> {
    const fs::path path = input_root / sample.image_path;
    std::error_code missing;
    if (!fs::is_regular_file(path, missing) && !sample.embedded_image.empty()) return sample.embedded_image;
    return ReadFile(path);
  };
  io.write = [&](const Sample& out, const std::string& bytes) { return WriteFile(scratch.path() / out.image_path, bytes); };
  io.preview = [&](const cv::Mat& before, const Sample& in, const cv::Mat& after, const Sample& out) -> Status {
    const fs::path path = previews->staging() / (fs::path(out.image_path).stem().string() + ".jpg");
    std::vector<uint8_t> bytes;
    EncodeImage(".jpg", DrawPreview(before, in, after, out), bytes, {cv::IMWRITE_JPEG_QUALITY, 90});
    return WriteFile(path, std::string(bytes.begin(), bytes.end()));
  };
  io.progress = options.progress;
  std::atomic<int64_t> objects_read{0}, samples_out{0}, objects_out{0};
  SampleFlow flow;
  flow.image_paths = input->image_paths();
  if (!options.shard.whole()) flow.inputs = inputs;
  flow.take = [&](size_t i) -> Result<Sample> {
    GRASPKIT_TRY(Sample sample, input->Take(i));
    objects_read += static_cast<int64_t>(sample.objects.size());
    return sample;
  };
  flow.put = [&](size_t o, Sample sample) -> Status {
    samples_out += 1;
    objects_out += static_cast<int64_t>(sample.objects.size());
    return output->Add(o, std::move(sample));
  };
  const StreamOptions stream{options.threads, read.lenient, options.preview};
  Report augment_report;
  GRASPKIT_RETURN_IF_ERROR(AugmentStream(pipeline, flow, io, stream, augment_report));
  output->RecordInConfig("counts", augment_report.ToJson()["counts"]);  // for graspkit report augment
  Report write_report;
  GRASPKIT_RETURN_IF_ERROR(output->Finish(write_report));
  if (previews) GRASPKIT_RETURN_IF_ERROR(previews->Commit());

  const PipelineConfig& used = pipeline.config();
  report.figures()["source"] = source.string();
  report.figures()["from"] = formats::FormatName(*read.format);
  report.figures()["images_read"] = inputs.size();
  if (!options.shard.whole()) report.figures()["shard"] = options.shard.ToString();
  report.figures()["objects_read"] = objects_read.load();
  report.figures()["labels_streamed"] = output->streams() && input->streams();
  report.figures()["seed"] = used.seed;
  report.figures()["copies"] = used.copies;
  report.figures()["keep_original"] = used.keep_original;
  report.Merge(augment_report);
  report.Merge(write_report);
  if (!options.shard.whole())
    report.text() += fmt::format("shard {}: {} of the {} images\n", options.shard.ToString(), inputs.size(), input->size());
  report.text() += fmt::format("augmented {} images into {} ({} objects) with seed {}: {} ({})\n", inputs.size(),
                               samples_out.load(), objects_out.load(), used.seed, destination.string(),
                               formats::FormatName(write.format));
  if (previews) report.text() += fmt::format("previews: {}\n", PreviewPathFor(destination).string());
  return {};
}

}  // namespace graspkit::augment
