// SPDX-License-Identifier: MIT
#include "augment/video_config.h"

#include <fmt/format.h>

#include "augment/param_yaml.h"
#include "augment/sequence_config.h"
#include "core/files.h"

namespace graspkit::augment {
namespace {

constexpr const char* kConveyor = "conveyor";
constexpr const char* kTurntable = "turntable";
constexpr const char* kDetector = "detector";
constexpr const char* kMaskNoise = "mask_noise";

ParamList TopParams(const VideoConfig& config) {
  auto& c = const_cast<VideoConfig&>(config);
  ParamList list;
  list.Unsigned("seed", &c.seed, "global seed of the per-video random streams");
  list.Integer("frames", &c.frames, 1, 1000000, "frames per video");
  list.Number("fps", &c.fps, 1e-3, 10000, "camera frame rate");
  list.Size("size", &c.size, 16, 8192, "frame [width, height]");
  list.Enum("platform", &c.platform.kind, {{kConveyor, PlatformKind::kConveyor}, {kTurntable, PlatformKind::kTurntable}},
            "the platform objects move on");
  list.Number("px_per_cm", &c.platform.px_per_cm, 1e-6, 10000, "view pixels per centimetre");
  list.Interval("initial_objects", &c.initial_objects, 0, 1000, "objects in view at the first frame");
  list.Number("arrivals_per_s", &c.arrivals_per_s, 0, 1000, "new objects per second");
  list.Integer("max_objects", &c.max_objects, 1, 10000, "most objects on the platform at once");
  list.Interval("dwell_s", &c.dwell_s, 0, 1e6, "turntable: seconds before an object is picked off");
  list.Interval("object_scale", &c.object_scale, 1e-3, 100, "view pixels per source pixel");
  list.Interval("rotation_deg", &c.rotation_deg, -360, 360, "start orientation, degrees clockwise");
  list.Number("hflip_p", &c.hflip_p, 0, 1, "probability of mirroring an object");
  list.Number("min_gap_px", &c.min_gap_px, 0, 1000, "new objects keep this far from the others");
  list.Integer("min_visible_px", &c.min_visible_px, 1, 1000000, "fewer visible pixels: out of the frame's truth");
  list.Number("background_grey", &c.background_grey, 0, 255, "grey level of the platform");
  list.Number("background_texture", &c.background_texture, 0, 128, "std of the platform's grain");
  list.Flag("images", &c.images, "write colour frames and masks (false: labels only)");
  return list;
}

ParamList DetectorParams(const DetectorNoise& noise) {
  auto& d = const_cast<DetectorNoise&>(noise);
  ParamList list;
  list.Number("miss_p", &d.miss_p, 0, 1, "probability a visible object is missed");
  list.Number("false_positive_p", &d.false_positive_p, 0, 10, "false detections per object per frame");
  list.Number("centre_jitter_px", &d.centre_jitter_px, 0, 100, "std of a detection's shift");
  list.Number("size_jitter", &d.size_jitter, 0, 1, "std of a detection's relative size change");
  list.Interval("true_score", &d.true_score, 0, 1, "scores of true detections");
  list.Interval("false_score", &d.false_score, 0, 1, "scores of false positives");
  list.Flag("reorder", &d.reorder, "shuffle each frame's detections");
  return list;
}

}  // namespace

Status VideoConfig::Validate() const {
  GRASPKIT_RETURN_IF_ERROR(TopParams(*this).Validate(""));
  GRASPKIT_RETURN_IF_ERROR(ConveyorParams(platform.conveyor).Validate(std::string(kConveyor) + "."));
  GRASPKIT_RETURN_IF_ERROR(TurntableParams(platform.turntable).Validate(std::string(kTurntable) + "."));
  GRASPKIT_RETURN_IF_ERROR(DetectorParams(detector).Validate(std::string(kDetector) + "."));
  GRASPKIT_RETURN_IF_ERROR(NoiseParams(detector.mask).Validate(std::string(kDetector) + "." + kMaskNoise + "."));
  GRASPKIT_RETURN_IF_ERROR(WholeRange(initial_objects, "initial_objects"));
  return {};
}

Result<VideoConfig> ParseVideoConfig(const std::string& yaml, const std::string& path) {
  YamlParamReader reader(path);
  GRASPKIT_TRY(const YAML::Node root, reader.Load(yaml));
  VideoConfig config;
  if (root.IsNull()) return config;
  GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(root, TopParams(config), "", {kConveyor, kTurntable, kDetector}));
  if (const YAML::Node node = root[kConveyor])
    GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(node, ConveyorParams(config.platform.conveyor), std::string(kConveyor) + "."));
  if (const YAML::Node node = root[kTurntable])
    GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(node, TurntableParams(config.platform.turntable), std::string(kTurntable) + "."));
  if (const YAML::Node node = root[kDetector]) {
    GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(node, DetectorParams(config.detector), std::string(kDetector) + ".", {kMaskNoise}));
    if (const YAML::Node noise = node[kMaskNoise])
      GRASPKIT_RETURN_IF_ERROR(
          reader.ReadParams(noise, NoiseParams(config.detector.mask), std::string(kDetector) + "." + kMaskNoise + "."));
  }
  if (Status valid = config.Validate(); !valid) return reader.Placed(valid.error());
  return config;
}

Result<VideoConfig> ReadVideoConfig(const std::filesystem::path& path) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  return ParseVideoConfig(text, path.string());
}

std::string WriteVideoConfig(const VideoConfig& config) {
  YAML::Node root = ParamsNode(TopParams(config));
  root[kConveyor] = ParamsNode(ConveyorParams(config.platform.conveyor));
  root[kTurntable] = ParamsNode(TurntableParams(config.platform.turntable));
  YAML::Node detector = ParamsNode(DetectorParams(config.detector));
  detector[kMaskNoise] = ParamsNode(NoiseParams(config.detector.mask));
  root[kDetector] = detector;
  return ToYamlText(root);
}

}  // namespace graspkit::augment
