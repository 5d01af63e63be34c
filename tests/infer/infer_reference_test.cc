// SPDX-License-Identifier: MIT
// graspkit's inference against each family's own PyTorch decode and Ultralytics'
// post-processing on the same network and photos (tests/infer/models/*.expected.json,
// made by tools/models/make_test_models.py): the same kept set, boxes within 1e-3 px,
// scores within 1e-5, masks of IoU >= 0.99. Detections whose score is within 1e-4 of
// the threshold are left out on both sides: 1e-7 between the two engines' forward passes
// decides those, and being the lowest scored they suppress nothing. So are the
// reference's boxes clipped to no area, which graspkit drops (after NMS: they suppressed
// what they suppressed).
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/angle_conventions.h"
#include "core/rle.h"
#include "infer/model.h"
#include "infer/run_inference.h"
#include "tests/kit/test_kit.h"

namespace graspkit::infer {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::SourceDir;

fs::path ModelDir() { return SourceDir() / "tests/infer/models"; }

Result<Model> OpenTestModel(const std::string& file, Head head = Head::kAuto) {
  Report report;
  ModelOptions m;
  m.model = ModelDir() / file;
  m.head = head;
  return Model::Open(m, report);
}

struct Reference {
  nlohmann::json json;
  Dataset photos;
};

Reference LoadReference(const std::string& name) {
  Reference r;
  r.json = nlohmann::json::parse(ReadText(ModelDir() / (name + ".expected.json")));
  r.photos.root = SourceDir();
  for (const auto& image : r.json["images"]) {
    Sample s;
    s.image_path = image["image"].get<std::string>();
    r.photos.samples.push_back(s);
  }
  return r;
}

std::optional<InferRun> Run(const std::string& model_file, const Reference& ref, Head head,
                            const std::vector<std::string>& classes) {
  Report report;
  ModelOptions m;
  m.model = ModelDir() / model_file;
  m.head = head;
  m.class_names = classes;
  auto model = Model::Open(m, report);
  EXPECT_TRUE(model) << model.error().ToString();
  if (!model) return std::nullopt;
  InferOptions o;
  o.model = m;
  o.images = ModelDir();
  o.conf = ref.json["conf"].get<float>();
  o.iou = ref.json["iou"].get<float>();
  auto run = RunInference(o, *model, ref.photos, report);
  EXPECT_TRUE(run) << run.error().ToString();
  if (!run) return std::nullopt;
  return std::move(*run);
}

// Largest coordinate difference between a reference detection and an object, or +inf
// when the kinds differ.
double GeometryGap(const nlohmann::json& ref, const Object& o, double& mask_iou) {
  mask_iou = 1;
  if (ref.contains("rbox")) {
    const auto* r = std::get_if<RotatedBox>(&o.geometry);
    if (!r) return INFINITY;
    // The reference is Ultralytics' regularised xywhr; compare in graspkit's le90.
    const auto& v = ref["rbox"];
    const RotatedBox expected = FromUltralytics(RotatedBox{v[0], v[1], v[2], v[3], v[4]});
    const double angle = std::abs(std::remainder(expected.angle_rad - r->angle_rad, std::numbers::pi));
    return std::max({std::abs(expected.cx - r->cx), std::abs(expected.cy - r->cy), std::abs(expected.w - r->w),
                     std::abs(expected.h - r->h), angle * 100});
  }
  const auto& v = ref["box"];
  const Box b = o.bbox ? *o.bbox : std::get<Box>(o.geometry);
  const double gap = std::max({std::abs(b.x0 - v[0].get<double>()), std::abs(b.y0 - v[1].get<double>()),
                               std::abs(b.x1 - v[2].get<double>()), std::abs(b.y1 - v[3].get<double>())});
  if (ref.contains("mask_rle")) {
    const auto* mask = std::get_if<Mask>(&o.geometry);
    if (!mask) return INFINITY;
    Mask expected{mask->height, mask->width, ref["mask_rle"].get<std::vector<uint32_t>>()};
    const double inter = rle::IntersectionArea(expected, *mask);
    const double uni = rle::Area(expected) + rle::Area(*mask) - inter;
    mask_iou = uni > 0 ? inter / uni : 1;
  }
  return gap;
}

void ExpectSameDetections(const std::string& reference, const std::string& model_file, Head head = Head::kAuto,
                          const std::vector<std::string>& classes = {}) {
  const Reference ref = LoadReference(reference);
  const std::optional<InferRun> ran = Run(model_file, ref, head, classes);
  ASSERT_TRUE(ran);
  const InferRun& run = *ran;
  const double conf = ref.json["conf"].get<double>(), margin = 1e-4;
  size_t compared = 0;
  for (size_t i = 0; i < ref.photos.samples.size(); ++i) {
    std::vector<const Object*> got;
    for (const Object& o : run.detections.samples[i].objects) {
      if (*o.score > conf + margin) got.push_back(&o);
    }
    std::vector<bool> used(got.size(), false);
    size_t expected_count = 0;
    for (const auto& d : ref.json["images"][i]["detections"]) {
      if (d["score"].get<double>() <= conf + margin) continue;
      // graspkit drops boxes clipped to no area (the reference keeps them): they match nothing.
      if (d.contains("box") && !(d["box"][2].get<double>() > d["box"][0].get<double>() &&
                                 d["box"][3].get<double>() > d["box"][1].get<double>())) {
        continue;
      }
      ++expected_count;
      const std::string category = "class" + std::to_string(d["class"].get<int>());
      double best = INFINITY, best_iou = 0;
      size_t best_k = got.size();
      for (size_t k = 0; k < got.size(); ++k) {
        if (used[k] || run.detections.CategoryName(got[k]->category_id) != category) continue;
        if (std::abs(*got[k]->score - d["score"].get<double>()) > 1e-5) continue;
        double iou = 1;
        const double gap = GeometryGap(d, *got[k], iou);
        if (gap < best) best = gap, best_iou = iou, best_k = k;
      }
      if (best_k == got.size()) {
        std::string kept;
        for (const Object* o : got) {
          if (const auto* r = std::get_if<RotatedBox>(&o->geometry)) {
            kept += fmt::format("\n  {} {:.6f} rbox {:.4f} {:.4f} {:.4f} {:.4f} {:.5f}", o->category_id, *o->score, r->cx,
                                r->cy, r->w, r->h, r->angle_rad);
          } else {
            const Box b = o->bbox ? *o->bbox : std::get<Box>(o->geometry);
            kept += fmt::format("\n  {} {:.6f} box {:.4f} {:.4f} {:.4f} {:.4f}", o->category_id, *o->score, b.x0, b.y0,
                                b.x1, b.y1);
          }
        }
        FAIL() << reference << " image " << i << ": no detection matches " << d.dump() << "; graspkit kept:" << kept;
      }
      EXPECT_LT(best, 1e-3) << reference << " image " << i << ": " << d.dump();
      EXPECT_GE(best_iou, 0.99) << reference << " image " << i << ": mask of " << d["score"];
      used[best_k] = true;
      ++compared;
    }
    EXPECT_EQ(got.size(), expected_count) << reference << " image " << i << ": graspkit kept other detections";
  }
  EXPECT_GT(compared, reference == "detection-output" ? 10u : 20u) << "too few detections above the threshold to compare";
}

TEST(InferReference, Yolov8StockExportCutAtTheRawHead) {
  ExpectSameDetections("yolov8-detect", "yolov8-detect.onnx");
}

TEST(InferReference, Yolov8Opset17StockExportCutAtTheRawHead) {
  ExpectSameDetections("yolov8-detect", "yolov8-detect-opset17.onnx");
}

TEST(InferReference, Yolov8RawMapsExport) { ExpectSameDetections("yolov8-detect", "yolov8-detect-raw.onnx"); }

TEST(InferReference, Yolov8NonSquareInput) {
  ExpectSameDetections("yolov8-detect-256x320", "yolov8-detect-256x320.onnx");
}

TEST(InferReference, Yolov8ObbProbIouNms) { ExpectSameDetections("yolov8-obb", "yolov8-obb.onnx"); }

TEST(InferReference, Yolov8SegMasks) { ExpectSameDetections("yolov8-seg", "yolov8-seg.onnx"); }

TEST(InferReference, Yolov5ObjectnessTimesClass) { ExpectSameDetections("yolov5-detect", "yolov5-detect.onnx"); }

TEST(InferReference, Yolov5SegSigmoidBeforeUpsampling) { ExpectSameDetections("yolov5-seg", "yolov5-seg.onnx"); }

// YOLACT's boxes are whole pixels (it truncates them): the same integers are expected.
TEST(InferReference, YolactFastNmsAndMasks) { ExpectSameDetections("yolact", "yolact.onnx"); }

// DetectionOutput rows (SSD, Faster R-CNN graphs): the graph has suppressed already.
TEST(InferReference, DetectionOutputRows) {
  ExpectSameDetections("detection-output", "detection-output.onnx", Head::kAuto, {"class0", "class1", "class2"});
}

TEST(InferModel, DetectionOutputWithoutAClassListIsRefused) {
  auto model = OpenTestModel("detection-output.onnx");
  ASSERT_FALSE(model);
  EXPECT_NE(model.error().message.find("does not carry its class count: give --classes"), std::string::npos)
      << model.error().message;
}

TEST(InferModel, OutputsOfNoFamilyAreRefusedListingThem) {
  auto model = OpenTestModel("odd-outputs.onnx");
  ASSERT_FALSE(model);
  EXPECT_NE(model.error().message.find("match no family graspkit decodes"), std::string::npos) << model.error().message;
  EXPECT_NE(model.error().message.find("scores [1, 10]"), std::string::npos) << model.error().message;
  EXPECT_NE(model.error().message.find("tried yolov8"), std::string::npos) << model.error().message;
}

TEST(InferModel, ModelsOtherThanOnnxNeedAnInputSizeAndAReadableFile) {
  testing::TempDir dir;
  testing::WriteText(dir / "frozen.pb", "not a TensorFlow graph");
  Report report;
  ModelOptions m;
  m.model = dir / "frozen.pb";
  auto no_size = Model::Open(m, report);
  ASSERT_FALSE(no_size);
  EXPECT_NE(no_size.error().message.find("give --imgsz"), std::string::npos) << no_size.error().message;
  m.width = m.height = 300;
  auto corrupt = Model::Open(m, report);
  ASSERT_FALSE(corrupt);
  EXPECT_NE(corrupt.error().message.find("OpenCV DNN cannot read the model"), std::string::npos)
      << corrupt.error().message;
}

TEST(InferModel, YolactConfAndLocOfTheSameWidthToldApart) {
  auto model = OpenTestModel("yolact.onnx");
  ASSERT_TRUE(model) << model.error().ToString();
  const HeadLayout& layout = model->layout();
  EXPECT_EQ(layout.head, Head::kYolact);
  EXPECT_EQ(layout.classes, 3);  // conf is [1, P, 4] like loc
  EXPECT_TRUE(layout.conf_softmax);
  EXPECT_EQ(model->yolact_priors().size(), 4u * 19248);
  EXPECT_EQ(model->input().resize, Resize::kStretch);
}

TEST(InferModel, StockExportFailsInOpenCvAndIsCut) {
  auto model = OpenTestModel("yolov8-obb.onnx");
  ASSERT_TRUE(model) << model.error().ToString();
  EXPECT_NE(model->facts().import_as_is.find("forward pass fails"), std::string::npos) << model->facts().import_as_is;
  EXPECT_EQ(model->facts().cut_at.size(), 6u);  // three levels, three angle maps
  EXPECT_EQ(model->layout().head, Head::kYolov8Obb);
  EXPECT_TRUE(model->layout().raw);
  EXPECT_EQ(model->layout().classes, 2);
}

TEST(InferModel, RawExportImportsAsItIs) {
  auto model = OpenTestModel("yolov8-detect-raw.onnx");
  ASSERT_TRUE(model) << model.error().ToString();
  EXPECT_EQ(model->facts().import_as_is, "runs");
  EXPECT_TRUE(model->facts().cut_at.empty());
  EXPECT_EQ(model->input().width, 320);
}

TEST(InferModel, HeadThatDoesNotFitIsRefused) {
  auto model = OpenTestModel("yolov5-detect.onnx", Head::kYolov8Seg);
  ASSERT_FALSE(model);
  EXPECT_NE(model.error().message.find("does not fit"), std::string::npos) << model.error().message;
}

TEST(InferModel, ClassListOfTheWrongLengthIsRefused) {
  Report report;
  ModelOptions m;
  m.model = ModelDir() / "yolov8-detect.onnx";
  m.class_names = {"a", "b"};
  auto model = Model::Open(m, report);
  ASSERT_FALSE(model);
  EXPECT_EQ(model.error().message, "--classes lists 2 names but the model has 3 classes");
}

TEST(InferModel, InputSizeOtherThanTheExportsIsRefused) {
  Report report;
  ModelOptions m;
  m.model = ModelDir() / "yolov8-detect.onnx";
  m.width = 640;
  m.height = 640;
  auto model = Model::Open(m, report);
  ASSERT_FALSE(model);
  EXPECT_NE(model.error().message.find("not the export's input size 320x320"), std::string::npos);
}

}  // namespace
}  // namespace graspkit::infer
