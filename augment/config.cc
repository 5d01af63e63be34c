// SPDX-License-Identifier: MIT
#include "augment/config.h"

#include <fmt/format.h>

#include "augment/param_yaml.h"
#include "augment/registry.h"
#include "core/files.h"

namespace graspkit::augment {

namespace {

// Transforms by their `type`, each with its keys; compositions with their `transforms`.
class TransformReader {
 public:
  explicit TransformReader(YamlParamReader& reader) : reader_(reader) {}

  Result<std::unique_ptr<Transform>> Read(const YAML::Node& node, const std::string& where, bool in_one_of) {
    if (!node.IsMap()) return reader_.Bad(node, where, "must be a map with a 'type' key, such as {type: hflip, p: 0.5}");
    const YAML::Node type_node = node["type"];
    if (!type_node || !type_node.IsScalar()) return reader_.Bad(node, where, "needs a 'type' key naming the transform");
    const std::string type = type_node.Scalar();
    std::unique_ptr<Transform> transform = MakeTransform(type);
    if (!transform) {
      std::string known;
      for (const std::string& name : TransformTypes()) known += (known.empty() ? "" : ", ") + name;
      return reader_.Bad(type_node, where + ".type", fmt::format("unknown transform '{}' (known: {})", type, known));
    }
    std::vector<std::string> structural = {"type"};
    if (transform->children()) structural.push_back("transforms");
    GRASPKIT_RETURN_IF_ERROR(reader_.ReadParams(node, transform->Params(in_one_of), where + ".", structural));
    if (auto* kids = transform->children()) {
      const YAML::Node list = node["transforms"];
      if (!list) return reader_.Bad(node, where, fmt::format("{} needs a 'transforms' list", type));
      GRASPKIT_TRY(*kids, ReadList(list, where + ".transforms", type == "one_of"));
    }
    return transform;
  }

  Result<std::vector<std::unique_ptr<Transform>>> ReadList(const YAML::Node& list, const std::string& where, bool in_one_of) {
    if (!list.IsSequence()) return reader_.Bad(list, where, "must be a list of transforms");
    std::vector<std::unique_ptr<Transform>> out;
    for (size_t i = 0; i < list.size(); ++i) {
      GRASPKIT_TRY(auto transform, Read(list[i], fmt::format("{}[{}]", where, i), in_one_of));
      out.push_back(std::move(transform));
    }
    return out;
  }

 private:
  YamlParamReader& reader_;
};

YAML::Node TransformNode(const Transform& transform, bool in_one_of) {
  YAML::Node node(YAML::NodeType::Map);
  node["type"] = transform.type();
  for (const auto& entry : ParamsNode(transform.Params(in_one_of))) node[entry.first] = entry.second;
  if (const auto* kids = transform.children()) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const auto& child : *kids) list.push_back(TransformNode(*child, transform.type() == "one_of"));
    node["transforms"] = list;
  }
  return node;
}

YAML::Node ConfigNode(const PipelineConfig& config) {
  YAML::Node root = ParamsNode(ConfigParams(config));
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& transform : config.transforms) list.push_back(TransformNode(*transform, false));
  root["transforms"] = list;
  return root;
}

}  // namespace

Result<PipelineConfig> ParseConfig(const std::string& yaml, const std::string& path) {
  YamlParamReader reader(path);
  GRASPKIT_TRY(const YAML::Node root, reader.Load(yaml));
  if (!root.IsMap()) return reader.Bad(root, "(top level)", "must be a map with a 'transforms' list");
  PipelineConfig config;
  GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(root, ConfigParams(config), "", {"transforms"}));
  const YAML::Node list = root["transforms"];
  if (!list) return reader.Bad(root, "transforms", "the configuration needs a 'transforms' list");
  TransformReader transforms(reader);
  GRASPKIT_TRY(config.transforms, transforms.ReadList(list, "transforms", false));
  if (Status valid = config.Validate(); !valid) return reader.Placed(valid.error());
  return config;
}

Result<PipelineConfig> ReadConfig(const std::filesystem::path& path) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  return ParseConfig(text, path.string());
}

std::string WriteConfig(const PipelineConfig& config) { return ToYamlText(ConfigNode(config)); }

nlohmann::ordered_json ConfigJson(const PipelineConfig& config) { return YamlToJson(ConfigNode(config)); }

}  // namespace graspkit::augment
