// SPDX-License-Identifier: MIT
#include "annotate/split_plan.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace graspkit::annotate {
namespace {

Object Of(int category_id, Geometry geometry = Box{0, 0, 1, 1}) {
  Object o;
  o.category_id = category_id;
  o.geometry = geometry;
  return o;
}

Sample At(std::string image_path, std::vector<Object> objects = {}) {
  Sample s;
  s.image_path = std::move(image_path);
  s.objects = std::move(objects);
  return s;
}

SplitOptions Ratios(std::vector<double> ratios, uint64_t seed, bool stratify = false, std::string group_by = {}) {
  SplitOptions o;
  o.ratios = std::move(ratios);
  o.seed = seed;
  o.stratify = stratify;
  o.group_by = std::move(group_by);
  return o;
}

// `count[c]` single-object images of class c (names "s<k>.jpg"), plus `empty` images
// without objects.
Dataset SingleObjectImages(const std::vector<int>& count, int empty = 0) {
  Dataset d;
  int k = 0;
  for (size_t c = 0; c < count.size(); ++c) {
    const int id = d.AddCategory("class" + std::to_string(c));
    for (int i = 0; i < count[c]; ++i) {
      d.samples.push_back(At(fmt::format("img/s{:04}.jpg", k++), {Of(id)}));
    }
  }
  for (int i = 0; i < empty; ++i) d.samples.push_back(At(fmt::format("img/s{:04}.jpg", k++)));
  return d;
}

std::map<std::string, std::string> SplitByPath(const Dataset& d, const SplitPlan& plan) {
  std::map<std::string, std::string> out;
  for (size_t i = 0; i < d.samples.size(); ++i) out[d.samples[i].image_path] = plan.names[plan.split_of_sample[i]];
  return out;
}

TEST(ExactCounts, LargestRemainderAddsUpExactly) {
  EXPECT_EQ(ExactCounts({0.8, 0.2}, 2000), (std::vector<int64_t>{1600, 400}));
  EXPECT_EQ(ExactCounts({0.7, 0.2, 0.1}, 10), (std::vector<int64_t>{7, 2, 1}));
  EXPECT_EQ(ExactCounts({0.5, 0.5}, 7), (std::vector<int64_t>{4, 3}));
  EXPECT_EQ(ExactCounts({0.6, 0.25, 0.15}, 7), (std::vector<int64_t>{4, 2, 1}));  // 4.2, 1.75, 1.05
  EXPECT_EQ(ExactCounts({1.0 / 3, 1.0 / 3, 1.0 / 3}, 100), (std::vector<int64_t>{34, 33, 33}));
  EXPECT_EQ(ExactCounts({0.5, 0.5}, 0), (std::vector<int64_t>{0, 0}));
}

TEST(SplitPlan, ExactCountsForTheSortingCellSplit) {
  const Dataset d = SingleObjectImages({700, 900, 400});
  auto plan = PlanSplit(d, Ratios({0.8, 0.2}, 3));
  ASSERT_TRUE(plan) << plan.error().ToString();
  EXPECT_EQ(plan->names, (std::vector<std::string>{"train", "test"}));
  EXPECT_EQ(plan->samples, (std::vector<int64_t>{1600, 400}));
  for (int j : plan->split_of_sample) EXPECT_TRUE(j == 0 || j == 1);
}

TEST(SplitPlan, SameSeedSameSplitWhateverTheInputOrder) {
  Dataset d = SingleObjectImages({30, 20, 7}, 5);
  const SplitOptions options = Ratios({0.7, 0.2, 0.1}, 42);
  auto a = PlanSplit(d, options);
  ASSERT_TRUE(a);
  Dataset reversed = d;
  std::reverse(reversed.samples.begin(), reversed.samples.end());
  auto b = PlanSplit(reversed, options);
  ASSERT_TRUE(b);
  EXPECT_EQ(SplitByPath(d, *a), SplitByPath(reversed, *b));

  auto other_seed = PlanSplit(d, Ratios({0.7, 0.2, 0.1}, 43));
  ASSERT_TRUE(other_seed);
  EXPECT_NE(SplitByPath(d, *a), SplitByPath(d, *other_seed));
  EXPECT_EQ(other_seed->samples, a->samples);
}

TEST(SplitPlan, StratifiedWithinOneInstancePerClass) {
  const std::vector<std::vector<int>> class_counts = {
      {3, 5, 11, 40, 97, 2, 1}, {1, 1, 1, 1, 1, 50}, {10, 10, 10, 10}, {7, 13, 29, 3, 3, 3, 3, 3, 60}};
  const std::vector<std::vector<double>> all_ratios = {{0.8, 0.2}, {0.7, 0.2, 0.1}, {0.6, 0.2, 0.2}};
  for (const auto& counts : class_counts) {
    const Dataset d = SingleObjectImages(counts, 9);
    for (const auto& ratios : all_ratios) {
      for (uint64_t seed = 0; seed < 10; ++seed) {
        const SplitOptions options = Ratios(ratios, seed, /*stratify=*/true);
        auto plan = PlanSplit(d, options);
        ASSERT_TRUE(plan);
        EXPECT_EQ(plan->samples, plan->target_samples);
        for (size_t c = 0; c < plan->class_names.size(); ++c) {
          int64_t total = 0;
          for (int64_t n : plan->instances[c]) total += n;
          for (size_t j = 0; j < ratios.size(); ++j)
            EXPECT_LE(std::abs(static_cast<double>(plan->instances[c][j]) - ratios[j] * total), 1.0)
                << "seed " << seed << " class " << plan->class_names[c] << " split " << j;
        }
      }
    }
  }
}

TEST(SplitPlan, StratifiesImagesWithSeveralObjects) {
  Dataset d;
  const int a = d.AddCategory("cup"), b = d.AddCategory("bowl"), c = d.AddCategory("mug");
  for (int i = 0; i < 100; ++i) {
    Sample s = At(fmt::format("{:03}.png", i), {Of(a)});
    if (i % 3 == 0) s.objects.push_back(Of(b));
    if (i % 10 == 0) s.objects.push_back(Of(c));
    d.samples.push_back(s);
  }
  auto plan = PlanSplit(d, Ratios({0.8, 0.2}, 1, /*stratify=*/true));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->samples, (std::vector<int64_t>{80, 20}));
  EXPECT_EQ(plan->instances[0], (std::vector<int64_t>{80, 20}));
  EXPECT_LE(std::abs(plan->instances[1][1] - 0.2 * 34), 1.0);
  EXPECT_LE(std::abs(plan->instances[2][1] - 0.2 * 10), 1.0);
}

TEST(SplitPlan, GroupsNeverSitOnTwoSides) {
  Dataset d;
  const int id = d.AddCategory("part");
  const int frames[] = {12, 3, 7, 20, 1, 9, 4, 15, 6, 2, 8, 13};
  for (int v = 0; v < 12; ++v)
    for (int f = 0; f < frames[v]; ++f)
      d.samples.push_back(At(fmt::format("frames/video{:02}_frame{:04}.jpg", v, f), {Of(id)}));
  d.samples.push_back(At("frames/stray.jpg"));  // no match: its own group
  auto plan = PlanSplit(d, Ratios({0.75, 0.25}, 5, false, "^(video\\d+)_"));
  ASSERT_TRUE(plan) << plan.error().ToString();
  EXPECT_EQ(plan->groups, 13);
  EXPECT_EQ(plan->unmatched_names, 1);
  std::map<std::string, std::set<int>> sides;
  for (size_t i = 0; i < d.samples.size(); ++i)
    sides[d.samples[i].image_path.substr(7, 7)].insert(plan->split_of_sample[i]);
  for (const auto& [video, splits] : sides) EXPECT_EQ(splits.size(), 1u) << video;
  // 101 samples: targets 76/25; the groups can make exactly that.
  EXPECT_EQ(plan->target_samples, (std::vector<int64_t>{76, 25}));
  EXPECT_EQ(plan->samples, plan->target_samples);
}

TEST(SplitPlan, GroupedAndStratified) {
  Dataset d;
  const int a = d.AddCategory("a"), b = d.AddCategory("b");
  for (int v = 0; v < 40; ++v)
    for (int f = 0; f < 3; ++f)
      d.samples.push_back(At(fmt::format("scene{}-{}.jpg", v, f), {Of(v % 4 == 0 ? b : a)}));
  auto plan = PlanSplit(d, Ratios({0.5, 0.5}, 9, true, "scene\\d+"));
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->samples, (std::vector<int64_t>{60, 60}));
  EXPECT_EQ(plan->instances[1], (std::vector<int64_t>{15, 15}));
}

TEST(SplitOptions, ValidateNamesFieldValueAndRule) {
  auto message = [](std::vector<double> ratios, std::vector<std::string> names = {}, std::string group_by = {}) {
    SplitOptions o = Ratios(std::move(ratios), 0, false, std::move(group_by));
    o.names = std::move(names);
    return o.Validate().error().message;
  };
  EXPECT_EQ(message({}), "split options: ratios is empty; give one fraction per split, e.g. 0.8,0.2");
  EXPECT_EQ(message({0.8, 0.3}), "split options: ratios add up to 1.1, must add up to 1");
  EXPECT_EQ(message({1.2, -0.2}), "split options: ratios[1] = -0.2 must be a fraction > 0");
  EXPECT_EQ(message({0.5, 0.5}, {"train"}), "split options: 1 names for 2 ratios; give one name per ratio");
  EXPECT_EQ(message({0.5, 0.5}, {"a", "a"}), "split options: name 'a' given twice");
  EXPECT_EQ(message({0.5, 0.5}, {"a", "b/c"}),
            "split options: name 'b/c' must be non-empty letters, digits, '-' or '_'");
  EXPECT_EQ(message({0.5, 0.5}, {}, "(video").rfind("split options: group_by '(video' is not a valid regex: ", 0), 0u);
  EXPECT_TRUE(SplitOptions{}.Validate());
  EXPECT_EQ(Ratios({0.25, 0.25, 0.25, 0.25}, 0).EffectiveNames(),
            (std::vector<std::string>{"split1", "split2", "split3", "split4"}));
}

}  // namespace
}  // namespace graspkit::annotate
