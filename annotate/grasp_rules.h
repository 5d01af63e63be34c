// SPDX-License-Identifier: MIT
// Grasp labels derived from object geometry, for datasets labelled without grasps: a
// parallel two-finger gripper closes across the object's narrow side, and objects wider
// than the gripper's maximum opening get none. All in the pixel frame; the grasp angle is
// the closing direction, clockwise on screen from +x, in [-pi/2, pi/2) (core/geometry.h).
#pragma once

#include <optional>
#include <string>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::annotate {

enum class GraspRule {
  // The object's rotated box (its own, or the minimum-area one of a polygon, mask, box or
  // point set): centre = box centre, fingers close along the box's short side, needed
  // opening = the short side.
  kNarrowSide,
  // Principal axes of the object's region (second moments of a mask's pixels or of a
  // polygon's area; of the points for point sets and polylines): centre = centroid,
  // moved to the middle of the region's extent across the long axis; fingers close along
  // the minor axis; needed opening = the region's full extent along it. The moving-object
  // paper's grasp from the object's contour.
  kPrincipalAxes,
};

// "narrow-side", "principal-axes".
const char* GraspRuleName(GraspRule rule);
Result<GraspRule> ParseGraspRule(const std::string& name);

struct GraspRuleOptions {
  GraspRule rule = GraspRule::kNarrowSide;
  // The gripper's maximum opening, px (> 0); objects needing more get no grasp.
  // 0 = no limit.
  double max_opening_px = 0;
  double clearance_px = 0;  // added to the needed opening, px (>= 0)
  double jaw_px = 10;       // finger width across the closing direction, px (> 0)
  // Objects that already carry grasps keep them unless this is set.
  bool replace_existing = false;

  Status Validate() const;
};

enum class GraspSkip {
  kNone,
  kTooWide,      // needed opening + clearance > max_opening_px
  kUnsupported,  // geometry without extent to grasp (an empty shape, a grasp itself)
};

struct GraspOutcome {
  std::optional<Grasp> grasp;
  GraspSkip skip = GraspSkip::kNone;
  double needed_opening_px = 0;  // what the object needs before clearance
  bool ambiguous_axis = false;   // no clear long axis (round or square): angle arbitrary
};

// One object's grasp under the rule. Masks are read in their own frame (they cover the
// image), so the grasp is in image pixels for every kind.
GraspOutcome DeriveGrasp(const Geometry& geometry, const GraspRuleOptions& options);

// Adds a derived grasp to every object of `dataset` (keeping existing grasps unless
// options.replace_existing) and counts in `report` what was derived and what was not,
// and why.
void DeriveGrasps(Dataset& dataset, const GraspRuleOptions& options, Report& report);

}  // namespace graspkit::annotate
