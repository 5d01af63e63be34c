// SPDX-License-Identifier: MIT
// Commands of the report library: report eval, report dataset, report calib, report augment.
#include <functional>
#include <memory>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "cli/eval_flags.h"
#include "cli/read_flags.h"
#include "report/calib_page.h"
#include "report/dataset_page.h"
#include "report/eval_page.h"
#include "report/synth_page.h"

namespace graspkit::cli {
namespace {

struct PageFlags {
  report::PageOptions page;
  OutputFlags output;
  bool overwrite = false;
  int threads = 0;
};

// The flags every kind takes; `own_threads_and_overwrite` false where the command has
// them already (report eval: eval's).
void AddPageFlags(CLI::App& command, PageFlags& flags, int default_images, bool own_threads_and_overwrite = true) {
  flags.page.max_images = default_images;
  if (own_threads_and_overwrite) {
    command.add_flag("--overwrite", flags.overwrite, "Replace an existing page");
    command.add_option("--threads", flags.threads, "Worker threads (0 = one per core); the page does not depend on it");
  }
  command.add_option("--out", flags.page.out, "The page: one self-contained .html file (atomic)")->required();
  command.add_option("--title", flags.page.title, "The page's title (default: one per kind)");
  command.add_option("--max-images", flags.page.max_images, "Pictures drawn on the page (>= 0)")->capture_default_str();
  command.add_option("--thumb-px", flags.page.thumb_px, "Longer side of each picture, px, in [64, 4096]")
      ->capture_default_str();
  command.add_option("--jpeg-quality", flags.page.jpeg_quality, "Quality of the embedded JPEG pictures, in [20, 100]")
      ->capture_default_str();
  AddOutputFlags(command, flags.output);
}

// The command line as typed, for the page's subtitle, without the flags that change
// where and how the page is written but not what it shows (so that the page is the same
// bytes whatever --out and --threads are).
std::string CommandLine(int argc, char** argv) {
  std::string line = "graspkit";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quiet" || arg == "--overwrite" || arg == "--json") continue;
    if (arg == "--out" || arg == "--threads") {
      ++i;
      continue;
    }
    if (arg.rfind("--out=", 0) == 0 || arg.rfind("--threads=", 0) == 0) continue;
    line += " " + arg;
  }
  return line;
}

// Writes the page with `write` and prints what it says; `command` is shown under its title.
void MakePage(const PageFlags& flags, const std::string& command,
              const std::function<Status(const report::PageOptions&, Report&)>& write) {
  report::PageOptions page = flags.page;
  page.command = command;
  page.threads = flags.threads;
  page.progress = !flags.output.quiet;
  page.overwrite = flags.overwrite ? Overwrite::kYes : Overwrite::kNo;
  Report report;
  OrDie(write(page, report));
  report.text() += "wrote " + page.out.string() + "\n";
  PrintReport(report, flags.output);
}

struct ReportEvalFlags {
  EvalFlags eval;
  PageFlags page;
  double min_score = 0.25;
};

void RunReportEval(ReportEvalFlags& flags, const std::string& command) {
  infer::EvalPlots plots;
  const Report evaluation = Evaluation(flags.eval, &plots);
  report::EvalPageInputs in;
  in.metric = flags.eval.metric;
  in.evaluation = &evaluation;
  in.plots = &plots;
  in.truth = flags.eval.options.truth;
  in.truth_read.format = flags.eval.options.truth_format;
  in.truth_read.class_names = flags.eval.options.class_names;
  in.truth_read.voc_offset = flags.eval.options.voc_offset;
  in.truth_read.lenient = flags.eval.options.lenient;
  in.detections = flags.eval.model.model.empty() ? flags.eval.options.detections : std::filesystem::path(flags.eval.save);
  in.detections_format = flags.eval.options.detections_format;
  in.iou = flags.eval.iou.value_or(0.5);
  in.min_score = flags.min_score;
  flags.page.threads = flags.eval.options.threads;
  flags.page.overwrite = flags.eval.overwrite;
  MakePage(flags.page, command,
           [&](const report::PageOptions& page, Report& report) { return report::WriteEvalPage(in, page, report); });
}

struct ReportDatasetFlags {
  std::string path;
  ReadFlags read;
  report::DatasetPageInputs in;
  PageFlags page;
};

struct ReportCalibFlags {
  std::string result;
  PageFlags page;
};

struct ReportSynthFlags {
  report::SynthPageInputs in;
  PageFlags page;
};

void AddSynthCommand(CLI::App& report, const std::string& name, const std::string& description,
                     const std::string& command) {
  auto flags = std::make_shared<ReportSynthFlags>();
  CLI::App* cmd = report.add_subcommand(name, description);
  cmd->add_option("DST", flags->in.output, "What " + name + " wrote (DST.graspkit.json beside it)")->required();
  if (name == "augment")
    cmd->add_option("--source", flags->in.source,
                    "augment's input dataset (default: the source DST.graspkit.json names, relative to where augment ran)");
  AddPageFlags(*cmd, flags->page, 24);
  cmd->callback([flags, command] {
    MakePage(flags->page, command, [&](const report::PageOptions& page, Report& report) {
      return report::WriteSynthPage(flags->in, page, report);
    });
  });
}

}  // namespace

void RegisterReportCommands(CLI::App& app, int argc, char** argv) {
  CLI::App* report = app.add_subcommand(
      "report",
      "One self-contained HTML page (inline styles and SVG plots, embedded JPEG pictures, no script, nothing "
      "fetched) per evaluation, dataset, calibration or augmentation: the numbers the command line prints, the "
      "curves, and the pictures worth looking at. docs/report.md shows each kind.");
  report->require_subcommand(1);
  const std::string command = CommandLine(argc, argv);

  auto eval = std::make_shared<ReportEvalFlags>();
  CLI::App* e = report->add_subcommand(
      "eval",
      "The page of `graspkit eval` with the same flags: the metric table and every figure of --json, per-class AP "
      "bars and precision-recall curves (the --plots drawings), the F-score confusion matrix, the score "
      "distribution of true and false positives, and the images with the most misses and false positives, truth "
      "beside detections (matched as `graspkit draw --det` matches: one image at a time, greedy by score). "
      "latency and prediction: their tables and per-stage / per-step bars.");
  AddEvalFlags(*e, eval->eval);
  AddPageFlags(*e, eval->page, 24, /*own_threads_and_overwrite=*/false);
  e->add_option("--min-score", eval->min_score,
                "Detections scoring below are not drawn nor counted in the ranking of the pictures, in [0, 1]")
      ->capture_default_str();
  auto dataset = std::make_shared<ReportDatasetFlags>();
  CLI::App* d = report->add_subcommand(
      "dataset",
      "The page of a labelled dataset: what `graspkit info` and `graspkit lint` say (class counts as bars, objects "
      "per image, image sizes, splits, geometry kinds, every finding), the images the findings concern and an even "
      "sample of the dataset, labels drawn as `graspkit draw` draws them.");
  d->add_option("PATH", dataset->path, "Dataset: a folder or a label file")->required();
  AddReadFlags(*d, dataset->read);
  d->add_option("--min-instances", dataset->in.lint.min_instances, "Classes with fewer objects are marked (0 = off)")
      ->capture_default_str();
  AddPageFlags(*d, dataset->page, 24);
  d->callback([dataset, command] {
    report::DatasetPageInputs in = dataset->in;
    in.path = dataset->path;
    in.read = ToReadOptions(dataset->read);
    MakePage(dataset->page, command, [&](const report::PageOptions& page, Report& report) {
      return report::WriteDatasetPage(in, page, report);
    });
  });

  auto calib = std::make_shared<ReportCalibFlags>();
  CLI::App* c = report->add_subcommand(
      "calib",
      "The page of a calibration from the --json of `graspkit calib hand-eye` or `calib intrinsics` (save it with "
      "> RESULT.json): the transform or camera and its uncertainty, per-pose (per-image) reprojection error and PnP "
      "consistency as bars with outliers marked, every corner's residual vector over the image (hand-eye), the "
      "warnings and every figure.");
  c->add_option("RESULT", calib->result, "The calib command's --json output")->required();
  AddPageFlags(*c, calib->page, 0);
  c->callback([calib, command] {
    MakePage(calib->page, command, [&](const report::PageOptions& page, Report& report) {
      return report::WriteCalibPage(calib->result, page, report);
    });
  });

  AddSynthCommand(*report, "augment",
                  "The page of an augment output: each input beside its augmented copies with the labels drawn (so "
                  "that a box that drifted off its object shows), the run's counts (clipped, dropped, truncated) from "
                  "DST.graspkit.json, the effective pipeline and what info says of the output.",
                  command);
  AddSynthCommand(*report, "composite",
                  "The page of a composite output: the scenes with their labels drawn, the run's counts from "
                  "DST.graspkit.json, the effective configuration and what info says of the output.",
                  command);

  e->callback([eval, command] {
    eval->eval.output = eval->page.output;
    RunReportEval(*eval, command);
  });
}

}  // namespace graspkit::cli
