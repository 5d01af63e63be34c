// SPDX-License-Identifier: MIT
#include "calib/transform_io.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace graspkit::calib {
namespace {

void Emit(YAML::Emitter& out, const nlohmann::ordered_json& value) {
  if (value.is_object()) {
    out << YAML::BeginMap;
    for (const auto& [key, item] : value.items()) {
      out << YAML::Key << key << YAML::Value;
      Emit(out, item);
    }
    out << YAML::EndMap;
  } else if (value.is_array()) {
    const bool flat = std::all_of(value.begin(), value.end(), [](const auto& v) { return v.is_primitive(); });
    out << (flat ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& item : value) Emit(out, item);
    out << YAML::EndSeq;
  } else if (value.is_string()) {
    out << value.get<std::string>();
  } else if (value.is_boolean()) {
    out << value.get<bool>();
  } else if (value.is_number_integer()) {
    out << value.get<int64_t>();
  } else if (value.is_number()) {
    out << fmt::format("{}", value.get<double>());
  } else {
    out << YAML::Null;
  }
}

}  // namespace

nlohmann::ordered_json TransformJson(const Rigid& parent_from_child, const std::string& parent,
                                     const std::string& child) {
  const Eigen::Vector3d t = parent_from_child.translation();
  const Eigen::Quaterniond q = CanonicalQuaternion(parent_from_child.rotation());
  const Eigen::Vector3d rpy = RollPitchYaw(parent_from_child.rotation());
  nlohmann::ordered_json out;
  out["parent_frame"] = parent;
  out["child_frame"] = child;
  out["convention"] = "p_in_" + parent + " = " + parent + "_from_" + child + " * p_in_" + child;
  out["translation_m"] = {t.x(), t.y(), t.z()};
  out["translation_mm"] = {t.x() * 1000, t.y() * 1000, t.z() * 1000};
  out["quaternion_xyzw"] = {q.x(), q.y(), q.z(), q.w()};
  out["quaternion_wxyz"] = {q.w(), q.x(), q.y(), q.z()};
  out["rpy_rad"] = {rpy.x(), rpy.y(), rpy.z()};
  out["rpy_deg"] = {rpy.x() * 180 / M_PI, rpy.y() * 180 / M_PI, rpy.z() * 180 / M_PI};
  const Eigen::Matrix4d m = parent_from_child.matrix();
  out["matrix"] = nlohmann::ordered_json::array();
  for (int r = 0; r < 4; ++r) out["matrix"].push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return out;
}

std::string StaticTransformPublisher(const Rigid& parent_from_child, const std::string& parent,
                                     const std::string& child) {
  const Eigen::Vector3d t = parent_from_child.translation();
  const Eigen::Quaterniond q = CanonicalQuaternion(parent_from_child.rotation());
  return fmt::format(
      "ros2 run tf2_ros static_transform_publisher --x {:.9g} --y {:.9g} --z {:.9g} --qx {:.9g} --qy {:.9g} --qz {:.9g} "
      "--qw {:.9g} --frame-id {} --child-frame-id {}",
      t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w(), parent, child);
}

std::string JsonToYaml(const nlohmann::ordered_json& value) {
  YAML::Emitter out;
  Emit(out, value);
  return std::string(out.c_str()) + "\n";
}

}  // namespace graspkit::calib
