// SPDX-License-Identifier: MIT
#include "depth/grasp_run.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "calib/camera_io.h"
#include "calib/points_io.h"
#include "core/image_codecs.h"
#include "core/progress.h"
#include "depth/arm.h"
#include "depth/camera_rays.h"
#include "depth/depth_image.h"
#include "depth/grasp_draw.h"
#include "depth/grasp_estimate.h"
#include "depth/json_geometry.h"
#include "depth/object_region.h"
#include "depth/pick_order.h"
#include "depth/table_plane.h"

namespace graspkit::depth {

namespace fs = std::filesystem;
using J = nlohmann::ordered_json;

namespace {

constexpr double kDeg = 180.0 / M_PI;

// The depth image of `image_path`: the same name (any depth extension) in `folder`.
std::optional<fs::path> FindDepth(const fs::path& folder, const std::string& image_path) {
  const std::string stem = fs::path(image_path).stem().string();
  for (const char* ext : {".png", ".tiff", ".tif"}) {
    const fs::path p = folder / (stem + ext);
    if (fs::exists(p)) return p;
  }
  return std::nullopt;
}

std::optional<fs::path> FindImage(const fs::path& folder, const std::string& image_path) {
  if (folder.empty()) return std::nullopt;
  for (const fs::path& p : {folder / image_path, folder / fs::path(image_path).filename()})
    if (fs::exists(p)) return p;
  return std::nullopt;
}

struct ObjectResult {
  int index = 0;  // the object's position among the sample's objects
  std::string class_name;
  std::optional<double> score;
  GraspRuleKind rule = GraspRuleKind::kTop;
  ObjectRegion region;  // released once the image is done (results are kept for the whole run)
  std::optional<cv::Rect> box;  // the region's pixels' box
  GraspEstimate grasp;
  PickDecision pick;
  std::optional<ArmSolution> arm, arm_approach;
  double time_ms = 0;
};

struct ImageResult {
  std::string image;
  std::vector<ObjectResult> objects;
  std::string skipped;  // why the whole image was skipped (lenient)
  bool table_from_pose = false;
};

J ObjectJson(const ObjectResult& o, const std::optional<Eigen::Isometry3d>& base_from_camera) {
  const GraspEstimate& g = o.grasp;
  J j = {{"index", o.index}, {"class", o.class_name}};
  j["score"] = o.score ? J(Rounded(*o.score, 1e-6)) : J(nullptr);
  j["rule"] = GraspRuleName(o.rule);
  // The pixel frame's box: pixel (c, r) spans [c, c + 1] x [r, r + 1].
  if (o.box) j["box"] = J::array({o.box->x, o.box->y, o.box->x + o.box->width, o.box->y + o.box->height});
  j["found"] = g.found;
  if (!g.found) {
    j["why_not"] = g.why_not;
    j["points"] = g.points;
    j["time_ms"] = Rounded(o.time_ms, 1e-6);
    return j;
  }
  j["pixel"] = PixelJson(g.pixel);
  j["point_camera_m"] = VectorJson(g.point);
  j["point_base_m"] = base_from_camera ? VectorJson(*base_from_camera * g.point) : J(nullptr);
  j["approach"] = VectorJson(g.approach);
  j["approach_base"] = base_from_camera ? VectorJson(base_from_camera->linear() * g.approach) : J(nullptr);
  j["normal"] = VectorJson(g.normal);
  j["normal_base"] = base_from_camera ? VectorJson(base_from_camera->linear() * g.normal) : J(nullptr);
  j["curvature"] = Rounded(g.curvature, 1e-9);
  j["yaw_deg"] = Rounded(g.yaw_rad * kDeg, 1e-6);
  j["width_m"] = Rounded(g.width_m);
  j["mean_depth_m"] = Rounded(g.mean_depth_m);
  j["mean_height_m"] = Rounded(g.mean_height_m);
  j["height_spread_m"] = Rounded(g.height_spread_m);
  j["top_height_m"] = Rounded(g.top_height_m);
  j["points"] = g.points;
  j["surface_points"] = g.surface_points;
  j["order"] = o.pick.order;
  j["order_reason"] = o.pick.reason;
  j["rests_on"] = o.pick.rests_on;
  if (o.arm) {
    j["reachable"] = o.arm->reachable && o.arm_approach->reachable;
    if (!o.arm->reachable) j["unreachable"] = "grasp: " + o.arm->reason;
    else if (!o.arm_approach->reachable) j["unreachable"] = "approach point: " + o.arm_approach->reason;
    auto joints = [](const ArmSolution& a) {
      J list = J::array();
      for (double deg : a.joints_deg) list.push_back(Rounded(deg, 1e-6));
      return list;
    };
    if (o.arm->reachable) j["joints_deg"] = joints(*o.arm);
    if (o.arm_approach->reachable) j["approach_joints_deg"] = joints(*o.arm_approach);
  } else {
    j["reachable"] = nullptr;
  }
  j["time_ms"] = Rounded(o.time_ms, 1e-6);
  return j;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

Status RunGrasp(const fs::path& out, const GraspOptions& options, Report& report) {
  if (options.depth.empty()) return Fail("--depth (the folder of depth images) is required");
  if (!fs::is_directory(options.depth)) return Fail("not a folder of depth images", options.depth);
  if (options.camera.empty()) return Fail("--camera (the intrinsics file) is required");
  if (!fs::exists(options.camera)) return Fail("camera file not found", options.camera);
  if (!options.images.empty() && !fs::is_directory(options.images)) return Fail("not a folder of images", options.images);
  GRASPKIT_TRY(calib::Camera camera, calib::ReadCamera(options.camera));
  std::optional<Eigen::Isometry3d> base_from_camera;
  if (!options.base_from_camera.empty()) {
    GRASPKIT_TRY(calib::NamedTransform t, calib::ReadTransform(options.base_from_camera));
    if (!t.name.empty() && t.name != "base_from_camera")
      return Fail("this file gives " + t.name +
                      ", not base_from_camera: for an eye-in-hand result, compose it with the robot's pose at capture "
                      "(base_from_gripper * gripper_from_camera)",
                  options.base_from_camera);
    base_from_camera = t.parent_from_child;
  }
  RuleSet rules;
  if (!options.rules.empty()) {
    GRASPKIT_TRY(rules, ReadRules(options.rules));
  }
  std::optional<Arm> arm;
  if (!options.arm.empty()) {
    GRASPKIT_TRY(arm, ReadArm(options.arm));
    if (!base_from_camera) return Fail("--arm needs --base-from-camera (the arm works in the base frame)");
  }
  Report read_report;
  formats::ReadOptions read = options.read;
  read.lenient = read.lenient || options.lenient;
  GRASPKIT_TRY(Dataset detections, formats::Read(options.detections, read, read_report));
  report.Merge(read_report);
  if (detections.samples.empty()) return Fail("no images in the detections", options.detections);

  GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(out, options.overwrite));
  std::optional<AtomicOutput> draw;
  if (!options.draw.empty()) {
    GRASPKIT_TRY(draw, AtomicOutput::Create(options.draw, options.overwrite));
    GRASPKIT_RETURN_IF_ERROR(draw->MakeDirectory());
  }
  std::optional<AtomicOutput> priors_out;
  if (!options.learn_priors.empty()) {
    GRASPKIT_TRY(priors_out, AtomicOutput::Create(options.learn_priors, options.overwrite));
  }

  std::unique_ptr<CameraRays> rays;
  std::once_flag rays_once;
  std::mutex error_mutex;
  std::optional<Error> first_error;
  std::atomic<bool> failed{false};
  const size_t n = detections.samples.size();
  std::vector<ImageResult> results(n);
  auto fail = [&](Error e) {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (!first_error) first_error = std::move(e);
    failed = true;
  };
  {
    ThreadLimit limit(options.threads);
    ProgressBar bar("images", static_cast<int64_t>(n), options.progress);
    tbb::parallel_for(size_t{0}, n, [&](size_t i) {
      if (failed) return;
      const Sample& sample = detections.samples[i];
      ImageResult& result = results[i];
      result.image = sample.image_path;
      auto skip_or_fail = [&](Error e) {
        if (options.lenient) result.skipped = e.path.empty() ? e.message : e.path + ": " + e.message;
        else fail(std::move(e));
      };
      const std::optional<fs::path> depth_path = FindDepth(options.depth, sample.image_path);
      if (!depth_path) {
        skip_or_fail(Error{"no depth image for " + sample.image_path + " (looked for its name with .png, .tiff, .tif)",
                           options.depth.string(), ""});
        return;
      }
      auto depth = ReadDepth(*depth_path, options.depth_scale);
      if (!depth) return skip_or_fail(depth.error());
      const int w = depth->cols, h = depth->rows;
      if ((camera.width && camera.width != w) || (camera.height && camera.height != h)) {
        return skip_or_fail(Error{fmt::format("depth image is {}x{} but the camera file says {}x{}", w, h, camera.width,
                                              camera.height),
                                  depth_path->string(), ""});
      }
      if (sample.width && sample.height && (sample.width != w || sample.height != h)) {
        return skip_or_fail(Error{fmt::format("depth image is {}x{} but its colour image {} is {}x{} (not registered?)",
                                              w, h, sample.image_path, sample.width, sample.height),
                                  depth_path->string(), ""});
      }
      std::call_once(rays_once, [&] {
        calib::Camera sized = camera;
        sized.width = w, sized.height = h;
        rays = std::make_unique<CameraRays>(sized);
      });
      if (rays->width() != w || rays->height() != h) {
        return skip_or_fail(Error{fmt::format("depth image is {}x{}, other depth images {}x{}", w, h, rays->width(), rays->height()),
                                  depth_path->string(), ""});
      }
      // Regions, then the table they stand on.
      cv::Mat objects_mask = cv::Mat::zeros(h, w, CV_8U);
      for (size_t k = 0; k < sample.objects.size(); ++k) {
        const Object& object = sample.objects[k];
        if (object.score && *object.score < options.min_score) continue;
        ObjectResult o;
        o.index = static_cast<int>(k);
        o.class_name = detections.CategoryName(object.category_id);
        o.score = object.score;
        o.rule = rules.For(o.class_name).rule;
        auto region = RegionOf(object.geometry, w, h);
        if (!region) {
          o.grasp.why_not = std::string("a ") + KindName(KindOf(object.geometry)) + " has no area to take depth from" +
                            (std::holds_alternative<Mask>(object.geometry) ? " (or its size is not the depth image's)" : "");
          result.objects.push_back(std::move(o));
          continue;
        }
        o.region = std::move(*region);
        if (!o.region.pixels.empty()) o.box = cv::boundingRect(o.region.pixels);
        for (const cv::Point& p : o.region.pixels) objects_mask.at<uchar>(p) = 255;
        result.objects.push_back(std::move(o));
      }
      TablePlane table;
      if (base_from_camera) {
        table = PlaneFromPose(*base_from_camera, *depth, *rays, objects_mask);
      } else {
        auto fitted = FitTablePlane(*depth, *rays, objects_mask);
        if (!fitted) return skip_or_fail(Error{"too few depth readings outside the objects to find the table", depth_path->string(), ""});
        table = *fitted;
      }
      result.table_from_pose = table.from_pose;
      const Eigen::Vector3d toward = base_from_camera ? Eigen::Vector3d(base_from_camera->inverse().translation())
                                                      : Eigen::Vector3d(-table.offset * table.up);
      for (ObjectResult& o : result.objects) {
        if (o.region.pixels.empty()) continue;
        const auto start = std::chrono::steady_clock::now();
        o.grasp = EstimateGrasp(*depth, *rays, o.region, table, o.rule, rules, toward);
        o.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      }
      std::vector<PickCandidate> candidates(result.objects.size());
      for (size_t k = 0; k < result.objects.size(); ++k) {
        const ObjectResult& o = result.objects[k];
        PickCandidate& c = candidates[k];
        c.name = o.index;
        c.found = o.grasp.found;
        c.mean_height_m = o.grasp.mean_height_m, c.top_height_m = o.grasp.top_height_m, c.low_height_m = o.grasp.low_height_m;
        c.prior_sigma_m = rules.For(o.class_name).prior_sigma_m;
        c.pixels = &o.region.pixels, c.heights = &o.grasp.heights;
      }
      const auto supports = FindSupports(candidates, cv::Size(w, h));
      const auto picks = OrderPicks(candidates, supports, rules.prior_weight);
      for (size_t k = 0; k < result.objects.size(); ++k) {
        ObjectResult& o = result.objects[k];
        o.pick = picks[k];
        if (arm && o.grasp.found) {
          const Eigen::Vector3d p = *base_from_camera * o.grasp.point;
          const Eigen::Vector3d a = base_from_camera->linear() * o.grasp.approach;
          o.arm = SolveArm(*arm, p, a);
          o.arm_approach = SolveArm(*arm, p - arm->approach_distance_m * a, a);
        }
      }
      if (draw) {
        const std::optional<fs::path> image_path = FindImage(options.images, sample.image_path);
        cv::Mat canvas;
        if (image_path) canvas = ReadImage(image_path->string(), cv::IMREAD_COLOR);
        if (canvas.empty() || canvas.cols != w || canvas.rows != h) canvas = DepthPicture(*depth);
        std::vector<DrawnGrasp> drawn;
        for (const ObjectResult& o : result.objects) {
          if (!o.grasp.found) continue;
          DrawnGrasp d;
          d.pixel = o.grasp.pixel;
          d.order = o.pick.order;
          d.reachable = !o.arm || (o.arm->reachable && o.arm_approach->reachable);
          d.label = o.class_name;
          // The jaws: where the gripper's fingers touch, half the width either side.
          d.jaw_a = rays->Project(o.grasp.point + 0.5 * o.grasp.width_m * o.grasp.closing);
          d.jaw_b = rays->Project(o.grasp.point - 0.5 * o.grasp.width_m * o.grasp.closing);
          drawn.push_back(d);
        }
        DrawGrasps(canvas, drawn);
        std::vector<uchar> bytes;
        EncodeImage(".png", canvas, bytes, {cv::IMWRITE_PNG_COMPRESSION, 3});
        const std::string name = fs::path(sample.image_path).stem().string() + ".png";
        Status s = WriteFile(draw->staging() / name, std::string(bytes.begin(), bytes.end()));
        if (!s) return fail(s.error());
      }
      // What the JSON needs is kept; the pixels and their heights go (they would hold
      // every image's regions until the end of the run).
      for (ObjectResult& o : result.objects) {
        std::vector<cv::Point>().swap(o.region.pixels);
        std::vector<float>().swap(o.grasp.heights);
      }
      bar.Tick();
    });
  }
  if (first_error) return Fail(*first_error);

  J images = J::array();
  int64_t objects = 0, found = 0, reachable = 0, skipped_images = 0;
  std::map<std::string, int64_t> why_not;
  std::vector<double> times, top_times;
  std::map<std::string, std::vector<double>> spreads;
  for (const ImageResult& r : results) {
    if (!r.skipped.empty()) {
      ++skipped_images;
      report.Warn("skipped " + r.image + ": " + r.skipped);
      continue;
    }
    J list = J::array();
    for (const ObjectResult& o : r.objects) {
      list.push_back(ObjectJson(o, base_from_camera));
      ++objects;
      if (o.grasp.found) {
        ++found;
        times.push_back(o.time_ms);
        if (o.rule == GraspRuleKind::kTop) top_times.push_back(o.time_ms);
        spreads[o.class_name].push_back(o.grasp.height_spread_m);
        if (o.arm && o.arm->reachable && o.arm_approach->reachable) ++reachable;
      } else {
        ++why_not[o.grasp.why_not.substr(0, o.grasp.why_not.find(" ("))];
      }
    }
    images.push_back({{"image", r.image}, {"table", r.table_from_pose ? "from the camera pose" : "fitted (RANSAC)"},
                      {"objects", list}});
  }
  if (!options.lenient && objects > 0 && found == 0)
    report.Warn("no object got a grasp: are the depth images registered to the colour images?");
  const auto [tmin, tmax] = times.empty() ? std::pair(0.0, 0.0) : std::pair(*std::min_element(times.begin(), times.end()),
                                                                              *std::max_element(times.begin(), times.end()));
  double tmean = 0;
  for (double t : times) tmean += t;
  if (!times.empty()) tmean /= static_cast<double>(times.size());
  J summary = {{"images", static_cast<int64_t>(results.size()) - skipped_images},
               {"skipped_images", skipped_images},
               {"objects", objects},
               {"found", found},
               {"found_share", objects ? static_cast<double>(found) / objects : 0.0},
               {"reachable", arm ? J(reachable) : J(nullptr)},
               {"time_ms", {{"min", Rounded(tmin, 1e-6)}, {"mean", Rounded(tmean, 1e-6)}, {"median", Rounded(Median(times), 1e-6)},
                            {"max", Rounded(tmax, 1e-6)}, {"median_top_rule", Rounded(Median(top_times), 1e-6)}}}};
  J doc = {{"schema", "graspkit-grasps/1"},
           {"units", "metres, degrees; pixels in graspkit's frame (the centre of the top-left pixel at 0.5, 0.5)"},
           {"camera", options.camera.string()},
           {"base_from_camera", base_from_camera ? MatrixJson(*base_from_camera) : J(nullptr)},
           {"arm", arm ? J(arm->name) : J(nullptr)},
           {"summary", summary},
           {"images", images}};
  GRASPKIT_RETURN_IF_ERROR(WriteFile(output.staging(), doc.dump(1) + "\n"));
  if (priors_out) {
    RuleSet learned = rules;
    for (auto& [name, values] : spreads) {
      ClassRule rule = rules.For(name);
      rule.prior_sigma_m = Rounded(Median(values), 1e-6);
      learned.classes[name] = rule;
    }
    GRASPKIT_RETURN_IF_ERROR(WriteFile(priors_out->staging(), RulesYaml(learned)));
  }
  GRASPKIT_RETURN_IF_ERROR(output.Commit());
  if (draw) GRASPKIT_RETURN_IF_ERROR(draw->Commit());
  if (priors_out) GRASPKIT_RETURN_IF_ERROR(priors_out->Commit());

  report.Count("objects", objects);
  report.Count("grasps found", found);
  for (const auto& [why, count] : why_not) report.Count("no grasp: " + why, count);
  if (skipped_images) report.Count("images skipped", skipped_images);
  report.figures() = summary;
  report.figures()["out"] = out.string();
  std::string text = fmt::format("{} images, {} objects, {} grasps found ({:.1f} %)", summary["images"].get<int64_t>(), objects,
                                 found, objects ? 100.0 * found / objects : 0.0);
  if (arm) text += fmt::format(", {} reachable by {}", reachable, arm->name.empty() ? "the arm" : arm->name);
  text += fmt::format("\ngrasp time per object: min {:.3f} ms, median {:.3f} ms, mean {:.3f} ms, max {:.3f} ms\nwrote {}\n",
                      tmin, Median(times), tmean, tmax, out.string());
  if (draw) text += "drew the grasps in " + options.draw.string() + "\n";
  if (priors_out) text += "wrote measured class priors to " + options.learn_priors.string() + "\n";
  report.text() = text;
  return {};
}

}  // namespace graspkit::depth
