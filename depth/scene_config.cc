// SPDX-License-Identifier: MIT
#include "depth/scene_config.h"

#include <cmath>


#include "core/files.h"
#include "depth/yaml_fields.h"
#include "formats/format.h"

namespace graspkit::depth {

namespace {

// The configuration's own shapes of value: a range and a colour.
Result<Span> SpanOf(const YamlFields& r, const YAML::Node& node, const std::string& key, double lo, double hi) {
  if (node.IsScalar()) {
    GRASPKIT_TRY(double v, r.Number(node, key, lo, hi));
    return Span{v, v};
  }
  GRASPKIT_TRY(std::vector<double> v, r.Numbers(node, key, 2, lo, hi));
  if (v[0] > v[1]) return r.Bad(node, key, "[lo, hi] needs lo <= hi");
  return Span{v[0], v[1]};
}

Result<std::array<int, 3>> Colour(const YamlFields& r, const YAML::Node& node, const std::string& key) {
  GRASPKIT_TRY(std::vector<double> v, r.Numbers(node, key, 3, 0, 255));
  return std::array<int, 3>{static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2])};
}

Result<SolidKind> ParseShape(const std::string& name) {
  for (SolidKind k : {SolidKind::kCylinder, SolidKind::kBox, SolidKind::kCup, SolidKind::kMug, SolidKind::kBowl})
    if (name == SolidKindName(k)) return k;
  return Fail("shape must be cylinder, box, cup, mug or bowl, not '" + name + "'");
}

Result<ObjectClass> ParseClass(const YamlFields& r, const YAML::Node& node, const std::string& key) {
  ObjectClass c;
  YamlMap map(r, node, key);
  auto span = [&](Span& field, double hi) {
    return [&field, &r, hi](const YAML::Node& n, const std::string& k) -> Status {
      GRASPKIT_TRY(field, SpanOf(r, n, k, 0.001, hi));
      return {};
    };
  };
  bool shape_given = false;
  GRASPKIT_RETURN_IF_ERROR(map.Read({
      {"name", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(c.name, r.Text(n, k));
         return {};
       }},
      {"shape", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(std::string s, r.Text(n, k));
         auto shape = ParseShape(s);
         if (!shape) return r.Bad(n, k, shape.error().message);
         c.shape = *shape, shape_given = true;
         return {};
       }},
      {"rule", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(std::string s, r.Text(n, k));
         auto rule = ParseGraspRule(s);
         if (!rule) return r.Bad(n, k, rule.error().message);
         c.rule = *rule;
         return {};
       }},
      {"radius_m", span(c.radius, 1)},
      {"radius_top_m", span(c.radius_top, 1)},
      {"height_m", span(c.height, 2)},
      {"length_m", span(c.length, 2)},
      {"width_m", span(c.width, 2)},
      {"sphere_radius_m", span(c.sphere_radius, 1)},
      {"handle_length_m", span(c.handle_length, 1)},
      {"handle_width_m", span(c.handle_width, 1)},
      {"lying_p", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(c.lying_p, r.Number(n, k, 0, 1));
         return {};
       }},
      {"stackable", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(c.stackable, r.Flag(n, k));
         return {};
       }},
      {"weight", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(c.weight, r.Number(n, k, 0, 1e6));
         return {};
       }},
      {"colour", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(c.colour, Colour(r, n, k));
         return {};
       }},
      {"colour_jitter", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(double v, r.Number(n, k, 0, 127));
         c.colour_jitter = static_cast<int>(v);
         return {};
       }},
  }));
  if (c.name.empty()) return r.Bad(node, key, "every class needs a name");
  if (!shape_given) return r.Bad(node, key, "every class needs a shape (cylinder, box, cup, mug, bowl)");
  return c;
}

Status CheckClass(const ObjectClass& c, const std::string& key) {
  auto bad = [&](const std::string& message) { return Fail(key + " (" + c.name + "): " + message); };
  if (c.shape == SolidKind::kMug && c.handle_length.lo < 0.7 * c.radius.hi)
    return bad("handle_length_m must be at least 0.7 x radius_m, so that the outer quarter of the mug is handle");
  if (c.shape == SolidKind::kBowl && c.height.hi > 2 * c.sphere_radius.lo)
    return bad("height_m (the bowl's depth) must not exceed the sphere's diameter");
  if (c.shape == SolidKind::kBowl && c.height.lo < 0.5 * c.sphere_radius.hi)
    return bad("height_m (the bowl's depth) must be at least half sphere_radius_m");
  if (c.lying_p > 0 && c.shape != SolidKind::kCylinder) return bad("lying_p applies to cylinders only");
  if (c.rule == GraspRuleKind::kHandle && c.shape != SolidKind::kMug) return bad("the handle rule needs a mug");
  if (c.rule == GraspRuleKind::kRim && c.shape != SolidKind::kBowl && c.shape != SolidKind::kCup)
    return bad("the rim rule needs a bowl or a cup");
  return {};
}

Result<Eigen::Isometry3d> MatrixOf(const YamlFields& r, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 4) return r.Bad(node, key, "must be a 4 x 4 matrix (four rows of four)");
  Eigen::Matrix4d m;
  for (int i = 0; i < 4; ++i) {
    GRASPKIT_TRY(std::vector<double> row, r.Numbers(node[i], key + "[" + std::to_string(i) + "]", 4, -1e6, 1e6));
    for (int j = 0; j < 4; ++j) m(i, j) = row[j];
  }
  const Eigen::Matrix3d rot = m.topLeftCorner<3, 3>();
  if ((rot.transpose() * rot - Eigen::Matrix3d::Identity()).norm() > 1e-6 || rot.determinant() < 0)
    return r.Bad(node, key, "the upper-left 3 x 3 block is not a rotation");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rot;
  t.translation() = m.topRightCorner<3, 1>();
  return t;
}

}  // namespace

std::vector<ObjectClass> DefaultClasses() {
  std::vector<ObjectClass> out;
  auto add = [&](ObjectClass c) { out.push_back(std::move(c)); };
  ObjectClass bottle;
  bottle.name = "bottle", bottle.shape = SolidKind::kCylinder, bottle.radius = {0.028, 0.036},
  bottle.height = {0.16, 0.22}, bottle.lying_p = 0.5, bottle.stackable = true, bottle.colour = {40, 110, 200};
  add(bottle);
  ObjectClass flashlight = bottle;
  flashlight.name = "flashlight", flashlight.radius = {0.015, 0.02}, flashlight.height = {0.12, 0.18},
  flashlight.lying_p = 0.8, flashlight.colour = {30, 30, 30};
  add(flashlight);
  ObjectClass pill = bottle;
  pill.name = "pill_bottle", pill.radius = {0.02, 0.026}, pill.height = {0.06, 0.09}, pill.lying_p = 0.3,
  pill.colour = {230, 150, 40};
  add(pill);
  ObjectClass box;
  box.name = "box", box.shape = SolidKind::kBox, box.length = {0.09, 0.16}, box.width = {0.06, 0.11},
  box.height = {0.03, 0.08}, box.stackable = true, box.weight = 1.5, box.colour = {200, 60, 50};
  add(box);
  ObjectClass cup;
  cup.name = "cup", cup.shape = SolidKind::kCup, cup.radius = {0.025, 0.03}, cup.radius_top = {0.036, 0.042},
  cup.height = {0.08, 0.11}, cup.colour = {240, 240, 235};
  add(cup);
  ObjectClass mug;
  mug.name = "mug", mug.shape = SolidKind::kMug, mug.radius = {0.036, 0.042}, mug.height = {0.085, 0.1},
  mug.handle_length = {0.03, 0.036}, mug.handle_width = {0.012, 0.016}, mug.rule = GraspRuleKind::kHandle,
  mug.colour = {70, 150, 80};
  add(mug);
  ObjectClass bowl;
  bowl.name = "bowl", bowl.shape = SolidKind::kBowl, bowl.sphere_radius = {0.06, 0.075}, bowl.height = {0.05, 0.06},
  bowl.rule = GraspRuleKind::kRim, bowl.colour = {220, 200, 90};
  add(bowl);
  return out;
}

Eigen::Isometry3d SceneConfig::BaseFromCamera() const {
  if (base_from_camera) return *base_from_camera;
  const Eigen::Vector3d z = (target_m - position_m).normalized();
  // The image's y axis points down: against image_up, made orthogonal to the view.
  Eigen::Vector3d y = -(image_up - image_up.dot(z) * z);
  y.normalize();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x, t.linear().col(1) = y, t.linear().col(2) = z;
  t.translation() = position_m;
  return t;
}

Status SceneConfig::Validate() const {
  if (!base_from_camera) {
    const Eigen::Vector3d view = target_m - position_m;
    if (view.norm() < 1e-6) return Fail("camera.target_m must differ from camera.position_m");
    if (image_up.cross(view).norm() < 1e-6 * view.norm() * image_up.norm())
      return Fail("camera.image_up must not be parallel to the viewing direction");
  }
  const Eigen::Isometry3d pose = BaseFromCamera();
  if (pose.translation().z() <= table_z_m + 0.05) return Fail("the camera must be at least 5 cm above the table");
  if (pose.linear().col(2).z() >= 0) return Fail("the camera must look down at the table");
  if (objects_lo > objects_hi) return Fail("objects: [lo, hi] needs lo <= hi");
  if (classes.empty()) return Fail("classes: at least one class is needed");
  double total = 0;
  for (size_t i = 0; i < classes.size(); ++i) {
    GRASPKIT_RETURN_IF_ERROR(CheckClass(classes[i], "classes[" + std::to_string(i) + "]"));
    total += classes[i].weight;
    for (size_t j = 0; j < i; ++j)
      if (classes[j].name == classes[i].name) return Fail("classes: '" + classes[i].name + "' is listed twice");
  }
  if (!(total > 0)) return Fail("classes: the weights must not all be 0");
  if (colour_format != "png" && colour_format != "jpg") return Fail("colour_format must be png or jpg");
  auto format = formats::ParseFormat(labels);
  if (!format) return Fail("labels: " + format.error().message);
  return {};
}

Result<SceneConfig> ParseSceneConfig(const std::string& yaml, const std::string& path) {
  GRASPKIT_TRY(YAML::Node root, LoadYaml(yaml, path));
  SceneConfig c;
  c.camera.width = 640, c.camera.height = 480, c.camera.fx = c.camera.fy = 600, c.camera.cx = 319.5, c.camera.cy = 239.5;
  c.classes = DefaultClasses();
  if (root.IsNull()) return c;
  const YamlFields r{path};
  auto number = [&r](double& field, double lo, double hi) {
    return [&field, &r, lo, hi](const YAML::Node& n, const std::string& k) -> Status {
      GRASPKIT_TRY(field, r.Number(n, k, lo, hi));
      return {};
    };
  };
  auto vec3 = [&r](Eigen::Vector3d& field) {
    return [&field, &r](const YAML::Node& n, const std::string& k) -> Status {
      GRASPKIT_TRY(std::vector<double> v, r.Numbers(n, k, 3, -100, 100));
      field = Eigen::Vector3d(v[0], v[1], v[2]);
      return {};
    };
  };
  auto vec2 = [&r](Eigen::Vector2d& field, double lo) {
    return [&field, &r, lo](const YAML::Node& n, const std::string& k) -> Status {
      GRASPKIT_TRY(std::vector<double> v, r.Numbers(n, k, 2, lo, 100));
      field = Eigen::Vector2d(v[0], v[1]);
      return {};
    };
  };
  double seed = 0, objects_lo = c.objects_lo, objects_hi = c.objects_hi, min_visible = c.min_visible_px;
  std::string encoding = DepthEncodingName(c.encoding), noise_model = "clean";
  YamlMap top(r, root, "");
  GRASPKIT_RETURN_IF_ERROR(top.Read({
      {"seed", number(seed, 0, 9007199254740992.0)},
      {"camera", [&](const YAML::Node& n, const std::string& k) -> Status {
         YamlMap cam(r, n, k);
         double w = c.camera.width, h = c.camera.height;
         return cam.Read({
             {"width", number(w, 8, 8192)},
             {"height", number(h, 8, 8192)},
             {"fx", number(c.camera.fx, 1, 1e5)},
             {"fy", number(c.camera.fy, 1, 1e5)},
             {"cx", number(c.camera.cx, -1e5, 1e5)},
             {"cy", number(c.camera.cy, -1e5, 1e5)},
             {"position_m", vec3(c.position_m)},
             {"target_m", vec3(c.target_m)},
             {"image_up", vec3(c.image_up)},
             {"base_from_camera", [&](const YAML::Node& m, const std::string& km) -> Status {
                GRASPKIT_TRY(c.base_from_camera, MatrixOf(r, m, km));
                return {};
              }},
         }).and_then([&]() -> Status {
           c.camera.width = static_cast<int>(w), c.camera.height = static_cast<int>(h);
           return {};
         });
       }},
      {"table", [&](const YAML::Node& n, const std::string& k) -> Status {
         YamlMap table(r, n, k);
         return table.Read({
             {"z_m", number(c.table_z_m, -100, 100)},
             {"area_centre_m", vec2(c.area_centre_m, -100)},
             {"area_size_m", vec2(c.area_size_m, 0.01)},
             {"colour", [&](const YAML::Node& m, const std::string& km) -> Status {
                GRASPKIT_TRY(c.table_colour, Colour(r, m, km));
                return {};
              }},
             {"texture", [&](const YAML::Node& m, const std::string& km) -> Status {
                GRASPKIT_TRY(c.table_texture, r.Text(m, km));
                return {};
              }},
             {"texture_mm_per_px", number(c.texture_mm_per_px, 0.01, 1000)},
         });
       }},
      {"objects", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(Span s, SpanOf(r, n, k, 0, 64));
         objects_lo = s.lo, objects_hi = s.hi;
         return {};
       }},
      {"stack_p", number(c.stack_p, 0, 1)},
      {"min_visible_px", number(min_visible, 1, 1e7)},
      {"classes", [&](const YAML::Node& n, const std::string& k) -> Status {
         if (!n.IsSequence() || n.size() == 0) return r.Bad(n, k, "must be a list of classes");
         c.classes.clear();
         for (size_t i = 0; i < n.size(); ++i) {
           GRASPKIT_TRY(ObjectClass oc, ParseClass(r, n[i], k + "[" + std::to_string(i) + "]"));
           c.classes.push_back(std::move(oc));
         }
         return {};
       }},
      {"noise", [&](const YAML::Node& n, const std::string& k) -> Status {
         if (n.IsScalar()) {
           noise_model = n.Scalar();
           return {};
         }
         YamlMap noise(r, n, k);
         SensorNoise& s = c.noise;
         return noise.Read({
             {"model", [&](const YAML::Node& m, const std::string& km) -> Status {
                GRASPKIT_TRY(noise_model, r.Text(m, km));
                return {};
              }},
             {"sigma_base_m", number(s.sigma_base_m, 0, 1)},
             {"sigma_quad", number(s.sigma_quad, 0, 1)},
             {"sigma_ref_m", number(s.sigma_ref_m, 0, 100)},
             {"baseline_m", number(s.baseline_m, 0, 10)},
             {"disparity_step_px", number(s.disparity_step_px, 0, 10)},
             {"edge_threshold_m", number(s.edge_threshold_m, 0.0001, 10)},
             {"edge_missing_p", number(s.edge_missing_p, 0, 1)},
             {"flying_p", number(s.flying_p, 0, 1)},
             {"dropout_p", number(s.dropout_p, 0, 1)},
         });
       }},
      {"depth_encoding", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(encoding, r.Text(n, k));
         return {};
       }},
      {"colour_format", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(c.colour_format, r.Text(n, k));
         return {};
       }},
      {"labels", [&](const YAML::Node& n, const std::string& k) -> Status {
         GRASPKIT_TRY(c.labels, r.Text(n, k));
         return {};
       }},
  }));
  c.seed = static_cast<uint64_t>(seed);
  c.objects_lo = static_cast<int>(objects_lo), c.objects_hi = static_cast<int>(objects_hi);
  c.min_visible_px = static_cast<int>(min_visible);
  if (noise_model != "clean" && noise_model != "sensor")
    return Fail("noise.model must be clean or sensor, not '" + noise_model + "'", path);
  c.noise.enabled = noise_model == "sensor";
  auto enc = ParseDepthEncoding(encoding);
  if (!enc) return Fail("depth_encoding: " + enc.error().message, path);
  c.encoding = *enc;
  auto valid = c.Validate();
  if (!valid) return Fail(valid.error().message, path);
  return c;
}

Result<SceneConfig> ReadSceneConfig(const std::filesystem::path& path) {
  GRASPKIT_TRY(std::string text, ReadFile(path));
  return ParseSceneConfig(text, path.string());
}

nlohmann::ordered_json SceneConfigJson(const SceneConfig& c) {
  using J = nlohmann::ordered_json;
  auto v3 = [](const Eigen::Vector3d& v) { return J::array({v.x(), v.y(), v.z()}); };
  auto span = [](const Span& s) { return J::array({s.lo, s.hi}); };
  J camera = {{"width", c.camera.width}, {"height", c.camera.height}, {"fx", c.camera.fx}, {"fy", c.camera.fy},
              {"cx", c.camera.cx}, {"cy", c.camera.cy}};
  if (c.base_from_camera) {
    J m = J::array();
    const Eigen::Matrix4d t = c.base_from_camera->matrix();
    for (int i = 0; i < 4; ++i) m.push_back(J::array({t(i, 0), t(i, 1), t(i, 2), t(i, 3)}));
    camera["base_from_camera"] = m;
  } else {
    camera["position_m"] = v3(c.position_m), camera["target_m"] = v3(c.target_m), camera["image_up"] = v3(c.image_up);
  }
  J classes = J::array();
  for (const ObjectClass& oc : c.classes) {
    J j = {{"name", oc.name}, {"shape", SolidKindName(oc.shape)}, {"rule", GraspRuleName(oc.rule)}};
    switch (oc.shape) {
      case SolidKind::kCylinder: j["radius_m"] = span(oc.radius), j["height_m"] = span(oc.height); break;
      case SolidKind::kBox:
        j["length_m"] = span(oc.length), j["width_m"] = span(oc.width), j["height_m"] = span(oc.height);
        break;
      case SolidKind::kCup:
        j["radius_m"] = span(oc.radius), j["radius_top_m"] = span(oc.radius_top), j["height_m"] = span(oc.height);
        break;
      case SolidKind::kMug:
        j["radius_m"] = span(oc.radius), j["height_m"] = span(oc.height);
        j["handle_length_m"] = span(oc.handle_length), j["handle_width_m"] = span(oc.handle_width);
        break;
      case SolidKind::kBowl: j["sphere_radius_m"] = span(oc.sphere_radius), j["height_m"] = span(oc.height); break;
    }
    if (oc.shape == SolidKind::kCylinder) j["lying_p"] = oc.lying_p;
    j["stackable"] = oc.stackable, j["weight"] = oc.weight;
    j["colour"] = J::array({oc.colour[0], oc.colour[1], oc.colour[2]}), j["colour_jitter"] = oc.colour_jitter;
    classes.push_back(j);
  }
  const SensorNoise& n = c.noise;
  J noise = {{"model", n.enabled ? "sensor" : "clean"}, {"sigma_base_m", n.sigma_base_m}, {"sigma_quad", n.sigma_quad},
             {"sigma_ref_m", n.sigma_ref_m}, {"baseline_m", n.baseline_m}, {"disparity_step_px", n.disparity_step_px},
             {"edge_threshold_m", n.edge_threshold_m}, {"edge_missing_p", n.edge_missing_p}, {"flying_p", n.flying_p},
             {"dropout_p", n.dropout_p}};
  J table = {{"z_m", c.table_z_m},
             {"area_centre_m", J::array({c.area_centre_m.x(), c.area_centre_m.y()})},
             {"area_size_m", J::array({c.area_size_m.x(), c.area_size_m.y()})},
             {"colour", J::array({c.table_colour[0], c.table_colour[1], c.table_colour[2]})}};
  if (!c.table_texture.empty()) table["texture"] = c.table_texture, table["texture_mm_per_px"] = c.texture_mm_per_px;
  return J{{"seed", c.seed},
           {"camera", camera},
           {"table", table},
           {"objects", J::array({c.objects_lo, c.objects_hi})},
           {"stack_p", c.stack_p},
           {"min_visible_px", c.min_visible_px},
           {"classes", classes},
           {"noise", noise},
           {"depth_encoding", DepthEncodingName(c.encoding)},
           {"colour_format", c.colour_format},
           {"labels", c.labels}};
}

}  // namespace graspkit::depth
