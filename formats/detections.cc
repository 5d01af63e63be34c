// SPDX-License-Identifier: MIT
#include "formats/detections.h"

#include <fmt/format.h>

#include "core/files.h"
#include "formats/layout_support.h"
#include "formats/text_lines.h"
#include "formats/text_numbers.h"

namespace graspkit::formats {

std::unordered_map<std::string, int64_t> SampleIndexByStem(const Dataset& truth) {
  std::unordered_map<std::string, int64_t> by_stem;
  by_stem.reserve(truth.samples.size());
  for (size_t i = 0; i < truth.samples.size(); ++i) {
    auto [it, fresh] = by_stem.emplace(truth.samples[i].Stem(), static_cast<int64_t>(i));
    if (!fresh) it->second = -1;
  }
  return by_stem;
}

Result<DetectionTable> ReadDetectionFiles(const std::vector<std::filesystem::path>& files, const Dataset& truth,
                                          const ReadOptions& options, Report& report, DetectionFileReader read_file) {
  const std::unordered_map<std::string, int64_t> by_stem = SampleIndexByStem(truth);
  DetectionTable table;
  for (const std::filesystem::path& file : files) {
    const Status read = read_file(file, truth, by_stem, options, table, report);
    GRASPKIT_RETURN_IF_ERROR(KeepOrSkip(read, options.lenient, report));
  }
  return table;
}

namespace {

// The truth sample of image id `id`: an error when no sample or two have that stem.
Result<uint32_t> DetectionImage(std::string_view id, const std::unordered_map<std::string, int64_t>& by_stem,
                                const std::string& path, const std::string& where) {
  const auto it = by_stem.find(std::string(id));
  if (it == by_stem.end()) return Fail("image id '" + std::string(id) + "' is not in the ground truth", path, where);
  if (it->second < 0) return Fail("image id '" + std::string(id) + "' names two ground-truth samples", path, where);
  return static_cast<uint32_t>(it->second);
}

}  // namespace

Status ForEachDetectionLine(const std::filesystem::path& file, size_t fields, const std::string& what,
                            const std::unordered_map<std::string, int64_t>& by_stem, const ReadOptions& options,
                            Report& report, const DetectionLineVisitor& visit) {
  const std::string path = file.string();
  GRASPKIT_TRY(const std::string text, ReadFile(file));
  std::vector<std::string_view> tokens;
  return ForEachLine(text, [&](std::string_view line, int number) -> Status {
    auto parse = [&]() -> Status {
      const std::string where = LinePlace(number);
      SplitTokens(line, tokens);
      if (tokens.size() != fields)
        return Fail(fmt::format("expected an image id, a score and {}, got {} field{}", what, tokens.size(),
                                tokens.size() == 1 ? "" : "s"),
                    path, where);
      GRASPKIT_TRY(const uint32_t image, DetectionImage(tokens[0], by_stem, path, where));
      GRASPKIT_TRY(const double score, ParseFinite(tokens[1], path, where));
      return visit(tokens, image, score, where);
    };
    GRASPKIT_RETURN_IF_ERROR(KeepOrSkip(parse(), options.lenient, report));  // lenient: skipped, noted
    return {};
  });
}

void DetectionTable::Reserve(size_t n) {
  sample.reserve(n);
  category_id.reserve(n);
  score.reserve(n);
  box.reserve(n);
}

void DetectionTable::Add(uint32_t sample_index, int category, double detection_score, const Box& detection_box) {
  sample.push_back(sample_index);
  category_id.push_back(category);
  score.push_back(detection_score);
  box.push_back(detection_box);
  if (!shape.empty()) shape.emplace_back(detection_box);
}

void DetectionTable::Add(uint32_t sample_index, int category, double detection_score, const Box& detection_box,
                         Geometry geometry) {
  if (shape.empty()) {
    shape.reserve(box.capacity());
    for (const Box& b : box) shape.emplace_back(b);
  }
  sample.push_back(sample_index);
  category_id.push_back(category);
  score.push_back(detection_score);
  box.push_back(detection_box);
  shape.push_back(std::move(geometry));
}

Dataset DetectionTable::ToDataset(const Dataset& truth) const {
  Dataset out;
  out.root = truth.root;
  out.categories = truth.categories;
  out.samples.resize(truth.samples.size());
  std::vector<size_t> per_sample(truth.samples.size(), 0);
  for (uint32_t s : sample) ++per_sample[s];
  for (size_t s = 0; s < truth.samples.size(); ++s) {
    const Sample& from = truth.samples[s];
    Sample& to = out.samples[s];
    to.image_path = from.image_path;
    to.width = from.width;
    to.height = from.height;
    to.channels = from.channels;
    to.split = from.split;
    to.source_id = from.source_id;
    to.objects.reserve(per_sample[s]);
  }
  size_t next_extra = 0;
  for (size_t i = 0; i < size(); ++i) {
    Object object;
    object.category_id = category_id[i];
    object.score = score[i];
    if (shape.empty() || std::holds_alternative<Box>(shape[i])) {
      object.geometry = box[i];
    } else {
      object.geometry = shape[i];
      object.bbox = box[i];
      if (const auto* points = std::get_if<PointSet>(&shape[i])) object.keypoints = *points;
    }
    if (next_extra < extras.size() && extras[next_extra].first == i) {
      object.attributes = extras[next_extra++].second;
      if (auto it = object.attributes.find("area"); it != object.attributes.end() && it->second.is_number()) {
        object.area = it->second.get<double>();
        object.attributes.erase(it);
      }
    }
    out.samples[sample[i]].objects.push_back(std::move(object));
  }
  return out;
}

}  // namespace graspkit::formats
