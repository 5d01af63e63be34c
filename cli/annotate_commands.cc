// SPDX-License-Identifier: MIT
// Commands of the annotate library: lint, split, draw, grasps.
#include <memory>

#include "annotate/draw.h"
#include "annotate/grasps.h"
#include "annotate/lint.h"
#include "annotate/split.h"
#include "cli/cli_util.h"
#include "cli/commands.h"
#include "core/progress.h"
#include "formats/io.h"
#include "formats/read_support.h"

namespace graspkit::cli {
namespace {

constexpr const char* kFormatList =
    "voc, rolabelimg, labelme, dota, coco, yolo, yolo-seg, yolo-obb, cornell, jacquard, boxlist, webdataset";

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

formats::ReadOptions ToReadOptions(const DatasetFlags& flags, bool lenient) {
  formats::ReadOptions options;
  if (!flags.from.empty()) options.format = OrDie(formats::ParseFormat(flags.from));
  if (!flags.classes.empty()) options.class_names = OrDie(formats::ReadClassNames(flags.classes));
  options.voc_offset = OrDie(formats::ParseVocOffset(flags.voc_offset));
  options.lenient = lenient;
  return options;
}

// "0.8,0.2" -> {0.8, 0.2}; "train,test" -> {"train", "test"}.
std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  for (char c : text + ",") {
    if (c != ',') {
      item += c;
      continue;
    }
    out.push_back(item);
    item.clear();
  }
  return out;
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
    ThreadLimit threads(flags->dataset.threads);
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

struct SplitFlags {
  DatasetFlags dataset;
  std::string ratios = "0.8,0.2";
  std::string names;
  bool stratify = false;
  std::string group_by;
  uint64_t seed = 0;
  std::string out, to;
  std::string images = "copy";
  bool overwrite = false;
  bool lenient = false;
  OutputFlags output;
};

void RegisterSplit(CLI::App& app) {
  auto flags = std::make_shared<SplitFlags>();
  CLI::App* split = app.add_subcommand("split", "Split a dataset deterministically: exact counts, stratified, grouped");
  split->footer(
      "Counts are exact: round(ratio x samples) by largest remainder. The same seed gives the\n"
      "same split whatever the input order. Without --out, only split files are added:\n"
      "VOC/roLabelImg: ImageSets/Main/<split>.txt and <class>_<split>.txt (+ trainval.txt);\n"
      "COCO: instances_<split>.json beside the input; others: splits/<split>.txt (image paths).\n"
      "With --out, the dataset is written there with its splits (--to FORMAT), as that format\n"
      "lays splits out.");
  AddDatasetFlags(*split, flags->dataset, /*classes=*/true);
  split->add_option("--ratios", flags->ratios, "Fractions per split, adding up to 1 (default 0.8,0.2)");
  split->add_option("--names", flags->names, "Split names (default train,test; train,val,test for three)");
  split->add_flag("--stratify", flags->stratify, "Keep every class's share close to the ratios (per-class counts reported)");
  split->add_option("--group-by", flags->group_by,
                    "Regex over image file names: samples with the same match (or first group) stay together");
  split->add_option("--seed", flags->seed, "Seed (default 0)");
  split->add_option("--out", flags->out, "Write the whole dataset with its splits here instead of split files in place");
  split->add_option("--to", flags->to, std::string("With --out: output format (default: the input's): ") + kFormatList);
  split->add_option("--images", flags->images, "With --out: images copy (default), link or none")
      ->check(CLI::IsMember({"copy", "link", "none"}));
  split->add_flag("--overwrite", flags->overwrite, "Replace existing split files or output");
  split->add_flag("--lenient", flags->lenient, "Skip bad records (counted) instead of failing");
  AddOutputFlags(*split, flags->output);
  split->callback([flags] {
    ThreadLimit threads(flags->dataset.threads);
    annotate::SplitOptions options;
    options.ratios.clear();
    for (const std::string& r : SplitList(flags->ratios)) {
      try {
        size_t used = 0;
        options.ratios.push_back(std::stod(r, &used));
        if (used != r.size()) throw std::invalid_argument(r);
      } catch (const std::exception&) {
        Die("--ratios: '" + r + "' is not a number (give fractions like 0.8,0.2)", 2);
      }
    }
    if (!flags->names.empty()) options.names = SplitList(flags->names);
    options.stratify = flags->stratify;
    options.group_by = flags->group_by;
    options.seed = flags->seed;
    annotate::SplitOutput output;
    output.out = flags->out;
    if (!flags->to.empty()) output.to = OrDie(formats::ParseFormat(flags->to));
    output.images = OrDie(formats::ParseImageMode(flags->images));
    output.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    Report report;
    OrDie(annotate::Split(flags->dataset.path, ToReadOptions(flags->dataset, flags->lenient), options, output, report));
    PrintReport(report, flags->output);
  });
}

struct DrawFlags {
  DatasetFlags dataset;
  std::string out;
  std::string detections, detections_from;
  std::string only;
  double iou = 0.5;
  double min_score = 0;
  int sheet = 0;
  int tile = 320;
  std::string ext = "png";
  bool overwrite = false;
  bool lenient = false;
  OutputFlags output;
};

void RegisterDraw(CLI::App& app) {
  auto flags = std::make_shared<DrawFlags>();
  CLI::App* draw = app.add_subcommand("draw", "Draw every object on its image; detections against ground truth; contact sheets");
  draw->footer(std::string("Boxes, rotated boxes (a tick marks the head edge p0 -> p1), polygons (quadrilaterals\n"
                           "marked like rotated boxes), masks as translucent fills, polylines, points, circles, and\n"
                           "grasps as the two-finger rectangle (thick finger plates, arrows along the closing\n"
                           "direction); class names, scores and #track ids on tags. Colours are fixed per class\n"
                           "(its position in the class list, 20-colour palette). With --detections: truth solid,\n"
                           "detections dashed; matched (IoU >= --iou, same class, greedy by score) labelled with\n"
                           "their score, FP for false positives, MISSED for truth without a detection.\n\n") +
               kFrame);
  AddDatasetFlags(*draw, flags->dataset, /*classes=*/true);
  draw->add_option("OUT", flags->out, "Output folder for the pictures")->required();
  draw->add_option("--detections", flags->detections, "Detections: COCO results JSON, or a dataset with scores");
  draw->add_option("--detections-from", flags->detections_from, "Format of --detections (detected when omitted)");
  draw->add_option("--only", flags->only, "Draw only these classes (comma-separated names)");
  draw->add_option("--iou", flags->iou, "IoU at which a detection matches a truth of its class (default 0.5)");
  draw->add_option("--min-score", flags->min_score, "Do not draw detections scoring below this (default 0)");
  draw->add_option("--sheet", flags->sheet, "Contact sheets of N images each instead of one picture per image")
      ->check(CLI::NonNegativeNumber);
  draw->add_option("--tile", flags->tile, "Contact sheet tile size in px (default 320)");
  draw->add_option("--format", flags->ext, "Picture format: png (default) or jpg")->check(CLI::IsMember({"png", "jpg"}));
  draw->add_flag("--overwrite", flags->overwrite, "Replace OUT if it exists");
  draw->add_flag("--lenient", flags->lenient, "Skip bad records (counted) instead of failing");
  AddOutputFlags(*draw, flags->output);
  draw->callback([flags] {
    ThreadLimit threads(flags->dataset.threads);
    annotate::DrawOptions options;
    options.detections = flags->detections;
    if (!flags->detections_from.empty()) options.detections_format = OrDie(formats::ParseFormat(flags->detections_from));
    if (!flags->only.empty()) options.only_classes = SplitList(flags->only);
    options.iou = flags->iou;
    options.min_score = flags->min_score;
    options.sheet = flags->sheet;
    options.tile_px = flags->tile;
    options.ext = "." + flags->ext;
    options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    Report report;
    OrDie(annotate::Draw(flags->dataset.path, ToReadOptions(flags->dataset, flags->lenient), options, flags->out, report));
    PrintReport(report, flags->output);
  });
}

struct GraspsFlags {
  DatasetFlags dataset;
  std::string out, to, rule, shard;
  double max_opening = 0;
  double clearance = 0;
  double jaw = 10;
  bool replace = false;
  std::string images = "copy";
  bool overwrite = false;
  bool lenient = false;
  OutputFlags output;
};

void RegisterGrasps(CLI::App& app) {
  auto flags = std::make_shared<GraspsFlags>();
  CLI::App* grasps = app.add_subcommand("grasps", "Derive grasp labels from object geometry for a dataset without any");
  grasps->footer(std::string("Rules: narrow-side closes the fingers across the short side of the object's rotated box\n"
                             "(its own, or the minimum-area one of a polygon or mask); principal-axes closes them\n"
                             "along the minor axis of the region's second moments, centred across the object. The\n"
                             "opening is what the object needs plus --clearance; objects needing more than\n"
                             "--max-opening get no grasp (counted). All sizes in pixels.\n\n") +
                 kFrame);
  AddDatasetFlags(*grasps, flags->dataset, /*classes=*/true);
  grasps->add_option("OUT", flags->out, "Output dataset")->required();
  grasps->add_option("--rule", flags->rule, "narrow-side or principal-axes")->required();
  grasps->add_option("--max-opening", flags->max_opening, "The gripper's maximum opening, px (0 = no limit)");
  grasps->add_option("--clearance", flags->clearance, "Added to the needed opening, px (default 0)");
  grasps->add_option("--jaw", flags->jaw, "Finger width across the closing direction, px (default 10)");
  grasps->add_flag("--replace", flags->replace, "Replace grasps objects already have (kept by default)");
  grasps->add_option("--to", flags->to, "Output format holding grasps: labelme, coco, cornell, jacquard, webdataset (default: the input's)");
  grasps->add_option("--images", flags->images, "Images copy (default), link or none")
      ->check(CLI::IsMember({"copy", "link", "none"}));
  grasps->add_flag("--overwrite", flags->overwrite, "Replace OUT if it exists");
  grasps->add_flag("--lenient", flags->lenient, "Skip bad records (counted) instead of failing");
  AddShardFlag(*grasps, flags->shard);
  AddOutputFlags(*grasps, flags->output);
  grasps->callback([flags] {
    ThreadLimit threads(flags->dataset.threads);
    annotate::GraspRuleOptions rule;
    rule.rule = OrDie(annotate::ParseGraspRule(flags->rule));
    rule.max_opening_px = flags->max_opening;
    rule.clearance_px = flags->clearance;
    rule.jaw_px = flags->jaw;
    rule.replace_existing = flags->replace;
    annotate::GraspsOutput output;
    output.out = flags->out;
    if (!flags->to.empty()) output.to = OrDie(formats::ParseFormat(flags->to));
    output.images = OrDie(formats::ParseImageMode(flags->images));
    output.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    output.shard = ShardFromFlag(flags->shard);
    Report report;
    OrDie(annotate::DeriveGraspLabels(flags->dataset.path, ToReadOptions(flags->dataset, flags->lenient), rule, output,
                                      report));
    PrintReport(report, flags->output);
  });
}

}  // namespace

void RegisterAnnotateCommands(CLI::App& app) {
  RegisterLint(app);
  RegisterSplit(app);
  RegisterDraw(app);
  RegisterGrasps(app);
}

}  // namespace graspkit::cli
