// SPDX-License-Identifier: MIT
#include "depth/scene_render.h"

#include <algorithm>
#include <cmath>

namespace graspkit::depth {

namespace {

using Eigen::Vector3d;

// An object prepared for casting: its frame, its bounds in the image's normalised
// coordinates (for culling) and its bounding sphere in the base frame (for shadows).
struct Caster {
  const SceneObject* object = nullptr;
  Eigen::Matrix3d object_from_base;
  Vector3d camera_in_object;
  double x0 = -INFINITY, x1 = INFINITY, y0 = -INFINITY, y1 = INFINITY;
  Vector3d sphere_centre;
  double sphere_radius = 0;
  // The image bounds (normalised coordinates) of the points it can shadow: its own image
  // and its shadow on the table, seen from the camera.
  double sx0 = -INFINITY, sx1 = INFINITY, sy0 = -INFINITY, sy1 = INFINITY;
};

// Bounds the caster's possible shadow: its box's corners and their shadows on the table
// plane (cast from the projector), in the camera image. Points it shadows lie on segments
// from those corners' hull to the projector, between the table and the object.
void BoundShadow(Caster& c, const Eigen::Isometry3d& base_from_camera, const Vector3d& projector, double table_z) {
  Vector3d centre, half;
  SolidBounds(c.object->shape, centre, half);
  const Eigen::Isometry3d camera_from_base = base_from_camera.inverse();
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (int k = 0; k < 8; ++k) {
    const Vector3d corner = c.object->base_from_object *
                            (centre + Vector3d((k & 1) ? half.x() : -half.x(), (k & 2) ? half.y() : -half.y(),
                                               (k & 4) ? half.z() : -half.z()));
    const double dz = corner.z() - projector.z();
    if (dz >= 0 || corner.z() < table_z - 1e-9) return;  // the projector not above it: no culling
    const Vector3d on_table = projector + (table_z - projector.z()) / dz * (corner - projector);
    for (const Vector3d& q : {corner, on_table}) {
      const Vector3d p = camera_from_base * q;
      if (p.z() <= 1e-6) return;
      x0 = std::min(x0, p.x() / p.z()), x1 = std::max(x1, p.x() / p.z());
      y0 = std::min(y0, p.y() / p.z()), y1 = std::max(y1, p.y() / p.z());
    }
  }
  c.sx0 = x0, c.sx1 = x1, c.sy0 = y0, c.sy1 = y1;
}

Caster Prepare(const SceneObject& o, const Eigen::Isometry3d& base_from_camera) {
  Caster c;
  c.object = &o;
  c.object_from_base = o.base_from_object.linear().transpose();
  c.camera_in_object = o.base_from_object.inverse() * base_from_camera.translation();
  Vector3d centre, half;
  SolidBounds(o.shape, centre, half);
  c.sphere_centre = o.base_from_object * centre;
  c.sphere_radius = half.norm();
  const Eigen::Isometry3d camera_from_object = base_from_camera.inverse() * o.base_from_object;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (int k = 0; k < 8; ++k) {
    const Vector3d corner = centre + Vector3d((k & 1) ? half.x() : -half.x(), (k & 2) ? half.y() : -half.y(),
                                              (k & 4) ? half.z() : -half.z());
    const Vector3d p = camera_from_object * corner;
    if (p.z() <= 1e-6) return c;  // behind the camera: no culling
    x0 = std::min(x0, p.x() / p.z()), x1 = std::max(x1, p.x() / p.z());
    y0 = std::min(y0, p.y() / p.z()), y1 = std::max(y1, p.y() / p.z());
  }
  c.x0 = x0, c.x1 = x1, c.y0 = y0, c.y1 = y1;
  return c;
}

// Whether the segment from `p` to `q` (base frame) passes through an object; `ray` is the
// pixel's normalised coordinates, for the shadow bounds.
bool Blocked(const std::vector<Caster>& casters, const Vector3d& p, const Vector3d& q, const Eigen::Vector2d& ray) {
  const Vector3d d = q - p;
  const double len2 = d.squaredNorm();
  for (const Caster& c : casters) {
    if (ray.x() < c.sx0 || ray.x() > c.sx1 || ray.y() < c.sy0 || ray.y() > c.sy1) continue;
    // The segment's closest approach to the bounding sphere first.
    const double s = std::clamp((c.sphere_centre - p).dot(d) / len2, 0.0, 1.0);
    if ((p + s * d - c.sphere_centre).squaredNorm() > c.sphere_radius * c.sphere_radius) continue;
    const Vector3d o = c.object->base_from_object.inverse() * p;
    const Vector3d dir = c.object_from_base * d;
    auto hit = IntersectSolid(c.object->shape, o, dir, 1e-5);
    if (hit && hit->t < 1.0) return true;
  }
  return false;
}

cv::Vec3b Shade(const std::array<int, 3>& rgb, double shade) {
  auto channel = [&](int v) { return static_cast<uchar>(std::clamp(static_cast<int>(std::lround(v * shade)), 0, 255)); };
  return cv::Vec3b(channel(rgb[2]), channel(rgb[1]), channel(rgb[0]));  // BGR
}

}  // namespace

RenderedScene RenderScene(const Scene& scene, const SceneConfig& config, const CameraRays& rays,
                          const Eigen::Isometry3d& base_from_camera, const cv::Mat& texture, double baseline_m) {
  const int w = rays.width(), h = rays.height();
  RenderedScene out;
  out.colour.create(h, w, CV_8UC3);
  out.depth.create(h, w, CV_32F);
  out.ids.create(h, w, CV_16U);
  if (baseline_m > 0) out.shadow = cv::Mat::zeros(h, w, CV_8U);
  std::vector<Caster> casters;
  const Vector3d projector = base_from_camera * Vector3d(baseline_m, 0, 0);
  for (const SceneObject& o : scene.objects) {
    casters.push_back(Prepare(o, base_from_camera));
    if (baseline_m > 0) BoundShadow(casters.back(), base_from_camera, projector, config.table_z_m);
  }
  const Eigen::Matrix3d rotation = base_from_camera.linear();
  const Vector3d camera = base_from_camera.translation();
  const Vector3d light = Vector3d(0.3, 0.2, 1.0).normalized();
  const double table_shade = 0.45 + 0.55 * light.z();
  const cv::Vec3b flat_table = Shade(config.table_colour, table_shade);
  for (int row = 0; row < h; ++row) {
    cv::Vec3b* colour = out.colour.ptr<cv::Vec3b>(row);
    float* depth = out.depth.ptr<float>(row);
    uint16_t* ids = out.ids.ptr<uint16_t>(row);
    for (int col = 0; col < w; ++col) {
      const Eigen::Vector2d ray = rays.Ray(col, row);
      // With the ray's camera-frame z = 1, its parameter is the depth along the optical axis.
      const Vector3d direction = rotation * Vector3d(ray.x(), ray.y(), 1.0);
      double best_t = INFINITY;
      const Caster* best = nullptr;
      RayHit best_hit;
      for (const Caster& c : casters) {
        if (ray.x() < c.x0 || ray.x() > c.x1 || ray.y() < c.y0 || ray.y() > c.y1) continue;
        auto hit = IntersectSolid(c.object->shape, c.camera_in_object, c.object_from_base * direction, 1e-9);
        if (hit && hit->t < best_t) best_t = hit->t, best = &c, best_hit = *hit;
      }
      double t_hit = 0;
      const double table_t = direction.z() < 0 ? (config.table_z_m - camera.z()) / direction.z() : INFINITY;
      if (best && best_t <= table_t) {
        const Vector3d n = best->object->base_from_object.linear() * best_hit.normal;
        const double shade = (0.45 + 0.55 * std::max(0.0, n.dot(light))) * (best_hit.part == 1 ? 0.9 : 1.0);
        colour[col] = Shade(best->object->colour, shade);
        depth[col] = static_cast<float>(best_t);
        t_hit = best_t;
        ids[col] = static_cast<uint16_t>(best->object->id);
      } else if (table_t < INFINITY) {
        const Vector3d p = camera + table_t * direction;
        if (texture.empty()) {
          colour[col] = flat_table;
        } else {
          const double scale = 1000.0 / config.texture_mm_per_px;
          int tx = static_cast<int>(std::floor((p.x() - config.area_centre_m.x()) * scale)) % texture.cols;
          int ty = static_cast<int>(std::floor((p.y() - config.area_centre_m.y()) * scale)) % texture.rows;
          if (tx < 0) tx += texture.cols;
          if (ty < 0) ty += texture.rows;
          const cv::Vec3b t = texture.at<cv::Vec3b>(ty, tx);
          colour[col] = Shade({t[2], t[1], t[0]}, table_shade);
        }
        depth[col] = static_cast<float>(table_t);
        t_hit = table_t;
        ids[col] = 0;
      } else {
        colour[col] = cv::Vec3b(0, 0, 0);
        depth[col] = 0;
        ids[col] = 0;
      }
      if (baseline_m > 0 && t_hit > 0 && Blocked(casters, camera + t_hit * direction, projector, ray))
        out.shadow.at<uchar>(row, col) = 255;
    }
  }
  return out;
}

}  // namespace graspkit::depth
