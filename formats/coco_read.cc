// SPDX-License-Identifier: MIT
// COCO instances JSON reader (formats/coco.h), on simdjson: the file is parsed once into
// simdjson's tape and walked field by field; nothing is looked up twice.
#include <limits>
#include <unordered_map>

#include <fmt/format.h>

#include "formats/coco.h"
#include "formats/coco_json.h"
#include "formats/coco_layout.h"
#include "formats/json_input.h"
#include "formats/read_support.h"

namespace graspkit::formats {

namespace {

using json::Document;
using json::ValueReader;
using json::element;
using json::Path;

// Skips a bad record under --lenient, counting it; otherwise the error ends the read.
Status Skip(Error error, const ReadOptions& options, Report& report) {
  if (!options.lenient) return Fail(std::move(error));
  NoteSkipped(error, report);
  return {};
}

class CocoReader {
 public:
  CocoReader(const Document& doc, std::string split, const ReadOptions& options, Report& report)
      : doc_(doc), options_(options), report_(report), split_(std::move(split)) {}

  Result<Dataset> Read() {
    const Path root = Path::Root();
    json::object top;
    if (doc_.root().get_object().get(top)) {
      if (doc_.root().is_array())
        return doc_.Fail(root, "expected a COCO instances object, got an array (a results file is read against "
                               "its ground truth)");
      return doc_.WrongType(doc_.root(), root, "a COCO instances object");
    }
    element images, annotations, categories;
    bool has_images = false, has_annotations = false, has_categories = false;
    for (auto field : top) {
      // A key given twice would be read twice or half: refused (records are not checked,
      // to keep the single pass over files of a million annotations).
      const bool twice = (field.key == "images" && has_images) || (field.key == "annotations" && has_annotations) ||
                         (field.key == "categories" && has_categories) ||
                         dataset_.attributes.contains(std::string(field.key));
      if (twice) return doc_.Fail(root.Key(field.key), "a key given twice in one object");
      if (field.key == "images") images = field.value, has_images = true;
      else if (field.key == "annotations") annotations = field.value, has_annotations = true;
      else if (field.key == "categories") categories = field.value, has_categories = true;
      else dataset_.attributes[std::string(field.key)] = json::ToNlohmann(field.value);
    }
    if (!has_images) return doc_.Fail(root, "missing \"images\"");
    if (!has_categories) return doc_.Fail(root, "missing \"categories\"");
    GRASPKIT_RETURN_IF_ERROR(ReadList(categories, root.Key("categories"), &CocoReader::ReadCategory));
    GRASPKIT_RETURN_IF_ERROR(ReadList(images, root.Key("images"), &CocoReader::ReadImage));
    if (has_annotations)
      GRASPKIT_RETURN_IF_ERROR(
          ReadList(annotations, root.Key("annotations"), &CocoReader::ReadAnnotation));
    return std::move(dataset_);
  }

 private:
  using ItemReader = Status (CocoReader::*)(const element&, const Path&);

  Status ReadList(const element& value, const Path& path, ItemReader read) {
    GRASPKIT_TRY(json::array items, doc_.Array(value, path));
    size_t i = 0;
    for (element item : items) {
      const Path item_path = path.Index(i++);
      if (auto status = (this->*read)(item, item_path); !status)
        GRASPKIT_RETURN_IF_ERROR(Skip(std::move(status).error(), options_, report_));
    }
    return {};
  }

  Status ReadCategory(const element& value, const Path& path) {
    GRASPKIT_TRY(json::object fields, doc_.Object(value, path));
    Category category;
    bool has_id = false, has_name = false;
    for (auto field : fields) {
      if (field.key == "id") {
        GRASPKIT_TRY(const int64_t id, doc_.Integer(field.value, path.Key("id")));
        if (id < std::numeric_limits<int>::min() || id > std::numeric_limits<int>::max())
          return doc_.Fail(path.Key("id"), fmt::format("category id {} is out of range", id));
        category.id = static_cast<int>(id);
        has_id = true;
      } else if (field.key == "name") {
        GRASPKIT_TRY(const std::string_view name, doc_.String(field.value, path.Key("name")));
        category.name = name;
        has_name = true;
      } else if (field.key == "supercategory") {
        if (field.value.is_null()) continue;  // labelme2coco writes null: read as none
        GRASPKIT_TRY(const std::string_view super, doc_.String(field.value, path.Key("supercategory")));
        category.supercategory = super;
      } else {
        category.attributes[std::string(field.key)] = json::ToNlohmann(field.value);
      }
    }
    if (!has_id) return doc_.Fail(path, "missing \"id\"");
    if (!has_name) return doc_.Fail(path, "missing \"name\"");
    if (!category_ids_.emplace(category.id, true).second)
      return doc_.Fail(path.Key("id"), fmt::format("duplicate category id {}", category.id));
    dataset_.categories.push_back(std::move(category));
    return {};
  }

  Status ReadImage(const element& value, const Path& path) {
    GRASPKIT_TRY(json::object fields, doc_.Object(value, path));
    Sample sample;
    bool has_file_name = false;
    for (auto field : fields) {
      if (field.key == "id") {
        GRASPKIT_TRY(sample.source_id, doc_.Integer(field.value, path.Key("id")));
      } else if (field.key == "file_name") {
        GRASPKIT_TRY(const std::string_view name, doc_.String(field.value, path.Key("file_name")));
        sample.image_path = name;
        has_file_name = true;
      } else if (field.key == "width" || field.key == "height") {
        const Path size_path = path.Key(field.key);
        GRASPKIT_TRY(const int64_t size, doc_.Integer(field.value, size_path));
        if (size < 0 || size > std::numeric_limits<int>::max())
          return doc_.Fail(size_path, fmt::format("bad image {} {}", field.key, size));
        (field.key == "width" ? sample.width : sample.height) = static_cast<int>(size);
      } else {
        sample.attributes[std::string(field.key)] = json::ToNlohmann(field.value);
      }
    }
    if (!sample.source_id) return doc_.Fail(path, "missing \"id\"");
    if (!has_file_name) return doc_.Fail(path, "missing \"file_name\"");
    if (!sample_of_id_.emplace(*sample.source_id, dataset_.samples.size()).second)
      return doc_.Fail(path.Key("id"), fmt::format("duplicate image id {}", *sample.source_id));
    sample.split = split_;
    dataset_.samples.push_back(std::move(sample));
    return {};
  }

  // The keys of an annotation's Datumaro-style "attributes" object that are graspkit flags.
  Status ReadFlags(const element& value, const Path& path, Object& object) {
    GRASPKIT_TRY(json::object fields, doc_.Object(value, path));
    nlohmann::json rest = nlohmann::json::object();
    for (auto field : fields) {
      const Path flag_path = path.Key(field.key);
      if (field.key == "difficult") {
        GRASPKIT_TRY(object.difficult, doc_.Flag(field.value, flag_path));
      } else if (field.key == "truncated") {
        GRASPKIT_TRY(object.truncated, doc_.Flag(field.value, flag_path));
      } else if (field.key == "occluded") {
        GRASPKIT_TRY(object.occluded, doc_.Flag(field.value, flag_path));
      } else if (field.key == "group_id" || field.key == "track_id") {
        GRASPKIT_TRY(const int64_t id, doc_.Integer(field.value, flag_path));
        if (id < std::numeric_limits<int>::min() || id > std::numeric_limits<int>::max())
          return doc_.Fail(flag_path, fmt::format("{} {} is out of range", field.key, id));
        (field.key == "group_id" ? object.group_id : object.track_id) = static_cast<int>(id);
      } else {
        rest[std::string(field.key)] = json::ToNlohmann(field.value);
      }
    }
    if (!rest.empty()) object.attributes["attributes"] = std::move(rest);
    return {};
  }

  Status ReadAnnotation(const element& value, const Path& path) {
    GRASPKIT_TRY(json::object fields, doc_.Object(value, path));
    Object object;
    element image_id, category_id, bbox, segmentation, keypoints;
    bool has_image_id = false, has_category_id = false, has_bbox = false, has_segmentation = false,
         has_keypoints = false;
    for (auto field : fields) {
      const std::string_view key = field.key;
      if (key == "image_id") image_id = field.value, has_image_id = true;
      else if (key == "category_id") category_id = field.value, has_category_id = true;
      else if (key == "bbox") bbox = field.value, has_bbox = true;
      else if (key == "segmentation") segmentation = field.value, has_segmentation = true;
      else if (key == "keypoints") keypoints = field.value, has_keypoints = true;
      else if (key == "area") {
        GRASPKIT_TRY(object.area, doc_.Number(field.value, path.Key("area")));
      } else if (key == "iscrowd") {
        GRASPKIT_TRY(object.iscrowd, doc_.Flag(field.value, path.Key("iscrowd")));
      } else if (key == "id") {
        object.attributes[kCocoIdHint] = json::ToNlohmann(field.value);
      } else if (key == "score") {
        GRASPKIT_TRY(object.score, doc_.Number(field.value, path.Key("score")));
      } else if (key == "attributes" && field.value.is_object()) {
        GRASPKIT_RETURN_IF_ERROR(ReadFlags(field.value, path.Key("attributes"), object));
      } else {
        object.attributes[std::string(key)] = json::ToNlohmann(field.value);
      }
    }
    if (!has_image_id) return doc_.Fail(path, "missing \"image_id\"");
    if (!has_category_id) return doc_.Fail(path, "missing \"category_id\"");
    GRASPKIT_TRY(const int64_t image, doc_.Integer(image_id, path.Key("image_id")));
    const auto sample_it = sample_of_id_.find(image);
    if (sample_it == sample_of_id_.end())
      return doc_.Fail(path.Key("image_id"), fmt::format("image id {} is not in $.images", image));
    Sample& sample = dataset_.samples[sample_it->second];
    GRASPKIT_TRY(const int64_t category, doc_.Integer(category_id, path.Key("category_id")));
    if (category < std::numeric_limits<int>::min() || category > std::numeric_limits<int>::max() ||
        !category_ids_.count(static_cast<int>(category)))
      return doc_.Fail(path.Key("category_id"), fmt::format("category id {} is not in $.categories", category));
    object.category_id = static_cast<int>(category);

    std::optional<Box> box;
    if (has_bbox) {
      GRASPKIT_TRY(box, coco::ReadBox(doc_, bbox, path.Key("bbox")));
    }
    std::optional<Geometry> shape;
    if (has_segmentation) {
      GRASPKIT_TRY(shape, coco::ReadSegmentation(doc_, segmentation, path.Key("segmentation"), sample.width,
                                                 sample.height, report_));
      if (!shape) object.attributes[kCocoEmptySegmentationHint] = true;  // written back as []
    }
    if (shape) {
      object.geometry = std::move(*shape);
      object.bbox = box;
    } else if (box) {
      object.geometry = *box;
    } else {
      return doc_.Fail(path, "no \"bbox\" and no \"segmentation\"");
    }
    if (has_keypoints) {
      GRASPKIT_TRY(object.keypoints, coco::ReadKeypoints(doc_, keypoints, path.Key("keypoints"),
                                                         /*any_third_value=*/false, nullptr));
    }
    sample.objects.push_back(std::move(object));
    return {};
  }

  const Document& doc_;
  const ReadOptions& options_;
  Report& report_;
  Dataset dataset_;
  std::string split_;
  std::unordered_map<int64_t, size_t> sample_of_id_;
  std::unordered_map<int, bool> category_ids_;
};

Result<Dataset> ReadCocoDocument(const Document& doc, const std::string& split, const ReadOptions& options,
                                 Report& report) {
  return CocoReader(doc, split, options, report).Read();
}

}  // namespace

Result<Dataset> ParseCoco(std::string_view json_text, const std::string& file, const ReadOptions& options,
                          Report& report) {
  GRASPKIT_TRY(const Document doc, Document::Parse(json_text, file));
  return ReadCocoDocument(doc, "", options, report);
}

Result<Dataset> ReadCoco(const std::filesystem::path& json_file, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const Document doc, Document::Load(json_file));
  const CocoFileLayout layout = CocoLayoutOf(json_file);
  GRASPKIT_TRY(Dataset dataset, ReadCocoDocument(doc, layout.split, options, report));
  dataset.root = layout.image_root;
  return dataset;
}

}  // namespace graspkit::formats
