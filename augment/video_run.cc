// SPDX-License-Identifier: MIT
#include "augment/video_run.h"

#include <atomic>
#include <iterator>
#include <mutex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "augment/param_yaml.h"
#include "core/angle_conventions.h"
#include "core/rle.h"
#include "core/image_codecs.h"
#include "core/progress.h"
#include "formats/io.h"
#include "formats/text_numbers.h"

namespace graspkit::augment {
namespace {

namespace fs = std::filesystem;

std::string VideoName(uint64_t index) { return fmt::format("video_{:04d}", index); }

// %.10g as the MOT writer: boxes from pixel counts are whole, jittered ones keep 1e-6 px.
void AppendBox(std::string& out, const Box& b) {
  fmt::format_to(std::back_inserter(out), ",{:.10g},{:.10g},{:.10g},{:.10g}", b.x0, b.y0, b.Width(), b.Height());
}

Status WriteVideo(const VideoMaker& maker, uint64_t index, const fs::path& folder, Report& report) {
  const VideoConfig& c = maker.config();
  std::error_code ec;
  fs::create_directories(folder / "gt", ec);
  fs::create_directories(folder / "det", ec);
  if (c.images) {
    fs::create_directories(folder / "img1", ec);
    fs::create_directories(folder / "masks", ec);
  }
  if (ec) return Fail("cannot create the video's folders: " + ec.message(), folder);
  std::string gt, det;
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  // With frames, the truth and the detections also as COCO instances with masks (track_id
  // on the truth, score on the detections): any graspkit command reads them.
  Dataset gt_masks, det_masks;
  for (const std::string& name : maker.class_names()) gt_masks.AddCategory(name), det_masks.AddCategory(name);
  cv::Mat full;
  auto encode = [&](const cv::Mat& bits, cv::Point origin) {
    if (full.empty()) full = cv::Mat::zeros(c.size, CV_8U);
    const cv::Rect roi(origin, bits.size());
    full(roi).setTo(1, bits);
    Mask mask = rle::Encode(full);
    full(roi).setTo(0);
    return mask;
  };
  auto sink = [&](const VideoFrame& frame) -> Status {
    nlohmann::ordered_json objects = nlohmann::ordered_json::array();
    for (const VideoTruth& t : frame.truth) {
      gt += fmt::format("{},{}", frame.frame, t.id);
      AppendBox(gt, t.box);
      gt += fmt::format(",1,{},{:.6g}\n", t.category_id, t.visibility);
      const auto encoded = EncodeGraspAngle(t.grasp.angle_rad);
      objects.push_back({{"id", t.id},
                         {"class", maker.class_names()[t.category_id - 1]},
                         {"box", {t.box.x0, t.box.y0, t.box.Width(), t.box.Height()}},
                         {"centroid", {t.centroid.x, t.centroid.y}},
                         {"visibility", t.visibility},
                         {"visible_px", t.visible_px},
                         {"grasp",
                          {{"x", t.grasp.cx},
                           {"y", t.grasp.cy},
                           {"angle_deg", t.grasp.angle_rad * 180 / M_PI},
                           {"sin2t", encoded[0]},
                           {"cos2t", encoded[1]},
                           {"opening", t.grasp.opening}}}});
    }
    for (const VideoDetection& d : frame.detections) {
      det += fmt::format("{},-1", frame.frame);
      AppendBox(det, d.box);
      det += fmt::format(",{:.4f},-1,-1,-1\n", d.score);
    }
    frames.push_back({{"frame", frame.frame}, {"time_s", frame.time_s}, {"objects", std::move(objects)}});
    if (c.images) {
      Sample sample;
      sample.image_path = fmt::format("img1/{:06d}.jpg", frame.frame);
      sample.width = c.size.width;
      sample.height = c.size.height;
      Sample detected = sample;
      for (const VideoTruth& t : frame.truth) {
        Object object;
        object.category_id = t.category_id;
        object.geometry = encode(t.bits, t.origin);
        object.track_id = t.id;
        sample.objects.push_back(std::move(object));
      }
      for (const VideoDetection& d : frame.detections) {
        Object object;
        object.category_id = 1;  // a false positive: the first class
        for (const VideoTruth& t : frame.truth)
          if (t.id == d.truth_id) object.category_id = t.category_id;
        if (d.bits.empty()) object.geometry = d.box;  // a false positive: a box
        else object.geometry = encode(d.bits, d.origin);
        object.score = d.score;
        detected.objects.push_back(std::move(object));
      }
      gt_masks.samples.push_back(std::move(sample));
      det_masks.samples.push_back(std::move(detected));
      const std::string name = fmt::format("{:06d}", frame.frame);
      if (!WriteImage((folder / "img1" / (name + ".jpg")).string(), frame.image, {cv::IMWRITE_JPEG_QUALITY, 92}))
        return Fail("cannot write the frame", folder / "img1" / (name + ".jpg"));
      if (!WriteImage((folder / "masks" / (name + ".png")).string(), frame.ids, {cv::IMWRITE_PNG_COMPRESSION, 1}))
        return Fail("cannot write the mask", folder / "masks" / (name + ".png"));
    }
    return {};
  };
  GRASPKIT_TRY(const VideoSummary summary, maker.Make(index, sink, report));
  GRASPKIT_RETURN_IF_ERROR(WriteFile(folder / "gt" / "gt.txt", gt));
  if (c.images) {
    formats::WriteOptions coco;
    coco.format = formats::Format::kCoco;
    coco.images = formats::ImageMode::kNone;
    Report quiet;  // what the COCO writer derives (boxes of masks) is expected, not news
    gt_masks.root = det_masks.root = folder;
    GRASPKIT_RETURN_IF_ERROR(formats::Write(gt_masks, folder / "gt" / "gt.json", coco, quiet));
    GRASPKIT_RETURN_IF_ERROR(formats::Write(det_masks, folder / "det" / "det.json", coco, quiet));
  }
  GRASPKIT_RETURN_IF_ERROR(WriteFile(folder / "det" / "det.txt", det));
  GRASPKIT_RETURN_IF_ERROR(WriteFile(folder / "seqinfo.ini",
                                     fmt::format("[Sequence]\nname={}\nimDir=img1\nframeRate={}\nseqLength={}\nimWidth={}\n"
                                                 "imHeight={}\nimExt=.jpg\n",
                                                 VideoName(index), c.fps, c.frames, c.size.width, c.size.height)));
  nlohmann::ordered_json truth;
  truth["video"] = VideoName(index);
  truth["platform"] = PlatformName(c.platform.kind);
  truth["fps"] = c.fps;
  truth["width"] = c.size.width;
  truth["height"] = c.size.height;
  truth["px_per_cm"] = c.platform.px_per_cm;
  if (c.platform.kind == PlatformKind::kConveyor)
    truth["velocity_px_s"] = {summary.motion.velocity_px_s.x, summary.motion.velocity_px_s.y};
  else {
    truth["centre_px"] = {summary.motion.centre.x, summary.motion.centre.y};
    truth["omega_deg_s"] = summary.motion.omega_rad_s * 180 / M_PI;
  }
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const VideoObject& o : summary.objects)
    objects.push_back({{"id", o.id}, {"class", o.class_name}, {"source", o.source}, {"first_frame", o.first_frame},
                       {"last_frame", o.last_frame}});
  truth["objects"] = std::move(objects);
  truth["classes"] = maker.class_names();
  truth["frames"] = std::move(frames);
  return WriteFile(folder / "truth.json", truth.dump() + "\n");
}

}  // namespace

Status Videos(const fs::path& destination, const VideoOptions& options, Report& report) {
  VideoConfig config;
  if (!options.config.empty()) {
    GRASPKIT_TRY(config, ReadVideoConfig(options.config));
  }
  if (options.platform) config.platform.kind = *options.platform;
  if (options.frames) config.frames = *options.frames;
  if (options.seed) config.seed = *options.seed;
  if (options.images) config.images = *options.images;
  if (Status valid = config.Validate(); !valid) {
    Error e = valid.error();
    e.path = options.config.string();
    return Fail(std::move(e));
  }
  if (options.count < 1) return Fail(fmt::format("count must be at least 1, got {}", options.count));
  GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(destination, options.overwrite));
  formats::ReadOptions read = options.read;
  GRASPKIT_TRY(const Dataset source, ReadCutoutSource(options.objects, read, report));
  CutoutOptions cut_options;
  cut_options.margin_px = 0;
  cut_options.pixels = config.images ? CutoutPixels::kLoad : CutoutPixels::kMaskOnly;
  GRASPKIT_TRY(const std::vector<Cutout> cutouts, LoadCutouts(source, cut_options, report));
  GRASPKIT_TRY(const VideoMaker maker, VideoMaker::Create(cutouts, config));
  GRASPKIT_RETURN_IF_ERROR(output.MakeDirectory());

  std::vector<Report> reports(options.count);
  std::vector<Status> results(options.count);
  ProgressBar progress("videos", options.count, options.progress);
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(int64_t{0}, options.count, [&](int64_t i) {
      results[i] = WriteVideo(maker, static_cast<uint64_t>(i), output.staging() / VideoName(i), reports[i]);
      progress.Tick();
    });
  });
  for (int64_t i = 0; i < options.count; ++i) {
    GRASPKIT_RETURN_IF_ERROR(results[i]);
    report.Merge(reports[i]);
  }
  GRASPKIT_TRY(AtomicOutput config_output, AtomicOutput::Create(formats::ConfigPathFor(destination), Overwrite::kYes));
  nlohmann::ordered_json effective;
  effective["command"] = "videos";
  effective["objects"] = options.objects.string();
  effective["read"] = formats::ToJson(read);
  effective["count"] = options.count;
  effective["threads"] = options.threads;
  YamlParamReader reader("effective");
  effective["videos"] = YamlToJson(*reader.Load(WriteVideoConfig(config)));
  GRASPKIT_RETURN_IF_ERROR(WriteFile(config_output.staging(), effective.dump(2) + "\n"));
  GRASPKIT_RETURN_IF_ERROR(output.Commit());
  GRASPKIT_RETURN_IF_ERROR(config_output.Commit());
  report.figures()["videos"] = options.count;
  report.figures()["frames"] = config.frames;
  report.figures()["seed"] = config.seed;
  report.text() += fmt::format("made {} {} videos of {} frames at {}x{} px, {} fps, seed {}: {}\n", options.count,
                               PlatformName(config.platform.kind), config.frames, config.size.width, config.size.height,
                               config.fps, config.seed, destination.string());
  return {};
}

}  // namespace graspkit::augment
