// SPDX-License-Identifier: MIT
#include "depth/grasp_rule.h"

#include <fmt/format.h>

#include "core/files.h"
#include "depth/yaml_fields.h"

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

Result<ClassRule> ParseClassRule(const YamlFields& fields, const YAML::Node& node, const std::string& key, ClassRule rule) {
  if (!node.IsMap()) return fields.Bad(node, key, "must be a map like {rule: top}");
  GRASPKIT_RETURN_IF_ERROR(YamlMap(fields, node, key).Read({
      {"rule", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(std::string name, fields.Text(n, k));
         auto kind = ParseGraspRule(name);
         if (!kind) return fields.Bad(n, k, kind.error().message);
         rule.rule = *kind;
         return {};
       }},
      {"prior_sigma_m", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(rule.prior_sigma_m, fields.Number(n, k, 0, 10));
         return {};
       }},
  }));
  return rule;
}

}  // namespace

Result<RuleSet> ParseRules(const std::string& yaml, const std::string& path) {
  GRASPKIT_TRY(YAML::Node root, LoadYaml(yaml, path));
  RuleSet rules;
  if (root.IsNull()) return rules;
  const YamlFields fields{path};
  GRASPKIT_RETURN_IF_ERROR(YamlMap(fields, root, "").Read({
      {"default", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(rules.fallback, ParseClassRule(fields, n, k, rules.fallback));
         return {};
       }},
      {"classes", [&](const YAML::Node& n, const std::string& k) -> Status {
         if (!n.IsMap()) return fields.Bad(n, k, "must map class names to rules");
         rules.classes.clear();
         for (const auto& c : n) {
           GRASPKIT_TRY(const std::string name, fields.Key(c.first, k));
           GRASPKIT_TRY(ClassRule rule, ParseClassRule(fields, c.second, k + "." + name, rules.fallback));
           rules.classes[name] = rule;
         }
         return {};
       }},
      {"band_m", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(rules.band_m, fields.Number(n, k, 1e-6, 0.999999));
         return {};
       }},
      {"prior_weight", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(rules.prior_weight, fields.Number(n, k, 0, 100));
         return {};
       }},
      {"min_points", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(rules.min_points, fields.Number(n, k, 3, 1e6));
         return {};
       }},
  }));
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
