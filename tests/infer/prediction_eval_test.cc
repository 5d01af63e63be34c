// SPDX-License-Identifier: MIT
// Future grasp-point errors, and the sequence file schema in JSON and CSV.
#include "infer/prediction_eval.h"

#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit::infer {
namespace {

using testing::TempDir;
using testing::WriteText;

TEST(AngleError, IsModuloHalfTurn) {
  EXPECT_DOUBLE_EQ(AngleErrorDeg(179, 1), 2);
  EXPECT_DOUBLE_EQ(AngleErrorDeg(-45, 45), 90);
  EXPECT_DOUBLE_EQ(AngleErrorDeg(10, 370), 0);
}

TEST(Prediction, JsonAndCsvSchemasReadTheSame) {
  TempDir dir;
  WriteText(dir / "t.json", R"({"samples": [{"id": "s1", "class": "cup", "steps": [
      {"x": 10, "y": 20, "angle_deg": 5}, {"x": 12, "y": 22, "angle_deg": 175}]}]})");
  WriteText(dir / "t.csv", "sample,step,x,y,angle_deg,class\ns1,2,12,22,175,cup\ns1,1,10,20,5,cup\n");
  auto j = ReadGraspPointSequences(dir / "t.json");
  auto c = ReadGraspPointSequences(dir / "t.csv");
  ASSERT_TRUE(j) << j.error().ToString();
  ASSERT_TRUE(c) << c.error().ToString();
  ASSERT_EQ(j->size(), 1u);
  ASSERT_EQ(c->size(), 1u);
  EXPECT_EQ((*c)[0].class_name, "cup");
  ASSERT_EQ((*c)[0].steps.size(), 2u);
  EXPECT_EQ((*c)[0].steps[1].x, (*j)[0].steps[1].x);
  EXPECT_EQ(*(*c)[0].steps[1].angle_deg, 175);
}

TEST(Prediction, ErrorsPerStepAndClass) {
  std::vector<GraspPointSequence> truth = {{"s1", "cup", {{10, 20, 5.0}, {12, 22, 175.0}}},
                                           {"s2", "box", {{0, 0, 0.0}, {0, 0, 0.0}}}};
  std::vector<GraspPointSequence> pred = {{"s1", "", {{11, 18, 7.0}, {16, 22, -3.0}}}};
  Report report;
  auto e = EvaluatePredictions(truth, pred, "p.json", {}, report);
  ASSERT_TRUE(e) << e.error().ToString();
  EXPECT_EQ(e->samples, 1);
  EXPECT_EQ(e->samples_without_prediction, 1);
  const PredictionErrors& all = e->rows[0];  // ("", 0)
  EXPECT_EQ(all.step, 0);
  EXPECT_EQ(all.points, 2);
  EXPECT_DOUBLE_EQ(all.mean_dx_px, 2.5);
  EXPECT_DOUBLE_EQ(all.max_dx_px, 4);
  EXPECT_DOUBLE_EQ(all.mean_dy_px, 1);
  EXPECT_DOUBLE_EQ(all.mean_angle_deg, 2);  // 2 and 2 (175 vs -3 is 2 modulo 180)
  EXPECT_EQ(e->rows[2].step, 2);
  EXPECT_DOUBLE_EQ(e->rows[2].max_dx_px, 4);
  EXPECT_EQ(e->rows.back().class_name, "cup");
}

TEST(Prediction, BadInputMessages) {
  TempDir dir;
  WriteText(dir / "t.json", R"({"samples": [{"id": "s1", "steps": [{"x": 1}]}]})");
  EXPECT_EQ(ReadGraspPointSequences(dir / "t.json").error().ToString(),
            (dir / "t.json").string() + ":$.samples[0].steps[0]: missing \"y\"");
  WriteText(dir / "t.json", "[]");
  EXPECT_EQ(ReadGraspPointSequences(dir / "t.json").error().ToString(),
            (dir / "t.json").string() + ":$: expected an object with a \"samples\" list");
  WriteText(dir / "t.csv", "sample,step,x,y\ns1,2,0,0\n");
  EXPECT_EQ(ReadGraspPointSequences(dir / "t.csv").error().ToString(),
            (dir / "t.csv").string() + ": sample 's1' has no step 1");
  std::vector<GraspPointSequence> truth = {{"s1", "", {{0, 0, {}}}}};
  std::vector<GraspPointSequence> pred = {{"s9", "", {{0, 0, {}}}}};
  Report report;
  EXPECT_EQ(EvaluatePredictions(truth, pred, "p.json", {}, report).error().ToString(),
            "p.json: prediction for sample 's9', which the truth does not have");
  pred = {{"s1", "", {{0, 0, {}}, {1, 1, {}}}}};
  EXPECT_EQ(EvaluatePredictions(truth, pred, "p.json", {}, report).error().ToString(),
            "p.json: sample 's1' has 1 true steps but 2 predicted");
}

}  // namespace
}  // namespace graspkit::infer
