// SPDX-License-Identifier: MIT
// Commands of the motion library: track (numbering detections across frames) and predict
// (future grasp points of moving objects).
#include <cmath>
#include <memory>
#include <optional>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "motion/predict_run.h"
#include "motion/predict_tracks.h"
#include "motion/track_run.h"

namespace graspkit::cli {
namespace {

constexpr const char* kTrackFooter =
    "Input: MOTChallenge det.txt (frame,id,left,top,width,height,conf,...), a MOTChallenge sequence folder\n"
    "(det/det.txt, seqinfo.ini) or split (one per sequence), or any format graspkit reads, one image per frame\n"
    "in the dataset's order (COCO: its image list; folders: names sorted). Boxes, rotated boxes, polygons and\n"
    "masks: the centre is the box's, or the mask's or polygon's centroid; IoU is on enclosing boxes.\n"
    "Output (--to mot, the default): MOTChallenge results, a file for one sequence when --out ends in .txt, else\n"
    "a folder of SEQ.txt (TrackEval's tracker layout). --to FORMAT writes the input dataset with track_id on\n"
    "every object a track took. Each output row is the detection's own box (not a filter's estimate).\n"
    "Methods: greedy = the moving-object paper's numbering (nearest centre of the previous frame's objects,\n"
    "accepted under --gate-px); hungarian = the same gate, optimal assignment; sort = Bewley et al. 2016;\n"
    "bytetrack = Zhang et al. 2022. docs/motion.md.";

struct TrackFlags {
  std::string det, out, to = "mot", from, method = "greedy", motion = "none", gt, draw, frames;
  std::vector<double> centre;
  motion::TrackerOptions tracker;
  bool overwrite = false;
  OutputFlags output;
};

void RegisterTrack(CLI::App& app) {
  auto flags = std::make_shared<TrackFlags>();
  CLI::App* command = app.add_subcommand("track", "Number detections across frames so each object keeps its id");
  command->footer(kTrackFooter);
  command->add_option("--det", flags->det, "Detections (see below)")->required();
  command->add_option("--out", flags->out, "Tracks: a .txt file, or a folder (atomic)")->required();
  command->add_option("--method", flags->method, "greedy | hungarian | sort | bytetrack")->capture_default_str();
  command->add_option("--gate-px", flags->tracker.gate_px, "greedy, hungarian: accept a match only under this centre distance")
      ->capture_default_str();
  command->add_option("--max-age", flags->tracker.max_age,
                      "Frames a track may go unmatched and still continue (default: greedy, hungarian 0 = the previous "
                      "frame only; sort 1; bytetrack 30)");
  command->add_option("--min-hits", flags->tracker.min_hits,
                      "sort: updates before a track is reported (default 3); greedy, hungarian: tracks seen fewer times "
                      "choose after the others and end at their first miss (default 1: off)");
  command->add_option("--iou", flags->tracker.iou, "sort: least IoU of a match")->capture_default_str();
  command->add_option("--min-score", flags->tracker.min_score, "greedy, hungarian, sort: ignore detections below")
      ->capture_default_str();
  command->add_option("--high-score", flags->tracker.high_score, "bytetrack: first-association threshold (track_thresh)")
      ->capture_default_str();
  command->add_option("--low-score", flags->tracker.low_score, "bytetrack: detections at or below are dropped")
      ->capture_default_str();
  command->add_option("--match-cost", flags->tracker.match_cost, "bytetrack: match_thresh on 1 - IoU x score")
      ->capture_default_str();
  command->add_option("--motion", flags->motion, "greedy, hungarian: none | cv (constant velocity) | rotation (turntable)")
      ->capture_default_str();
  command->add_option("--turntable-centre", flags->centre, "rotation: the turntable's centre X Y, view pixels")
      ->expected(2)
      ->delimiter(',');
  command->add_option("--fill-gaps", flags->tracker.fill_gaps,
                      "Fill gaps of up to N frames inside a track with interpolated boxes (ByteTrack's post-processing)")
      ->capture_default_str();
  command->add_option("--to", flags->to, "mot, or a graspkit format to write the input with track ids")->capture_default_str();
  command->add_option("--from", flags->from, "Format of --det when it is not detected");
  command->add_option("--frames", flags->frames,
                      "With COCO results (a list of detections) as --det: the COCO instances file (or any dataset) "
                      "whose images, in order, are the frames");
  command->add_option("--gt", flags->gt, "Truth with ids: also score the tracks (as eval --metric mot)");
  command->add_option("--draw", flags->draw,
                      "Draw every frame that has an image: boxes, ids and 30-frame trails, one colour per id");
  command->add_flag("--overwrite", flags->overwrite, "Replace --out if it exists");
  AddOutputFlags(*command, flags->output);
  command->callback([flags] {
    motion::TrackRunOptions options;
    options.detections = flags->det;
    options.frames = flags->frames;
    options.out = flags->out;
    options.to = flags->to;
    options.truth = flags->gt;
    options.draw = flags->draw;
    if (!flags->from.empty()) options.read.format = OrDie(formats::ParseFormat(flags->from));
    options.tracker = flags->tracker;
    options.tracker.method = OrDie(motion::ParseTrackMethod(flags->method));
    options.tracker.motion = OrDie(motion::ParseMotionPrior(flags->motion));
    if (flags->centre.size() == 2) options.tracker.turntable_centre = Point{flags->centre[0], flags->centre[1]};
    options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    Report report;
    OrDie(motion::RunTrack(options, report));
    PrintReport(report, flags->output);
  });
}

constexpr const char* kPredictFooter =
    "Reads the shards of graspkit sequences (shard_*.npy masks, shard_*.json labels), or tracks (--tracks), and writes,\n"
    "per object, its K future grasp points in the schema graspkit eval --metric prediction reads (score with --gt on\n"
    "the same folder, or on --future-truth for tracks). Observations (--observe masks, the default):\n"
    "each object's centroid and second-moment grasp angle from its mask in each input frame, as a system would\n"
    "see it, mask noise included; --observe labels uses the true grasps instead (an upper bound).\n"
    "Methods: cv (constant velocity), ca (constant acceleration), kalman (constant-velocity Kalman filter),\n"
    "circle (turntable: shared centre and angular rate, the grasp angle turning with the table), model (a network:\n"
    "--model NET.onnx --layout net1|net2, run through OpenCV DNN). Angles: degrees, clockwise on screen. docs/motion.md.";

struct PredictFlags {
  std::string sequences, tracks, future_truth, from, out, method = "cv", model, layout = "net2", observe = "masks", draw;
  int frames = 3, horizon = 5, interval = 20, every = 1;
  double fps = 40;
  std::vector<double> centre;
  std::optional<double> belt_deg;
  motion::PredictOptions physics;
  int threads = 0;
  bool overwrite = false;
  OutputFlags output;
};

void RegisterPredict(CLI::App& app) {
  auto flags = std::make_shared<PredictFlags>();
  CLI::App* command = app.add_subcommand("predict", "Predict where moving objects' grasp points will be");
  command->footer(kPredictFooter);
  command->add_option("--sequences", flags->sequences, "Output folder of graspkit sequences");
  command->add_option("--tracks", flags->tracks,
                      "Or tracks (graspkit track's output, MOTChallenge results or gt.txt, a dataset with track ids): "
                      "predict every object at every frame it has the last --frames observations --interval apart");
  command->add_option("--frames", flags->frames, "tracks: observations per prediction")->capture_default_str();
  command->add_option("--horizon", flags->horizon, "tracks: steps predicted")->capture_default_str();
  command->add_option("--interval", flags->interval, "tracks: camera frames between observations and steps")
      ->capture_default_str();
  command->add_option("--fps", flags->fps, "tracks: camera frame rate")->capture_default_str();
  command->add_option("--every", flags->every, "tracks: predict at every Nth frame")->capture_default_str();
  command->add_option("--future-truth", flags->future_truth,
                      "tracks: also write where each track really went, in the same schema (score with eval --metric "
                      "prediction --lenient: tracks that end early have no truth)");
  command->add_option("--from", flags->from, "tracks: format of --tracks when it is not detected");
  command->add_option("--out", flags->out, "Predictions (.json)")->required();
  command->add_option("--method", flags->method, "cv | ca | kalman | circle | model")->capture_default_str();
  command->add_option("--model", flags->model, "model: the network (ONNX)");
  command->add_option("--layout", flags->layout, "model: net1 (centres + last mask) | net2 (three masks)")
      ->capture_default_str();
  command->add_option("--observe", flags->observe, "masks | labels")->capture_default_str();
  command->add_option("--turntable-centre", flags->centre, "circle: the turntable's centre X Y (default: fitted)")
      ->expected(2)
      ->delimiter(',');
  command->add_flag("--centre-from-all", flags->physics.centre_from_all,
                    "circle: fit one turntable centre to every object of the input (one turntable), rates per sample");
  command->add_option("--belt-direction-deg", flags->belt_deg,
                      "cv, ca, kalman: the conveyor's direction (clockwise from +x); motion is kept along it");
  command->add_option("--observation-noise-px", flags->physics.observation_noise_px, "kalman: std of an observed centre")
      ->capture_default_str();
  command->add_option("--acceleration-noise", flags->physics.acceleration_noise, "kalman: px / s^2")->capture_default_str();
  command->add_option("--draw", flags->draw,
                      "sequences: a contact sheet of the first 16 samples (masks, observed, predicted, true future)");
  command->add_option("--threads", flags->threads, "Worker threads, 0 = all cores");
  command->add_flag("--overwrite", flags->overwrite, "Replace --out if it exists");
  AddOutputFlags(*command, flags->output);
  command->callback([flags] {
    if (flags->sequences.empty() == flags->tracks.empty()) Die("give --sequences SRC or --tracks TRACKS (one of them)", 2);
    if (!flags->tracks.empty()) {
      if (flags->method == "model") Die("--method model reads masks: give --sequences, not --tracks", 2);
      motion::PredictTracksOptions t;
      t.tracks = flags->tracks;
      t.out = flags->out;
      t.future_truth = flags->future_truth;
      if (!flags->from.empty()) t.read.format = OrDie(formats::ParseFormat(flags->from));
      t.physics = flags->physics;
      t.physics.method = OrDie(motion::ParsePredictMethod(flags->method));
      if (flags->centre.size() == 2) t.physics.turntable_centre = Point{flags->centre[0], flags->centre[1]};
      if (flags->belt_deg) t.physics.belt_direction_rad = *flags->belt_deg * M_PI / 180;
      t.frames = flags->frames;
      t.horizon = flags->horizon;
      t.interval = flags->interval;
      t.fps = flags->fps;
      t.every = flags->every;
      t.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
      Report report;
      OrDie(motion::RunPredictTracks(t, report));
      PrintReport(report, flags->output);
      return;
    }
    motion::PredictRunOptions options;
    options.sequences = flags->sequences;
    options.out = flags->out;
    options.method = flags->method;
    options.model = flags->model;
    options.layout = flags->layout;
    options.draw = flags->draw;
    options.physics = flags->physics;
    if (flags->centre.size() == 2) options.physics.turntable_centre = Point{flags->centre[0], flags->centre[1]};
    if (flags->belt_deg) options.physics.belt_direction_rad = *flags->belt_deg * M_PI / 180;
    if (flags->observe != "masks" && flags->observe != "labels") Die("--observe must be masks or labels", 2);
    options.observe = flags->observe == "masks" ? motion::Observe::kMasks : motion::Observe::kLabels;
    options.threads = flags->threads;
    options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    Report report;
    OrDie(motion::RunPredict(options, report));
    PrintReport(report, flags->output);
  });
}

}  // namespace

void RegisterMotionCommands(CLI::App& app) {
  RegisterTrack(app);
  RegisterPredict(app);
}

}  // namespace graspkit::cli
