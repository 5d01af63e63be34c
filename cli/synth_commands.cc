// SPDX-License-Identifier: MIT
// Commands of the augment library's synthesis: composite, sequences, videos.

#include <memory>
#include <optional>
#include <string>

#include "augment/composite_run.h"
#include "augment/sequence_run.h"
#include "augment/video_run.h"
#include "cli/cli_util.h"
#include "core/memory.h"
#include "cli/commands.h"
#include "cli/read_flags.h"
#include "formats/io.h"
#include "formats/read_support.h"

namespace graspkit::cli {
namespace {

constexpr const char* kCompositeFooter =
    "Each image: a background drawn from DIR, then 'objects' cutouts (from SRC's polygons or\n"
    "masks) pasted one after another, each turned about its centroid, scaled, mirrored,\n"
    "recoloured and placed in the background's region; later pastes lie on top. Every label\n"
    "is exactly the pixels its object was pasted on, reduced to what later objects leave\n"
    "visible; fully covered objects are dropped, those below min_visible_fraction dropped or\n"
    "marked occluded. The edge blend (hard, feather, blur, poisson) changes pixels only.\n\n"
    "Conventions: pixel coordinates in the continuous frame (origin at the top-left corner\n"
    "of the top-left pixel, x right, y down); rotations in degrees, clockwise on screen;\n"
    "scale = output pixels per source pixel.\n\n"
    "Writes DST atomically in the output format, each image's stacking graph (who lies on\n"
    "whom, visible fractions, a top-first pick order) to DST.stacking/<image>.json and the\n"
    "effective configuration (seed included) to DST.graspkit.json. Deterministic: image i\n"
    "draws from a stream seeded by (seed, i), the same bytes with any --threads.\n"
    "Configuration keys: docs/synthesis.md; a starting point: samples/synthesis/composite.yaml.";

constexpr const char* kSequencesFooter =
    "Each sample: 1..n objects (masks of SRC's polygons or masks) set on the platform at a\n"
    "random pose; a conveyor moves them at one velocity, a turntable turns them about its\n"
    "centre (their grasp angles turn with them). FRAMES masks are rendered INTERVAL camera\n"
    "frames apart (at fps, default 40), pixel value = object id (1, 2, ...), 0 = background;\n"
    "labels give each object's grasp at every input frame and at HORIZON future steps.\n\n"
    "Grasp label: the centroid of the object's mask, fingers closing across its major axis\n"
    "(second moments), angle as (sin 2a, cos 2a) with a clockwise on screen from +x; it moves\n"
    "rigidly with the object, so masks noise (noise: keys) never changes it. Coordinates in\n"
    "view pixels (origin top-left corner, y down); speeds in cm/s with px_per_cm.\n\n"
    "Writes DST/shard_<n>.npy (uint8 [samples, frames, height, width]) and shard_<n>.json\n"
    "(labels, docs/synthesis.md) atomically, DST/png/ with --png, and the effective\n"
    "configuration to DST.graspkit.json. Deterministic with any --threads.";


struct ReadFlags {
  std::string from, classes;
  std::string voc_offset = "one";
  bool lenient = false;

  void Add(CLI::App& command) {
    command.add_option("--from", from, "Format of SRC (detected when omitted)");
    command.add_option("--classes", classes, "Class list file, one name per line (fixes category ids)");
    command.add_option("--voc-offset", voc_offset, "VOC <bndbox> integers: one (1-based, default) or zero")
        ->check(CLI::IsMember({"one", "zero"}));
    command.add_flag("--lenient", lenient, "Skip bad records of SRC (counted) instead of stopping");
  }
  formats::ReadOptions Options() const {
    formats::ReadOptions read;
    if (!from.empty()) read.format = OrDie(formats::ParseFormat(from));
    if (!classes.empty()) read.class_names = OrDie(formats::ReadClassNames(classes));
    read.voc_offset = OrDie(formats::ParseVocOffset(voc_offset));
    read.lenient = lenient;
    return read;
  }
};

struct CompositeFlags {
  std::string objects, backgrounds, out, config, to, shard;
  int64_t count = 0;
  std::optional<uint64_t> seed;
  int threads = 0;
  int64_t cache_mb = 512;
  bool overwrite = false;
  ReadFlags read;
  TarFlags tar;
  OutputFlags output;
};

void RegisterComposite(CLI::App& app) {
  auto flags = std::make_shared<CompositeFlags>();
  CLI::App* command = app.add_subcommand(
      "composite", "Make composite scenes: labelled cutouts pasted, stacked and occluded, onto background photos");
  command->footer(kCompositeFooter);
  command->add_option("--objects", flags->objects, "Labelled photos to cut objects from (polygons or masks)")->required();
  command->add_option("--backgrounds", flags->backgrounds, "Folder of background images")->required();
  command->add_option("--count", flags->count, "Images to make")->required();
  command->add_option("--out", flags->out, "Output dataset")->required();
  command->add_option("--config", flags->config, "Composite configuration (YAML; see docs/synthesis.md)");
  command->add_option("--seed", flags->seed, "Seed of the random streams (replaces the configuration's seed)");
  command->add_option("--to", flags->to, "Output format (default: that of --objects): coco, labelme, voc, dota, webdataset, ...");
  AddTarFlags(*command, flags->tar);
  command->add_option("--threads", flags->threads, "Worker threads, 0 = all cores");
  command->add_option("--background-cache-mb", flags->cache_mb, "Decoded backgrounds kept in memory, MB (default 512)");
  command->add_flag("--overwrite", flags->overwrite, "Replace DST if it exists");
  flags->read.Add(*command);
  AddShardFlag(*command, flags->shard);
  AddOutputFlags(*command, flags->output);
  command->callback([flags] {
    augment::CompositeOptions options;
    options.objects = flags->objects;
    options.read = flags->read.Options();
    options.backgrounds = flags->backgrounds;
    options.config = flags->config;
    options.seed = flags->seed;
    options.count = flags->count;
    if (!flags->to.empty()) options.to = OrDie(formats::ParseFormat(flags->to));
    options.write.voc_offset = options.read.voc_offset;
    options.write.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    ApplyTarFlags(flags->tar, options.write);
    options.threads = flags->threads;
    options.progress = !flags->output.quiet;
    options.background_cache_mb = flags->cache_mb;
    options.shard = ShardFromFlag(flags->shard);
    KeepFreedMemory();
    Report report;
    OrDie(augment::Composite(flags->out, options, report));
    PrintReport(report, flags->output);
  });
}

// --platform conveyor | turntable (CLI11 checks the name); empty: the configuration's.
std::optional<augment::PlatformKind> PlatformFlag(const std::string& name) {
  if (name.empty()) return std::nullopt;
  return name == "conveyor" ? augment::PlatformKind::kConveyor : augment::PlatformKind::kTurntable;
}

struct SequenceFlags {
  std::string objects, out, config, platform, shard;
  int64_t count = 0;
  std::optional<int> frames, horizon, interval, size, shard_size;
  std::optional<uint64_t> seed;
  int threads = 0;
  bool png = false;
  bool overwrite = false;
  ReadFlags read;
  OutputFlags output;
};

void RegisterSequences(CLI::App& app) {
  auto flags = std::make_shared<SequenceFlags>();
  CLI::App* command = app.add_subcommand(
      "sequences", "Make mask sequences of objects moving on a conveyor or a turntable, labelled with future grasps");
  command->footer(kSequencesFooter);
  command->add_option("--objects", flags->objects, "Labelled objects (polygons or masks) in any format")->required();
  command->add_option("--platform", flags->platform, "conveyor or turntable (replaces the configuration's)")
      ->check(CLI::IsMember({"conveyor", "turntable"}));
  command->add_option("--count", flags->count, "Samples to make")->required();
  command->add_option("--out", flags->out, "Output folder of shards")->required();
  command->add_option("--config", flags->config, "Sequence configuration (YAML; see docs/synthesis.md)");
  command->add_option("--frames", flags->frames, "Input frames per sample (default 3)");
  command->add_option("--horizon", flags->horizon, "Future steps labelled (default 5)");
  command->add_option("--interval", flags->interval, "Camera frames between input frames (default 20, 0.5 s at 40 fps)");
  command->add_option("--size", flags->size, "Square view side in pixels (default 128; size: [w, h] in the configuration)");
  command->add_option("--shard-size", flags->shard_size, "Samples per shard (default 1000)");
  command->add_option("--seed", flags->seed, "Seed of the random streams (replaces the configuration's seed)");
  command->add_option("--threads", flags->threads, "Worker threads, 0 = all cores");
  command->add_flag("--png", flags->png, "Also write one PNG per mask, for inspection");
  command->add_flag("--overwrite", flags->overwrite, "Replace DST if it exists");
  flags->read.Add(*command);
  command->add_option("--shard", flags->shard,
                      "Write only the packed shards (shard_<n>) that process K of N holds, to gather later with "
                      "graspkit merge; auto / auto/N: from the job array's variables (docs/scale.md)");
  AddOutputFlags(*command, flags->output);
  command->callback([flags] {
    augment::SequenceOptions options;
    options.objects = flags->objects;
    options.read = flags->read.Options();
    options.config = flags->config;
    options.platform = PlatformFlag(flags->platform);
    options.frames = flags->frames;
    options.horizon = flags->horizon;
    options.interval = flags->interval;
    options.shard_size = flags->shard_size;
    if (flags->size) options.size = cv::Size(*flags->size, *flags->size);
    options.seed = flags->seed;
    if (flags->png) options.png = true;
    options.run.count = flags->count;
    options.run.threads = flags->threads;
    options.run.progress = !flags->output.quiet;
    options.run.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    options.shard = ShardFromFlag(flags->shard);
    KeepFreedMemory();
    Report report;
    OrDie(augment::Sequences(flags->out, options, report));
    PrintReport(report, flags->output);
  });
}

constexpr const char* kVideosFooter =
    "Writes DST/video_NNNN/ in MOTChallenge's layout: img1/ (colour frames), masks/ (16-bit ids, 0 = platform),\n"
    "gt/gt.txt (frame,id,left,top,width,height,1,class,visibility), det/det.txt (the simulated detector:\n"
    "misses, false positives, jitter, disturbed masks, a new order every frame), seqinfo.ini, and truth.json (every\n"
    "object's id, visible box, centroid, visibility and true grasp in every frame). Boxes are the visible pixels'.\n"
    "Every configuration key: docs/motion.md. Sample: samples/motion/videos-conveyor.yaml.";

struct VideoFlags {
  std::string objects, out, config, platform;
  int64_t count = 1;
  std::optional<int> frames;
  std::optional<uint64_t> seed;
  int threads = 0;
  bool no_images = false, overwrite = false;
  ReadFlags read;
  OutputFlags output;
};

void RegisterVideos(CLI::App& app) {
  auto flags = std::make_shared<VideoFlags>();
  CLI::App* command = app.add_subcommand(
      "videos", "Make full-frame videos of objects entering, riding and leaving a conveyor or a turntable, with "
                "tracking truth and simulated detections");
  command->footer(kVideosFooter);
  command->add_option("--objects", flags->objects, "Labelled objects (polygons or masks) in any format")->required();
  command->add_option("--out", flags->out, "Output folder (atomic)")->required();
  command->add_option("--count", flags->count, "Videos to make")->capture_default_str();
  command->add_option("--config", flags->config, "Video configuration (YAML; docs/motion.md)");
  command->add_option("--platform", flags->platform, "conveyor or turntable (replaces the configuration's)")
      ->check(CLI::IsMember({"conveyor", "turntable"}));
  command->add_option("--frames", flags->frames, "Frames per video (replaces the configuration's)");
  command->add_option("--seed", flags->seed, "Seed of the random streams (replaces the configuration's)");
  command->add_option("--threads", flags->threads, "Worker threads, 0 = all cores");
  command->add_flag("--no-images", flags->no_images, "Labels only: truth and detections, no frames or masks");
  command->add_flag("--overwrite", flags->overwrite, "Replace DST if it exists");
  flags->read.Add(*command);
  AddOutputFlags(*command, flags->output);
  command->callback([flags] {
    augment::VideoOptions options;
    options.objects = flags->objects;
    options.read = flags->read.Options();
    options.config = flags->config;
    options.platform = PlatformFlag(flags->platform);
    options.frames = flags->frames;
    options.seed = flags->seed;
    if (flags->no_images) options.images = false;
    options.count = flags->count;
    options.threads = flags->threads;
    options.progress = !flags->output.quiet;
    options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    Report report;
    OrDie(augment::Videos(flags->out, options, report));
    PrintReport(report, flags->output);
  });
}

}  // namespace

void RegisterSynthCommands(CLI::App& app) {
  RegisterComposite(app);
  RegisterSequences(app);
  RegisterVideos(app);
}

}  // namespace graspkit::cli
