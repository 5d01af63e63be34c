// SPDX-License-Identifier: MIT
#include "depth/grasp_rule.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/files.h"

namespace graspkit::depth {

const char* GraspRuleName(GraspRuleKind kind) {
  switch (kind) {
    case GraspRuleKind::kTop: return "top";
    case GraspRuleKind::kCentroid: return "centroid";
    case GraspRuleKind::kHandle: return "handle";
    case GraspRuleKind::kRim: return "rim";
  }
  return "?";
}

Result<GraspRuleKind> ParseGraspRule(const std::string& name) {
  for (GraspRuleKind k : {GraspRuleKind::kTop, GraspRuleKind::kCentroid, GraspRuleKind::kHandle, GraspRuleKind::kRim})
    if (name == GraspRuleName(k)) return k;
  return Fail("grasp rule must be top, centroid, handle or rim, not '" + name + "'");
}

const ClassRule& RuleSet::For(const std::string& class_name) const {
  auto it = classes.find(class_name);
  return it == classes.end() ? fallback : it->second;
}

namespace {

std::string Where(const YAML::Node& node, const std::string& key) {
  return "line " + std::to_string(node.Mark().line + 1) + ", " + key;
}

Result<ClassRule> ParseClassRule(const YAML::Node& node, const std::string& key, const std::string& path,
                                 ClassRule rule) {
  if (!node.IsMap()) return Fail("must be a map like {rule: top}", path, Where(node, key));
  for (const auto& item : node) {
    const std::string name = item.first.as<std::string>();
    try {
      if (name == "rule") {
        auto kind = ParseGraspRule(item.second.as<std::string>());
        if (!kind) return Fail(kind.error().message, path, Where(item.second, key + ".rule"));
        rule.rule = *kind;
      } else if (name == "prior_sigma_m") {
        rule.prior_sigma_m = item.second.as<double>();
        if (!(rule.prior_sigma_m >= 0 && rule.prior_sigma_m < 10))
          return Fail("must be within [0, 10) metres", path, Where(item.second, key + ".prior_sigma_m"));
      } else {
        return Fail("unknown key '" + name + "' (known: rule, prior_sigma_m)", path, Where(item.first, key));
      }
    } catch (const YAML::Exception&) {
      return Fail("is not a " + std::string(name == "rule" ? "rule name" : "number"), path, Where(item.second, key + "." + name));
    }
  }
  return rule;
}

}  // namespace

Result<RuleSet> ParseRules(const std::string& yaml, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    return Fail("not valid YAML: " + e.msg, path, "line " + std::to_string(e.mark.line + 1));
  }
  RuleSet rules;
  if (root.IsNull()) return rules;
  if (!root.IsMap()) return Fail("a rules file is a map (default, classes, band_m, prior_weight, min_points)", path);
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    const YAML::Node& value = item.second;
    if (key == "default") {
      GRASPKIT_TRY(rules.fallback, ParseClassRule(value, key, path, rules.fallback));
    } else if (key == "classes") {
      if (!value.IsMap()) return Fail("must map class names to rules", path, Where(value, key));
      rules.classes.clear();
      for (const auto& c : value) {
        const std::string name = c.first.as<std::string>();
        GRASPKIT_TRY(ClassRule rule, ParseClassRule(c.second, "classes." + name, path, rules.fallback));
        rules.classes[name] = rule;
      }
    } else if (key == "band_m" || key == "prior_weight" || key == "min_points") {
      double v = 0;
      try {
        v = value.as<double>();
      } catch (const YAML::Exception&) {
        return Fail("is not a number", path, Where(value, key));
      }
      if (key == "band_m") {
        if (!(v > 0 && v < 1)) return Fail("must be within (0, 1) metres", path, Where(value, key));
        rules.band_m = v;
      } else if (key == "prior_weight") {
        if (!(v >= 0 && v <= 100)) return Fail("must be within [0, 100]", path, Where(value, key));
        rules.prior_weight = v;
      } else {
        if (!(v >= 3 && v <= 1e6)) return Fail("must be within [3, 1e6]", path, Where(value, key));
        rules.min_points = v;
      }
    } else {
      return Fail("unknown key '" + key + "' (known: default, classes, band_m, prior_weight, min_points)", path,
                  Where(item.first, key));
    }
  }
  return rules;
}

Result<RuleSet> ReadRules(const std::filesystem::path& path) {
  GRASPKIT_TRY(std::string text, ReadFile(path));
  return ParseRules(text, path.string());
}

std::string RulesYaml(const RuleSet& rules) {
  auto rule_line = [](const ClassRule& r) {
    return fmt::format("{{rule: {}, prior_sigma_m: {:.6g}}}", GraspRuleName(r.rule), r.prior_sigma_m);
  };
  std::string out = "# graspkit grasp rules (docs/depth.md)\n";
  out += "default: " + rule_line(rules.fallback) + "\n";
  out += "band_m: " + fmt::format("{:.6g}", rules.band_m) + "\n";
  out += "prior_weight: " + fmt::format("{:.6g}", rules.prior_weight) + "\n";
  out += "min_points: " + fmt::format("{:.6g}", rules.min_points) + "\n";
  out += "classes:\n";
  for (const auto& [name, r] : rules.classes) out += "  " + name + ": " + rule_line(r) + "\n";
  return out;
}

}  // namespace graspkit::depth
