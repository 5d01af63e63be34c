// SPDX-License-Identifier: MIT
// Grasp rules per class, as RULES.yaml gives them:
//
//   top       the highest point near the centre (cylinders, boxes, cups): the centre of
//             the upper surface at its top height, approached straight down the table
//             normal
//   centroid  the centre of the upper surface, approached against its normal
//   handle    a mug's handle: the side the object sticks out to along its main axis,
//             the outer quarter of the object's extent on that side, its top centre
//   rim       a bowl's rim: the rim point nearest the robot base (the camera when the
//             base is unknown)
//
//   default: {rule: top}
//   classes:
//     mug: {rule: handle}
//     bowl: {rule: rim, prior_sigma_m: 0.004}
//   band_m: 0.006          # the upper surface: points within band_m of the top
//   prior_weight: 1.0      # pick order key = mean height - prior_weight * prior_sigma_m
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "core/error.h"

namespace graspkit::depth {

enum class GraspRuleKind { kTop, kCentroid, kHandle, kRim };

const char* GraspRuleName(GraspRuleKind kind);
Result<GraspRuleKind> ParseGraspRule(const std::string& name);

struct ClassRule {
  GraspRuleKind rule = GraspRuleKind::kTop;
  // How much the mean height of this class's upper surface varies between objects of the
  // class (metres): the sorting cell's prior; a class known to vary little is trusted more.
  double prior_sigma_m = 0;
};

struct RuleSet {
  ClassRule fallback;
  // Without a rules file: the fetch robot's rules, the handle of a mug and the rim of a
  // bowl, the top of everything else. A rules file's `classes` replace these.
  std::map<std::string, ClassRule> classes = {{"mug", {GraspRuleKind::kHandle, 0}}, {"bowl", {GraspRuleKind::kRim, 0}}};
  double band_m = 0.006;       // upper surface: points within this of the top height
  double prior_weight = 1.0;
  double min_points = 20;      // fewer valid depth points: no grasp for the object

  const ClassRule& For(const std::string& class_name) const;
};

Result<RuleSet> ParseRules(const std::string& yaml, const std::string& path);
Result<RuleSet> ReadRules(const std::filesystem::path& path);
std::string RulesYaml(const RuleSet& rules);

}  // namespace graspkit::depth
