// SPDX-License-Identifier: MIT
// YAML maps read into and written from ParamList-described keys, with the file and the
// line in every error. Private to augment/ (it exposes yaml-cpp types): the synthesis
// configurations (composite.yaml, sequences.yaml) are read with it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "augment/params.h"
#include "core/error.h"

namespace graspkit::augment {

class YamlParamReader {
 public:
  explicit YamlParamReader(std::string path) : path_(std::move(path)) {}

  // Parses `text`; a syntax error names the file and the line.
  Result<YAML::Node> Load(const std::string& text) const;

  // An error at `node`'s line and key path: "path:line 5, objects: message".
  tl::unexpected<Error> Bad(const YAML::Node& node, const std::string& key_path, const std::string& message) const;
  // The error of a Validate() call (where = key path), placed at the line of that key.
  tl::unexpected<Error> Placed(const Error& error) const;

  // Reads every key of `map` into `params`; `prefix` starts each key path ("noise.").
  // Keys in `also_allowed` are skipped (the caller reads them); any other unknown key
  // fails, listing the known ones.
  Status ReadParams(const YAML::Node& map, const ParamList& params, const std::string& prefix,
                    const std::vector<std::string>& also_allowed = {});
  // Remembers the line of key `key_path` (for Placed) without reading it.
  void NoteLine(const std::string& key_path, const YAML::Node& key) { lines_[key_path] = key.Mark().line + 1; }

  // A map's key: plain text (YAML allows a list or a map as a key: `? [a, b]`), `where`
  // naming the map.
  Result<std::string> Key(const YAML::Node& key, const std::string& where) const;

  // Readers for the shapes ParamList has no type for.
  Result<double> Number(const YAML::Node& node, const std::string& key_path) const;
  Result<std::vector<Point>> Points(const YAML::Node& node, const std::string& key_path) const;

  const std::string& path() const { return path_; }

 private:
  Status ReadValue(const YAML::Node& node, const Param& param, const std::string& key_path) const;
  template <typename T>
  Result<T> Scalar(const YAML::Node& node, const std::string& key_path, const std::string& what) const;
  Result<std::vector<double>> Numbers(const YAML::Node& node, const std::string& key_path, size_t min_n, size_t max_n,
                                      const std::string& what) const;

  std::string path_;
  std::map<std::string, int> lines_;  // key path -> line
};

// The keys with their values, flow style, as an effective configuration shows them.
YAML::Node ParamsNode(const ParamList& params);
// A node as YAML text with a trailing newline.
std::string ToYamlText(const YAML::Node& node);
// YAML as JSON: maps, lists, and scalars as numbers, booleans and null where they read
// as such, strings otherwise. For effective configurations recorded in JSON.
nlohmann::ordered_json YamlToJson(const YAML::Node& node);
// How a node reads in an error message: 'text' for scalars, flow YAML otherwise.
std::string NodeText(const YAML::Node& node);

}  // namespace graspkit::augment
