// SPDX-License-Identifier: MIT
#include "formats/yolo_yaml.h"

#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/files.h"
#include "formats/text_numbers.h"

namespace graspkit::formats {

namespace {

namespace fs = std::filesystem;

const std::set<std::string> kReserved = {"path", "names", "nc"};
const std::vector<std::string> kSplitKeys = {"train", "val", "test"};

nlohmann::json ToJson(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: {
      nlohmann::json out = nlohmann::json::array();
      for (const YAML::Node& item : node) out.push_back(ToJson(item));
      return out;
    }
    case YAML::NodeType::Map: {
      nlohmann::json out = nlohmann::json::object();
      for (const auto& item : node) out[item.first.as<std::string>()] = ToJson(item.second);
      return out;
    }
    case YAML::NodeType::Scalar: {
      const std::string text = node.Scalar();
      if (node.Tag() == "!") return text;  // quoted: a string
      if (const auto i = ParseInt(text)) return *i;
      if (const auto d = ParseDouble(text)) return *d;
      if (text == "true" || text == "True") return true;
      if (text == "false" || text == "False") return false;
      return text;
    }
    default: return nullptr;
  }
}

void Emit(YAML::Emitter& out, const nlohmann::json& value) {
  if (value.is_object()) {
    out << YAML::BeginMap;
    for (const auto& [key, item] : value.items()) {
      out << YAML::Key << key << YAML::Value;
      Emit(out, item);
    }
    out << YAML::EndMap;
  } else if (value.is_array()) {
    out << YAML::BeginSeq;
    for (const nlohmann::json& item : value) Emit(out, item);
    out << YAML::EndSeq;
  } else if (value.is_string()) {
    // Quoted when it would read back as something else ("1.0", "true", "null").
    const std::string text = value.get<std::string>();
    const bool ambiguous = ParseDouble(text) || text == "true" || text == "false" || text == "True" ||
                           text == "False" || text == "null" || text == "~" || text.empty();
    if (ambiguous) out << YAML::DoubleQuoted;
    out << text;
  } else if (value.is_null()) {
    out << YAML::Null;
  } else {
    out << value.dump();
  }
}

// The image sources a split's value names, resolved against `root`; empty when it names
// nothing that exists.
std::vector<fs::path> Sources(const YAML::Node& value, const fs::path& root) {
  std::vector<fs::path> out;
  auto add = [&](const YAML::Node& item) {
    if (!item.IsScalar()) return;
    fs::path p(item.Scalar());
    if (p.is_relative()) p = root / p;
    std::error_code ec;
    if (fs::exists(p, ec)) out.push_back(p.lexically_normal());
  };
  if (value.IsSequence())
    for (const YAML::Node& item : value) add(item);
  else
    add(value);
  return out;
}

}  // namespace

Result<YoloDataYaml> ReadDataYaml(const fs::path& file, Report& report) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    return Fail("cannot read file", file);
  } catch (const YAML::Exception& e) {
    return Fail("invalid YAML: " + e.msg, file, fmt::format("line {}, column {}", e.mark.line + 1, e.mark.column + 1));
  }
  if (!doc.IsMap()) return Fail("expected a map of keys (train, val, names, ...)", file);
  YoloDataYaml data;
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  data.root = folder;
  if (const YAML::Node path = doc["path"]; path && path.IsScalar() && !path.Scalar().empty()) {
    fs::path p(path.Scalar());
    std::error_code ec;
    if (p.is_absolute() && fs::is_directory(p, ec)) {
      data.root = p;
    } else if (p.is_relative() && fs::is_directory(folder / p, ec)) {
      data.root = (folder / p).lexically_normal();
    } else {
      report.Warn("data.yaml path '" + path.Scalar() +
                  "' is not a folder beside data.yaml: using data.yaml's folder (Ultralytics resolves a relative "
                  "path against its datasets_dir setting)");
    }
  }
  try {
    if (const YAML::Node names = doc["names"]) {
      data.has_names = true;
      if (names.IsSequence()) {
        for (const YAML::Node& name : names) data.names.push_back(name.as<std::string>());
      } else if (names.IsMap()) {
        for (const auto& item : names) {
          const std::optional<int64_t> index = ParseInt(item.first.Scalar());
          if (!index || *index < 0 || *index > 100000)
            return Fail("names: expected class indices 0, 1, ... as keys, got '" + item.first.Scalar() + "'", file,
                        fmt::format("line {}", item.first.Mark().line + 1));
          if (static_cast<size_t>(*index) >= data.names.size()) {
            const size_t old = data.names.size();
            data.names.resize(*index + 1);
            for (size_t k = old; k < data.names.size(); ++k) data.names[k] = std::to_string(k);
          }
          data.names[*index] = item.second.as<std::string>();
        }
      } else {
        return Fail("names: expected a list or a map of index: name", file,
                    fmt::format("line {}", names.Mark().line + 1));
      }
    }
    for (const auto& item : doc) {
      const std::string key = item.first.as<std::string>();
      if (kReserved.count(key)) continue;
      const bool split_key = std::find(kSplitKeys.begin(), kSplitKeys.end(), key) != kSplitKeys.end();
      std::vector<fs::path> sources = item.second.IsNull() ? std::vector<fs::path>{} : Sources(item.second, data.root);
      if (!sources.empty()) {
        if (const std::string why = UnsafeFileNameReason(key); !why.empty())
          return Fail("'" + Printable(key) + "' names images but cannot be a split (a folder name): " + why, file,
                      fmt::format("line {}", item.first.Mark().line + 1));
        data.splits.emplace_back(key, std::move(sources));
      } else if (split_key && !item.second.IsNull()) {
        report.Warn("data.yaml " + key + ": '" + YAML::Dump(item.second) + "' does not exist");
      } else if (!split_key) {
        data.extras[key] = ToJson(item.second);
      }
    }
  } catch (const YAML::Exception& e) {
    return Fail("invalid data.yaml: " + e.msg, file, fmt::format("line {}", e.mark.line + 1));
  }
  if (const YAML::Node nc = doc["nc"]; nc && data.has_names) {
    const std::optional<int64_t> count = nc.IsScalar() ? ParseInt(nc.Scalar()) : std::nullopt;
    if (!count || *count != static_cast<int64_t>(data.names.size()))
      return Fail(fmt::format("nc is {} but names has {} classes", nc.IsScalar() ? nc.Scalar() : "not a number",
                              data.names.size()),
                  file, fmt::format("line {}", nc.Mark().line + 1));
  }
  return data;
}

std::string FormatDataYaml(const std::vector<std::pair<std::string, std::string>>& splits,
                           const std::vector<std::string>& names, const Attributes& extras) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (const auto& [split, folder] : splits) out << YAML::Key << split << YAML::Value << folder;
  out << YAML::Key << "nc" << YAML::Value << names.size();
  out << YAML::Key << "names" << YAML::Value << YAML::BeginMap;
  for (size_t k = 0; k < names.size(); ++k) out << YAML::Key << k << YAML::Value << names[k];
  out << YAML::EndMap;
  for (const auto& [key, value] : extras) {
    if (kReserved.count(key) || std::find(kSplitKeys.begin(), kSplitKeys.end(), key) != kSplitKeys.end()) continue;
    out << YAML::Key << key << YAML::Value;
    Emit(out, value);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace graspkit::formats
