// SPDX-License-Identifier: MIT
#include "augment/composite_run.h"

#include <algorithm>
#include <optional>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "augment/synth_run.h"
#include "core/files.h"

namespace graspkit::augment {

Result<Dataset> MakeComposites(const SceneMaker& maker, const std::vector<Category>& categories, const CompositeRun& run,
                               const std::filesystem::path& image_dir, const std::filesystem::path& graph_dir,
                               Report& report) {
  if (run.count < 1) return Fail(fmt::format("count must be at least 1, got {}", run.count));
  if (run.threads < 0) return Fail(fmt::format("threads must be 0 (every core) or more, got {}", run.threads));
  std::error_code ec;
  fs::create_directories(image_dir, ec);
  fs::create_directories(graph_dir, ec);
  if (ec) return Fail("cannot create folder: " + ec.message(), image_dir);

  const CompositeConfig& config = maker.config();
  const bool jpeg = config.encoding == ImageEncoding::kJpeg;
  const std::vector<int> encode_params =
      jpeg ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, config.jpeg_quality} : std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 1};

  Dataset dataset;
  dataset.root = image_dir;
  dataset.categories = categories;
  dataset.samples.resize(static_cast<size_t>(run.count));
  std::vector<std::optional<Error>> errors(dataset.samples.size());
  tbb::enumerable_thread_specific<Report> reports;
  ProgressBar progress("images", run.count, run.progress);

  const ThreadLimit limit(run.threads);
  tbb::parallel_for(int64_t{0}, run.count, [&](int64_t i) {
    Report& local = reports.local();
    std::string background;
    Result<Scene> scene = maker.Make(static_cast<uint64_t>(i), background, local);
    const std::string name = PaddedIndex(i, run.count);
    const std::string file = name + (jpeg ? ".jpg" : ".png");
    if (!scene) {
      errors[i] = scene.error();
      return;
    }
    std::vector<uint8_t> bytes;
    if (!cv::imencode(jpeg ? ".jpg" : ".png", scene->image, bytes, encode_params)) {
      errors[i] = Error{"cannot encode image", (image_dir / file).string(), ""};
      return;
    }
    nlohmann::ordered_json graph;
    graph["image"] = file;
    graph["background"] = background;
    graph["edge"] = EdgeModeName(config.edge);
    const nlohmann::ordered_json body = scene->graph.ToJson();
    for (const auto& [key, value] : body.items()) graph[key] = value;
    Status written = WriteFile(image_dir / file, std::string(bytes.begin(), bytes.end()));
    if (written) written = WriteFile(graph_dir / (name + ".json"), graph.dump(1) + "\n");
    if (!written) {
      errors[i] = written.error();
      return;
    }
    Sample& sample = dataset.samples[static_cast<size_t>(i)];
    sample.image_path = file;
    sample.width = scene->image.cols;
    sample.height = scene->image.rows;
    sample.channels = 3;
    sample.objects = std::move(scene->objects);
    progress.Tick();
  });
  for (const auto& error : errors)
    if (error) return Fail(*error);
  for (const Report& local : reports) report.Merge(local);
  report.figures()["images"] = run.count;
  report.figures()["objects"] = dataset.ObjectCount();
  report.figures()["edge"] = EdgeModeName(config.edge);
  return dataset;
}

}  // namespace graspkit::augment
