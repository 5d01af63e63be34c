// SPDX-License-Identifier: MIT
#include "augment/augment.h"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "augment/config.h"
#include "augment/preview.h"
#include "augment/scratch_folder.h"
#include "core/files.h"
#include "formats/io.h"

namespace graspkit::augment {

Status AugmentOptions::Validate() const {
  if (config.empty()) return Fail("config: a pipeline configuration file is needed");
  if (copies && (*copies < 0 || *copies > 10000)) return Fail(fmt::format("copies must be within [0, 10000], got {}", *copies));
  if (threads < 0 || threads > 1024) return Fail(fmt::format("threads must be within [0, 1024], got {}", threads));
  if (preview < 0) return Fail(fmt::format("preview must be at least 0, got {}", preview));
  if (write.images == formats::ImageMode::kNone) return Fail("write.images = none: augment writes the images it makes");
  return {};
}

fs::path PreviewPathFor(const fs::path& destination) {
  fs::path name = destination.filename();
  if (name.empty()) name = destination.parent_path().filename();
  return destination.parent_path() / (name.string() + ".preview");
}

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
  GRASPKIT_TRY(Dataset input, formats::Read(source, read, read_report));
  const size_t images_read = input.samples.size();
  const size_t objects_read = input.ObjectCount();
  report.Merge(read_report);

  const ScratchFolder scratch(ScratchPathFor(destination, "augment"));
  fs::create_directories(scratch.path(), ec);
  if (ec) return Fail("cannot create a temporary folder: " + ec.message(), scratch.path());
  std::optional<AtomicOutput> previews;
  if (options.preview > 0) {
    GRASPKIT_TRY(AtomicOutput out, AtomicOutput::Create(PreviewPathFor(destination), Overwrite::kYes));
    GRASPKIT_RETURN_IF_ERROR(out.MakeDirectory());
    previews.emplace(std::move(out));
  }

  const fs::path input_root = input.root;
  StreamIo io;
  io.read = [&](const Sample& sample) -> Result<std::string> {
    const fs::path path = input_root / sample.image_path;
    if (!fs::is_regular_file(path, ec) && !sample.embedded_image.empty()) return sample.embedded_image;
    return ReadFile(path);
  };
  io.write = [&](const Sample& output, const std::string& bytes) { return WriteFile(scratch.path() / output.image_path, bytes); };
  io.preview = [&](const cv::Mat& before, const Sample& in, const cv::Mat& after, const Sample& out) -> Status {
    const fs::path path = previews->staging() / (fs::path(out.image_path).stem().string() + ".jpg");
    std::vector<uint8_t> bytes;
    cv::imencode(".jpg", DrawPreview(before, in, after, out), bytes, {cv::IMWRITE_JPEG_QUALITY, 90});
    return WriteFile(path, std::string(bytes.begin(), bytes.end()));
  };
  io.progress = options.progress;
  StreamOptions stream{options.threads, read.lenient, options.preview};
  Report augment_report;
  Dataset output;
  output.categories = input.categories;
  output.attributes = input.attributes;
  output.root = scratch.path();
  GRASPKIT_TRY(output.samples, AugmentSamples(pipeline, std::move(input.samples), io, stream, augment_report));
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
  Report write_report;
  GRASPKIT_RETURN_IF_ERROR(formats::WriteWithConfig(output, destination, write, effective, write_report));
  if (previews) GRASPKIT_RETURN_IF_ERROR(previews->Commit());

  const PipelineConfig& used = pipeline.config();
  report.figures()["source"] = source.string();
  report.figures()["from"] = formats::FormatName(*read.format);
  report.figures()["images_read"] = images_read;
  report.figures()["objects_read"] = objects_read;
  report.figures()["seed"] = used.seed;
  report.figures()["copies"] = used.copies;
  report.figures()["keep_original"] = used.keep_original;
  report.Merge(augment_report);
  report.Merge(write_report);
  report.text() += fmt::format("augmented {} images into {} ({} objects) with seed {}: {} ({})\n", images_read,
                               output.samples.size(), output.ObjectCount(), used.seed, destination.string(),
                               formats::FormatName(write.format));
  if (previews) report.text() += fmt::format("previews: {}\n", PreviewPathFor(destination).string());
  return {};
}

}  // namespace graspkit::augment
