// SPDX-License-Identifier: MIT
// Commands of the annotate library: lint, split, draw, grasps.
#include <memory>

#include "annotate/lint.h"
#include "annotate/thread_limit.h"
#include "cli/cli_util.h"
#include "cli/commands.h"
#include "formats/io.h"
#include "formats/read_support.h"

namespace graspkit::cli {
namespace {

constexpr const char* kFormatList =
    "voc, rolabelimg, labelme, dota, coco, yolo, yolo-seg, yolo-obb, cornell, jacquard, boxlist";

constexpr const char* kFrame =
    "Coordinates are pixels in the continuous frame: origin at the top-left corner of the\n"
    "top-left pixel, x right, y down; an image W x H spans [0, W] x [0, H]. VOC <bndbox>\n"
    "integers are 1-based inclusive unless --voc-offset zero. Rotated boxes: w >= h, angle\n"
    "in [-pi/2, pi/2) radians, clockwise on screen. Grasps: the angle is the direction in\n"
    "which the fingers close (clockwise from +x, 180-degree symmetric), opening along it,\n"
    "jaw (finger width) across it.";

// Flags every annotate command reads a dataset with.
struct DatasetFlags {
  std::string path;
  std::string from;
  std::string classes;
  std::string voc_offset = "one";
  int threads = 0;
};

void AddDatasetFlags(CLI::App& command, DatasetFlags& flags, bool classes) {
  command.add_option("PATH", flags.path, "Dataset: a folder or a label file")->required();
  command.add_option("--from", flags.from, std::string("Input format (detected when omitted): ") + kFormatList);
  if (classes)
    command.add_option("--classes", flags.classes, "Class list file, one name per line");
  command.add_option("--voc-offset", flags.voc_offset, "VOC <bndbox> integers: one (1-based, default) or zero")
      ->check(CLI::IsMember({"one", "zero"}));
  command.add_option("--threads", flags.threads, "Worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
}

struct LintFlags {
  DatasetFlags dataset;
  int min_instances = 5;
  double duplicate_iou = 0.95;
  bool decode_images = false;
  bool fix = false;
  std::string out;
  std::string images = "copy";
  bool overwrite = false;
  OutputFlags output;
};

void RegisterLint(CLI::App& app) {
  auto flags = std::make_shared<LintFlags>();
  CLI::App* lint = app.add_subcommand("lint", "Check a dataset: images, shapes, classes, duplicates, splits, format traps");
  lint->footer(std::string("Every finding names the file and the place in it, a severity and a code (the codes\n"
                           "are listed in docs/annotate.md). Images are measured from their headers only unless\n"
                           "--decode-images. Exit code: 0 when there are no errors (warnings allowed), 1 when\n"
                           "there are; with --fix, of the repaired dataset.\n\n") +
               kFrame);
  AddDatasetFlags(*lint, flags->dataset, /*classes=*/true);
  lint->add_option("--min-instances", flags->min_instances, "Report classes with fewer objects than this (0 = off)")
      ->check(CLI::NonNegativeNumber);
  lint->add_option("--duplicate-iou", flags->duplicate_iou,
                   "Objects of one class overlapping by at least this IoU are duplicates (0 < x <= 1)");
  lint->add_flag("--decode-images", flags->decode_images, "Also decode every image in full (slow)");
  lint->add_flag("--fix", flags->fix,
                 "Repair what has a safe repair and write the repaired dataset to --out, listing every change");
  lint->add_option("--out", flags->out, "With --fix: where the repaired dataset is written (same format)");
  lint->add_option("--images", flags->images, "With --fix: images copy (default), link or none")
      ->check(CLI::IsMember({"copy", "link", "none"}));
  lint->add_flag("--overwrite", flags->overwrite, "With --fix: replace --out if it exists");
  AddOutputFlags(*lint, flags->output);
  lint->callback([flags] {
    annotate::ThreadLimit threads(flags->dataset.threads);
    annotate::LintOptions options;
    if (!flags->dataset.from.empty()) options.format = OrDie(formats::ParseFormat(flags->dataset.from));
    if (!flags->dataset.classes.empty()) options.class_names = OrDie(formats::ReadClassNames(flags->dataset.classes));
    options.voc_offset = OrDie(formats::ParseVocOffset(flags->dataset.voc_offset));
    options.min_instances = flags->min_instances;
    options.duplicate_iou = flags->duplicate_iou;
    options.decode_images = flags->decode_images;
    Report report;
    bool clean = false;
    if (flags->fix) {
      if (flags->out.empty()) Die("--fix needs --out DIR (the repaired dataset is written there)", 2);
      annotate::FixOptions fix;
      fix.out = flags->out;
      fix.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
      fix.images = OrDie(formats::ParseImageMode(flags->images));
      const annotate::FixResult result = OrDie(annotate::LintAndFix(flags->dataset.path, options, fix, report));
      Report before;
      annotate::DescribeLint(result.before, before);
      report.text() = before.text();
      nlohmann::ordered_json changes = nlohmann::ordered_json::array();
      for (const std::string& change : result.changes) {
        report.text() += "fixed: " + change + "\n";
        changes.push_back(change);
      }
      Report after;
      annotate::DescribeLint(result.after, after);
      report.text() += "after --fix, " + flags->out + ":\n" + after.text();
      report.figures()["before"] = before.figures();
      report.figures()["changes"] = changes;
      report.figures()["after"] = after.figures();
      clean = result.after.Clean();
    } else {
      const annotate::LintResult result = OrDie(annotate::Lint(flags->dataset.path, options));
      annotate::DescribeLint(result, report);
      clean = result.Clean();
    }
    PrintReport(report, flags->output);
    if (!clean) throw CommandFailure{1, ""};
  });
}

}  // namespace

void RegisterAnnotateCommands(CLI::App& app) { RegisterLint(app); }

}  // namespace graspkit::cli
