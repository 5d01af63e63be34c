// SPDX-License-Identifier: MIT
// How depth/'s configuration files (scenes.yaml, RULES.yaml, ARM.yaml) are read: every
// error names the file, the line and the key. Private to depth/ (it exposes yaml-cpp).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/error.h"

namespace graspkit::depth {

// Parses `text`; a syntax error names the file and the line.
Result<YAML::Node> LoadYaml(const std::string& text, const std::string& path);

// Typed values of one file's nodes.
struct YamlFields {
  const std::string& path;

  // "key: message" at the node's line.
  tl::unexpected<Error> Bad(const YAML::Node& node, const std::string& key, const std::string& message) const;
  Result<double> Number(const YAML::Node& node, const std::string& key, double lo, double hi) const;
  Result<std::vector<double>> Numbers(const YAML::Node& node, const std::string& key, size_t n, double lo,
                                      double hi) const;
  Result<std::string> Text(const YAML::Node& node, const std::string& key) const;
  // A map's key: plain text (YAML allows a list or a map as a key: `? [a, b]`), `where`
  // naming the map.
  Result<std::string> Key(const YAML::Node& key, const std::string& where) const;
  Result<bool> Flag(const YAML::Node& node, const std::string& key) const;
};

// Reads one map's keys, each by its handler; an unknown key fails listing the known ones.
class YamlMap {
 public:
  using Handler = std::function<Status(const YAML::Node&, const std::string& key_path)>;

  YamlMap(const YamlFields& fields, const YAML::Node& map, std::string prefix)
      : fields_(fields), map_(map), prefix_(std::move(prefix)) {}

  Status Read(const std::map<std::string, Handler>& handlers) const;
  std::string Path(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

 private:
  const YamlFields& fields_;
  const YAML::Node& map_;
  std::string prefix_;
};

}  // namespace graspkit::depth
