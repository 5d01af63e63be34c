// SPDX-License-Identifier: MIT
// Bringing truths and detections together: image and class matching, bad detections.
#include "infer/eval_set.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/infer/eval_fixtures.h"

namespace graspkit::infer {
namespace {

using testing::BoxObject;
using testing::EmptyDataset;

Result<EvalSet> Build(const Dataset& truth, const Dataset& dets, bool lenient, Report& report) {
  return BuildEvalSet(truth, dets, EvalSetOptions{"dets.json", lenient, false, std::nullopt}, report);
}

TEST(EvalSet, MatchesImagesByStemAndClassesByName) {
  Dataset truth = EmptyDataset(2, 2), dets;
  dets.categories.push_back(Category{7, "b", {}, {}});
  Sample s;
  s.image_path = "other/folder/img1.png";
  s.objects.push_back(BoxObject(7, 0, 0, 5, 5, 0.5));
  dets.samples.push_back(s);
  Report report;
  Result<EvalSet> set = Build(truth, dets, false, report);
  ASSERT_TRUE(set) << set.error().ToString();
  ASSERT_EQ(set->detections.size(), 1u);
  EXPECT_EQ(set->detections[0].image, 1);
  EXPECT_EQ(set->classes[set->detections[0].category], "b");
}

TEST(EvalSet, OrdersImagesByCocoIdAndMatchesDetectionsById) {
  Dataset truth = EmptyDataset(2, 1), dets;
  truth.samples[0].source_id = 9;
  truth.samples[1].source_id = 3;
  Sample s;
  s.source_id = 9;  // COCO results name images by id only
  s.objects.push_back(BoxObject(1, 0, 0, 5, 5, 0.5));
  dets.samples.push_back(s);
  Report report;
  Result<EvalSet> set = Build(truth, dets, false, report);
  ASSERT_TRUE(set) << set.error().ToString();
  EXPECT_EQ(set->images[0]->source_id, 3);
  EXPECT_EQ(set->detections[0].image, 1);
}

Dataset OneDetection(Object o, const std::string& image = "img0.jpg") {
  Dataset dets = EmptyDataset(0, 1);
  Sample s;
  s.image_path = image;
  s.objects.push_back(std::move(o));
  dets.samples.push_back(s);
  return dets;
}

std::string ErrorOf(const Dataset& dets) {
  Report report;
  Result<EvalSet> set = Build(EmptyDataset(1, 1), dets, false, report);
  return set ? std::string("no error") : set.error().ToString();
}

TEST(EvalSet, UnknownImageIsAnErrorNamingFileAndRecord) {
  EXPECT_EQ(ErrorOf(OneDetection(BoxObject(1, 0, 0, 5, 5, 0.5), "nope.jpg")),
            "dets.json:image 'nope', detection 1: detections for image 'nope', which the ground truth does not have");
}

TEST(EvalSet, UnknownClassIsAnError) {
  Dataset dets = OneDetection(BoxObject(1, 0, 0, 5, 5, 0.5));
  dets.categories[0].name = "zebra";
  EXPECT_EQ(ErrorOf(dets),
            "dets.json:image 'img0', detection 1: detection of class 'zebra', which the ground truth does not have");
}

TEST(EvalSet, BadScoresAreErrors) {
  EXPECT_EQ(ErrorOf(OneDetection(BoxObject(1, 0, 0, 5, 5, 1.5))),
            "dets.json:image 'img0', detection 1: score 1.5 is outside [0, 1]");
  EXPECT_EQ(ErrorOf(OneDetection(BoxObject(1, 0, 0, 5, 5, std::nan("")))),
            "dets.json:image 'img0', detection 1: score nan is outside [0, 1]");
  EXPECT_EQ(ErrorOf(OneDetection(BoxObject(1, 0, 0, 5, 5))),
            "dets.json:image 'img0', detection 1: detection has no score");
}

TEST(EvalSet, BadGeometryIsAnError) {
  EXPECT_EQ(ErrorOf(OneDetection(BoxObject(1, 0, 0, -5, 5, 0.5))),
            "dets.json:image 'img0', detection 1: box has a negative size (-5 x 5)");
  EXPECT_EQ(ErrorOf(OneDetection(BoxObject(1, 0, std::nan(""), 5, 5, 0.5))),
            "dets.json:image 'img0', detection 1: box has a non-finite coordinate");
  Object two_points;
  two_points.category_id = 1;
  two_points.score = 0.5;
  two_points.geometry = Polygon{{{Point(0, 0), Point(1, 1)}}};
  EXPECT_EQ(ErrorOf(OneDetection(two_points)),
            "dets.json:image 'img0', detection 1: polygon ring 0 has 2 points (at least 3 needed)");
}

TEST(EvalSet, LenientSkipsAndCounts) {
  Dataset dets = OneDetection(BoxObject(1, 0, 0, 5, 5, 2.0));
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 5, 5, 0.5));
  dets.samples.push_back(OneDetection(BoxObject(1, 0, 0, 5, 5, 0.5), "nope.jpg").samples[0]);
  Report report;
  Result<EvalSet> set = Build(EmptyDataset(1, 1), dets, true, report);
  ASSERT_TRUE(set);
  EXPECT_EQ(set->detections.size(), 1u);
  EXPECT_EQ(report.CountOf("detections skipped: score missing, NaN or outside [0, 1]"), 1);
  EXPECT_EQ(report.CountOf("detections skipped: image not in the ground truth"), 1);
}

}  // namespace
}  // namespace graspkit::infer
