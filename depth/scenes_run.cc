// SPDX-License-Identifier: MIT
#include "depth/scenes_run.h"

#include <algorithm>
#include <atomic>
#include <mutex>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <tbb/parallel_for.h>

#include "calib/camera_io.h"
#include "calib/transform_io.h"
#include "core/image_codecs.h"
#include "core/progress.h"
#include "core/rle.h"
#include "depth/depth_noise.h"
#include "depth/json_geometry.h"
#include "formats/png_write.h"
#include "formats/format.h"

namespace graspkit::depth {

namespace fs = std::filesystem;
using J = nlohmann::ordered_json;

std::string SceneName(int64_t index) { return fmt::format("scene_{:06d}", index); }

namespace {

J ShapeJson(const SolidShape& s) {
  J j = {{"solid", SolidKindName(s.kind)}};
  switch (s.kind) {
    case SolidKind::kCylinder: j["radius_m"] = Rounded(s.radius), j["height_m"] = Rounded(s.height); break;
    case SolidKind::kBox:
      j["length_m"] = Rounded(s.length), j["width_m"] = Rounded(s.width), j["height_m"] = Rounded(s.height);
      break;
    case SolidKind::kCup:
      j["radius_m"] = Rounded(s.radius), j["radius_top_m"] = Rounded(s.radius_top), j["height_m"] = Rounded(s.height);
      break;
    case SolidKind::kMug:
      j["radius_m"] = Rounded(s.radius), j["height_m"] = Rounded(s.height);
      j["handle_length_m"] = Rounded(s.handle_length), j["handle_width_m"] = Rounded(s.handle_width);
      j["handle_bottom_m"] = Rounded(s.handle_bottom), j["handle_top_m"] = Rounded(s.handle_top);
      break;
    case SolidKind::kBowl: j["sphere_radius_m"] = Rounded(s.sphere_radius), j["height_m"] = Rounded(s.height); break;
  }
  return j;
}

// Each object's visible pixel count and box (pixel indices, inclusive), by id.
struct Visible {
  std::vector<int> count, x0, y0, x1, y1;
  explicit Visible(const cv::Mat& ids, size_t objects)
      : count(objects + 1, 0), x0(objects + 1, INT32_MAX), y0(objects + 1, INT32_MAX), x1(objects + 1, -1),
        y1(objects + 1, -1) {
    for (int r = 0; r < ids.rows; ++r) {
      const uint16_t* row = ids.ptr<uint16_t>(r);
      for (int c = 0; c < ids.cols; ++c) {
        const uint16_t id = row[c];
        if (id == 0) continue;
        ++count[id];
        x0[id] = std::min(x0[id], c), x1[id] = std::max(x1[id], c);
        y0[id] = std::min(y0[id], r), y1[id] = std::max(y1[id], r);
      }
    }
  }
};

// The COCO run lengths (column-major) of the pixels of `ids` equal to `id`, read only
// inside its box: everything outside is background.
Mask MaskOf(const cv::Mat& ids, uint16_t id, const Visible& v) {
  Mask mask;
  mask.height = ids.rows, mask.width = ids.cols;
  uint32_t run = 0;
  bool on = false;
  auto flip = [&] {
    mask.counts.push_back(run);
    run = 0;
    on = !on;
  };
  run = static_cast<uint32_t>(v.x0[id]) * ids.rows;  // the columns left of the box
  for (int c = v.x0[id]; c <= v.x1[id]; ++c) {
    for (int r = 0; r < ids.rows; ++r) {
      const bool inside = r >= v.y0[id] && r <= v.y1[id] && ids.at<uint16_t>(r, c) == id;
      if (inside != on) flip();
      ++run;
    }
  }
  if (on) flip();
  run += static_cast<uint32_t>(ids.cols - 1 - v.x1[id]) * ids.rows;
  mask.counts.push_back(run);
  return mask;
}

// One scene's labels: a sample whose objects are the visible masks.
Sample SceneSample(const Scene& scene, const RenderedScene& r, const Visible& visible, const SceneConfig& config,
                   const Dataset& header, const std::string& image) {
  Sample sample;
  sample.image_path = image;
  sample.width = r.ids.cols, sample.height = r.ids.rows, sample.channels = 3;
  for (const SceneObject& o : scene.objects) {
    if (visible.count[o.id] < config.min_visible_px) continue;
    Object object;
    object.category_id = header.FindCategory(o.class_name)->id;
    object.geometry = MaskOf(r.ids, static_cast<uint16_t>(o.id), visible);
    sample.objects.push_back(std::move(object));
  }
  return sample;
}

std::vector<uchar> Encode(const std::string& ext, const cv::Mat& image, const std::vector<int>& params) {
  if (ext == ".png") {
    auto png = formats::EncodePng(image, {nullptr, true});
    if (!png) throw std::runtime_error(png.error().message);
    return std::vector<uchar>(png->begin(), png->end());
  }
  std::vector<uchar> bytes;
  if (!EncodeImage(ext, image, bytes, params)) throw std::runtime_error("could not encode a " + ext + " image");
  return bytes;
}

Status WriteBytes(const fs::path& path, const std::vector<uchar>& bytes) {
  return WriteFile(path, std::string(bytes.begin(), bytes.end()));
}

// The truth of one rendered scene: objects with fewer than min_visible_px pixels are
// kept with "labelled": false; the pick order ranks the labelled objects by the height of
// their tops (a stacked object is always above its support).
J SceneTruth(const Scene& scene, const SceneConfig& config, const RenderedScene& rendered, const Visible& seen,
             const CameraRays& rays,
             const Eigen::Isometry3d& base_from_camera, const std::string& image, const std::string& depth,
             const std::string& mask) {
  const Eigen::Isometry3d camera_from_base = base_from_camera.inverse();
  const std::vector<int>& visible = seen.count;
  // Pixel (c, r) spans [c, c + 1] x [r, r + 1] in graspkit's frame.
  auto box = [&](int id) {
    return visible[id] ? J::array({seen.x0[id], seen.y0[id], seen.x1[id] + 1, seen.y1[id] + 1}) : J::array({0, 0, 0, 0});
  };
  // Pick order: labelled objects by the height of their tops, highest first.
  std::vector<const SceneObject*> labelled;
  for (const SceneObject& o : scene.objects)
    if (visible[o.id] >= config.min_visible_px) labelled.push_back(&o);
  std::stable_sort(labelled.begin(), labelled.end(),
                   [](const SceneObject* a, const SceneObject* b) { return a->top_height > b->top_height; });
  std::vector<int> order(scene.objects.size() + 1, 0);
  for (size_t i = 0; i < labelled.size(); ++i) order[labelled[i]->id] = static_cast<int>(i) + 1;
  J objects = J::array();
  for (const SceneObject& o : scene.objects) {
    const Eigen::Vector3d grasp_camera = camera_from_base * o.grasp;
    // Whether the camera sees the grasp point: inside the image and nothing in front of it
    // (a box under another box, an object half out of view: it cannot be grasped now).
    const Eigen::Vector2d grasp_pixel = rays.Project(grasp_camera);
    const int gc = static_cast<int>(std::floor(grasp_pixel.x())), gr = static_cast<int>(std::floor(grasp_pixel.y()));
    const bool grasp_visible = grasp_camera.z() > 0 && gc >= 0 && gr >= 0 && gc < rendered.depth.cols &&
                               gr < rendered.depth.rows && rendered.depth.at<float>(gr, gc) >= grasp_camera.z() - 0.003;
    J supports = J::array();
    for (const SceneObject& q : scene.objects)
      if (q.support == o.id) supports.push_back(q.id);
    J j = {{"id", o.id},
           {"class", o.class_name},
           {"shape", ShapeJson(o.shape)},
           {"lying", o.lying},
           {"base_from_object", MatrixJson(o.base_from_object)},
           {"camera_from_object", MatrixJson(camera_from_base * o.base_from_object)},
           {"box", box(o.id)},
           {"rests_on", o.support},
           {"supports", supports},
           {"rule", GraspRuleName(o.rule)},
           {"grasp_base_m", VectorJson(o.grasp)},
           {"grasp_camera_m", VectorJson(grasp_camera)},
           {"grasp_pixel", PixelJson(grasp_pixel)},
           {"grasp_visible", grasp_visible},
           {"approach_base", VectorJson(o.approach)},
           {"approach_camera", VectorJson(camera_from_base.linear() * o.approach)},
           {"normal_base", VectorJson(o.normal)},
           {"normal_camera", VectorJson(camera_from_base.linear() * o.normal)},
           {"top_height_m", Rounded(o.top_height)},
           {"visible_px", visible[o.id]},
           {"labelled", visible[o.id] >= config.min_visible_px},
           {"order", order[o.id]}};
    objects.push_back(j);
  }
  return J{{"name", scene.name}, {"image", image}, {"depth", depth}, {"mask", mask}, {"objects", objects}};
}

}  // namespace

Status WriteScenes(const fs::path& out, const ScenesOptions& options, Report& report) {
  if (options.count < 1 || options.count > 10000000) return Fail("--count must be within [1, 10000000]");
  SceneConfig config;
  if (options.config.empty()) {
    GRASPKIT_TRY(config, ParseSceneConfig("", "(defaults)"));
  } else {
    GRASPKIT_TRY(config, ReadSceneConfig(options.config));
  }
  if (options.seed) config.seed = *options.seed;
  if (options.noise) config.noise.enabled = *options.noise;
  GRASPKIT_TRY(formats::Format label_format, formats::ParseFormat(config.labels));
  cv::Mat texture;
  if (!config.table_texture.empty()) {
    fs::path texture_path = config.table_texture;
    if (texture_path.is_relative() && !options.config.empty()) texture_path = options.config.parent_path() / texture_path;
    texture = ReadImage(texture_path.string(), cv::IMREAD_COLOR);
    if (texture.empty()) return Fail("table.texture is not a readable image", texture_path);
  }
  GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(out, options.overwrite));
  GRASPKIT_RETURN_IF_ERROR(output.MakeDirectory());
  const fs::path stage = output.staging();
  for (const char* folder : {"images", "depth", "masks"}) fs::create_directories(stage / folder);

  const CameraRays rays(config.camera);
  const Eigen::Isometry3d base_from_camera = config.BaseFromCamera();
  Dataset header;
  header.root = stage;
  for (const ObjectClass& c : config.classes) header.AddCategory(c.name);
  const std::string colour_ext = config.colour_format == "jpg" ? ".jpg" : ".png";
  const std::vector<int> colour_params = config.colour_format == "jpg"
                                             ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, 95}
                                             : std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 1};
  std::vector<Sample> samples(options.count);
  std::vector<J> truths(options.count);
  std::vector<int64_t> object_counts(options.count, 0), stacked_counts(options.count, 0);
  std::mutex error_mutex;
  std::optional<Error> first_error;
  std::atomic<bool> failed{false};
  {
    ThreadLimit limit(options.threads);
    ProgressBar bar("scenes", options.count, options.progress);
    tbb::parallel_for(int64_t{0}, options.count, [&](int64_t i) {
      if (failed) return;
      const std::string name = SceneName(i);
      const Scene scene = MakeScene(config, name);
      RenderedScene r = RenderScene(scene, config, rays, base_from_camera, texture,
                                    config.noise.enabled ? config.noise.baseline_m : 0.0);
      const std::string image = "images/" + name + colour_ext;
      const std::string depth = "depth/" + name + DepthExtension(config.encoding);
      const std::string mask = "masks/" + name + ".png";
      const Visible visible(r.ids, scene.objects.size());
      truths[i] = SceneTruth(scene, config, r, visible, rays, base_from_camera, image, depth, mask);  // on the clean depth
      if (config.noise.enabled) {
        RandomStream rng(config.seed, name, 1);
        ApplySensorNoise(r.depth, r.shadow, config.noise, config.camera.fx, rng);
      }
      cv::Mat ids8;
      r.ids.convertTo(ids8, CV_8U);
      Status written = WriteBytes(stage / image, Encode(colour_ext, r.colour, colour_params));
      auto depth_bytes = EncodeDepth(r.depth, config.encoding);
      if (written && depth_bytes) written = WriteBytes(stage / depth, *depth_bytes);
      if (written && !depth_bytes) written = Fail(depth_bytes.error());
      if (written) written = WriteBytes(stage / mask, Encode(".png", ids8, {cv::IMWRITE_PNG_COMPRESSION, 1}));
      if (!written) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!first_error) first_error = written.error();
        failed = true;
        return;
      }
      samples[i] = SceneSample(scene, r, visible, config, header, image);
      object_counts[i] = static_cast<int64_t>(samples[i].objects.size());
      for (const SceneObject& o : scene.objects) stacked_counts[i] += o.support != 0;
      bar.Tick();
    });
  }
  if (first_error) return Fail(*first_error);

  Dataset labels = header;
  labels.samples = std::move(samples);
  formats::WriteOptions write;
  write.format = label_format;
  write.images = label_format == formats::Format::kCoco ? formats::ImageMode::kNone : formats::ImageMode::kCopy;
  const fs::path labels_path = label_format == formats::Format::kCoco ? stage / "labels.json" : stage / "labels";
  Report label_report;
  GRASPKIT_RETURN_IF_ERROR(formats::Write(labels, labels_path, write, label_report));

  GRASPKIT_RETURN_IF_ERROR(WriteFile(stage / "camera.yaml", calib::OpenCvCameraYaml(config.camera)));
  J pose = {{"transform", "base_from_camera"},
            {"base_from_camera", calib::TransformJson(base_from_camera, "base", "camera")}};
  GRASPKIT_RETURN_IF_ERROR(WriteFile(stage / "base_from_camera.json", pose.dump(2) + "\n"));
  J truth = {{"schema", "graspkit-grasp3d-truth/1"},
             {"units", "metres; pixels in graspkit's frame (the centre of the top-left pixel at 0.5, 0.5)"},
             {"camera", {{"width", config.camera.width}, {"height", config.camera.height}, {"fx", config.camera.fx},
                         {"fy", config.camera.fy}, {"cx", config.camera.cx}, {"cy", config.camera.cy},
                         {"convention", "OpenCV: the centre of the top-left pixel at (0, 0)"}}},
             {"base_from_camera", MatrixJson(base_from_camera)},
             {"table", {{"z_m", config.table_z_m}, {"normal_base", J::array({0, 0, 1})}}},
             {"scenes", J(truths)}};
  GRASPKIT_RETURN_IF_ERROR(WriteFile(stage / "truth.json", truth.dump(1) + "\n"));
  J effective = SceneConfigJson(config);
  effective["count"] = options.count;
  GRASPKIT_RETURN_IF_ERROR(WriteFile(stage / "scenes.graspkit.json", effective.dump(2) + "\n"));
  GRASPKIT_RETURN_IF_ERROR(output.Commit());

  int64_t objects = 0, stacked = 0;
  for (int64_t i = 0; i < options.count; ++i) objects += object_counts[i], stacked += stacked_counts[i];
  report.Count("scenes", options.count);
  report.Count("labelled objects", objects);
  report.Count("stacked objects", stacked);
  report.figures()["scenes"] = options.count;
  report.figures()["objects"] = objects;
  report.figures()["stacked"] = stacked;
  report.figures()["noise"] = config.noise.enabled ? "sensor" : "clean";
  report.figures()["out"] = out.string();
  report.text() = fmt::format("rendered {} scenes ({} labelled objects, {} stacked; depth {}, {})\nwrote {}\n",
                              options.count, objects, stacked, DepthEncodingName(config.encoding),
                              config.noise.enabled ? "sensor noise" : "clean", out.string());
  return {};
}

}  // namespace graspkit::depth
