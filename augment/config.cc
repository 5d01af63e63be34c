// SPDX-License-Identifier: MIT
#include "augment/config.h"

#include <map>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "augment/registry.h"
#include "core/files.h"

namespace graspkit::augment {

namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  tl::unexpected<Error> Bad(const YAML::Node& node, const std::string& key_path, const std::string& message) const {
    return Fail(message, path_, fmt::format("line {}, {}", node.Mark().line + 1, key_path));
  }
  // The error of a Validate() call, placed at the line of the key it names.
  tl::unexpected<Error> Placed(const Error& error) const {
    auto it = lines_.find(error.where);
    const std::string where = it == lines_.end() ? error.where : fmt::format("line {}, {}", it->second, error.where);
    return Fail(error.message, path_, where);
  }

  Status ReadParams(const YAML::Node& map, const ParamList& params, const std::string& prefix,
                    const std::vector<std::string>& also_allowed) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      const std::string key_path = prefix + key;
      lines_[key_path] = it->first.Mark().line + 1;
      if (std::find(also_allowed.begin(), also_allowed.end(), key) != also_allowed.end()) continue;
      const Param* param = params.Find(key);
      if (!param) {
        std::string known;
        for (const Param& p : params.params()) known += (known.empty() ? "" : ", ") + p.key;
        return Bad(it->first, key_path, fmt::format("unknown key '{}' (known: {})", key, known));
      }
      GRASPKIT_RETURN_IF_ERROR(ReadValue(it->second, *param, key_path));
    }
    return {};
  }

  Result<std::unique_ptr<Transform>> ReadTransform(const YAML::Node& node, const std::string& where, bool in_one_of) {
    if (!node.IsMap()) return Bad(node, where, "must be a map with a 'type' key, such as {type: hflip, p: 0.5}");
    const YAML::Node type_node = node["type"];
    if (!type_node || !type_node.IsScalar()) return Bad(node, where, "needs a 'type' key naming the transform");
    const std::string type = type_node.as<std::string>();
    std::unique_ptr<Transform> transform = MakeTransform(type);
    if (!transform) {
      std::string known;
      for (const std::string& name : TransformTypes()) known += (known.empty() ? "" : ", ") + name;
      return Bad(type_node, where + ".type", fmt::format("unknown transform '{}' (known: {})", type, known));
    }
    std::vector<std::string> structural = {"type"};
    if (transform->children()) structural.push_back("transforms");
    GRASPKIT_RETURN_IF_ERROR(ReadParams(node, transform->Params(in_one_of), where + ".", structural));
    if (auto* kids = transform->children()) {
      const YAML::Node list = node["transforms"];
      if (!list) return Bad(node, where, fmt::format("{} needs a 'transforms' list", type));
      GRASPKIT_TRY(*kids, ReadList(list, where + ".transforms", type == "one_of"));
    }
    return transform;
  }

  Result<std::vector<std::unique_ptr<Transform>>> ReadList(const YAML::Node& list, const std::string& where, bool in_one_of) {
    if (!list.IsSequence()) return Bad(list, where, "must be a list of transforms");
    std::vector<std::unique_ptr<Transform>> out;
    for (size_t i = 0; i < list.size(); ++i) {
      GRASPKIT_TRY(auto transform, ReadTransform(list[i], fmt::format("{}[{}]", where, i), in_one_of));
      out.push_back(std::move(transform));
    }
    return out;
  }

 private:
  template <typename T>
  Result<T> Scalar(const YAML::Node& node, const std::string& key_path, const std::string& what) const {
    T value{};
    if (!node.IsScalar() || !YAML::convert<T>::decode(node, value))
      return Bad(node, key_path, fmt::format("must be {}, got {}", what, Text(node)));
    return value;
  }

  Result<std::vector<double>> Numbers(const YAML::Node& node, const std::string& key_path, size_t min_n, size_t max_n,
                                      const std::string& what) const {
    if (!node.IsSequence() || node.size() < min_n || node.size() > max_n)
      return Bad(node, key_path, fmt::format("must be {}, got {}", what, Text(node)));
    std::vector<double> out;
    for (const YAML::Node& item : node) {
      GRASPKIT_TRY(double v, Scalar<double>(item, key_path, what));
      out.push_back(v);
    }
    return out;
  }

  Status ReadValue(const YAML::Node& node, const Param& param, const std::string& key_path) {
    return std::visit(
        Overloaded{
            [&](double* v) -> Status {
              GRASPKIT_TRY(*v, Scalar<double>(node, key_path, "a number"));
              return {};
            },
            [&](int* v) -> Status {
              GRASPKIT_TRY(*v, Scalar<int>(node, key_path, "a whole number"));
              return {};
            },
            [&](uint64_t* v) -> Status {
              GRASPKIT_TRY(*v, Scalar<uint64_t>(node, key_path, "a whole number >= 0"));
              return {};
            },
            [&](bool* v) -> Status {
              GRASPKIT_TRY(*v, Scalar<bool>(node, key_path, "true or false"));
              return {};
            },
            [&](Range* v) -> Status {
              if (node.IsScalar()) {
                GRASPKIT_TRY(double x, Scalar<double>(node, key_path, "a number or a list [low, high]"));
                *v = {x, x};
                return {};
              }
              GRASPKIT_TRY(auto xs, Numbers(node, key_path, 2, 2, "a number or a list [low, high]"));
              *v = {xs[0], xs[1]};
              return {};
            },
            [&](cv::Size* v) -> Status {
              if (!node.IsSequence() || node.size() != 2)
                return Bad(node, key_path, fmt::format("must be [width, height], got {}", Text(node)));
              GRASPKIT_TRY(int w, Scalar<int>(node[0], key_path, "[width, height] in whole pixels"));
              GRASPKIT_TRY(int h, Scalar<int>(node[1], key_path, "[width, height] in whole pixels"));
              *v = {w, h};
              return {};
            },
            [&](cv::Scalar* v) -> Status {
              if (node.IsScalar()) {
                GRASPKIT_TRY(double x, Scalar<double>(node, key_path, "a number or a list [b, g, r]"));
                *v = cv::Scalar::all(x);
                return {};
              }
              GRASPKIT_TRY(auto xs, Numbers(node, key_path, 1, 4, "a number or a list [b, g, r]"));
              *v = cv::Scalar::all(xs.size() == 1 ? xs[0] : 0);
              for (size_t i = 0; i < xs.size(); ++i) (*v)[static_cast<int>(i)] = xs[i];
              return {};
            },
            [&](std::optional<Point>* v) -> Status {
              if (node.IsNull()) {
                v->reset();
                return {};
              }
              GRASPKIT_TRY(auto xs, Numbers(node, key_path, 2, 2, "a list [x, y] or null"));
              *v = Point{xs[0], xs[1]};
              return {};
            },
            [&](Choice& c) -> Status {
              const std::string text = node.IsScalar() ? node.as<std::string>() : "";
              if (std::find(c.names.begin(), c.names.end(), text) == c.names.end()) {
                std::string names;
                for (const std::string& n : c.names) names += (names.empty() ? "" : ", ") + n;
                return Bad(node, key_path, fmt::format("must be one of {}, got {}", names, Text(node)));
              }
              c.set(text);
              return {};
            },
        },
        const_cast<Param::Target&>(param.target));
  }

  static std::string Text(const YAML::Node& node) {
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    YAML::Emitter out;
    out << YAML::Flow << node;
    return out.c_str();
  }

  std::string path_;
  std::map<std::string, int> lines_;  // key path -> line, for Validate() errors
};

YAML::Node ParamsNode(const ParamList& params) {
  YAML::Node node(YAML::NodeType::Map);
  for (const Param& p : params.params()) {
    YAML::Node value = YAML::Load(ValueText(p));
    value.SetStyle(YAML::EmitterStyle::Flow);
    node[p.key] = value;
  }
  return node;
}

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

nlohmann::ordered_json ParamsJson(const ParamList& params) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const Param& p : params.params()) {
    j[p.key] = std::visit(
        Overloaded{
            [](const double* v) { return nlohmann::ordered_json(*v); },
            [](const int* v) { return nlohmann::ordered_json(*v); },
            [](const uint64_t* v) { return nlohmann::ordered_json(*v); },
            [](const bool* v) { return nlohmann::ordered_json(*v); },
            [](const Range* v) { return nlohmann::ordered_json::array({v->lo, v->hi}); },
            [](const cv::Size* v) { return nlohmann::ordered_json::array({v->width, v->height}); },
            [](const cv::Scalar* v) { return nlohmann::ordered_json::array({(*v)[0], (*v)[1], (*v)[2], (*v)[3]}); },
            [](const std::optional<Point>* v) {
              return *v ? nlohmann::ordered_json::array({(*v)->x, (*v)->y}) : nlohmann::ordered_json(nullptr);
            },
            [](const Choice& c) { return nlohmann::ordered_json(c.get()); },
        },
        p.target);
  }
  return j;
}

nlohmann::ordered_json TransformJson(const Transform& transform, bool in_one_of) {
  nlohmann::ordered_json j;
  j["type"] = transform.type();
  const nlohmann::ordered_json params = ParamsJson(transform.Params(in_one_of));
  for (const auto& [key, value] : params.items()) j[key] = value;
  if (const auto* kids = transform.children()) {
    j["transforms"] = nlohmann::ordered_json::array();
    for (const auto& child : *kids) j["transforms"].push_back(TransformJson(*child, transform.type() == "one_of"));
  }
  return j;
}

}  // namespace

nlohmann::ordered_json ConfigJson(const PipelineConfig& config) {
  nlohmann::ordered_json j = ParamsJson(ConfigParams(config));
  j["transforms"] = nlohmann::ordered_json::array();
  for (const auto& transform : config.transforms) j["transforms"].push_back(TransformJson(*transform, false));
  return j;
}

Result<PipelineConfig> ParseConfig(const std::string& yaml, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    return Fail("not valid YAML: " + e.msg, path, fmt::format("line {}", e.mark.line + 1));
  }
  Reader reader(path);
  if (!root.IsMap()) return reader.Bad(root, "(top level)", "must be a map with a 'transforms' list");
  PipelineConfig config;
  GRASPKIT_RETURN_IF_ERROR(reader.ReadParams(root, ConfigParams(config), "", {"transforms"}));
  if (const YAML::Node list = root["transforms"]) {
    GRASPKIT_TRY(config.transforms, reader.ReadList(list, "transforms", false));
  } else {
    return reader.Bad(root, "transforms", "the configuration needs a 'transforms' list");
  }
  if (Status valid = config.Validate(); !valid) return reader.Placed(valid.error());
  return config;
}

Result<PipelineConfig> ReadConfig(const std::filesystem::path& path) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  return ParseConfig(text, path.string());
}

std::string WriteConfig(const PipelineConfig& config) {
  YAML::Node root = ParamsNode(ConfigParams(config));
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& transform : config.transforms) list.push_back(TransformNode(*transform, false));
  root["transforms"] = list;
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace graspkit::augment
