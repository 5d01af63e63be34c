// SPDX-License-Identifier: MIT
// The bundled prediction networks through OpenCV DNN against torch's outputs on a fixed
// input (samples/models/predict-training.json, written by tools/models/train_predictors.py).
#include "motion/predict_model.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit::motion {
namespace {

const std::filesystem::path kModels = testing::SourceDir() / "samples/models";

// The reference input: a 20 x 10 px rectangle moving right, as the training script makes it.
ModelInput Reference(const nlohmann::json& rects) {
  ModelInput in;
  for (const auto& r : rects) {
    const int x0 = r[0], y0 = r[1], x1 = r[2], y1 = r[3];
    cv::Mat mask = cv::Mat::zeros(128, 128, CV_8U);
    mask(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(255);
    in.masks.push_back(mask);
    in.centres.push_back({(x0 + x1) / 2.0, (y0 + y1) / 2.0});
  }
  return in;
}

TEST(PredictModel, BothLayoutsReproduceTorch) {
  const nlohmann::json log = nlohmann::json::parse(testing::ReadText(kModels / "predict-training.json"));
  const ModelInput input = Reference(log["reference"]["rects"]);
  for (const char* layout : {"net1", "net2"}) {
    SCOPED_TRACE(layout);
    auto model = PredictModel::Load(kModels / (std::string("predict-") + layout + ".onnx"), *ParsePredictLayout(layout), 1);
    ASSERT_TRUE(model) << model.error().ToString();
    EXPECT_EQ(model->frames(), 3);
    EXPECT_EQ(model->size(), cv::Size(128, 128));
    const auto steps = model->Predict({input})[0];
    const std::vector<double> want = log["reference"][layout];
    const size_t per = std::string(layout) == "net2" ? 4 : 2;
    ASSERT_EQ(steps.size() * per, want.size());
    for (size_t k = 0; k < steps.size(); ++k) {
      EXPECT_NEAR(steps[k].p.x / 128, want[k * per], 1e-5);
      EXPECT_NEAR(steps[k].p.y / 128, want[k * per + 1], 1e-5);
      if (per == 4) EXPECT_NEAR(steps[k].angle_rad, std::atan2(want[k * 4 + 2], want[k * 4 + 3]) / 2, 1e-4);
      else EXPECT_TRUE(std::isnan(steps[k].angle_rad));
    }
  }
}

TEST(PredictModel, ABatchGivesEachSampleItsOwnAnswer) {
  const nlohmann::json log = nlohmann::json::parse(testing::ReadText(kModels / "predict-training.json"));
  const ModelInput input = Reference(log["reference"]["rects"]);
  ModelInput shifted = input;  // the same motion 10 px lower, given as frame pixels with a label
  for (cv::Mat& m : shifted.masks) {
    cv::Mat moved = cv::Mat::zeros(m.size(), CV_8U);
    m(cv::Rect(0, 0, 128, 118)).copyTo(moved(cv::Rect(0, 10, 128, 118)));
    moved.setTo(7, moved);
    m = moved;
  }
  shifted.label = 7;
  for (Point& c : shifted.centres) c.y += 10;
  auto one = PredictModel::Load(kModels / "predict-net2.onnx", PredictLayout::kNet2, 1);
  auto four = PredictModel::Load(kModels / "predict-net2.onnx", PredictLayout::kNet2, 4);
  ASSERT_TRUE(one && four);
  EXPECT_EQ(four->batch(), 4);  // the file says `batch: any`
  const auto alone = one->Predict({shifted})[0];
  const auto together = four->Predict({input, shifted, input});
  ASSERT_EQ(together.size(), 3u);
  for (size_t k = 0; k < alone.size(); ++k) {
    EXPECT_NEAR(together[1][k].p.x, alone[k].p.x, 1e-3);
    EXPECT_NEAR(together[1][k].p.y, alone[k].p.y, 1e-3);
    EXPECT_NEAR(together[0][k].p.y, together[2][k].p.y, 1e-6);
  }
  EXPECT_GT(alone[0].p.y - together[0][0].p.y, 3);  // the lower object is predicted lower
}

TEST(PredictModel, RefusesFilesThatAreNotTheLayout) {
  auto wrong = PredictModel::Load(kModels / "predict-net1.onnx", PredictLayout::kNet2);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().ToString().find("the model's inputs are not masks [1, T, H, W]"), std::string::npos)
      << wrong.error().ToString();
  testing::TempDir dir;
  testing::WriteText(dir / "broken.onnx", "not a model");
  EXPECT_FALSE(PredictModel::Load(dir / "broken.onnx", PredictLayout::kNet2));
  EXPECT_FALSE(ParsePredictLayout("lstm"));
}

}  // namespace
}  // namespace graspkit::motion
