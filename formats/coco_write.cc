// SPDX-License-Identifier: MIT
// COCO instances JSON writer (formats/coco.h): records formatted as text (the annotations
// straight, the rest as nlohmann json per record), so no document-sized tree is ever
// built; records are formatted on all cores, into blocks of about a megabyte, so the text
// of a large file is never one string grown by doubling (every doubling touched fresh
// pages and copied what was there: 31 MB for a 9 MB file).
#include <algorithm>
#include <atomic>
#include <unordered_set>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/files.h"
#include "core/geometry_ops.h"
#include "formats/coco.h"
#include "formats/coco_json.h"
#include "formats/coco_layout.h"
#include "formats/derive.h"
#include "formats/json_support.h"

namespace graspkit::formats {

namespace {

using ojson = nlohmann::ordered_json;

// The annotation id of every object in sample order: the carried ids when all are unique
// integers, 1..N otherwise.
std::vector<int64_t> AnnotationIds(const std::vector<const Sample*>& samples, Report& report) {
  std::vector<int64_t> ids;
  std::unordered_set<int64_t> seen;
  bool carried = true;
  size_t with_id = 0;
  for (const Sample* sample : samples) {
    for (const Object& object : sample->objects) {
      const auto it = object.attributes.find(kCocoIdHint);
      if (it != object.attributes.end() && it->second.is_number_integer()) {
        const int64_t id = it->second.get<int64_t>();
        ++with_id;
        carried = carried && seen.insert(id).second;
        ids.push_back(id);
      } else {
        carried = false;
        ids.push_back(0);
      }
    }
  }
  if (!carried) {
    if (with_id > 0) report.Count("COCO annotation ids renumbered (the carried ones were missing or repeated)");
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int64_t>(i) + 1;
  }
  return ids;
}

// The image ids of `samples` (CocoImageIds).
std::vector<int64_t> ImageIds(const std::vector<const Sample*>& samples) {
  std::vector<int64_t> ids;
  ids.reserve(samples.size());
  std::unordered_set<int64_t> seen;
  for (const Sample* sample : samples) {
    if (!sample->source_id || !seen.insert(*sample->source_id).second) {
      ids.clear();
      for (size_t i = 0; i < samples.size(); ++i) ids.push_back(static_cast<int64_t>(i) + 1);
      return ids;
    }
    ids.push_back(*sample->source_id);
  }
  return ids;
}

std::vector<const Sample*> AllSamples(const Dataset& dataset) {
  std::vector<const Sample*> samples;
  samples.reserve(dataset.samples.size());
  for (const Sample& sample : dataset.samples) samples.push_back(&sample);
  return samples;
}

// Text appended in blocks of about kBlock bytes.
class BlockText {
 public:
  static constexpr size_t kBlock = 1 << 20;
  BlockText() { NewBlock(); }
  std::string& tail() { return blocks_.back(); }
  // Starts a new block when the last one is full; call between records.
  void Seal() {
    if (tail().size() >= kBlock) NewBlock();
  }
  std::vector<std::string> Take() { return std::move(blocks_); }

 private:
  void NewBlock() {
    blocks_.emplace_back();
    blocks_.back().reserve(kBlock + kBlock / 4);
  }
  std::vector<std::string> blocks_;
};

class CocoWriter {
 public:
  // Writes `samples` of `dataset` (with its categories and attributes); `file_names`, when
  // not empty, replaces their image paths.
  CocoWriter(const Dataset& dataset, std::vector<const Sample*> samples, std::vector<std::string> file_names,
             const CocoWriteOptions& options, Report& report)
      : dataset_(dataset),
        samples_(std::move(samples)),
        file_names_(std::move(file_names)),
        options_(options),
        report_(report) {}

  std::vector<std::string> Write() {
    const std::vector<int64_t> image_ids = ImageIds(samples_);
    const std::vector<int64_t> annotation_ids = AnnotationIds(samples_, report_);
    BlockText text;
    auto out = [&text]() -> std::string& { return text.tail(); };
    out() = "{";
    bool first_key = true;
    auto key = [&](const std::string& name) {
      if (!first_key) out() += ",";
      first_key = false;
      AppendJsonString(out(), name);
      out() += ':';
    };
    for (const char* name : {"info", "licenses"}) {
      if (auto it = dataset_.attributes.find(name); it != dataset_.attributes.end()) {
        key(name);
        out() += it->second.dump();
      }
    }
    // Records formatted on all cores and joined in sample order; the annotations a chunk of
    // samples at a time, so that their text is held twice only for one chunk.
    std::vector<std::string> images(samples_.size());
    tbb::parallel_for(size_t{0}, samples_.size(), [&](size_t s) {
      const Sample& sample = *samples_[s];
      AppendImage(images[s], sample, file_names_.empty() ? sample.image_path : file_names_[s], image_ids[s]);
    });
    key("images");
    out() += "[";
    for (size_t s = 0; s < samples_.size(); ++s) {
      if (s) out() += ",";
      out() += images[s];
      text.Seal();
    }
    out() += "]";
    images = {};
    key("annotations");
    out() += "[";
    bool first_annotation_written = false;
    constexpr size_t kChunk = 1024;
    std::vector<size_t> first_annotation(samples_.size() + 1, 0);
    for (size_t s = 0; s < samples_.size(); ++s)
      first_annotation[s + 1] = first_annotation[s] + samples_[s]->objects.size();
    std::vector<std::string> annotations(std::min(kChunk, samples_.size()));
    std::atomic<int64_t> areas_computed{0};
    for (size_t chunk = 0; chunk < samples_.size(); chunk += kChunk) {
      const size_t end = std::min(chunk + kChunk, samples_.size());
      tbb::parallel_for(chunk, end, [&](size_t s) {
        const Sample& sample = *samples_[s];
        std::string& text = annotations[s - chunk];
        text.clear();
        int64_t computed = 0;
        for (size_t k = 0; k < sample.objects.size(); ++k) {
          if (k) text += ",";
          const int64_t id = annotation_ids[first_annotation[s] + k];
          AppendAnnotation(text, sample.objects[k], id, image_ids[s], computed);
        }
        areas_computed += computed;
      });
      for (size_t s = chunk; s < end; ++s) {
        const std::string& records = annotations[s - chunk];
        if (records.empty()) continue;
        if (first_annotation_written) out() += ",";
        first_annotation_written = true;
        out() += records;
        text.Seal();
      }
    }
    report_.Count("COCO areas computed from the geometry (none carried)", areas_computed.load());
    out() += "]";
    key("categories");
    out() += "[";
    for (size_t c = 0; c < dataset_.categories.size(); ++c) {
      if (c) out() += ",";
      AppendCategory(out(), dataset_.categories[c]);
    }
    out() += "]";
    for (const auto& [name, value] : dataset_.attributes) {
      if (name == "info" || name == "licenses" || name == "images" || name == "annotations" || name == "categories")
        continue;
      key(name);
      out() += value.dump();
    }
    out() += "}\n";
    return text.Take();
  }

 private:
  // Attributes appended as extra keys of a record: hints (ours, "coco:...") and the
  // record's own keys (`written`) are left out.
  static void AppendAttributes(std::string& out, const Attributes& attributes, const char* const* written,
                               size_t count) {
    for (const auto& [name, value] : attributes) {
      const std::string& key = name;  // clang before 16 cannot capture a structured binding in a lambda
      if (IsPrivateHintKey(name) || std::any_of(written, written + count, [&](const char* k) { return key == k; }))
        continue;
      out += ',';
      AppendJsonString(out, name);
      out += ':';
      AppendJsonValue(out, value);
    }
  }

  // One image record as nlohmann's dump() of it would read.
  static void AppendImage(std::string& out, const Sample& sample, const std::string& file_name, int64_t id) {
    static const char* const kKeys[] = {"id", "file_name", "width", "height"};
    out += "{\"id\":";
    AppendJsonInteger(out, id);
    out += ",\"file_name\":";
    AppendJsonString(out, file_name);
    out += ",\"width\":";
    AppendJsonInteger(out, sample.width);
    out += ",\"height\":";
    AppendJsonInteger(out, sample.height);
    AppendAttributes(out, sample.attributes, kKeys, 4);
    out += '}';
  }

  // One category record as nlohmann's dump() of it would read.
  static void AppendCategory(std::string& out, const Category& category) {
    static const char* const kKeys[] = {"id", "name", "supercategory"};
    out += "{\"id\":";
    AppendJsonInteger(out, category.id);
    out += ",\"name\":";
    AppendJsonString(out, category.name);
    if (!category.supercategory.empty()) {
      out += ",\"supercategory\":";
      AppendJsonString(out, category.supercategory);
    }
    // "supercategory" stays an attribute's key when the category has none of its own
    AppendAttributes(out, category.attributes, kKeys, category.supercategory.empty() ? 2 : 3);
    out += '}';
  }

  // One annotation record appended to `out` as nlohmann's dump() of it would read (the
  // same keys in the same order, the same numbers), without building the record: these
  // are most of a COCO file. Counts in `areas_computed` the areas computed for want of a
  // carried one. A dataset brought down by PrepareForWrite holds boxes (no segmentation),
  // polygons and masks only.
  void AppendAnnotation(std::string& out, const Object& object, int64_t id, int64_t image_id,
                        int64_t& areas_computed) const {
    const char* written[12];  // the keys so far: attributes of those names are not written again
    size_t count = 0;
    auto key = [&](const char* name) {
      out += count == 0 ? "{\"" : ",\"";
      out += name;
      out += "\":";
      written[count++] = name;
    };
    key("id");
    AppendJsonInteger(out, id);
    key("image_id");
    AppendJsonInteger(out, image_id);
    key("category_id");
    AppendJsonInteger(out, object.category_id);
    if (const auto* polygon = std::get_if<Polygon>(&object.geometry)) {
      key("segmentation");
      out += '[';
      for (size_t r = 0; r < polygon->rings.size(); ++r) {
        out += r ? ",[" : "[";
        for (size_t i = 0; i < polygon->rings[r].size(); ++i) {
          if (i) out += ',';
          AppendJsonDouble(out, polygon->rings[r][i].x);
          out += ',';
          AppendJsonDouble(out, polygon->rings[r][i].y);
        }
        out += ']';
      }
      out += ']';
    } else if (const auto* mask = std::get_if<Mask>(&object.geometry)) {
      const bool compressed =
          options_.rle == CocoRle::kCompressed || (options_.rle == CocoRle::kAsCoco && !object.iscrowd);
      key("segmentation");
      out += coco::RleJson(*mask, compressed).dump();
    } else {
      GRASPKIT_CHECK(std::holds_alternative<Box>(object.geometry), "COCO writer given an unprepared dataset");
      if (object.attributes.count(kCocoEmptySegmentationHint)) {
        key("segmentation");
        out += "[]";
      }
    }
    const Box box = object.bbox ? *object.bbox : BoundingBox(object.geometry);
    key("bbox");
    const double bbox[4] = {box.x0, box.y0, box.Width(), box.Height()};
    for (int i = 0; i < 4; ++i) {
      out += i ? ',' : '[';
      AppendJsonDouble(out, bbox[i]);
    }
    out += ']';
    key("area");
    if (object.area && !options_.recompute_area) {
      AppendJsonDouble(out, *object.area);
    } else {
      if (!options_.recompute_area) ++areas_computed;
      AppendJsonDouble(out, Area(object.geometry));
    }
    key("iscrowd");
    out += object.iscrowd ? '1' : '0';
    if (object.keypoints) {
      const PointSet& points = *object.keypoints;
      key("keypoints");
      out += coco::KeypointsJson(points, nullptr).dump();
      if (!object.attributes.count("num_keypoints")) {
        int labelled = 0;
        for (size_t i = 0; i < points.points.size(); ++i)
          labelled += i >= points.visibility.size() || points.visibility[i] > 0;
        key("num_keypoints");
        AppendJsonInteger(out, labelled);
      }
    }
    const bool any_flag = object.difficult || object.truncated || object.occluded || object.group_id || object.track_id;
    const auto given = object.attributes.find("attributes");
    const bool given_flags = given != object.attributes.end() && given->second.is_object() && !given->second.empty();
    if (any_flag || given_flags) {
      ojson flags = ojson::object();
      if (given_flags)
        for (const auto& [name, value] : given->second.items()) flags[name] = value;
      if (object.difficult) flags["difficult"] = true;
      if (object.truncated) flags["truncated"] = true;
      if (object.occluded) flags["occluded"] = true;
      if (object.group_id) flags["group_id"] = *object.group_id;
      if (object.track_id) flags["track_id"] = *object.track_id;
      key("attributes");
      out += flags.dump();
    }
    if (object.score) {
      key("score");
      AppendJsonDouble(out, *object.score);
    }
    AppendAttributes(out, object.attributes, written, count);
    out += '}';
  }

  const Dataset& dataset_;
  const std::vector<const Sample*> samples_;
  const std::vector<std::string> file_names_;
  const CocoWriteOptions& options_;
  Report& report_;
};

}  // namespace

std::vector<int64_t> CocoImageIds(const Dataset& dataset) { return ImageIds(AllSamples(dataset)); }

std::vector<std::string> FormatPreparedCocoPart(const Dataset& dataset, std::vector<const Sample*> samples,
                                                std::vector<std::string> file_names, const CocoWriteOptions& options,
                                                Report& report) {
  return CocoWriter(dataset, std::move(samples), std::move(file_names), options, report).Write();
}

std::vector<std::string> FormatPreparedCocoBlocks(const Dataset& dataset, const CocoWriteOptions& options,
                                                  Report& report) {
  return CocoWriter(dataset, AllSamples(dataset), {}, options, report).Write();
}

std::string FormatPreparedCoco(const Dataset& dataset, const CocoWriteOptions& options, Report& report) {
  const std::vector<std::string> blocks = FormatPreparedCocoBlocks(dataset, options, report);
  size_t size = 0;
  for (const std::string& block : blocks) size += block.size();
  std::string text;
  text.reserve(size);
  for (const std::string& block : blocks) text += block;
  return text;
}

Result<std::string> FormatCoco(const Dataset& dataset, const CocoWriteOptions& options, Report& report) {
  const Dataset prepared = PrepareForWrite(dataset, CocoCapabilities(), Format::kCoco, report);
  return FormatPreparedCoco(prepared, options, report);
}

Status WriteCoco(const Dataset& dataset, const std::filesystem::path& json_file, const CocoWriteOptions& options,
                 Report& report) {
  GRASPKIT_TRY(const std::string text, FormatCoco(dataset, options, report));
  return WriteFile(json_file, text);
}

}  // namespace graspkit::formats
