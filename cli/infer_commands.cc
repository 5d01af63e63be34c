// SPDX-License-Identifier: MIT
// Commands of the infer library: infer, eval.
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "cli/eval_flags.h"
#include "core/shard.h"
#include "formats/io.h"
#include "formats/read_support.h"
#include "infer/detection_writer.h"
#include "infer/evaluate.h"
#include "infer/run_inference.h"

namespace graspkit::cli {
namespace {

struct InferFlags {
  ModelFlags model;
  std::string images, out, to = "coco-results", from, check, dataset_classes, export_cut, shard;
  bool overwrite = false;
  OutputFlags output;
};

void RunInfer(InferFlags& flags) {
  if (!flags.check.empty()) {
    Report report;
    flags.model.model = flags.check;
    infer::InferOptions o = ResolveModelFlags(flags.model, true);
    auto model = infer::Model::Open(o.model, report);
    if (!model) Die(model.error());
    report.text() = infer::FactsText(model->facts());
    report.figures()["head"] = model->facts().head;
    report.figures()["import_as_is"] = model->facts().import_as_is;
    report.figures()["cut_at"] = model->facts().cut_at;
    report.figures()["identities_folded"] = model->facts().identities_folded;
    report.figures()["classes"] = model->class_names();
    if (!flags.export_cut.empty()) {
      auto staged = OrDie(AtomicOutput::Create(flags.export_cut, flags.overwrite ? Overwrite::kYes : Overwrite::kNo));
      OrDie(WriteFile(staged.staging(), model->prepared_onnx()));
      OrDie(staged.Commit());
      report.text() += "wrote the graph OpenCV runs to " + flags.export_cut + "\n";
    }
    PrintReport(report, flags.output);
    return;
  }
  if (flags.images.empty() || flags.out.empty()) Die("--images and --out are required (or --check MODEL)", 2);
  infer::InferOptions o = ResolveModelFlags(flags.model, flags.output.quiet);
  o.images = flags.images;
  if (!flags.from.empty()) o.images_format = OrDie(formats::ParseFormat(flags.from));
  if (!flags.dataset_classes.empty()) o.dataset_classes = OrDie(formats::ReadClassNames(flags.dataset_classes));
  infer::DetectionOutput out{flags.to, flags.out, flags.overwrite ? Overwrite::kYes : Overwrite::kNo,
                             flags.model.timings, {}};
  OrDie(infer::ValidateOutput(out));
  Report report;
  auto model = OrDie(infer::Model::Open(o.model, report));
  Dataset source = OrDie(infer::ReadImageSource(o, report));
  if (!flags.shard.empty()) {
    const Shard shard = OrDie(ParseShard(flags.shard));
    std::vector<std::pair<size_t, std::string>> items;
    const size_t all = source.samples.size();
    source = infer::ShardOfSource(source, shard, items);
    out.config = infer::InferConfiguration(o, flags.to);
    out.config["shard"] = ShardRecord(shard, out.config, items);
    report.figures()["shard"] = shard.ToString();
    report.text() += fmt::format("shard {}: {} of {} images\n", shard.ToString(), items.size(), all);
  }
  auto writer = OrDie(infer::DetectionWriter::Open(out, source));
  const infer::InferRun run = OrDie(infer::RunInference(o, model, source, report, writer->Stream(report)));
  OrDie(writer->Finish(run, report));
  infer::ReportInferRun(run, model, report);
  report.text() = "model: " + model.facts().head + "\n" +
                  (model.facts().cut_at.empty() ? std::string()
                                                : "the stock decode was cut off: graspkit decodes the raw head maps\n") +
                  report.text() + "wrote " + flags.out + "\n";
  PrintReport(report, flags.output);
}

void RegisterInferCommand(CLI::App& app) {
  auto flags = std::make_shared<InferFlags>();
  CLI::App* cmd = app.add_subcommand(
      "infer",
      "Run an exported detection network (ONNX, through OpenCV DNN) over a dataset's images and write scored "
      "detections. Families: YOLOv8 / YOLO11 detect, OBB, seg (stock exports too: graspkit cuts the decode OpenCV 4.6 "
      "cannot import and decodes the raw head in C++), YOLOv5 detect and seg, YOLACT cut before Detect. Pre- and "
      "post-processing as each family's own code: Ultralytics' letterbox, confidence > conf, class-wise NMS (OBB: "
      "probiou Fast NMS), boxes mapped back and clipped to the photo; YOLACT's resize, priors and Fast NMS. Pixel "
      "frame: origin at the top-left image corner; rotated boxes in radians, clockwise on screen, w >= h, angle in "
      "[-pi/2, pi/2). docs/infer.md says every convention.");
  cmd->add_option("--images", flags->images,
                  "A dataset in any format graspkit reads (its images in its order, so that detections line up with "
                  "its truth), a folder of images or a .txt list of image paths");
  cmd->add_option("--out", flags->out, "Output file or folder (atomic)");
  cmd->add_option("--to", flags->to,
                  "coco-results (a COCO results list; image and category ids those of the dataset) | dota-task1 | "
                  "voc-det (comp4_det_test_<class>.txt, 1-based like VOC XML) | a "
                  "dataset format (coco, labelme, voc, rolabelimg, dota, yolo, yolo-seg, yolo-obb: labels with scores "
                  "where the format holds them, to open and correct in a labelling tool)")
      ->capture_default_str();
  cmd->add_option("--from", flags->from, "Format of --images when detection is ambiguous");
  cmd->add_option("--dataset-classes", flags->dataset_classes, "Class list of an --images dataset with class indices (YOLO)");
  cmd->add_option("--check", flags->check,
                  "Say what MODEL is (inputs, outputs, opset), whether OpenCV imports it as it is, what graspkit does "
                  "to run it and which family it recognised; runs nothing else");
  cmd->add_option("--export-cut", flags->export_cut,
                  "With --check: write the graph as OpenCV runs it (Identity initializers folded, decode cut off) to "
                  "this .onnx file, for other OpenCV-based runners; its outputs are the raw head maps");
  cmd->add_flag("--overwrite", flags->overwrite, "Replace existing outputs");
  cmd->add_option("--shard", flags->shard,
                  "Run on this shard's images only: K/N | auto | auto/N (as eval --shard; split by the hash of each "
                  "image's path). The output holds those images' detections, exactly as one run gives them (COCO "
                  "image ids included), and OUT.graspkit.json records the shard (index, count, run hash, images)");
  AddModelFlags(*cmd, flags->model);
  cmd->get_option("--model")->required(false);
  AddOutputFlags(*cmd, flags->output);
  cmd->callback([flags] { RunInfer(*flags); });
}

}  // namespace

void RegisterInferCommands(CLI::App& app) {
  RegisterInferCommand(app);
  auto flags = std::make_shared<EvalFlags>();
  CLI::App* eval = app.add_subcommand(
      "eval",
      "Score detections against ground truth: COCO, VOC07, VOC, DOTA AP, F-score, grasp success, "
      "prediction error, latency, grasps from depth (grasp3d: graspkit grasp against graspkit scenes' truth), tracking "
      "(mot: HOTA, CLEAR MOT and IDF1 as TrackEval computes them). Pixel "
      "frame: origin at the top-left image corner, x right, y down; "
      "VOC integers are 1-based inclusive (read shifted by -1). Angles in degrees, clockwise on screen.");
  AddEvalFlags(*eval, *flags);
  AddEvalShardFlags(*eval, *flags);
  AddOutputFlags(*eval, flags->output);
  eval->callback([flags] { PrintReport(Evaluation(*flags), flags->output); });
}

}  // namespace graspkit::cli
