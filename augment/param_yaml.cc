// SPDX-License-Identifier: MIT
#include "augment/param_yaml.h"

#include <algorithm>

#include <fmt/format.h>

namespace graspkit::augment {

Result<YAML::Node> YamlParamReader::Load(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return Fail("not valid YAML: " + e.msg, path_, fmt::format("line {}", e.mark.line + 1));
  }
}

tl::unexpected<Error> YamlParamReader::Bad(const YAML::Node& node, const std::string& key_path,
                                           const std::string& message) const {
  return Fail(message, path_, fmt::format("line {}, {}", node.Mark().line + 1, key_path));
}

tl::unexpected<Error> YamlParamReader::Placed(const Error& error) const {
  // A rule about `a.b[2]` is placed at the line of `a.b` when the item has none.
  std::string key = error.where;
  auto it = lines_.find(key);
  while (it == lines_.end() && key.find_last_of(".[") != std::string::npos) {
    key = key.substr(0, key.find_last_of(".["));
    it = lines_.find(key);
  }
  const std::string where = it == lines_.end() ? error.where : fmt::format("line {}, {}", it->second, error.where);
  return Fail(error.message, path_, where);
}

Result<std::string> YamlParamReader::Key(const YAML::Node& key, const std::string& where) const {
  if (!key.IsScalar()) return Bad(key, where, "a key must be plain text, not a list or a map");
  return key.Scalar();
}

Status YamlParamReader::ReadParams(const YAML::Node& map, const ParamList& params, const std::string& prefix,
                                   const std::vector<std::string>& also_allowed) {
  if (!map.IsMap()) return Bad(map, prefix.empty() ? "(top level)" : prefix.substr(0, prefix.size() - 1), "must be a map of keys");
  for (auto it = map.begin(); it != map.end(); ++it) {
    GRASPKIT_TRY(const std::string key, Key(it->first, prefix.empty() ? "(top level)" : prefix.substr(0, prefix.size() - 1)));
    const std::string key_path = prefix + key;
    NoteLine(key_path, it->first);
    if (std::find(also_allowed.begin(), also_allowed.end(), key) != also_allowed.end()) continue;
    const Param* param = params.Find(key);
    if (!param) {
      std::string known;
      for (const Param& p : params.params()) known += (known.empty() ? "" : ", ") + p.key;
      for (const std::string& k : also_allowed) known += (known.empty() ? "" : ", ") + k;
      return Bad(it->first, key_path, fmt::format("unknown key '{}' (known: {})", key, known));
    }
    GRASPKIT_RETURN_IF_ERROR(ReadValue(it->second, *param, key_path));
  }
  return {};
}

template <typename T>
Result<T> YamlParamReader::Scalar(const YAML::Node& node, const std::string& key_path, const std::string& what) const {
  T value{};
  if (!node.IsScalar() || !YAML::convert<T>::decode(node, value))
    return Bad(node, key_path, fmt::format("must be {}, got {}", what, NodeText(node)));
  return value;
}

Result<std::vector<double>> YamlParamReader::Numbers(const YAML::Node& node, const std::string& key_path, size_t min_n,
                                                     size_t max_n, const std::string& what) const {
  if (!node.IsSequence() || node.size() < min_n || node.size() > max_n)
    return Bad(node, key_path, fmt::format("must be {}, got {}", what, NodeText(node)));
  std::vector<double> out;
  for (const YAML::Node& item : node) {
    GRASPKIT_TRY(double v, Scalar<double>(item, key_path, what));
    out.push_back(v);
  }
  return out;
}

Result<double> YamlParamReader::Number(const YAML::Node& node, const std::string& key_path) const {
  return Scalar<double>(node, key_path, "a number");
}

Result<std::vector<Point>> YamlParamReader::Points(const YAML::Node& node, const std::string& key_path) const {
  const std::string what = "a list of [x, y] points";
  if (!node.IsSequence()) return Bad(node, key_path, fmt::format("must be {}, got {}", what, NodeText(node)));
  std::vector<Point> out;
  for (const YAML::Node& item : node) {
    GRASPKIT_TRY(auto xy, Numbers(item, key_path, 2, 2, what));
    out.push_back({xy[0], xy[1]});
  }
  return out;
}

Status YamlParamReader::ReadValue(const YAML::Node& node, const Param& param, const std::string& key_path) const {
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
            const std::string what = "a number or a list [low, high]";
            if (node.IsScalar()) {
              GRASPKIT_TRY(double x, Scalar<double>(node, key_path, what));
              *v = {x, x};
              return {};
            }
            GRASPKIT_TRY(auto xs, Numbers(node, key_path, 2, 2, what));
            *v = {xs[0], xs[1]};
            return {};
          },
          [&](cv::Size* v) -> Status {
            const std::string what = "[width, height] in whole pixels";
            if (!node.IsSequence() || node.size() != 2)
              return Bad(node, key_path, fmt::format("must be {}, got {}", what, NodeText(node)));
            GRASPKIT_TRY(int w, Scalar<int>(node[0], key_path, what));
            GRASPKIT_TRY(int h, Scalar<int>(node[1], key_path, what));
            *v = {w, h};
            return {};
          },
          [&](cv::Scalar* v) -> Status {
            const std::string what = "a number or a list [b, g, r]";
            if (node.IsScalar()) {
              GRASPKIT_TRY(double x, Scalar<double>(node, key_path, what));
              *v = cv::Scalar::all(x);
              return {};
            }
            GRASPKIT_TRY(auto xs, Numbers(node, key_path, 1, 4, what));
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
          [&](const Choice& c) -> Status {
            const std::string text = node.IsScalar() ? node.Scalar() : "";
            if (std::find(c.names.begin(), c.names.end(), text) == c.names.end()) {
              std::string names;
              for (const std::string& n : c.names) names += (names.empty() ? "" : ", ") + n;
              return Bad(node, key_path, fmt::format("must be one of {}, got {}", names, NodeText(node)));
            }
            c.set(text);
            return {};
          },
      },
      param.target);
}

YAML::Node ParamsNode(const ParamList& params) {
  YAML::Node node(YAML::NodeType::Map);
  for (const Param& p : params.params()) {
    YAML::Node value = YAML::Load(ValueText(p));
    value.SetStyle(YAML::EmitterStyle::Flow);
    node[p.key] = value;
  }
  return node;
}

std::string ToYamlText(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

nlohmann::ordered_json YamlToJson(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (auto it = node.begin(); it != node.end(); ++it) j[it->first.Scalar()] = YamlToJson(it->second);
    return j;
  }
  if (node.IsSequence()) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const YAML::Node& item : node) j.push_back(YamlToJson(item));
    return j;
  }
  if (!node.IsScalar() || node.Scalar() == "null" || node.Scalar() == "~") return nullptr;
  int64_t whole = 0;
  uint64_t large = 0;
  double number = 0;
  bool flag = false;
  if (YAML::convert<int64_t>::decode(node, whole)) return whole;
  if (YAML::convert<uint64_t>::decode(node, large)) return large;
  if (YAML::convert<double>::decode(node, number)) return number;
  if (YAML::convert<bool>::decode(node, flag)) return flag;
  return node.Scalar();
}

std::string NodeText(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

}  // namespace graspkit::augment
