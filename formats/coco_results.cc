// SPDX-License-Identifier: MIT
// COCO results (detections) JSON, read against a ground truth and written (formats/coco.h).
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "core/files.h"
#include "core/geometry_ops.h"
#include "formats/coco.h"
#include "formats/coco_json.h"
#include "formats/json_input.h"
#include "formats/read_support.h"

namespace graspkit::formats {

namespace {

using json::element;
using json::Path;
using json::ValueReader;

constexpr const char* kExpected = "a list of detections (a COCO results file is a JSON list)";
// The shortest detection: {"image_id":1,"category_id":1,"bbox":[0,0,1,1],"score":1},
constexpr uintmax_t kMinDetectionBytes = 56;

// Reads detections one by one into a table, matching them to the ground truth.
class ResultsReader {
 public:
  // `file_bytes` sizes the table: reserved but untouched memory costs nothing, a vector
  // that grows by copying costs twice.
  ResultsReader(const std::string& file, const Dataset& truth, const ReadOptions& options, Report& report,
                uintmax_t file_bytes)
      : values_(file), truth_(truth), options_(options), report_(report) {
    table_.Reserve(static_cast<size_t>(file_bytes / kMinDetectionBytes) + 1);
    const std::vector<int64_t> ids = CocoImageIds(truth_);
    sample_of_id_.reserve(ids.size());
    for (size_t i = 0; i < ids.size(); ++i) sample_of_id_.emplace(ids[i], static_cast<uint32_t>(i));
    for (const Category& c : truth_.categories) category_ids_.insert(c.id);
  }

  // The visitor of each list element.
  Status Visit(const element& value, const Path& path) {
    if (auto status = ReadDetection(value, path); !status) {
      if (!options_.lenient) return status;
      NoteSkipped(status.error(), report_);
    }
    return {};
  }

  DetectionTable Take() { return std::move(table_); }

 private:
  Status ReadDetection(const element& value, const Path& path) {
    GRASPKIT_TRY(json::object fields, values_.Object(value, path));
    element image_id, category_id, score, bbox, segmentation, keypoints;
    bool has_image_id = false, has_category_id = false, has_score = false, has_bbox = false,
         has_segmentation = false, has_keypoints = false;
    Attributes extras;
    for (auto field : fields) {
      const std::string_view key = field.key;
      if (key == "image_id") image_id = field.value, has_image_id = true;
      else if (key == "category_id") category_id = field.value, has_category_id = true;
      else if (key == "score") score = field.value, has_score = true;
      else if (key == "bbox") bbox = field.value, has_bbox = true;
      else if (key == "segmentation") segmentation = field.value, has_segmentation = true;
      else if (key == "keypoints") keypoints = field.value, has_keypoints = true;
      else if (key == "area") {
        GRASPKIT_TRY(const double area, values_.Number(field.value, path.Key("area")));
        extras["area"] = area;
      } else {
        extras[std::string(key)] = json::ToNlohmann(field.value);
      }
    }
    if (!has_image_id) return values_.Fail(path, "missing \"image_id\"");
    if (!has_category_id) return values_.Fail(path, "missing \"category_id\"");
    if (!has_score) return values_.Fail(path, "missing \"score\"");
    GRASPKIT_TRY(const int64_t image, values_.Integer(image_id, path.Key("image_id")));
    const auto sample_it = sample_of_id_.find(image);
    if (sample_it == sample_of_id_.end())
      return values_.Fail(path.Key("image_id"), fmt::format("image id {} is not in the ground truth", image));
    const Sample& sample = truth_.samples[sample_it->second];
    GRASPKIT_TRY(const int64_t category, values_.Integer(category_id, path.Key("category_id")));
    if (category < std::numeric_limits<int>::min() || category > std::numeric_limits<int>::max() ||
        !category_ids_.count(static_cast<int>(category)))
      return values_.Fail(path.Key("category_id"), fmt::format("category id {} is not in the ground truth", category));
    GRASPKIT_TRY(const double confidence, values_.Number(score, path.Key("score")));

    std::optional<Box> box;
    if (has_bbox) {
      GRASPKIT_TRY(box, coco::ReadBox(values_, bbox, path.Key("bbox")));
    }
    std::optional<Geometry> shape;
    if (has_segmentation) {
      GRASPKIT_TRY(shape, coco::ReadSegmentation(values_, segmentation, path.Key("segmentation"), sample.width,
                                                 sample.height, report_));
    }
    if (has_keypoints) {
      std::vector<double> scores;
      GRASPKIT_TRY(PointSet points, coco::ReadKeypoints(values_, keypoints, path.Key("keypoints"),
                                                        /*any_third_value=*/true, &scores));
      if (shape) {
        report_.Count("keypoints of COCO detections that also have a segmentation: dropped");
      } else {
        if (!scores.empty()) extras["keypoint_scores"] = scores;
        shape = std::move(points);
      }
    }
    if (!box && !shape) return values_.Fail(path, "no \"bbox\", \"segmentation\" or \"keypoints\"");
    if (first_) table_.first_has_bbox = box.has_value(), first_ = false;
    const int category_index = static_cast<int>(category);
    if (!extras.empty()) table_.extras.emplace_back(static_cast<uint32_t>(table_.size()), std::move(extras));
    if (shape) table_.Add(sample_it->second, category_index, confidence, box ? *box : BoundingBox(*shape), std::move(*shape));
    else table_.Add(sample_it->second, category_index, confidence, *box);
    return {};
  }

  const ValueReader values_;
  const Dataset& truth_;
  const ReadOptions& options_;
  Report& report_;
  DetectionTable table_;
  bool first_ = true;
  std::unordered_map<int64_t, uint32_t> sample_of_id_;
  std::unordered_set<int> category_ids_;
};

}  // namespace

Result<DetectionTable> ParseCocoDetections(std::string_view json_text, const std::string& file, const Dataset& truth,
                                           const ReadOptions& options, Report& report) {
  ResultsReader reader(file, truth, options, report, json_text.size());
  GRASPKIT_RETURN_IF_ERROR(json::ForEachArrayElement(
      json_text, file, kExpected, [&](const element& value, const Path& path) { return reader.Visit(value, path); }));
  return reader.Take();
}

Result<DetectionTable> ReadCocoDetections(const std::filesystem::path& json_file, const Dataset& truth,
                                          const ReadOptions& options, Report& report) {
  std::error_code ec;
  const uintmax_t bytes = std::filesystem::file_size(json_file, ec);
  ResultsReader reader(json_file.string(), truth, options, report, ec ? 0 : bytes);
  GRASPKIT_RETURN_IF_ERROR(json::ForEachArrayElementInFile(
      json_file, kExpected, [&](const element& value, const Path& path) { return reader.Visit(value, path); }));
  return reader.Take();
}

Result<Dataset> ParseCocoResults(std::string_view json_text, const std::string& file, const Dataset& truth,
                                 const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const DetectionTable table, ParseCocoDetections(json_text, file, truth, options, report));
  return table.ToDataset(truth);
}

Result<Dataset> ReadCocoResults(const std::filesystem::path& json_file, const Dataset& truth,
                                const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const DetectionTable table, ReadCocoDetections(json_file, truth, options, report));
  return table.ToDataset(truth);
}

void AppendCocoResults(const Sample& sample, int64_t image_id, std::string& out, bool& first, Report& report) {
  for (const Object& object : sample.objects) {
    if (!object.score) {
      report.Count("objects without a score left out of the COCO results");
      continue;
    }
    nlohmann::ordered_json item;
    item["image_id"] = image_id;
    item["category_id"] = object.category_id;
    item["bbox"] = coco::BoxJson(object.bbox ? *object.bbox : BoundingBox(object.geometry));
    item["score"] = *object.score;
    if (const auto* mask = std::get_if<Mask>(&object.geometry)) item["segmentation"] = coco::RleJson(*mask, true);
    else if (const auto* polygon = std::get_if<Polygon>(&object.geometry))
      item["segmentation"] = coco::PolygonJson(*polygon);
    if (object.area) item["area"] = *object.area;
    std::vector<double> scores;
    if (auto it = object.attributes.find("keypoint_scores"); it != object.attributes.end() && it->second.is_array())
      scores = it->second.get<std::vector<double>>();
    if (object.keypoints) item["keypoints"] = coco::KeypointsJson(*object.keypoints, scores.empty() ? nullptr : &scores);
    for (const auto& [key, value] : object.attributes)
      if (key != "keypoint_scores" && !item.contains(key)) item[key] = value;
    if (!first) out += ",";
    first = false;
    out += item.dump();
  }
}

Result<std::string> FormatCocoResults(const Dataset& detections, Report& report) {
  const std::vector<int64_t> ids = CocoImageIds(detections);
  std::string out = "[";
  bool first = true;
  for (size_t s = 0; s < detections.samples.size(); ++s) AppendCocoResults(detections.samples[s], ids[s], out, first, report);
  out += "]\n";
  return out;
}

Status WriteCocoResults(const Dataset& detections, const std::filesystem::path& json_file, Report& report) {
  GRASPKIT_TRY(const std::string text, FormatCocoResults(detections, report));
  return WriteFile(json_file, text);
}

}  // namespace graspkit::formats
