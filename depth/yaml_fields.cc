// SPDX-License-Identifier: MIT
#include "depth/yaml_fields.h"

#include <cmath>
#include <sstream>

namespace graspkit::depth {

namespace {

std::string Format(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

Result<YAML::Node> LoadYaml(const std::string& text, const std::string& path) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    return Fail("not valid YAML: " + e.msg, path, "line " + std::to_string(e.mark.line + 1));
  }
}

tl::unexpected<Error> YamlFields::Bad(const YAML::Node& node, const std::string& key, const std::string& message) const {
  return Fail(key + ": " + message, path, "line " + std::to_string(node.Mark().line + 1));
}

Result<double> YamlFields::Number(const YAML::Node& node, const std::string& key, double lo, double hi) const {
  double v = 0;
  try {
    if (!node.IsScalar()) return Bad(node, key, "must be a number");
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    return Bad(node, key, "must be a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(v) || v < lo || v > hi)
    return Bad(node, key, "must be within [" + Format(lo) + ", " + Format(hi) + "], got " + node.Scalar());
  return v;
}

Result<std::vector<double>> YamlFields::Numbers(const YAML::Node& node, const std::string& key, size_t n, double lo,
                                                double hi) const {
  if (!node.IsSequence() || node.size() != n) return Bad(node, key, "must be a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i) {
    GRASPKIT_TRY(double v, Number(node[i], key + "[" + std::to_string(i) + "]", lo, hi));
    out.push_back(v);
  }
  return out;
}

Result<std::string> YamlFields::Text(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) return Bad(node, key, "must be text");
  return node.Scalar();
}

Result<std::string> YamlFields::Key(const YAML::Node& key, const std::string& where) const {
  if (!key.IsScalar()) return Bad(key, where, "a key must be plain text, not a list or a map");
  return key.Scalar();
}

Result<bool> YamlFields::Flag(const YAML::Node& node, const std::string& key) const {
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    return Bad(node, key, "must be true or false");
  }
}

Status YamlMap::Read(const std::map<std::string, Handler>& handlers) const {
  if (!map_.IsMap()) return fields_.Bad(map_, prefix_.empty() ? "configuration" : prefix_, "must be a map");
  for (const auto& item : map_) {
    GRASPKIT_TRY(const std::string key, fields_.Key(item.first, prefix_.empty() ? "configuration" : prefix_));
    auto it = handlers.find(key);
    if (it == handlers.end()) {
      std::string known;
      for (const auto& [name, unused] : handlers) known += (known.empty() ? "" : ", ") + name;
      return fields_.Bad(item.first, Path(key), "unknown key (known: " + known + ")");
    }
    GRASPKIT_RETURN_IF_ERROR(it->second(item.second, Path(key)));
  }
  return {};
}

}  // namespace graspkit::depth
