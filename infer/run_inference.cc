// SPDX-License-Identifier: MIT
#include "infer/run_inference.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <tbb/concurrent_queue.h>
#include <tbb/parallel_pipeline.h>

#include "core/angle_conventions.h"
#include "core/image_codecs.h"
#include "core/progress.h"
#include "formats/coco.h"
#include "infer/eval_report.h"
#include "infer/mask_assembly.h"

namespace graspkit::infer {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

const std::vector<std::string> kImageExtensions = {".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp"};

// One image on its way through the pipeline; reused, so buffers are allocated once per token.
struct Work {
  size_t index = 0;
  cv::Mat image, blob, scratch;
  LetterboxMap map;
  std::vector<cv::Mat> outputs;
  std::vector<float> coefficients;
  std::vector<Object> objects;
  double read_ms = 0, preprocess_ms = 0, forward_ms = 0, postprocess_ms = 0;
  int64_t empty_boxes = 0;  // dropped: clipped to no area
  int64_t unknown_labels = 0;  // DetectionOutput rows whose label is not in the class list
  std::optional<Error> error;
};

// Ultralytics regularize_rboxes: w/h swapped where (angle mod pi) >= pi/2, angle mod pi/2.
void Regularize(Candidate& c) {
  const float pi = static_cast<float>(std::numbers::pi);
  const float t = c.angle_rad - pi * std::floor(c.angle_rad / pi);
  if (t >= pi / 2) std::swap(c.x1, c.y1);
  c.angle_rad = c.angle_rad - (pi / 2) * std::floor(c.angle_rad / (pi / 2));
}

// The thresholds in force: the user's, else the family's defaults.
struct Thresholds {
  float conf, iou;
  int max_det;
};
Thresholds ThresholdsFor(const InferOptions& options, const HeadLayout& layout) {
  const bool yolact = layout.head == Head::kYolact, ssd = layout.head == Head::kSsd;
  return {options.conf.value_or(yolact ? 0.05f : ssd ? 0.5f : 0.25f), options.iou.value_or(yolact ? 0.5f : 0.7f),
          options.max_det.value_or(yolact ? 100 : 300)};
}

// OpenCV's DetectionOutput rows (image id, label, confidence, x0, y0, x1, y1 in [0, 1]),
// already suppressed by the graph: rows up to the first negative image id, confidence >
// conf, label L as model class L - 1 (0 is the background; labels past the class list
// are counted and left out), boxes times the photo's size, clipped; the best max_det.
std::vector<Object> DetectionOutputObjects(const cv::Mat& rows, const Thresholds& t, int classes, int photo_width,
                                           int photo_height, const std::vector<int>& category_ids,
                                           int64_t& unknown_labels) {
  const int n = rows.size[2];
  const float* r = rows.ptr<float>();
  std::vector<std::pair<float, Object>> found;
  for (int k = 0; k < n; ++k, r += 7) {
    if (r[0] < 0) break;
    if (!(r[2] > t.conf)) continue;
    const int label = static_cast<int>(std::lround(r[1]));
    if (label < 1 || label > classes) {
      ++unknown_labels;
      continue;
    }
    const auto clip = [](float v) { return std::clamp(v, 0.f, 1.f); };
    Object o;
    o.category_id = category_ids[static_cast<size_t>(label - 1)];
    o.score = r[2];
    o.geometry = Box{clip(r[3]) * static_cast<float>(photo_width), clip(r[4]) * static_cast<float>(photo_height),
                     clip(r[5]) * static_cast<float>(photo_width), clip(r[6]) * static_cast<float>(photo_height)};
    found.emplace_back(r[2], std::move(o));
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Object> objects;
  for (auto& [score, o] : found) {
    if (static_cast<int>(objects.size()) >= t.max_det) break;
    objects.push_back(std::move(o));
  }
  return objects;
}

std::vector<Object> PostProcess(const InferOptions& options, const Model& model, Work& w,
                                const std::vector<int>& category_ids) {
  const HeadLayout& layout = model.layout();
  const InputSpec& in = model.input();
  const Thresholds t = ThresholdsFor(options, layout);
  if (layout.head == Head::kSsd) {
    return DetectionOutputObjects(w.outputs[0], t, layout.classes, w.image.cols, w.image.rows, category_ids,
                                  w.unknown_labels);
  }
  if (layout.head == Head::kYolact) {
    return YolactDetect(layout, w.outputs, model.yolact_priors(), YolactSettings{t.conf, t.iou, 200, t.max_det},
                        w.image.cols, w.image.rows, category_ids);
  }
  std::vector<Candidate> candidates = DecodeCandidates(layout, w.outputs, in.height, t.conf, w.coefficients);
  const HeadKind kind = layout.kind();
  const std::vector<int> kept = kind == HeadKind::kObb ? RotatedFastNms(candidates, t.iou, options.agnostic, t.max_det)
                                                       : ClassNms(candidates, t.iou, options.agnostic, t.max_det);
  std::vector<Object> objects;
  objects.reserve(kept.size());
  for (int k : kept) {
    Candidate c = candidates[static_cast<size_t>(k)];
    Object o;
    o.category_id = category_ids[static_cast<size_t>(c.category)];
    o.score = c.score;
    if (kind == HeadKind::kObb) {
      Regularize(c);
      // scale_boxes(xywh=True): the centre unpadded, all four divided by the gain, then
      // clip_boxes on the four columns as if they were x, y, x, y.
      const float gx = static_cast<float>(w.map.gain_x), gy = static_cast<float>(w.map.gain_y);
      const float pw = static_cast<float>(w.map.photo_width), ph = static_cast<float>(w.map.photo_height);
      const float cx = std::clamp((c.x0 - static_cast<float>(w.map.pad_left)) / gx, 0.f, pw);
      const float cy = std::clamp((c.y0 - static_cast<float>(w.map.pad_top)) / gy, 0.f, ph);
      const float bw = std::clamp(c.x1 / gx, 0.f, pw), bh = std::clamp(c.y1 / gy, 0.f, ph);
      o.geometry = FromUltralytics(RotatedBox{cx, cy, bw, bh, c.angle_rad});
    } else {
      const Box box = w.map.BoxToPhoto(c.x0, c.y0, c.x1, c.y1);
      if (kind == HeadKind::kSegment) {
        const float* coefficients = w.coefficients.data() + static_cast<size_t>(c.anchor) * layout.extra_channels;
        o.geometry = AssembleMask(w.outputs[static_cast<size_t>(layout.prototypes)], coefficients, c, in.width,
                                  in.height, w.map,
                                  layout.head == Head::kYolov5Seg ? MaskActivation::kSigmoidFirst : MaskActivation::kLogits);
        o.bbox = box;
      } else {
        o.geometry = box;
      }
    }
    objects.push_back(std::move(o));
  }
  return objects;
}

// A box clipped to the photo can have no area left (a candidate beyond the edge): it can
// match nothing, and COCO-style evaluators refuse it.
void DropEmptyBoxes(Work& w) {
  const auto empty = [](const Object& o) {
    if (const auto* r = std::get_if<RotatedBox>(&o.geometry)) return !(r->w > 0 && r->h > 0);
    const Box b = o.bbox ? *o.bbox : std::get_if<Box>(&o.geometry) ? std::get<Box>(o.geometry) : Box{0, 0, 1, 1};
    return !(b.x1 > b.x0 && b.y1 > b.y0);
  };
  const size_t before = w.objects.size();
  w.objects.erase(std::remove_if(w.objects.begin(), w.objects.end(), empty), w.objects.end());
  w.empty_boxes = static_cast<int64_t>(before - w.objects.size());
}

// The source's category id of each model class, by name; names it lacks are added.
std::vector<int> CategoryIds(Dataset& dataset, const std::vector<std::string>& names) {
  std::vector<int> ids;
  for (const std::string& name : names) ids.push_back(dataset.AddCategory(name));
  return ids;
}

}  // namespace

Status InferOptions::Validate() const {
  if (auto m = model.Validate(); !m) return m;
  if (images.empty()) return Fail("InferOptions.images: no images given (--images)");
  if (conf && !(*conf >= 0 && *conf <= 1)) return Fail(fmt::format("InferOptions.conf: {} is not in [0, 1]", *conf));
  if (iou && !(*iou >= 0 && *iou <= 1)) return Fail(fmt::format("InferOptions.iou: {} is not in [0, 1]", *iou));
  if (max_det && *max_det < 1) return Fail(fmt::format("InferOptions.max_det: {} must be >= 1", *max_det));
  if (threads < 0) return Fail(fmt::format("InferOptions.threads: {} must be >= 0", threads));
  if (streams < 0) return Fail(fmt::format("InferOptions.streams: {} must be >= 0", streams));
  return {};
}

Result<Dataset> ReadImageSource(const InferOptions& options, Report& report) {
  const fs::path& path = options.images;
  std::error_code ec;
  if (!fs::exists(path, ec)) return Fail("no such file or folder", path);
  const bool list = fs::is_regular_file(path, ec) && LowerExtension(path) == ".txt";
  if (!list) {
    formats::ReadOptions read;
    read.format = options.images_format;
    read.class_names = options.dataset_classes;
    read.lenient = options.lenient;
    if (options.images_format || formats::Detect(path)) {
      // Only the images are needed: the labels are let go at once, so that they do not stay
      // in memory for the whole run.
      GRASPKIT_TRY(Dataset dataset, formats::Read(path, read, report));
      for (Sample& s : dataset.samples) {
        std::vector<Object>().swap(s.objects);
        s.attributes.clear();
      }
      return dataset;
    }
  }
  Dataset dataset;
  if (list) {
    dataset.root = path.parent_path();
    GRASPKIT_TRY(const std::string text, ReadFile(path));
    size_t at = 0;
    while (at < text.size()) {
      size_t end = text.find('\n', at);
      if (end == std::string::npos) end = text.size();
      std::string entry = text.substr(at, end - at);
      at = end + 1;
      while (!entry.empty() && (entry.back() == '\r' || entry.back() == ' ')) entry.pop_back();
      if (entry.empty() || entry[0] == '#') continue;
      Sample s;
      s.image_path = entry;
      dataset.samples.push_back(std::move(s));
    }
  } else if (fs::is_directory(path, ec)) {
    dataset.root = path;
    GRASPKIT_TRY(const auto names, ListNames(path, kImageExtensions));  // sorted by name
    for (const std::string& name : names) {
      Sample s;
      s.image_path = name;
      dataset.samples.push_back(std::move(s));
    }
  } else {
    return Fail("not a dataset graspkit reads, an image folder or a .txt list of images", path);
  }
  if (dataset.samples.empty()) return Fail("no images (jpg, jpeg, png, bmp, tif, tiff, webp)", path);
  return dataset;
}

Result<InferRun> RunInference(const InferOptions& options, Model& model, const Dataset& source, Report& report,
                              const DetectionStream& stream) {
  if (auto valid = options.Validate(); !valid) return Fail(valid.error());
  InferRun run;
  run.detections.root = source.root;
  run.detections.categories = source.categories;
  run.detections.attributes = source.attributes;
  const std::vector<int> category_ids = CategoryIds(run.detections, model.class_names());
  run.detections.samples.reserve(source.samples.size());
  for (const Sample& s : source.samples) {
    Sample d;
    d.image_path = s.image_path;
    d.width = s.width, d.height = s.height, d.channels = s.channels;
    d.split = s.split;
    d.source_id = s.source_id;
    run.detections.samples.push_back(std::move(d));
  }
  const size_t n = source.samples.size();
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // One single-threaded forward pass per core ran 1.7x faster here than one pass on all
  // cores (OpenCV DNN's small convolutions scale poorly with threads); capped at 4 copies.
  const int streams = options.streams > 0 ? std::min(options.streams, threads) : std::min(threads, 4);
  GRASPKIT_RETURN_IF_ERROR(model.SetStreams(streams));
  cv::setNumThreads(std::max(1, threads / streams));
  const ThreadLimit limit(threads);
  ProgressBar progress("images", static_cast<int64_t>(n), options.progress);

  // Tokens: one being read, one in the forward pass, one being post-processed per thread.
  const size_t tokens = static_cast<size_t>(threads) + 2;
  std::vector<std::unique_ptr<Work>> pool_storage;
  tbb::concurrent_queue<Work*> pool;
  for (size_t i = 0; i < tokens; ++i) {
    pool_storage.push_back(std::make_unique<Work>());
    pool.push(pool_storage.back().get());
  }
  std::optional<Error> failure;
  size_t next = 0;
  int64_t skipped = 0;
  run.timings.reserve(n * 4);
  const auto start = Clock::now();
  tbb::parallel_pipeline(
      tokens,
      tbb::make_filter<void, Work*>(tbb::filter_mode::serial_in_order,
                                    [&](tbb::flow_control& fc) -> Work* {
                                      Work* w = nullptr;
                                      if (next >= n || failure || !pool.try_pop(w)) {
                                        fc.stop();
                                        return nullptr;
                                      }
                                      w->index = next++;
                                      w->error.reset();
                                      return w;
                                    }) &
          tbb::make_filter<Work*, Work*>(
              tbb::filter_mode::parallel,
              [&](Work* w) {
                const Sample& s = source.samples[w->index];
                const fs::path file = source.root / s.image_path;
                auto t = Clock::now();
                if (!s.embedded_image.empty()) {
                  const cv::Mat bytes(1, static_cast<int>(s.embedded_image.size()), CV_8U,
                                      const_cast<char*>(s.embedded_image.data()));
                  w->image = DecodeImage(bytes, cv::IMREAD_COLOR);
                } else {
                  auto bytes = ReadFile(file);
                  if (!bytes) {
                    w->error = bytes.error();
                    return w;
                  }
                  const cv::Mat raw(1, static_cast<int>(bytes->size()), CV_8U, bytes->data());
                  w->image = DecodeImage(raw, cv::IMREAD_COLOR);
                }
                if (w->image.empty()) {
                  w->error = Error{"the image does not decode (corrupt, truncated or not an image)", file.string(), ""};
                  return w;
                }
                w->read_ms = MsSince(t);
                t = Clock::now();
                w->map = MakeBlob(w->image, model.input(), w->blob, w->scratch);
                w->preprocess_ms = MsSince(t);
                return w;
              }) &
          tbb::make_filter<Work*, Work*>(streams > 1 ? tbb::filter_mode::parallel : tbb::filter_mode::serial_in_order,
                                         [&](Work* w) {
                                           if (w->error) return w;
                                           const auto t = Clock::now();
                                           try {
                                             model.Forward(w->blob, w->outputs);
                                           } catch (const cv::Exception& e) {
                                             // The warm-up pass ran; a failure here is the image's.
                                             w->error = Error{fmt::format("the forward pass failed: {}", e.what()),
                                                              source.samples[w->index].image_path, ""};
                                           }
                                           w->forward_ms = MsSince(t);
                                           return w;
                                         }) &
          tbb::make_filter<Work*, Work*>(tbb::filter_mode::parallel,
                                         [&](Work* w) {
                                           if (w->error) return w;
                                           const auto t = Clock::now();
                                           w->unknown_labels = 0;
                                           w->objects = PostProcess(options, model, *w, category_ids);
                                           DropEmptyBoxes(*w);
                                           w->postprocess_ms = MsSince(t);
                                           return w;
                                         }) &
          tbb::make_filter<Work*, void>(tbb::filter_mode::serial_in_order, [&](Work* w) {
            Sample& d = run.detections.samples[w->index];
            if (w->error) {
              if (options.lenient) {
                ++skipped;
                report.Count("images skipped (unreadable or not decodable)");
                if (skipped <= 3) report.Warn(w->error->ToString());
              } else if (!failure) {
                failure = w->error;
              }
            } else {
              d.width = w->image.cols;
              d.height = w->image.rows;
              d.channels = 3;
              d.objects = std::move(w->objects);
              w->objects.clear();
              if (w->empty_boxes) report.Count("detections dropped: box clipped to no area at the photo's edge", w->empty_boxes);
              if (w->unknown_labels) report.Count("detections left out: label not in the class list", w->unknown_labels);
              std::string top;
              if (!d.objects.empty()) top = run.detections.CategoryName(d.objects.front().category_id);
              run.timings.push_back({d.image_path, "read", w->read_ms, top});
              run.timings.push_back({d.image_path, "preprocess", w->preprocess_ms, top});
              run.timings.push_back({d.image_path, "forward", w->forward_ms, top});
              run.timings.push_back({d.image_path, "postprocess", w->postprocess_ms, top});
              run.forward_s += w->forward_ms / 1000;
              if (stream && !failure) {
                if (auto status = stream(w->index, d); !status) failure = status.error();
                d.objects.clear();
                d.objects.shrink_to_fit();
              }
            }
            progress.Tick();
            pool.push(w);
          }));
  run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  run.streams = streams;
  if (failure) return Fail(*failure);
  if (skipped) {
    // Skipped images carry no detections; they stay in the dataset so that image ids line up.
    report.figures()["images_skipped"] = skipped;
  }
  return run;
}

void ReportInferRun(const InferRun& run, const Model& model, Report& report) {
  auto& figures = report.figures();
  figures["model"] = model.facts().head;
  int64_t detections = 0, images = 0;
  for (const Sample& s : run.detections.samples) {
    detections += static_cast<int64_t>(s.objects.size());
    images += s.width > 0 ? 1 : 0;
  }
  figures["images"] = images;
  figures["detections"] = detections;
  figures["wall_s"] = run.wall_s;
  figures["images_per_s"] = run.wall_s > 0 ? images / run.wall_s : 0;
  // The share of the forward slots' time spent in Net::forward: the rest is what reading,
  // pre- and post-processing cost the throughput.
  const double busy = run.wall_s > 0 ? run.forward_s / (run.streams * run.wall_s) : 0;
  figures["streams"] = run.streams;
  figures["forward_busy"] = busy;
  report.text() += fmt::format(
      "{} images, {} detections in {:.2f} s ({:.1f} images/s; {} forward stream{} busy {:.1f} % of the wall time)\n",
      images, detections, run.wall_s, run.wall_s > 0 ? images / run.wall_s : 0, run.streams,
      run.streams > 1 ? "s" : "", 100 * busy);
  if (run.timings.empty()) return;
  Report latency;
  ReportLatency(SummariseLatency(run.timings), latency);
  report.text() += latency.text();
  figures["latency"] = latency.figures()["rows"];
}

Dataset ShardOfSource(const Dataset& source, const Shard& shard, std::vector<std::pair<size_t, std::string>>& items) {
  std::vector<std::string> keys;
  keys.reserve(source.samples.size());
  for (const Sample& s : source.samples) keys.push_back(s.image_path);
  const std::vector<int64_t> ids = formats::CocoImageIds(source);
  Dataset out;
  out.root = source.root;
  out.categories = source.categories;
  out.attributes = source.attributes;
  for (size_t i : shard.Select(keys)) {
    out.samples.push_back(source.samples[i]);
    out.samples.back().source_id = ids[i];
    items.emplace_back(i, keys[i]);
  }
  return out;
}

nlohmann::ordered_json InferConfiguration(const InferOptions& options, const std::string& to) {
  nlohmann::ordered_json c;
  c["command"] = "infer";
  c["model"] = options.model.model.string();
  c["model_config"] = options.model.config.string();
  c["head"] = HeadName(options.model.head);
  c["imgsz"] = {options.model.width, options.model.height};
  c["classes"] = options.model.class_names;
  c["images"] = options.images.string();
  c["images_format"] = options.images_format ? nlohmann::ordered_json(formats::FormatName(*options.images_format))
                                             : nlohmann::ordered_json();
  c["dataset_classes"] = options.dataset_classes;
  c["to"] = to;
  auto optional = [](const auto& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(); };
  c["conf"] = optional(options.conf);
  c["iou"] = optional(options.iou);
  c["max_det"] = optional(options.max_det);
  c["agnostic"] = options.agnostic;
  c["resize"] = options.model.resize ? nlohmann::ordered_json(*options.model.resize == Resize::kStretch ? "stretch" : "letterbox")
                                     : nlohmann::ordered_json();
  c["mean"] = optional(options.model.mean);
  c["std"] = optional(options.model.std);
  c["lenient"] = options.lenient;
  c["threads"] = options.threads;
  return c;
}

}  // namespace graspkit::infer
