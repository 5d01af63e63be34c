// SPDX-License-Identifier: MIT
#include "depth/pick_order.h"

#include <gtest/gtest.h>

namespace graspkit::depth {
namespace {

// Two regions side by side on a 20 x 10 image: left (cols 0-9) and right (10-19).
struct TwoRegions {
  std::vector<cv::Point> left, right;
  std::vector<float> left_h, right_h;
  TwoRegions(double hl, double hr) {
    for (int r = 0; r < 10; ++r)
      for (int c = 0; c < 20; ++c) (c < 10 ? left : right).emplace_back(c, r), (c < 10 ? left_h : right_h).push_back(static_cast<float>(c < 10 ? hl : hr));
  }
};

PickCandidate Candidate(const std::vector<cv::Point>& pixels, const std::vector<float>& heights, double mean, double low,
                        double top) {
  PickCandidate c;
  c.found = true, c.mean_height_m = mean, c.low_height_m = low, c.top_height_m = top;
  c.pixels = &pixels, c.heights = &heights;
  return c;
}

TEST(PickOrder, AnObjectOnAnotherIsFoundAndPickedFirst) {
  const TwoRegions r(0.1, 0.05);  // left is a box resting on the right one's top
  std::vector<PickCandidate> objects = {Candidate(r.left, r.left_h, 0.1, 0.05, 0.1),
                                        Candidate(r.right, r.right_h, 0.05, 0.0, 0.05)};
  const auto supports = FindSupports(objects, cv::Size(20, 10));
  ASSERT_EQ(supports.size(), 1u);
  EXPECT_EQ(supports[0], std::make_pair(0, 1));
  const auto picks = OrderPicks(objects, supports, 1.0);
  EXPECT_EQ(picks[0].order, 1);
  EXPECT_EQ(picks[1].order, 2);
  EXPECT_NE(picks[0].reason.find("rests on #1"), std::string::npos) << picks[0].reason;
  EXPECT_NE(picks[1].reason.find("once #0 resting on it was taken"), std::string::npos) << picks[1].reason;
}

TEST(PickOrder, ATallObjectInFrontIsNotResting) {
  const TwoRegions r(0.2, 0.05);  // left is higher at the border but reaches the table
  std::vector<PickCandidate> objects = {Candidate(r.left, r.left_h, 0.2, 0.0, 0.2),
                                        Candidate(r.right, r.right_h, 0.05, 0.0, 0.05)};
  EXPECT_TRUE(FindSupports(objects, cv::Size(20, 10)).empty());
}

TEST(PickOrder, ClassPriorTrustsTheSteadyClass) {
  const TwoRegions r(0.1, 0.1);
  std::vector<PickCandidate> objects = {Candidate(r.left, r.left_h, 0.101, 0, 0.101),
                                        Candidate(r.right, r.right_h, 0.1, 0, 0.1)};
  objects[0].prior_sigma_m = 0.01;  // a class whose mean height varies by 1 cm
  const auto picks = OrderPicks(objects, {}, 1.0);
  EXPECT_EQ(picks[1].order, 1);
  EXPECT_EQ(OrderPicks(objects, {}, 0.0)[0].order, 1);  // without the prior: the higher first
}

TEST(PickOrder, ObjectsWithoutAGraspAreNotOrdered) {
  const TwoRegions r(0.1, 0.1);
  std::vector<PickCandidate> objects = {Candidate(r.left, r.left_h, 0.1, 0, 0.1), PickCandidate()};
  const auto picks = OrderPicks(objects, {}, 1.0);
  EXPECT_EQ(picks[0].order, 1);
  EXPECT_EQ(picks[1].order, 0);
}

}  // namespace
}  // namespace graspkit::depth
