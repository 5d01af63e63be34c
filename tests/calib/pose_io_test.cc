// SPDX-License-Identifier: MIT
#include "calib/pose_io.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit::calib {
namespace {

using testing::TempDir;
using testing::WriteText;

// The pose every layout below describes: 0.1 rad about z, at (0.5, -0.25, 0.75) m.
const Eigen::Quaterniond kQ(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));

void ExpectPose(const NamedPose& pose, double scale = 1.0) {
  EXPECT_NEAR(pose.parent_from_child.translation().x(), 0.5 * scale, 1e-12);
  EXPECT_NEAR(pose.parent_from_child.translation().y(), -0.25 * scale, 1e-12);
  EXPECT_NEAR(pose.parent_from_child.translation().z(), 0.75 * scale, 1e-12);
  EXPECT_LT(Eigen::AngleAxisd(pose.parent_from_child.rotation().transpose() * kQ.toRotationMatrix()).angle(), 1e-9);
}

std::string N(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string Q() {  // "qx, qy, qz, qw" values
  return N(kQ.x()) + ", " + N(kQ.y()) + ", " + N(kQ.z()) + ", " +
         N(kQ.w());
}

std::string Yaml(const std::string& extra = "") {
  return extra + "x: 0.5\ny: -0.25\nz: 0.75\nqx: " + N(kQ.x()) + "\nqy: 0\nqz: " + N(kQ.z()) +
         "\nqw: " + N(kQ.w()) + "\n";
}

TEST(PoseFiles, FolderOfYamlFilesIsNamedAndNaturallyOrdered) {
  TempDir tmp;
  for (const char* name : {"10", "2", "1"}) WriteText(tmp / "poses" / (std::string(name) + ".yaml"), Yaml());
  const Result<PoseSet> set = ReadPoses(tmp / "poses", {});
  ASSERT_TRUE(set) << set.error().ToString();
  ASSERT_EQ(set->poses.size(), 3u);
  EXPECT_TRUE(set->named);
  EXPECT_EQ(set->poses[0].name, "1");
  EXPECT_EQ(set->poses[1].name, "2");
  EXPECT_EQ(set->poses[2].name, "10");
  ExpectPose(set->poses[0]);
}

TEST(PoseFiles, CsvWithHeaderNamesItsColumns) {
  TempDir tmp;
  WriteText(tmp / "p.csv", "image,qw,qx,qy,qz,x,y,z\nimg/7.png," + N(kQ.w()) + "," +
                               N(kQ.x()) + ",0," + N(kQ.z()) + ",500,-250,750\n");
  PoseFormat format;
  format.unit = LengthUnit::kMillimetre;
  const Result<PoseSet> set = ReadPoses(tmp / "p.csv", format);
  ASSERT_TRUE(set) << set.error().ToString();
  EXPECT_EQ(set->poses[0].name, "7");
  ExpectPose(set->poses[0]);
}

TEST(PoseFiles, CsvWithoutHeaderUsesTheGivenQuaternionOrder) {
  TempDir tmp;
  WriteText(tmp / "p.csv", "# x y z qw qx qy qz\n0.5, -0.25, 0.75, " + N(kQ.w()) + ", " +
                               N(kQ.x()) + ", 0, " + N(kQ.z()) + "\n");
  PoseFormat format;
  format.order = QuaternionOrder::kWxyz;
  const Result<PoseSet> set = ReadPoses(tmp / "p.csv", format);
  ASSERT_TRUE(set) << set.error().ToString();
  EXPECT_FALSE(set->named);
  ExpectPose(set->poses[0]);
}

TEST(PoseFiles, JsonNamedKeysAndListsWithDirection) {
  TempDir tmp;
  WriteText(tmp / "p.json", R"({"poses": [{"name": "a", "position": [0.5, -0.25, 0.75], "quaternion": [)" + Q() +
                                R"(]}, {"name": "b", "x": 0.5, "y": -0.25, "z": 0.75, "qx": )" + N(kQ.x()) +
                                R"(, "qy": 0, "qz": )" + N(kQ.z()) + R"(, "qw": )" + N(kQ.w()) +
                                "}]}");
  const Result<PoseSet> set = ReadPoses(tmp / "p.json", {});
  ASSERT_TRUE(set) << set.error().ToString();
  ASSERT_EQ(set->poses.size(), 2u);
  ExpectPose(set->poses[0]);
  ExpectPose(set->poses[1]);
  PoseFormat inverse;
  inverse.direction = PoseDirection::kChildFromParent;
  const Result<PoseSet> inverted = ReadPoses(tmp / "p.json", inverse);
  ASSERT_TRUE(inverted);
  NamedPose back = inverted->poses[0];
  back.parent_from_child = back.parent_from_child.inverse();
  ExpectPose(back);
}

TEST(PoseFiles, YamlListWithNames) {
  TempDir tmp;
  WriteText(tmp / "p.yaml", "- name: first\n  x: 0.5\n  y: -0.25\n  z: 0.75\n  qx: " + N(kQ.x()) +
                                "\n  qy: 0\n  qz: " + N(kQ.z()) + "\n  qw: " + N(kQ.w()) + "\n");
  const Result<PoseSet> set = ReadPoses(tmp / "p.yaml", {});
  ASSERT_TRUE(set) << set.error().ToString();
  EXPECT_EQ(set->poses[0].name, "first");
  ExpectPose(set->poses[0]);
}

TEST(PoseFiles, UnitMismatchIsWarnedNotGuessed) {
  TempDir tmp;
  WriteText(tmp / "p.csv", "500, -250, 750, 0, 0, 0, 1\n");
  const Result<PoseSet> set = ReadPoses(tmp / "p.csv", {});
  ASSERT_TRUE(set);
  EXPECT_NEAR(set->poses[0].parent_from_child.translation().x(), 500.0, 1e-12);
  ASSERT_EQ(set->warnings.size(), 1u);
  EXPECT_EQ(set->warnings[0], (tmp / "p.csv").string() +
                                  ": a translation is 935.4 m long; if the file is in millimetres, say so (pose units mm)");
}

TEST(PoseFiles, BadPosesNameTheFileThePlaceAndTheProblem) {
  TempDir tmp;
  auto error = [&](const std::string& name, const std::string& text, PoseFormat format = {}) {
    WriteText(tmp / name, text);
    const Result<PoseSet> set = ReadPoses(tmp / name, format);
    return set ? std::string("no error") : set.error().ToString();
  };
  const std::string csv = (tmp / "p.csv").string();
  EXPECT_EQ(error("p.csv", "0.5, 0, 0, 0.1, 0.2, 0.3, 0.4\n"),
            csv + ":line 1: quaternion (qx 0.1, qy 0.2, qz 0.3, qw 0.4) has norm 0.547723, not 1 (check the quaternion "
                  "order and the values)");
  EXPECT_EQ(error("p.csv", "0.5, nan, 0, 0, 0, 0, 1\n"), csv + ":line 1: y is nan (not a finite number)");
  EXPECT_EQ(error("p.csv", "0.5, 0, 0, 0, 0, 1\n"),
            csv + ":line 1: 6 fields; expected [name,] x, y, z and 4 quaternion values");
  EXPECT_EQ(error("p.csv", "0.5, 0, zero, 0, 0, 0, 1\n"), csv + ":line 1, column 3: 'zero' is not a number");
  EXPECT_EQ(error("p.csv", "x,y,z,qx,qy,qz\n"), csv + ":line 1: header has no column 'qw'");
  const std::string yaml = (tmp / "7.yaml").string();
  EXPECT_EQ(error("7.yaml", "x: 0.5\ny: 0\nz: 0\nqx: 0\nqy: 0\nqz: 0\n"), yaml + ": missing key 'qw'");
  EXPECT_EQ(error("7.yaml", "x: 0.5\ny: .nan\nz: 0\nqx: 0\nqy: 0\nqz: 0\nqw: 1\n"), yaml + ": y is nan (not a finite number)");
  EXPECT_EQ(error("7.yaml", "x: [0.5\n"), yaml + ":line 2: end of sequence flow not found");
  EXPECT_EQ(error("7.yaml", "x: 0.5\ny: 0\nz: 0\nqx: 0\nqy: 0\nqz: 0\nqw: 1\nname: [a, b]\n"), yaml + ": 'name' must be text");
  const std::string json = (tmp / "p.json").string();
  EXPECT_EQ(error("p.json", R"([{"x": 1, "y": 0, "z": 0, "qx": 0, "qy": 0, "qz": 0, "qw": "one"}])"),
            json + ":$[0].qw: \"one\" is not a number");
  EXPECT_EQ(error("p.json", R"([{"position": [1, 0, 0], "quaternion": [0, 0, 1]}])"),
            json + ":$[0]: \"quaternion\" must be 4 numbers (x, y, z, w)");
  EXPECT_EQ(error("p.json", "[1,"), json + ":byte 4: invalid JSON: [json.exception.parse_error.101] parse error at "
                                           "line 1, column 4: syntax error while parsing value - unexpected end of "
                                           "input; expected '[', '{', or a literal");
  EXPECT_EQ(ReadPoses(tmp / "p.txtx", {}).error().ToString(),
            (tmp / "p.txtx").string() + ": file not found");
}

}  // namespace
}  // namespace graspkit::calib
