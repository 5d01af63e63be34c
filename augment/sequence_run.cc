// SPDX-License-Identifier: MIT
#include "augment/sequence_run.h"

#include <atomic>
#include <cmath>
#include <numbers>
#include <mutex>
#include <optional>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>

#include "augment/npy.h"
#include "augment/param_yaml.h"
#include "augment/synth_run.h"
#include "core/progress.h"
#include "core/angle_conventions.h"
#include "core/image_codecs.h"
#include "formats/io.h"

namespace graspkit::augment {

namespace {

// `v` to `digits` decimals; dividing by the power of ten (not multiplying by its inverse)
// gives the double that prints shortest.
double Rounded(double v, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(v * scale) / scale;
}

// A grasp as the evaluator's `prediction` metric reads it (x, y, angle_deg: clockwise,
// [-90, 90)), with the (sin 2a, cos 2a) encoding and the time beside.
nlohmann::ordered_json GraspJson(const Grasp& g, double t_s) {
  const auto [sin2, cos2] = EncodeGraspAngle(g.angle_rad);
  nlohmann::ordered_json j;
  j["x"] = Rounded(g.cx, 4);
  j["y"] = Rounded(g.cy, 4);
  j["angle_deg"] = Rounded(g.angle_rad * 180 / std::numbers::pi, 4);
  j["sin2"] = Rounded(sin2, 6);
  j["cos2"] = Rounded(cos2, 6);
  j["t_s"] = Rounded(t_s, 9);
  return j;
}

// Mask buffers of whole shards, reused: a fresh one would be zeroed and faulted in page
// by page for every shard, which cost as much as rendering the masks.
class BufferPool {
 public:
  explicit BufferPool(size_t bytes) : bytes_(bytes) {}
  std::shared_ptr<uint8_t[]> Take() {
    std::lock_guard lock(mutex_);
    if (free_.empty()) free_.emplace_back(new uint8_t[bytes_]);  // not zeroed: every byte is rendered
    std::unique_ptr<uint8_t[]> buffer = std::move(free_.back());
    free_.pop_back();
    return std::shared_ptr<uint8_t[]>(buffer.release(), [this](uint8_t* p) {
      std::lock_guard lock(mutex_);
      free_.emplace_back(p);
    });
  }

 private:
  size_t bytes_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<uint8_t[]>> free_;
};

struct PackedShard {
  int64_t index = 0;
  int64_t first = 0;  // global index of its first sample
  std::shared_ptr<uint8_t[]> masks;  // samples.size() * SampleBytes()
  std::vector<SequenceSample> samples;
  Report report;
};

std::string ShardName(int64_t shard) { return fmt::format("shard_{:05d}", shard); }

PackedShard MakeShard(const SequenceMaker& maker, int64_t shard, int64_t count, BufferPool& pool) {
  const int64_t size = maker.config().shard_size;
  PackedShard out;
  out.index = shard;
  out.first = shard * size;
  const int64_t n = std::min(size, count - out.first);
  const size_t bytes = maker.SampleBytes();
  out.masks = pool.Take();
  out.samples.resize(static_cast<size_t>(n));
  std::vector<Report> reports(static_cast<size_t>(n));
  tbb::parallel_for(int64_t{0}, n, [&](int64_t i) {
    out.samples[i] = maker.Make(static_cast<uint64_t>(out.first + i), out.masks.get() + i * bytes, reports[i]);
  });
  for (const Report& r : reports) out.report.Merge(r);
  return out;
}

Status WritePngs(const SequenceConfig& config, const PackedShard& shard, int64_t count, const fs::path& dir) {
  const double gain = 255.0 / config.objects.hi;  // ids spread over the grey levels
  const size_t frame_bytes = static_cast<size_t>(config.size.area());
  for (size_t i = 0; i < shard.samples.size(); ++i) {
    for (int t = 0; t < config.frames; ++t) {
      const cv::Mat frame(config.size, CV_8U, shard.masks.get() + (i * config.frames + t) * frame_bytes);
      const fs::path path = dir / fmt::format("{}_f{}.png", PaddedIndex(shard.first + static_cast<int64_t>(i), count), t);
      if (!WriteImage(path.string(), frame * gain)) return Fail("cannot write image", path);
    }
  }
  return {};
}

Status WriteShard(const SequenceConfig& config, const PackedShard& shard, int64_t count, const fs::path& dir) {
  const std::string name = ShardName(shard.index);
  const std::vector<int64_t> shape = {static_cast<int64_t>(shard.samples.size()), config.frames, config.size.height,
                                      config.size.width};
  GRASPKIT_RETURN_IF_ERROR(WriteNpy(dir / (name + ".npy"), shape, shard.masks.get()));
  const auto labels = ShardLabels(config, shard.samples, shard.first, count, name + ".npy");
  GRASPKIT_RETURN_IF_ERROR(WriteFile(dir / (name + ".json"), labels.dump() + "\n"));
  if (config.png) GRASPKIT_RETURN_IF_ERROR(WritePngs(config, shard, count, dir / "png"));
  return {};
}

}  // namespace

nlohmann::ordered_json ShardLabels(const SequenceConfig& config, const std::vector<SequenceSample>& samples, int64_t first,
                                   int64_t count, const std::string& masks) {
  nlohmann::ordered_json j;
  j["masks"] = masks;
  j["frames"] = config.frames;
  j["horizon"] = config.horizon;
  j["interval_frames"] = config.interval;
  j["future_interval_frames"] = config.FutureInterval();
  j["fps"] = config.fps;
  j["width"] = config.size.width;
  j["height"] = config.size.height;
  j["px_per_cm"] = config.platform.px_per_cm;
  j["platform"] = PlatformName(config.platform.kind);
  j["samples"] = nlohmann::ordered_json::array();
  const bool several = config.objects.hi > 1;
  for (size_t i = 0; i < samples.size(); ++i) {
    const std::string name = PaddedIndex(first + static_cast<int64_t>(i), count);
    for (const SequenceObject& object : samples[i].objects) {
      // The evaluator's keys first (id, class, steps); the rest it ignores.
      nlohmann::ordered_json o;
      o["id"] = several ? fmt::format("{}#{}", name, object.id) : name;
      o["class"] = object.class_name;
      o["steps"] = nlohmann::ordered_json::array();
      for (int k = 1; k <= static_cast<int>(object.future.size()); ++k)
        o["steps"].push_back(GraspJson(object.future[k - 1], config.StepTime(k)));
      o["sample"] = name;
      o["index"] = i;
      o["object"] = object.id;
      o["source"] = object.source;
      o["frames"] = nlohmann::ordered_json::array();
      for (int t = 0; t < static_cast<int>(object.frames.size()); ++t)
        o["frames"].push_back(GraspJson(object.frames[t], config.FrameTime(t)));
      j["samples"].push_back(std::move(o));
    }
  }
  return j;
}

Status WriteSequences(const SequenceMaker& maker, const SequenceRun& run, const fs::path& out, Report& report) {
  if (run.count < 1) return Fail(fmt::format("count must be at least 1, got {}", run.count));
  if (run.threads < 0) return Fail(fmt::format("threads must be 0 (every core) or more, got {}", run.threads));
  const SequenceConfig& config = maker.config();
  GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(out, run.overwrite));
  GRASPKIT_RETURN_IF_ERROR(output.MakeDirectory());
  const fs::path dir = output.staging();
  if (config.png) {
    std::error_code ec;
    fs::create_directories(dir / "png", ec);
    if (ec) return Fail("cannot create folder: " + ec.message(), dir / "png");
  }

  const int64_t shards = (run.count + config.shard_size - 1) / config.shard_size;
  const int64_t packs = run.only ? static_cast<int64_t>(run.only->size()) : shards;
  int64_t samples = 0;
  for (int64_t k = 0; k < packs; ++k) {
    const int64_t pack = run.only ? (*run.only)[static_cast<size_t>(k)] : k;
    samples += std::min<int64_t>(config.shard_size, run.count - pack * config.shard_size);
  }
  const ThreadLimit limit(run.threads);
  ProgressBar progress("samples", samples, run.progress);
  BufferPool pool(static_cast<size_t>(std::min<int64_t>(config.shard_size, run.count)) * maker.SampleBytes());
  std::optional<Error> failure;
  std::atomic<bool> failed{false};
  int64_t next = 0;
  // At most two shards in flight: one being made while the one before is written.
  tbb::parallel_pipeline(
      2,
      tbb::make_filter<void, int64_t>(tbb::filter_mode::serial_in_order,
                                      [&](tbb::flow_control& fc) -> int64_t {
                                        if (next >= packs || failed) {
                                          fc.stop();
                                          return 0;
                                        }
                                        const int64_t k = next++;
                                        return run.only ? (*run.only)[static_cast<size_t>(k)] : k;
                                      }) &
          tbb::make_filter<int64_t, std::shared_ptr<PackedShard>>(
              tbb::filter_mode::parallel,
              [&](int64_t shard) { return std::make_shared<PackedShard>(MakeShard(maker, shard, run.count, pool)); }) &
          tbb::make_filter<std::shared_ptr<PackedShard>, void>(tbb::filter_mode::serial_in_order, [&](std::shared_ptr<PackedShard> shard) {
            if (failed) return;
            if (Status written = WriteShard(config, *shard, run.count, dir); !written) {
              failure = written.error();
              failed = true;
              return;
            }
            report.Merge(shard->report);
            progress.Tick(static_cast<int64_t>(shard->samples.size()));
          }));
  if (failure) return Fail(*failure);

  GRASPKIT_RETURN_IF_ERROR(output.Commit());
  report.figures()["output"] = out.string();
  report.figures()["samples"] = samples;
  report.figures()["shards"] = packs;
  report.figures()["platform"] = PlatformName(config.platform.kind);
  report.figures()["mask_shape"] = {config.frames, config.size.height, config.size.width};
  return {};
}

Status Sequences(const fs::path& destination, const SequenceOptions& options, Report& report) {
  SequenceConfig config;
  if (!options.config.empty()) {
    GRASPKIT_TRY(config, ReadSequenceConfig(options.config));
  }
  if (options.platform) config.platform.kind = *options.platform;
  if (options.frames) config.frames = *options.frames;
  if (options.horizon) config.horizon = *options.horizon;
  if (options.interval) config.interval = *options.interval;
  if (options.shard_size) config.shard_size = *options.shard_size;
  if (options.size) config.size = *options.size;
  if (options.seed) config.seed = *options.seed;
  if (options.png) config.png = *options.png;
  if (Status valid = config.Validate(); !valid) {
    Error e = valid.error();
    e.path = options.config.string();
    return Fail(std::move(e));
  }
  if (options.run.count < 1) return Fail(fmt::format("count must be at least 1, got {}", options.run.count));
  GRASPKIT_RETURN_IF_ERROR(options.shard.Validate());
  std::error_code ec;
  if (fs::exists(destination, ec) && options.run.overwrite == Overwrite::kNo)
    return Fail("the output exists (use --overwrite to replace it)", destination);

  formats::ReadOptions read = options.read;
  GRASPKIT_TRY(const Dataset source, ReadCutoutSource(options.objects, read, report));
  CutoutOptions cut_options;
  cut_options.margin_px = 0;
  cut_options.pixels = CutoutPixels::kMaskOnly;
  GRASPKIT_TRY(const std::vector<Cutout> cutouts, LoadCutouts(source, cut_options, report));
  GRASPKIT_TRY(const SequenceMaker maker, SequenceMaker::Create(cutouts, config));

  GRASPKIT_TRY(AtomicOutput config_output, AtomicOutput::Create(formats::ConfigPathFor(destination), Overwrite::kYes));
  nlohmann::ordered_json effective;
  effective["command"] = "sequences";
  effective["objects"] = options.objects.string();
  effective["read"] = formats::ToJson(read);
  effective["count"] = options.run.count;
  effective["threads"] = options.run.threads;
  YamlParamReader reader("effective");
  effective["sequences"] = YamlToJson(*reader.Load(WriteSequenceConfig(config)));
  SequenceRun run = options.run;
  if (!options.shard.whole()) {
    std::vector<std::string> names;
    for (int64_t n = 0; n * config.shard_size < run.count; ++n) names.push_back(ShardName(n));
    run.only.emplace();
    std::vector<std::pair<size_t, std::string>> items;
    for (size_t n : options.shard.Select(names)) {
      run.only->push_back(static_cast<int64_t>(n));
      items.emplace_back(n, names[n]);
    }
    nlohmann::ordered_json record = ShardRecord(options.shard, effective, items);
    record["merge"] = "files";  // each part holds whole files of the run's output
    effective["shard"] = std::move(record);
    report.figures()["shard"] = options.shard.ToString();
    report.text() += fmt::format("shard {}: {} of the {} packed shards\n", options.shard.ToString(), items.size(),
                                 names.size());
  }
  GRASPKIT_RETURN_IF_ERROR(WriteFile(config_output.staging(), effective.dump(2) + "\n"));
  Report run_report;
  GRASPKIT_RETURN_IF_ERROR(WriteSequences(maker, run, destination, run_report));
  GRASPKIT_RETURN_IF_ERROR(config_output.Commit());

  report.figures()["objects"] = options.objects.string();
  report.figures()["from"] = formats::FormatName(*read.format);
  report.figures()["seed"] = config.seed;
  report.Merge(run_report);
  report.text() += fmt::format("made {} {} sequences of {} frames at {}x{} px with {} future steps, seed {}: {}\n",
                               run_report.figures()["samples"].get<int64_t>(), PlatformName(config.platform.kind), config.frames, config.size.width,
                               config.size.height, config.horizon, config.seed, destination.string());
  return {};
}

}  // namespace graspkit::augment
