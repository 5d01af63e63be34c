// SPDX-License-Identifier: MIT
// Commands of the augment library: augment.
#include <unistd.h>

#include <cstdio>
#include <memory>

#include "augment/augment.h"
#include "cli/cli_util.h"
#include "core/memory.h"
#include "cli/commands.h"
#include "cli/read_flags.h"
#include "formats/io.h"
#include "formats/read_support.h"

namespace graspkit::cli {
namespace {

constexpr const char* kAugmentFooter =
    "Every geometric transform is one matrix applied to the image and to every label: points,\n"
    "polygons and rotated boxes are mapped exactly, masks with nearest-neighbour sampling,\n"
    "grasps turn and mirror with the object; boxes are re-derived from the most precise\n"
    "geometry (mask, polygon, rotated box), a plain box by its corners (or box_rule: ellipse).\n"
    "Shapes are clipped to the image; an object keeping less than min_visibility of its area\n"
    "is dropped whole, a cut one is marked truncated. The report counts each rule used.\n\n"
    "Conventions: pixel coordinates in the continuous frame (origin at the top-left corner\n"
    "of the top-left pixel, x right, y down); rotation angles in degrees, positive = clockwise\n"
    "on screen; shifts and centres as fractions of the image size. Images are read as stored\n"
    "(EXIF orientation not applied).\n\n"
    "Deterministic: copy k of image P draws from a stream seeded by (seed, P, k), so the\n"
    "same seed gives byte-identical output with any --threads. Writes DST atomically, the\n"
    "effective configuration (seed included) to DST.graspkit.json, previews to DST.preview/.\n"
    "Configuration keys: docs/augment.md; starting points: samples/sorting_paper.yaml,\n"
    "samples/fetch_thesis.yaml.";

struct AugmentFlags {
  std::string source, destination, config, to, from, classes;
  std::string voc_offset = "one";
  std::string shard;
  std::optional<int> copies;
  std::optional<uint64_t> seed;
  int threads = 0;
  int preview = 0;
  bool lenient = false;
  bool overwrite = false;
  TarFlags tar;
  OutputFlags output;
};

// Progress on stderr, redrawn in place; silent when stderr is not a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled && ::isatty(2)) {}
  ~ProgressBar() { Finish(); }
  // Ends the bar's line, so that what follows starts on a fresh one.
  void Finish() {
    if (enabled_ && drawn_) std::fputs("\n", stderr);
    enabled_ = false;
  }
  void Update(size_t done, size_t total) {
    if (!enabled_) return;
    const int percent = total ? static_cast<int>(100 * done / total) : 100;
    if (percent == last_ && done != total) return;
    last_ = percent;
    drawn_ = true;
    std::fprintf(stderr, "\raugment: %zu/%zu images (%d%%)", done, total, percent);
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  bool drawn_ = false;
  int last_ = -1;
};

void RegisterAugment(CLI::App& app) {
  auto flags = std::make_shared<AugmentFlags>();
  CLI::App* command = app.add_subcommand(
      "augment", "Augment a labelled dataset: geometric and photometric transforms with every label following the pixels");
  command->footer(kAugmentFooter);
  command->add_option("SRC", flags->source, "Input dataset: a folder or a label file")->required();
  command->add_option("DST", flags->destination, "Output dataset")->required();
  command->add_option("--config", flags->config, "Pipeline configuration (YAML; see docs/augment.md)")->required();
  command->add_option("--copies", flags->copies, "Augmented copies per image (replaces the configuration's copies)")
      ->check(CLI::Range(0, 10000));
  command->add_option("--seed", flags->seed, "Seed of the random streams (replaces the configuration's seed)");
  command->add_option("--to", flags->to, "Output format (default: the input's): voc, rolabelimg, labelme, dota, coco, "
                                          "yolo, yolo-seg, yolo-obb, webdataset, ...");
  AddTarFlags(*command, flags->tar);
  command->add_option("--threads", flags->threads, "Worker threads, 0 = all cores")->check(CLI::Range(0, 1024));
  command->add_option("--preview", flags->preview, "Write before/after pictures of the first N images with labels drawn")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--from", flags->from, "Input format (detected when omitted)");
  command->add_option("--classes", flags->classes, "Class list file, one name per line (fixes category ids)");
  command->add_option("--voc-offset", flags->voc_offset, "VOC <bndbox> integers: one (1-based, default) or zero")
      ->check(CLI::IsMember({"one", "zero"}));
  command->add_flag("--lenient", flags->lenient, "Skip bad records and images that fail (counted) instead of stopping");
  command->add_flag("--overwrite", flags->overwrite, "Replace DST if it exists");
  AddShardFlag(*command, flags->shard);
  AddOutputFlags(*command, flags->output);
  command->callback([flags] {
    augment::AugmentOptions options;
    options.shard = ShardFromFlag(flags->shard);
    options.config = flags->config;
    if (!flags->from.empty()) options.read.format = OrDie(formats::ParseFormat(flags->from));
    if (!flags->classes.empty()) options.read.class_names = OrDie(formats::ReadClassNames(flags->classes));
    options.read.voc_offset = OrDie(formats::ParseVocOffset(flags->voc_offset));
    options.read.lenient = flags->lenient;
    if (!flags->to.empty()) options.to = OrDie(formats::ParseFormat(flags->to));
    options.write.voc_offset = options.read.voc_offset;
    options.write.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    ApplyTarFlags(flags->tar, options.write);
    options.seed = flags->seed;
    options.copies = flags->copies;
    options.threads = flags->threads;
    options.preview = flags->preview;
    ProgressBar bar(!flags->output.quiet);
    options.progress = [&bar](size_t done, size_t total) { bar.Update(done, total); };
    // Every image allocates and frees buffers of about a megabyte: ~5 ms per 640x480
    // image when glibc returns them to the kernel (bench/augment/RESULTS.md).
    KeepFreedMemory();
    Report report;
    Status status = augment::Augment(flags->source, flags->destination, options, report);
    bar.Finish();
    OrDie(std::move(status));
    PrintReport(report, flags->output);
  });
}

}  // namespace

void RegisterAugmentCommands(CLI::App& app) {
  RegisterAugment(app);
  RegisterSynthCommands(app);  // cli/synth_commands.cc
}

}  // namespace graspkit::cli
