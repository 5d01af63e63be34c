// SPDX-License-Identifier: MIT
#include "augment/stream.h"

#include <atomic>
#include <filesystem>
#include <numeric>
#include <optional>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_pipeline.h>

#include "augment/jpeg_codec.h"
#include "core/files.h"
#include "core/image_codecs.h"

namespace graspkit::augment {

namespace {

struct ItemResult {
  size_t index = 0;
  std::vector<Sample> outputs;
  Report report;
  std::optional<Error> error;
};

Result<std::string> Encode(const cv::Mat& image, const std::string& path, int jpeg_quality) {
  std::string ext = LowerExtension(path);
  if (ext.empty()) ext = ".png";
  std::vector<int> params;
  if (ext == ".jpg" || ext == ".jpeg") {
    if (std::optional<std::string> jpeg = EncodeJpeg(image, jpeg_quality)) return std::move(*jpeg);
    params = {cv::IMWRITE_JPEG_QUALITY, jpeg_quality};
  }
  std::vector<uint8_t> bytes;
  try {
    if (!EncodeImage(ext, image, bytes, params)) return Fail("cannot encode the augmented image as " + ext, path);
  } catch (const cv::Exception& e) {
    return Fail("cannot encode the augmented image as " + ext + ": " + e.err, path);
  }
  return std::string(bytes.begin(), bytes.end());
}

Status Process(const Pipeline& pipeline, const Sample& sample, const std::vector<std::string>& copy_paths,
               const StreamIo& io, bool preview, ItemResult& result) {
  const PipelineConfig& config = pipeline.config();
  GRASPKIT_TRY(const std::string bytes, io.read(sample));
  if (config.keep_original) {
    GRASPKIT_RETURN_IF_ERROR(io.write(sample, bytes));
    result.outputs.push_back(sample);
  }
  if (config.copies == 0) return {};
  std::optional<cv::Mat> jpeg = DecodeJpeg(bytes);
  const cv::Mat image =
      jpeg ? std::move(*jpeg)
           : DecodeImage(cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data())),
                          cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    const std::string why = LastImageFailure();
    return Fail("cannot decode the image" + (why.empty() ? std::string() : ": " + why), sample.image_path);
  }
  if (image.depth() != CV_8U) return Fail("augment works on 8-bit images; this one has more bits per channel", sample.image_path);
  if ((sample.width && sample.width != image.cols) || (sample.height && sample.height != image.rows))
    return Fail(fmt::format("the labels are for a {}x{} image but the image is {}x{}", sample.width, sample.height,
                            image.cols, image.rows),
                sample.image_path);
  for (int copy = 1; copy <= config.copies; ++copy) {
    RandomStream rng(config.seed, sample.image_path, static_cast<uint64_t>(copy));
    Augmented augmented = pipeline.Apply(image, sample.objects, rng, result.report);
    Sample out = sample;
    out.image_path = copy_paths[copy - 1];
    out.width = augmented.image.cols;
    out.height = augmented.image.rows;
    out.channels = augmented.image.channels();
    out.objects = std::move(augmented.objects);
    out.embedded_image.clear();  // the augmented pixels are in the written file
    out.source_id.reset();       // the copy is a new image
    GRASPKIT_TRY(const std::string encoded, Encode(augmented.image, out.image_path, config.jpeg_quality));
    GRASPKIT_RETURN_IF_ERROR(io.write(out, encoded));
    if (preview && copy == 1 && io.preview) GRASPKIT_RETURN_IF_ERROR(io.preview(image, sample, augmented.image, out));
    result.outputs.push_back(std::move(out));
  }
  return {};
}

}  // namespace

Status StreamOptions::Validate() const {
  if (threads < 0 || threads > 1024) return Fail(fmt::format("threads must be within [0, 1024], got {}", threads));
  if (preview < 0) return Fail(fmt::format("preview must be at least 0, got {}", preview));
  return {};
}

size_t OutputsPerInput(const PipelineConfig& config) {
  return (config.keep_original ? 1 : 0) + static_cast<size_t>(config.copies);
}

std::vector<std::vector<std::string>> CopyPaths(std::span<const std::string> image_paths, int copies) {
  std::set<std::string> taken;
  for (const std::string& p : image_paths) taken.insert(std::filesystem::path(p).stem().string());
  std::vector<size_t> order(image_paths.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return image_paths[a] < image_paths[b]; });
  std::vector<std::vector<std::string>> paths(image_paths.size());
  for (size_t i : order) {
    const std::filesystem::path path(image_paths[i]);
    for (int copy = 1; copy <= copies; ++copy) {
      std::string stem = path.stem().string() + "_aug" + std::to_string(copy);
      for (int n = 2; taken.count(stem); ++n) stem = path.stem().string() + "_aug" + std::to_string(copy) + "_" + std::to_string(n);
      taken.insert(stem);
      const std::string name = stem + path.extension().string();
      paths[i].push_back(path.has_parent_path() ? (path.parent_path() / name).generic_string() : name);
    }
  }
  return paths;
}

std::vector<std::string> OutputImagePaths(std::span<const std::string> image_paths, const PipelineConfig& config) {
  const std::vector<std::vector<std::string>> copies = CopyPaths(image_paths, config.copies);
  std::vector<std::string> paths;
  paths.reserve(image_paths.size() * OutputsPerInput(config));
  for (size_t i = 0; i < image_paths.size(); ++i) {
    if (config.keep_original) paths.push_back(image_paths[i]);
    paths.insert(paths.end(), copies[i].begin(), copies[i].end());
  }
  return paths;
}

Status AugmentStream(const Pipeline& pipeline, const SampleFlow& flow, const StreamIo& io, const StreamOptions& options,
                     Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));

  const size_t count = flow.inputs ? flow.inputs->size() : flow.image_paths.size();
  const size_t per_input = OutputsPerInput(pipeline.config());
  const std::vector<std::vector<std::string>> copy_paths = CopyPaths(flow.image_paths, pipeline.config().copies);
  std::optional<Error> first_error;
  std::atomic<bool> stop{false};
  size_t next = 0, done = 0;
  int64_t skipped = 0;
  auto run = [&](size_t position, ItemResult& result) -> Status {
    const size_t i = flow.inputs ? (*flow.inputs)[position] : position;
    GRASPKIT_TRY(const Sample sample, flow.take(i));
    const bool preview = position < static_cast<size_t>(options.preview);
    GRASPKIT_RETURN_IF_ERROR(Process(pipeline, sample, copy_paths[i], io, preview, result));
    for (size_t k = 0; k < result.outputs.size(); ++k)
      GRASPKIT_RETURN_IF_ERROR(flow.put(i * per_input + k, std::move(result.outputs[k])));
    result.outputs.clear();
    return {};
  };
  tbb::parallel_pipeline(
      static_cast<size_t>(2 * threads),
      tbb::make_filter<void, size_t>(tbb::filter_mode::serial_in_order,
                                     [&](tbb::flow_control& flow_control) -> size_t {
                                       if (next >= count || stop) {
                                         flow_control.stop();
                                         return 0;
                                       }
                                       return next++;
                                     }) &
          tbb::make_filter<size_t, std::shared_ptr<ItemResult>>(
              tbb::filter_mode::parallel,
              [&](size_t i) {
                auto result = std::make_shared<ItemResult>();
                result->index = i;
                if (stop) return result;
                if (Status status = run(i, *result); !status) result->error = status.error();
                return result;
              }) &
          tbb::make_filter<std::shared_ptr<ItemResult>, void>(
              tbb::filter_mode::serial_in_order, [&](const std::shared_ptr<ItemResult>& result) {
                if (stop) return;
                if (result->error) {
                  if (!options.lenient) {
                    first_error = result->error;
                    stop = true;
                    return;
                  }
                  report.Warn("skipped: " + result->error->ToString());
                  ++skipped;
                } else {
                  report.Merge(result->report);
                }
                if (io.progress) io.progress(++done, count);
              }));
  if (first_error) return Fail(*first_error);
  if (skipped) report.Count("images skipped (could not be augmented)", skipped);
  return {};
}

Result<std::vector<Sample>> AugmentSamples(const Pipeline& pipeline, std::vector<Sample> samples, const StreamIo& io,
                                           const StreamOptions& options, Report& report) {
  std::vector<std::string> image_paths;
  for (const Sample& s : samples) image_paths.push_back(s.image_path);
  SampleFlow flow;
  flow.image_paths = image_paths;
  std::vector<std::optional<Sample>> outputs(samples.size() * OutputsPerInput(pipeline.config()));
  flow.take = [&](size_t i) -> Result<Sample> { return std::exchange(samples[i], Sample{}); };
  flow.put = [&](size_t o, Sample sample) -> Status {
    outputs[o] = std::move(sample);
    return {};
  };
  GRASPKIT_RETURN_IF_ERROR(AugmentStream(pipeline, flow, io, options, report));
  std::vector<Sample> kept;
  for (std::optional<Sample>& s : outputs)
    if (s) kept.push_back(std::move(*s));
  return kept;
}

}  // namespace graspkit::augment
