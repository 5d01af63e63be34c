// SPDX-License-Identifier: MIT
#include "augment/composite_config.h"

#include <cmath>

#include <fmt/format.h>

#include "augment/param_yaml.h"
#include "core/files.h"

namespace graspkit::augment {

namespace {

ParamList JitterParams(const ObjectJitter& jitter) {
  auto& j = const_cast<ObjectJitter&>(jitter);
  ParamList list;
  list.Number("p", &j.p, 0, 1, "probability that an object is jittered");
  list.Interval("brightness", &j.brightness, -1, 1, "added brightness, in units of full scale");
  list.Interval("contrast", &j.contrast, 0, 10, "contrast factor about the mean");
  list.Interval("hue_deg", &j.hue_deg, -180, 180, "hue shift in degrees");
  list.Interval("saturation", &j.saturation, 0, 10, "saturation factor");
  list.Interval("value", &j.value, 0, 10, "value (brightness) factor");
  return list;
}

constexpr const char* kPhotometric = "photometric";
constexpr const char* kClassWeights = "class_weights";
constexpr const char* kRegions = "regions";

bool Whole(double v) { return std::floor(v) == v; }

// Numbers in their shortest exact form (0.1, not 0.10000000000000001).
YAML::Node NumberNode(double v) { return YAML::Node(fmt::format("{}", v)); }

}  // namespace

const char* EdgeModeName(EdgeMode mode) {
  switch (mode) {
    case EdgeMode::kHard: return "hard";
    case EdgeMode::kFeather: return "feather";
    case EdgeMode::kBlur: return "blur";
    case EdgeMode::kPoisson: return "poisson";
  }
  return "unknown";
}

ParamList CompositeParams(const CompositeConfig& config) {
  auto& c = const_cast<CompositeConfig&>(config);
  ParamList list;
  list.Unsigned("seed", &c.seed, "global seed of the per-image random streams");
  list.Size("size", &c.size, 0, 65535, "output [width, height]; [0, 0] keeps each background's size");
  list.Interval("objects", &c.objects, 0, 250, "objects per image, whole numbers");
  list.Interval("scale", &c.scale, 1e-3, 100, "output pixels per source pixel");
  list.Interval("rotation_deg", &c.rotation_deg, -360, 360, "in-plane rotation, degrees clockwise");
  list.Number("hflip_p", &c.hflip_p, 0, 1, "probability of mirroring an object left-right");
  list.Number("vflip_p", &c.vflip_p, 0, 1, "probability of mirroring an object top-bottom");
  list.Enum("overlap", &c.overlap, {{"allow", OverlapPolicy::kAllow}, {"forbid", OverlapPolicy::kForbid}, {"max", OverlapPolicy::kMax}},
            "overlap policy");
  list.Number("max_overlap", &c.max_overlap, 0, 1, "overlap: max, shared pixels over the smaller object's pixels");
  list.Integer("placement_tries", &c.placement_tries, 1, 1000, "positions tried per object");
  list.Enum("placement", &c.placement, {{"centre", PlacementRule::kCentre}, {"whole", PlacementRule::kWhole}},
            "what must lie inside a region: the centroid or every pixel");
  list.Number("min_visible_fraction", &c.min_visible_fraction, 0, 1, "objects less visible are dropped or marked occluded");
  list.Enum("occluded", &c.occluded, {{"drop", OccludedPolicy::kDrop}, {"mark", OccludedPolicy::kMark}},
            "what happens to objects below min_visible_fraction");
  list.Enum("edge", &c.edge,
            {{"hard", EdgeMode::kHard}, {"feather", EdgeMode::kFeather}, {"blur", EdgeMode::kBlur}, {"poisson", EdgeMode::kPoisson}},
            "how pasted edges are blended");
  list.Number("feather_px", &c.feather_px, 0.5, 50, "feather: width of the inward alpha ramp");
  list.Number("blur_sigma_px", &c.blur_sigma_px, 0.1, 20, "blur: sigma of the Gaussian-blurred mask edge");
  list.Enum("label_geometry", &c.label_geometry,
            {{"keep", LabelGeometry::kKeep}, {"mask", LabelGeometry::kMask}, {"polygon", LabelGeometry::kPolygon}},
            "geometry of the written labels");
  list.Enum("image_format", &c.encoding, {{"jpg", ImageEncoding::kJpeg}, {"png", ImageEncoding::kPng}}, "image files written");
  list.Integer("jpeg_quality", &c.jpeg_quality, 1, 100, "quality of JPEG images");
  return list;
}

Status CompositeConfig::Validate() const {
  GRASPKIT_RETURN_IF_ERROR(CompositeParams(*this).Validate(""));
  GRASPKIT_RETURN_IF_ERROR(JitterParams(photometric).Validate(std::string(kPhotometric) + "."));
  if (!Whole(objects.lo) || !Whole(objects.hi))
    return FailAt("objects", fmt::format("must be whole numbers, got [{}, {}]", objects.lo, objects.hi));
  if ((size.width == 0) != (size.height == 0))
    return FailAt("size", fmt::format("width and height must both be 0 or both be positive, got [{}, {}]", size.width, size.height));
  double total = 0;
  for (const auto& [name, weight] : class_weights) {
    if (!(weight >= 0) || !std::isfinite(weight))
      return FailAt(std::string(kClassWeights) + "." + name, fmt::format("weight must be a finite number >= 0, got {}", weight));
    total += weight;
  }
  if (!class_weights.empty() && total <= 0) return FailAt(kClassWeights, "at least one weight must be above 0");
  for (const auto& [name, polygons] : regions) {
    for (size_t i = 0; i < polygons.size(); ++i) {
      if (polygons[i].size() < 3)
        return FailAt(fmt::format("{}.{}[{}]", kRegions, name, i), fmt::format("a region needs at least 3 points, got {}", polygons[i].size()));
    }
  }
  return {};
}

Result<CompositeConfig> ParseCompositeConfig(const std::string& yaml, const std::string& path) {
  YamlParamReader reader(path);
  GRASPKIT_TRY(const YAML::Node root, reader.Load(yaml));
  CompositeConfig config;
  if (root.IsNull()) return config;  // an empty file: every default
  GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(root, CompositeParams(config), "", {kPhotometric, kClassWeights, kRegions}));
  if (const YAML::Node jitter = root[kPhotometric])
    GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(jitter, JitterParams(config.photometric), std::string(kPhotometric) + "."));
  if (const YAML::Node weights = root[kClassWeights]) {
    if (!weights.IsMap()) return reader.Bad(weights, kClassWeights, "must be a map of class name to weight, such as {cup: 2, box: 1}");
    for (auto it = weights.begin(); it != weights.end(); ++it) {
      GRASPKIT_TRY(const std::string name, reader.Key(it->first, kClassWeights));
      const std::string key_path = std::string(kClassWeights) + "." + name;
      reader.NoteLine(key_path, it->first);
      GRASPKIT_TRY(config.class_weights[name], reader.Number(it->second, key_path));
    }
  }
  if (const YAML::Node regions = root[kRegions]) {
    if (!regions.IsMap())
      return reader.Bad(regions, kRegions, "must be a map of background file name to a list of polygons [[x, y], ...]");
    for (auto it = regions.begin(); it != regions.end(); ++it) {
      GRASPKIT_TRY(const std::string name, reader.Key(it->first, kRegions));
      const std::string key_path = std::string(kRegions) + "." + name;
      reader.NoteLine(key_path, it->first);
      if (!it->second.IsSequence()) return reader.Bad(it->second, key_path, "must be a list of polygons [[x, y], ...]");
      for (size_t i = 0; i < it->second.size(); ++i) {
        GRASPKIT_TRY(auto ring, reader.Points(it->second[i], fmt::format("{}[{}]", key_path, i)));
        config.regions[name].push_back(std::move(ring));
      }
    }
  }
  if (Status valid = config.Validate(); !valid) return reader.Placed(valid.error());
  return config;
}

Result<CompositeConfig> ReadCompositeConfig(const std::filesystem::path& path) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  return ParseCompositeConfig(text, path.string());
}

std::string WriteCompositeConfig(const CompositeConfig& config) {
  YAML::Node root = ParamsNode(CompositeParams(config));
  root[kPhotometric] = ParamsNode(JitterParams(config.photometric));
  YAML::Node weights(YAML::NodeType::Map);
  for (const auto& [name, weight] : config.class_weights) weights[name] = NumberNode(weight);
  weights.SetStyle(YAML::EmitterStyle::Flow);
  root[kClassWeights] = weights;
  YAML::Node regions(YAML::NodeType::Map);
  for (const auto& [name, polygons] : config.regions) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const auto& ring : polygons) {
      YAML::Node points(YAML::NodeType::Sequence);
      for (const Point& p : ring) {
        YAML::Node xy(YAML::NodeType::Sequence);
        xy.push_back(NumberNode(p.x));
        xy.push_back(NumberNode(p.y));
        points.push_back(xy);
      }
      list.push_back(points);
    }
    list.SetStyle(YAML::EmitterStyle::Flow);
    regions[name] = list;
  }
  root[kRegions] = regions;
  return ToYamlText(root);
}

}  // namespace graspkit::augment
