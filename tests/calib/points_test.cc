// SPDX-License-Identifier: MIT
#include "calib/points.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "core/random.h"
#include "tests/kit/test_kit.h"

namespace graspkit::calib {
namespace {

// The fetch-robot thesis' hand-measured camera-to-base transform: -90 deg about z, then
// 120 deg about y, at (-0.13, 0, 0.31) m.
Rigid ThesisTransform() {
  return MakeRigid(AxisAngle(Eigen::Vector3d::UnitZ(), -M_PI / 2) * AxisAngle(Eigen::Vector3d::UnitY(), 2 * M_PI / 3),
                   Eigen::Vector3d(-0.13, 0, 0.31));
}

struct Pairs {
  std::vector<Eigen::Vector3d> camera, base;
  std::vector<std::string> names;
};

Pairs MakePairs(int n, double noise_mm, uint64_t seed = 1) {
  RandomStream random(seed, "points-test");
  Pairs out;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p(random.Uniform(-0.2, 0.2), random.Uniform(-0.15, 0.15), random.Uniform(0.4, 0.9));
    out.camera.push_back(p);
    out.base.push_back(ThesisTransform() * p + 1e-3 * noise_mm *
                                                   Eigen::Vector3d(random.Normal(), random.Normal(), random.Normal()));
    out.names.push_back(fmt::format("p{}", i));
  }
  return out;
}

TEST(Points, RecoversTheTransformExactlyFromPerfectPoints) {
  const Pairs pairs = MakePairs(6, 0);
  const Result<PointsResult> r = RegisterPoints(pairs.camera, pairs.base, pairs.names, {});
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_LT(RotationErrorDeg(r->base_from_camera, ThesisTransform()), 1e-7);
  EXPECT_LT(TranslationErrorMm(r->base_from_camera, ThesisTransform()), 1e-6);
}

TEST(Points, OneBadPointIsFlaggedAndDoesNotSpoilTheFit) {
  Pairs pairs = MakePairs(12, 1.0);
  pairs.base[5].x() += 0.03;
  const Result<PointsResult> r = RegisterPoints(pairs.camera, pairs.base, pairs.names, {});
  ASSERT_TRUE(r) << r.error().ToString();
  for (size_t k = 0; k < pairs.names.size(); ++k) EXPECT_EQ(r->points[k].outlier, k == 5) << k;
  EXPECT_LT(TranslationErrorMm(r->base_from_camera, ThesisTransform()), 2.0);
  EXPECT_LT(r->rms_mm, 2.0);
  EXPECT_GT(r->closed_form_rms_mm, 5.0);  // the closed form alone is pulled by the bad point
  // The leave-one-out error is larger than the fit residual: the fit flatters itself.
  EXPECT_GT(r->leave_one_out_rms_mm, r->rms_mm);
  ASSERT_TRUE(r->std_translation_mm.has_value());
}

TEST(Points, CollinearPointsAreAnErrorAndTooFewToo) {
  std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {0.1, 0, 0}, {0.2, 0, 0}, {0.3, 0, 0}};
  std::vector<std::string> names = {"a", "b", "c", "d"};
  Result<PointsResult> r = RegisterPoints(line, line, names, {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().ToString(),
            "the points lie on a line (spread 0 mm across it): the rotation about it is unobservable; add points off "
            "the line");
  r = RegisterPoints({line[0], line[1]}, {line[0], line[1]}, {"a", "b"}, {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().ToString(), "2 point pairs; a rigid transform needs at least 3");
}

TEST(Points, FilesAreMatchedByNameAndAppliedBack) {
  testing::TempDir tmp;
  const Pairs pairs = MakePairs(8, 0.5);
  std::string camera = "name,x,y,z\n", base = "# the same points, other order, in mm\n";
  for (int i = 7; i >= 0; --i) {
    const Eigen::Vector3d& b = pairs.base[i];
    base += fmt::format("{},{},{},{}\n", pairs.names[i], b.x() * 1000, b.y() * 1000, b.z() * 1000);
  }
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d& c = pairs.camera[i];
    camera += fmt::format("{},{},{},{}\n", pairs.names[i], c.x() * 1000, c.y() * 1000, c.z() * 1000);
  }
  testing::WriteText(tmp / "camera.csv", camera);
  testing::WriteText(tmp / "base.csv", base);
  PointsOptions options;
  options.camera_points = tmp / "camera.csv";
  options.base_points = tmp / "base.csv";
  options.unit = LengthUnit::kMillimetre;
  options.output = tmp / "result.yaml";
  const Result<Report> report = RunPoints(options);
  ASSERT_TRUE(report) << report.error().ToString();
  EXPECT_LT(report->figures()["rms_mm"].get<double>(), 1.5);

  ApplyOptions apply;
  apply.transform = tmp / "result.yaml";
  apply.point = Eigen::Vector3d(0, 0, 500);  // mm, in the camera frame
  apply.unit = LengthUnit::kMillimetre;
  const Result<Report> applied = RunApply(apply);
  ASSERT_TRUE(applied) << applied.error().ToString();
  EXPECT_EQ(applied->figures()["transform"], "base_from_camera");
  const Eigen::Vector3d expected = ThesisTransform() * Eigen::Vector3d(0, 0, 0.5) * 1000;
  const auto& xyz = applied->figures()["points"][0]["xyz"];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(xyz[k].get<double>(), expected[k], 2.0);
  apply.inverse = true;
  EXPECT_EQ(RunApply(apply)->figures()["transform"], "camera_from_base");
}

TEST(PointFiles, TransformFilesOfOtherTools) {
  testing::TempDir tmp;
  testing::WriteText(tmp / "easy.yaml",
                     "eye_on_hand: false\ntransformation:\n  x: 1\n  y: 2\n  z: 3\n  qx: 0\n  qy: 0\n  qz: 0\n  qw: 1\n");
  const Result<NamedTransform> easy = ReadTransform(tmp / "easy.yaml");
  ASSERT_TRUE(easy) << easy.error().ToString();
  EXPECT_EQ(easy->parent_from_child.translation(), Eigen::Vector3d(1, 2, 3));
  testing::WriteText(tmp / "m.json", R"({"matrix": [1,0,0,0.5, 0,1,0,0, 0,0,1,0, 0,0,0,1]})");
  const Result<NamedTransform> m = ReadTransform(tmp / "m.json");
  ASSERT_TRUE(m) << m.error().ToString();
  EXPECT_EQ(m->parent_from_child.translation().x(), 0.5);
  testing::WriteText(tmp / "bad.json", R"({"matrix": [2,0,0,0.5, 0,1,0,0, 0,0,1,0, 0,0,0,1]})");
  EXPECT_EQ(ReadTransform(tmp / "bad.json").error().ToString(),
            (tmp / "bad.json").string() + ":$.matrix: matrix's 3 x 3 part is not a rotation");
  testing::WriteText(tmp / "none.yaml", "a: 1\n");
  EXPECT_EQ(ReadTransform(tmp / "none.yaml").error().ToString(),
            (tmp / "none.yaml").string() + ":$: no matrix and no x, y, z, qx, qy, qz, qw (missing 'x')");
}

TEST(PointFiles, BadPointFilesNameThePlace) {
  testing::TempDir tmp;
  auto error = [&](const std::string& name, const std::string& text) {
    testing::WriteText(tmp / name, text);
    const Result<PointSet> set = ReadPoints(tmp / name, LengthUnit::kMetre);
    return set ? std::string("no error") : set.error().ToString();
  };
  EXPECT_EQ(error("p.csv", "1,2\n"), (tmp / "p.csv").string() + ":line 1: 2 fields; expected [name,] x, y, z");
  EXPECT_EQ(error("p.csv", "a,1,two,3\n"), (tmp / "p.csv").string() + ":line 1, column 3: 'two' is not a number");
  EXPECT_EQ(error("p.json", R"([[1, 2, 3], {"x": 1, "y": 2}])"), (tmp / "p.json").string() + ":$[1]: missing key 'z'");
  EXPECT_EQ(error("p.yaml", "- [1, .nan, 3]\n"), (tmp / "p.yaml").string() + ":$[0]: a coordinate is not a finite number");
  // Found by fuzz/calib_files: nlohmann throws out_of_range, not parse_error, on 1e999.
  EXPECT_EQ(error("p.json", "[[1, 2, 1e999]]"),
            (tmp / "p.json").string() + ": invalid JSON: [json.exception.out_of_range.406] number overflow parsing '1e999'");
  // Found by fuzz/calib_files: YAML passes bytes that are not UTF-8 through, and the
  // message quoting them threw.
  EXPECT_EQ(error("p.yaml", "- [\xff\xfe, 2, 3]\n"), (tmp / "p.yaml").string() + ":$[0][0]: \"\xEF\xBF\xBD\xEF\xBF\xBD\" is not a number");
}

}  // namespace
}  // namespace graspkit::calib
