// SPDX-License-Identifier: MIT
// Commands of the depth library: scenes (rendered RGB-D scenes with exact truth) and
// grasp (grasp points, normals, pick order and reachability from registered depth).
#include <memory>
#include <optional>

#include "cli/cli_util.h"
#include "core/memory.h"
#include "cli/commands.h"
#include "depth/grasp_run.h"
#include "depth/scenes_run.h"

namespace graspkit::cli {

namespace {

constexpr const char* kScenesFooter =
    "Writes DST/: images/, depth/ (16-bit PNG millimetres, 0 = no reading, as RealSense and Kinect drivers; or\n"
    "float TIFF metres), masks/ (visible object ids), labels.json (COCO masks; `labels:` picks another format),\n"
    "camera.yaml, base_from_camera.json, truth.json (pose, grasp, approach, normal, order, support of every\n"
    "object) and scenes.graspkit.json (the effective configuration). Camera intrinsics follow OpenCV (the centre\n"
    "of the top-left pixel at 0, 0); every pixel coordinate graspkit writes is in its own frame (0.5, 0.5).\n"
    "Every configuration key: docs/depth.md. Sample: samples/depth/scenes.yaml.";

constexpr const char* kGraspFooter =
    "Per object: depth pixels in its mask (or polygon, or box) deprojected, the upper surface (points within\n"
    "band_m of the top, heights along the table normal), its PCA normal and curvature (PCL's definitions), the\n"
    "class rule's point (top | centroid | handle | rim, RULES.yaml), yaw (graspkit's grasp angle: the closing\n"
    "direction, radians clockwise on screen, here in degrees in [-90, 90)), width, pick order with its reason,\n"
    "and with --arm the joint angles or why the arm cannot reach. Intrinsics are OpenCV's (pixel centres at\n"
    "integers); graspkit converts to its own frame (centres at i + 0.5) at that one place. docs/depth.md.";

struct ScenesFlags {
  std::string out, config;
  int64_t count = 10;
  std::optional<uint64_t> seed;
  std::string noise;
  int threads = 0;
  bool overwrite = false;
  OutputFlags output;
};

void RegisterScenes(CLI::App& app) {
  auto flags = std::make_shared<ScenesFlags>();
  CLI::App* command = app.add_subcommand(
      "scenes", "Render RGB-D scenes of simple solids on a table (some stacked) with exact grasp truth");
  command->footer(kScenesFooter);
  command->add_option("--out", flags->out, "Output folder (atomic)")->required();
  command->add_option("--count", flags->count, "Scenes to render")->capture_default_str();
  command->add_option("--config", flags->config, "Scene configuration (YAML; docs/depth.md)");
  command->add_option("--seed", flags->seed, "Seed of the random streams (replaces the configuration's)");
  command->add_option("--noise", flags->noise, "clean | sensor (replaces noise.model)")
      ->check(CLI::IsMember({"clean", "sensor"}));
  command->add_option("--threads", flags->threads, "Worker threads, 0 = all cores");
  command->add_flag("--overwrite", flags->overwrite, "Replace DST if it exists");
  AddOutputFlags(*command, flags->output);
  command->callback([flags] {
    depth::ScenesOptions options;
    options.config = flags->config;
    options.count = flags->count;
    options.seed = flags->seed;
    if (!flags->noise.empty()) options.noise = flags->noise == "sensor";
    options.threads = flags->threads;
    options.progress = !flags->output.quiet;
    options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    KeepFreedMemory();
    Report report;
    OrDie(depth::WriteScenes(flags->out, options, report));
    PrintReport(report, flags->output);
  });
}

struct GraspFlags {
  std::string images, depth, camera, det, from, base_from_camera, rules, arm, out, draw, learn_priors;
  double depth_scale = 0.001, min_score = 0;
  int threads = 0;
  bool lenient = false, overwrite = false;
  OutputFlags output;
};

void RegisterGrasp(CLI::App& app) {
  auto flags = std::make_shared<GraspFlags>();
  CLI::App* command = app.add_subcommand(
      "grasp", "Grasp points, surface normals, pick order and reachability from detections and registered depth");
  command->footer(kGraspFooter);
  command->add_option("--images", flags->images, "Folder of the colour images (drawn on with --draw; optional)");
  command->add_option("--depth", flags->depth, "Folder of registered depth images, named as the colour images")->required();
  command->add_option("--camera", flags->camera, "Intrinsics of the depth-registered camera (any file calib reads)")->required();
  command->add_option("--det", flags->det,
                      "Detections or labels in any dataset format graspkit reads (masks are used where there are; "
                      "graspkit infer --to coco writes one)")
      ->required();
  command->add_option("--from", flags->from, "Format of --det when detection is ambiguous");
  command->add_option("--base-from-camera", flags->base_from_camera,
                      "The camera's pose in the robot base frame (calib's --json output or a transform file naming "
                      "base_from_camera); without it the table is fitted to the depth and points stay in the camera frame");
  command->add_option("--rules", flags->rules, "RULES.yaml: class -> grasp rule and prior (docs/depth.md)");
  command->add_option("--arm", flags->arm, "ARM.yaml: a 4-DOF arm (base yaw + three pitch joints) to check reach");
  command->add_option("--out", flags->out, "GRASPS.json (atomic)")->required();
  command->add_option("--draw", flags->draw, "Folder of images with grasps, jaws and order drawn");
  command->add_option("--learn-priors", flags->learn_priors,
                      "Also write RULES.yaml with each class's prior sigma measured here (the median spread of its "
                      "upper surfaces)");
  command->add_option("--depth-scale", flags->depth_scale, "Metres per unit of 16-bit depth (RealSense: 0.001)")
      ->capture_default_str();
  command->add_option("--min-score", flags->min_score, "Skip detections scored below this")->capture_default_str();
  command->add_option("--threads", flags->threads, "Worker threads, 0 = all cores");
  command->add_flag("--lenient", flags->lenient, "Skip and count images that cannot be used instead of failing");
  command->add_flag("--overwrite", flags->overwrite, "Replace outputs that exist");
  AddOutputFlags(*command, flags->output);
  command->callback([flags] {
    depth::GraspOptions options;
    options.images = flags->images;
    options.depth = flags->depth;
    options.camera = flags->camera;
    options.detections = flags->det;
    if (!flags->from.empty()) options.read.format = OrDie(formats::ParseFormat(flags->from));
    options.base_from_camera = flags->base_from_camera;
    options.rules = flags->rules;
    options.arm = flags->arm;
    options.draw = flags->draw;
    options.learn_priors = flags->learn_priors;
    options.depth_scale = flags->depth_scale;
    options.min_score = flags->min_score;
    options.lenient = flags->lenient;
    options.threads = flags->threads;
    options.progress = !flags->output.quiet;
    options.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    KeepFreedMemory();
    Report report;
    OrDie(depth::RunGrasp(flags->out, options, report));
    PrintReport(report, flags->output);
  });
}

}  // namespace

void RegisterDepthCommands(CLI::App& app) {
  RegisterScenes(app);
  RegisterGrasp(app);
}

}  // namespace graspkit::cli
