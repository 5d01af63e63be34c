// SPDX-License-Identifier: MIT
#include "tests/reliability/commands.h"

#include "tests/kit/test_kit.h"

namespace graspkit::testing {
namespace {

std::string Sample(const std::string& path) { return (SourceDir() / "samples" / path).string(); }

std::vector<std::string> Convert(const std::string& out) {
  return {"convert", Sample("tabletop/labelme"), out, "--to", "coco", "--classes", Sample("tabletop/classes.txt"),
          "--images", "copy", "--quiet"};
}
std::vector<std::string> Augment(const std::string& out) {
  return {"augment", Sample("tabletop/labelme"), out, "--config", Sample("sorting_paper.yaml"), "--copies", "4",
          "--quiet"};
}
std::vector<std::string> Composite(const std::string& out) {
  return {"composite", "--objects", Sample("tabletop/labelme"), "--backgrounds", Sample("synthesis/backgrounds"),
          "--count", "30", "--out", out, "--to", "coco", "--config", Sample("synthesis/composite.yaml"), "--quiet"};
}
std::vector<std::string> Sequences(const std::string& out) {
  return {"sequences", "--objects", Sample("tabletop/labelme"), "--count", "12", "--out", out, "--config",
          Sample("synthesis/sequences.yaml"), "--quiet"};
}
std::vector<std::string> Split(const std::string& out) {
  return {"split", Sample("tabletop/labelme"), "--classes", Sample("tabletop/classes.txt"), "--ratios", "0.8,0.2",
          "--stratify", "--out", out, "--to", "voc", "--images", "copy", "--quiet"};
}
std::vector<std::string> LintFix(const std::string& out) {
  return {"lint", Sample("tabletop/labelme"), "--classes", Sample("tabletop/classes.txt"), "--fix", "--out", out,
          "--quiet"};
}
std::vector<std::string> Grasps(const std::string& out) {
  return {"grasps", Sample("tabletop/labelme"), out, "--classes", Sample("tabletop/classes.txt"), "--rule",
          "narrow-side", "--to", "cornell", "--quiet"};
}
std::vector<std::string> CalibSimulate(const std::string& out) {
  return {"calib", "simulate", "--setup", "eye-in-hand", "--poses", "12", "--render", "--out", out, "--quiet"};
}
std::vector<std::string> HandEye(const std::string& out) {
  const std::string calib = Sample("calib/eye-in-hand-charuco");
  return {"calib", "hand-eye", "--setup", "eye-in-hand", "--poses", calib + "/poses", "--images", calib + "/images",
          "--board", "charuco:7x5:0.04:0.03:DICT_5X5_100", "--intrinsics", calib + "/camera.yaml", "--out", out};
}

std::vector<std::string> EvalPlots(const std::string& out) {
  return {"eval", "--model", Sample("models/tabletop-yolov8.onnx"), "--gt", Sample("tabletop/labelme"), "--metric",
          "coco", "--plots", out, "--quiet"};
}

std::vector<std::string> ReportDataset(const std::string& out) {
  return {"report", "dataset", Sample("tabletop/labelme"), "--out", out, "--quiet"};
}

}  // namespace

const std::vector<WritingCommand>& WritingCommands() {
  static const std::vector<WritingCommand> commands = {
      {"convert", Convert, /*has_threads=*/false},
      {"augment", Augment, true, /*has_seed=*/true},
      {"composite", Composite, true, true},
      {"sequences", Sequences, true, true},
      {"split", Split, true, true},
      // The samples keep one polygon that crosses itself, which --fix cannot repair.
      {"lint_fix", LintFix, true, false, false, /*exit_code=*/1},
      {"grasps", Grasps, true},
      {"calib_simulate", CalibSimulate, false, true},
      {"calib_hand_eye", HandEye, false, false, /*file_output=*/true},
      {"eval_plots", EvalPlots, true},
      {"report_dataset", ReportDataset, true, false, /*file_output=*/true},
  };
  return commands;
}

}  // namespace graspkit::testing
