// SPDX-License-Identifier: MIT
#include "augment/composite_run.h"

#include <algorithm>
#include <optional>

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "augment/composite_config.h"
#include "augment/jpeg_codec.h"
#include "augment/param_yaml.h"
#include "augment/scratch_folder.h"
#include "augment/synth_run.h"
#include "core/progress.h"
#include "core/files.h"
#include "core/image_codecs.h"
#include "formats/io.h"
#include "formats/merge.h"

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
  const int64_t made = run.only ? static_cast<int64_t>(run.only->size()) : run.count;
  dataset.samples.resize(static_cast<size_t>(made));
  std::vector<std::optional<Error>> errors(dataset.samples.size());
  tbb::enumerable_thread_specific<Report> reports;
  ProgressBar progress("images", made, run.progress);

  const ThreadLimit limit(run.threads);
  tbb::parallel_for(int64_t{0}, made, [&](int64_t position) {
    const int64_t i = run.only ? (*run.only)[static_cast<size_t>(position)] : position;
    Report& local = reports.local();
    std::string background;
    Result<Scene> scene = maker.Make(static_cast<uint64_t>(i), background, local);
    const std::string name = PaddedIndex(i, run.count);
    const std::string file = name + (jpeg ? ".jpg" : ".png");
    if (!scene) {
      errors[position] = scene.error();
      return;
    }
    std::optional<std::string> bytes = jpeg ? EncodeJpeg(scene->image, config.jpeg_quality) : std::nullopt;
    if (!bytes) {
      std::vector<uint8_t> encoded;
      if (!EncodeImage(jpeg ? ".jpg" : ".png", scene->image, encoded, encode_params)) {
        errors[position] = Error{"cannot encode image", (image_dir / file).string(), ""};
        return;
      }
      bytes.emplace(encoded.begin(), encoded.end());
    }
    nlohmann::ordered_json graph;
    graph["image"] = file;
    graph["background"] = background;
    graph["edge"] = EdgeModeName(config.edge);
    const nlohmann::ordered_json body = scene->graph.ToJson();
    for (const auto& [key, value] : body.items()) graph[key] = value;
    Status written = WriteFile(image_dir / file, *bytes);
    if (written) written = WriteFile(graph_dir / (name + ".json"), graph.dump(1) + "\n");
    if (!written) {
      errors[position] = written.error();
      return;
    }
    Sample& sample = dataset.samples[static_cast<size_t>(position)];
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
  report.figures()["images"] = made;
  report.figures()["objects"] = dataset.ObjectCount();
  report.figures()["edge"] = EdgeModeName(config.edge);
  return dataset;
}

Status CompositeOptions::Validate() const {
  if (count < 1) return Fail(fmt::format("count must be at least 1, got {}", count));
  if (threads < 0 || threads > 1024) return Fail(fmt::format("threads must be within [0, 1024], got {}", threads));
  if (background_cache_mb < 0) return Fail(fmt::format("background cache must be at least 0 MB, got {}", background_cache_mb));
  GRASPKIT_RETURN_IF_ERROR(shard.Validate());
  if (write.images == formats::ImageMode::kNone) return Fail("write.images = none: composite writes the images it makes");
  return {};
}

fs::path StackingPathFor(const fs::path& destination) { return formats::PathBeside(destination, ".stacking"); }

Status Composite(const fs::path& destination, const CompositeOptions& options, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  std::error_code ec;
  if (fs::exists(destination, ec) && options.write.overwrite == Overwrite::kNo)
    return Fail("the output exists (use --overwrite to replace it)", destination);

  CompositeConfig config;
  if (!options.config.empty()) {
    GRASPKIT_TRY(config, ReadCompositeConfig(options.config));
  }
  if (options.seed) config.seed = *options.seed;

  formats::ReadOptions read = options.read;
  GRASPKIT_TRY(const Dataset source, ReadCutoutSource(options.objects, read, report));
  CutoutOptions cut_options;  // the margin the edge blend reads, and bilinear sampling's pixel
  cut_options.margin_px = 2 + BlendMargin({config.edge, config.feather_px, config.blur_sigma_px});
  GRASPKIT_TRY(const std::vector<Cutout> cutouts, LoadCutouts(source, cut_options, report));
  GRASPKIT_TRY(const BackgroundSet backgrounds,
               BackgroundSet::Open(options.backgrounds, config, static_cast<size_t>(options.background_cache_mb) << 20));
  Result<SceneMaker> maker = SceneMaker::Create(cutouts, backgrounds, config);
  if (!maker) {
    Error e = maker.error();
    if (e.path.empty()) e.path = options.config.string();  // a configuration rule: name the file
    return Fail(std::move(e));
  }

  GRASPKIT_TRY(const fs::path scratch_path, ScratchPathBeside(destination, "composite"));
  const ScratchFolder scratch(scratch_path);
  GRASPKIT_TRY(AtomicOutput graphs, AtomicOutput::Create(StackingPathFor(destination), Overwrite::kYes));
  CompositeRun run{options.count, std::nullopt, options.threads, options.progress};
  std::vector<std::string> names;
  if (!options.shard.whole()) {
    // Keyed by the image names, which do not depend on the encoding.
    for (int64_t i = 0; i < options.count; ++i) names.push_back(PaddedIndex(i, options.count));
    run.only.emplace();
    for (size_t i : options.shard.Select(names)) run.only->push_back(static_cast<int64_t>(i));
  }
  Report make_report;
  GRASPKIT_TRY(Dataset output,
               MakeComposites(*maker, source.categories, run, scratch.path(), graphs.staging(), make_report));
  output.attributes = source.attributes;

  formats::WriteOptions write = options.write;
  write.format = options.to.value_or(*read.format);
  write.images = formats::ImageMode::kMove;  // the scratch folder's own files
  nlohmann::ordered_json effective;
  effective["command"] = "composite";
  effective["objects"] = options.objects.string();
  effective["backgrounds"] = options.backgrounds.string();
  effective["count"] = options.count;
  effective["threads"] = options.threads;
  effective["read"] = formats::ToJson(read);
  effective["write"] = formats::ToJson(write);
  YamlParamReader reader("effective");
  effective["composite"] = YamlToJson(*reader.Load(WriteCompositeConfig(config)));
  effective["counts"] = make_report.ToJson()["counts"];  // for graspkit report composite
  if (run.only) {
    std::vector<std::pair<size_t, std::string>> items;
    for (size_t k = 0; k < run.only->size(); ++k)
      items.emplace_back(static_cast<size_t>((*run.only)[k]), output.samples[k].image_path);
    effective["shard"] = formats::PartShardRecord(options.shard, effective, items, output);
    report.figures()["shard"] = options.shard.ToString();
    report.text() += fmt::format("shard {}: {} of the {} images\n", options.shard.ToString(), run.only->size(), options.count);
  }
  Report write_report;
  GRASPKIT_RETURN_IF_ERROR(formats::WriteWithConfig(output, destination, write, effective, write_report));
  GRASPKIT_RETURN_IF_ERROR(graphs.Commit());

  report.figures()["objects"] = options.objects.string();
  report.figures()["from"] = formats::FormatName(*read.format);
  report.figures()["backgrounds"] = backgrounds.size();
  report.figures()["seed"] = config.seed;
  report.Merge(make_report);
  report.Merge(write_report);
  report.text() += fmt::format("made {} composite images ({} objects, {} edges) with seed {}: {} ({}), stacking graphs in {}\n",
                               output.samples.size(), output.ObjectCount(), EdgeModeName(config.edge), config.seed,
                               destination.string(), formats::FormatName(write.format), StackingPathFor(destination).string());
  return {};
}

}  // namespace graspkit::augment
