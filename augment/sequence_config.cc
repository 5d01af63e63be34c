// SPDX-License-Identifier: MIT
#include "augment/sequence_config.h"

#include <cmath>

#include <fmt/format.h>

#include "augment/param_yaml.h"
#include "core/files.h"

namespace graspkit::augment {

namespace {

constexpr const char* kConveyor = "conveyor";
constexpr const char* kTurntable = "turntable";
constexpr const char* kNoise = "noise";

ParamList TopParams(const SequenceConfig& config) {
  auto& c = const_cast<SequenceConfig&>(config);
  ParamList list;
  list.Unsigned("seed", &c.seed, "global seed of the per-sample random streams");
  list.Integer("frames", &c.frames, 1, 64, "input frames per sample");
  list.Integer("horizon", &c.horizon, 0, 1000, "future steps labelled");
  list.Integer("interval", &c.interval, 1, 1000000, "camera frames between input frames");
  list.Integer("future_interval", &c.future_interval, 0, 1000000, "camera frames between future steps; 0 = interval");
  list.Number("fps", &c.fps, 1e-3, 10000, "camera frame rate");
  list.Size("size", &c.size, 8, 4096, "rendered view [width, height]");
  list.Interval("objects", &c.objects, 1, 255, "objects per sample, whole numbers");
  list.Interval("object_scale", &c.object_scale, 1e-3, 100, "view pixels per source pixel");
  list.Interval("rotation_deg", &c.rotation_deg, -360, 360, "start orientation, degrees clockwise");
  list.Number("hflip_p", &c.hflip_p, 0, 1, "probability of mirroring an object");
  list.Number("frame_jitter_px", &c.frame_jitter_px, 0, 100, "std of each input frame's random shift");
  list.Number("margin_px", &c.margin_px, 0, 4096, "input-frame centroids stay this far inside the view");
  list.Enum("platform", &c.platform.kind, {{kConveyor, PlatformKind::kConveyor}, {kTurntable, PlatformKind::kTurntable}},
            "the platform objects move on");
  list.Number("px_per_cm", &c.platform.px_per_cm, 1e-6, 10000, "view pixels per centimetre");
  list.Integer("shard_size", &c.shard_size, 1, 1000000, "samples per shard");
  list.Flag("png", &c.png, "also write one PNG per frame");
  return list;
}

}  // namespace

Status WholeRange(const Range& r, const std::string& key) {
  if (std::floor(r.lo) != r.lo || std::floor(r.hi) != r.hi)
    return FailAt(key, fmt::format("must be whole numbers, got [{}, {}]", r.lo, r.hi));
  return {};
}

ParamList ConveyorParams(const ConveyorOptions& options) {
  auto& o = const_cast<ConveyorOptions&>(options);
  ParamList list;
  list.Number("direction_deg", &o.direction_deg, -360, 360, "travel direction, degrees clockwise from +x");
  list.Number("direction_jitter_deg", &o.direction_jitter_deg, 0, 180, "each sample's direction within +- this");
  list.Interval("speed_cm_s", &o.speed_cm_s, 0, 1000, "speed in cm/s");
  return list;
}

ParamList TurntableParams(const TurntableOptions& options) {
  auto& o = const_cast<TurntableOptions&>(options);
  ParamList list;
  list.OptionalPoint("centre_px", &o.centre_px, -1e6, 1e6, "turntable centre in the view; null = the view's centre");
  list.Interval("radius_cm", &o.radius_cm, 0, 1000, "distance of objects from the centre");
  list.Interval("speed_deg_s", &o.speed_deg_s, 0, 3600, "angular speed, degrees per second");
  list.Enum("direction", &o.direction,
            {{"cw", TurnDirection::kClockwise}, {"ccw", TurnDirection::kCounterClockwise}, {"either", TurnDirection::kEither}},
            "turning direction on screen");
  return list;
}

ParamList NoiseParams(const MaskNoise& noise) {
  auto& n = const_cast<MaskNoise&>(noise);
  ParamList list;
  list.Number("p", &n.p, 0, 1, "probability that a frame's mask is disturbed");
  list.Interval("erode_dilate_px", &n.erode_dilate_px, -20, 20, "whole pixels, < 0 erodes, > 0 dilates");
  list.Number("boundary_jitter_px", &n.boundary_jitter_px, 0, 20, "std of the boundary's random shift");
  list.Number("boundary_jitter_scale_px", &n.boundary_jitter_scale_px, 1, 256, "distance over which the shift varies");
  list.Interval("holes", &n.holes, 0, 100, "holes punched in, whole numbers");
  list.Interval("hole_radius_px", &n.hole_radius_px, 0.5, 100, "hole radius");
  return list;
}

Status SequenceConfig::Validate() const {
  GRASPKIT_RETURN_IF_ERROR(TopParams(*this).Validate(""));
  GRASPKIT_RETURN_IF_ERROR(ConveyorParams(platform.conveyor).Validate(std::string(kConveyor) + "."));
  GRASPKIT_RETURN_IF_ERROR(TurntableParams(platform.turntable).Validate(std::string(kTurntable) + "."));
  GRASPKIT_RETURN_IF_ERROR(NoiseParams(noise).Validate(std::string(kNoise) + "."));
  GRASPKIT_RETURN_IF_ERROR(WholeRange(objects, "objects"));
  GRASPKIT_RETURN_IF_ERROR(WholeRange(noise.erode_dilate_px, "noise.erode_dilate_px"));
  GRASPKIT_RETURN_IF_ERROR(WholeRange(noise.holes, "noise.holes"));
  if (2 * margin_px >= std::min(size.width, size.height))
    return FailAt("margin_px", fmt::format("must be less than half the view's shorter side ({} px), got {}",
                                           std::min(size.width, size.height) / 2.0, margin_px));
  return {};
}

Result<SequenceConfig> ParseSequenceConfig(const std::string& yaml, const std::string& path) {
  YamlParamReader reader(path);
  GRASPKIT_TRY(const YAML::Node root, reader.Load(yaml));
  SequenceConfig config;
  if (root.IsNull()) return config;
  GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(root, TopParams(config), "", {kConveyor, kTurntable, kNoise}));
  if (const YAML::Node node = root[kConveyor])
    GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(node, ConveyorParams(config.platform.conveyor), std::string(kConveyor) + "."));
  if (const YAML::Node node = root[kTurntable])
    GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(node, TurntableParams(config.platform.turntable), std::string(kTurntable) + "."));
  if (const YAML::Node node = root[kNoise])
    GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(node, NoiseParams(config.noise), std::string(kNoise) + "."));
  if (Status valid = config.Validate(); !valid) return reader.Placed(valid.error());
  return config;
}

Result<SequenceConfig> ReadSequenceConfig(const std::filesystem::path& path) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  return ParseSequenceConfig(text, path.string());
}

std::string WriteSequenceConfig(const SequenceConfig& config) {
  YAML::Node root = ParamsNode(TopParams(config));
  root[kConveyor] = ParamsNode(ConveyorParams(config.platform.conveyor));
  root[kTurntable] = ParamsNode(TurntableParams(config.platform.turntable));
  root[kNoise] = ParamsNode(NoiseParams(config.noise));
  return ToYamlText(root);
}

}  // namespace graspkit::augment
