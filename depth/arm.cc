// SPDX-License-Identifier: MIT
#include "depth/arm.h"

#include <cmath>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/files.h"
#include "depth/yaml_fields.h"

namespace graspkit::depth {

namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string Line(const YAML::Node& node) { return "line " + std::to_string(node.Mark().line + 1); }

}  // namespace

Result<Arm> ParseArm(const std::string& yaml, const std::string& path) {
  GRASPKIT_TRY(YAML::Node root, LoadYaml(yaml, path));
  const YamlFields fields{path};
  if (!root.IsMap()) return Fail("an arm file is a map (name, shoulder_height_m, links_m, joints, ...)", path);
  Arm arm;
  bool have_links = false, have_joints = false;
  for (const auto& item : root) {
    GRASPKIT_TRY(const std::string key, fields.Key(item.first, "arm"));
    const YAML::Node& v = item.second;
    if (key == "name") {
      arm.name = v.Scalar();
    } else if (key == "shoulder_height_m") {
      GRASPKIT_TRY(arm.shoulder_height_m, fields.Number(v, key, -10, 10));
    } else if (key == "approach_distance_m") {
      GRASPKIT_TRY(arm.approach_distance_m, fields.Number(v, key, 0, 10));
    } else if (key == "plane_tolerance_deg") {
      GRASPKIT_TRY(arm.plane_tolerance_deg, fields.Number(v, key, 0, 90));
    } else if (key == "elbow") {
      if (v.Scalar() != "up" && v.Scalar() != "down") return Fail("elbow: must be up or down", path, Line(v));
      arm.elbow_up = v.Scalar() == "up";
    } else if (key == "links_m") {
      if (!v.IsSequence() || v.size() != 3) return Fail("links_m: three lengths (shoulder-elbow, elbow-wrist, wrist-tool)", path, Line(v));
      for (int i = 0; i < 3; ++i) {
        GRASPKIT_TRY(arm.links_m[i], fields.Number(v[i], fmt::format("links_m[{}]", i), i == 2 ? 0.0 : 1e-4, 10));
      }
      have_links = true;
    } else if (key == "joints") {
      if (!v.IsSequence() || v.size() != 4) return Fail("joints: four joints (base yaw, shoulder, elbow, wrist)", path, Line(v));
      for (int i = 0; i < 4; ++i) {
        const YAML::Node& j = v[i];
        if (!j.IsMap()) return Fail(fmt::format("joints[{}]: must be a map", i), path, Line(j));
        ArmJoint joint;
        for (const auto& f : j) {
          GRASPKIT_TRY(const std::string fk, fields.Key(f.first, fmt::format("joints[{}]", i)));
          const std::string where = fmt::format("joints[{}].{}", i, fk);
          if (fk == "name") joint.name = f.second.Scalar();
          else if (fk == "min_deg") { GRASPKIT_TRY(joint.min_deg, fields.Number(f.second, where, -720, 720)); }
          else if (fk == "max_deg") { GRASPKIT_TRY(joint.max_deg, fields.Number(f.second, where, -720, 720)); }
          else if (fk == "offset_deg") { GRASPKIT_TRY(joint.offset_deg, fields.Number(f.second, where, -720, 720)); }
          else return Fail(where + ": unknown key (known: name, min_deg, max_deg, offset_deg)", path, Line(f.first));
        }
        if (joint.min_deg > joint.max_deg) return Fail(fmt::format("joints[{}]: min_deg > max_deg", i), path, Line(j));
        if (joint.name.empty()) joint.name = fmt::format("joint{}", i + 1);
        arm.joints[i] = joint;
      }
      have_joints = true;
    } else {
      return Fail("unknown key '" + key +
                      "' (known: name, shoulder_height_m, links_m, elbow, approach_distance_m, plane_tolerance_deg, joints)",
                  path, Line(item.first));
    }
  }
  if (!have_links) return Fail("links_m is required", path);
  if (!have_joints) return Fail("joints is required (four: base yaw, shoulder, elbow, wrist)", path);
  return arm;
}

Result<Arm> ReadArm(const std::filesystem::path& path) {
  GRASPKIT_TRY(std::string text, ReadFile(path));
  return ParseArm(text, path.string());
}

ArmSolution SolveArm(const Arm& arm, const Eigen::Vector3d& p, const Eigen::Vector3d& approach) {
  ArmSolution s;
  const double r = std::hypot(p.x(), p.y());
  if (r < 1e-9) {
    s.reason = "the target is on the base's yaw axis";
    return s;
  }
  const double yaw = std::atan2(p.y(), p.x());
  const Eigen::Vector3d radial(std::cos(yaw), std::sin(yaw), 0), lateral(-std::sin(yaw), std::cos(yaw), 0);
  const Eigen::Vector3d a = approach.normalized();
  const double out_of_plane = std::asin(std::clamp(a.dot(lateral), -1.0, 1.0)) * kDeg;
  if (std::abs(out_of_plane) > arm.plane_tolerance_deg) {
    s.reason = fmt::format("the approach is {:.1f} deg out of the arm's vertical plane (a 4-DOF arm approaches only "
                           "in the plane through its yaw axis; tolerance {:.1f} deg)",
                           std::abs(out_of_plane), arm.plane_tolerance_deg);
    return s;
  }
  const double pitch = std::atan2(a.z(), a.dot(radial));  // the tool's direction in the plane
  const auto [l1, l2, l3] = arm.links_m;
  const double wr = r - l3 * std::cos(pitch), wz = p.z() - arm.shoulder_height_m - l3 * std::sin(pitch);
  const double d2 = wr * wr + wz * wz, d = std::sqrt(d2);
  if (d > l1 + l2) {
    s.reason = fmt::format("the wrist would be {:.0f} mm from the shoulder, beyond the arm's reach of {:.0f} mm", d * 1000,
                           (l1 + l2) * 1000);
    return s;
  }
  if (d < std::abs(l1 - l2)) {
    s.reason = fmt::format("the wrist would be {:.0f} mm from the shoulder, closer than the arm folds ({:.0f} mm)",
                           d * 1000, std::abs(l1 - l2) * 1000);
    return s;
  }
  const double cos_elbow = std::clamp((d2 - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0);
  const double elbow = (arm.elbow_up ? -1.0 : 1.0) * std::acos(cos_elbow);
  const double shoulder = std::atan2(wz, wr) - std::atan2(l2 * std::sin(elbow), l1 + l2 * std::cos(elbow));
  const double wrist = pitch - shoulder - elbow;
  const std::array<double, 4> model = {yaw, shoulder, elbow, wrist};
  for (int i = 0; i < 4; ++i) {
    double reading = model[i] * kDeg + arm.joints[i].offset_deg;
    reading = std::remainder(reading, 360.0);  // (-180, 180]
    s.joints_deg[i] = reading;
    if (reading < arm.joints[i].min_deg || reading > arm.joints[i].max_deg) {
      s.reason = fmt::format("joint {} would be at {:.1f} deg, outside [{:.1f}, {:.1f}]", arm.joints[i].name, reading,
                             arm.joints[i].min_deg, arm.joints[i].max_deg);
      return s;
    }
  }
  s.reachable = true;
  return s;
}

Eigen::Vector3d ArmToolPoint(const Arm& arm, const std::array<double, 4>& joints_deg) {
  double q[4];
  for (int i = 0; i < 4; ++i) q[i] = (joints_deg[i] - arm.joints[i].offset_deg) / kDeg;
  const double a1 = q[1], a2 = q[1] + q[2], a3 = q[1] + q[2] + q[3];
  const double r = arm.links_m[0] * std::cos(a1) + arm.links_m[1] * std::cos(a2) + arm.links_m[2] * std::cos(a3);
  const double z = arm.shoulder_height_m + arm.links_m[0] * std::sin(a1) + arm.links_m[1] * std::sin(a2) +
                   arm.links_m[2] * std::sin(a3);
  return {r * std::cos(q[0]), r * std::sin(q[0]), z};
}

}  // namespace graspkit::depth
