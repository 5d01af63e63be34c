// SPDX-License-Identifier: MIT
// --to webdataset end to end, through the real binary: Python's tarfile reads the shards
// and finds each sample's members as the webdataset library groups them; convert and
// augment read the shards back; augment writes the same bytes with 1 and 4 threads; bad
// shards fail naming the tar and the member.
#include <cstdlib>

#include <gtest/gtest.h>

#include "core/files.h"
#include "formats/format.h"
#include "formats/io.h"
#include "tests/formats/fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

namespace fs = std::filesystem;
using testing::RunGraspkit;
using testing::TempDir;
using testing::TreeOf;
using testing::WriteText;

fs::path MakeLabelMe(const TempDir& tmp) {
  const Dataset d = testing::MakeEveryKindDataset(tmp / "src");
  WriteOptions options;
  options.format = Format::kLabelMe;
  Report report;
  EXPECT_TRUE(Write(d, tmp / "labelme", options, report));
  return tmp / "labelme";
}

// Groups every tar's members by key as webdataset's tariterators do (the base name up to
// its first dot), then checks each sample: its JSON's key and image, the image's bytes
// against the source folder, the .cls an integer, and the fixed headers.
constexpr const char* kPythonCheck = R"(
import json, os, sys, tarfile
shards, source = sys.argv[1], sys.argv[2]
meta = json.load(open(os.path.join(shards, "dataset.json")))
count = 0
for shard in meta["shards"]:
    with tarfile.open(os.path.join(shards, shard["name"])) as tar:
        samples, order = {}, []
        for m in tar.getmembers():
            assert m.isfile() and m.mtime == 0 and m.uid == 0 and m.gid == 0 and m.mode == 0o644, m.name
            base = os.path.basename(m.name)
            key = os.path.join(os.path.dirname(m.name), base.split(".", 1)[0])
            ext = base.split(".", 1)[1]
            if key not in samples:
                samples[key] = {}
                order.append(key)
            samples[key][ext] = tar.extractfile(m).read()
        assert len(order) == shard["samples"], shard
        for key in order:
            members = samples[key]
            doc = json.loads(members["json"])
            assert doc["schema"] == "graspkit-sample/1" and doc["key"] == key, doc
            if doc["image"] is not None:
                ext = doc["image"].split(".", 1)[1]
                with open(os.path.join(source, doc["image_path"]), "rb") as f:
                    assert members[ext] == f.read(), key
            if doc["objects"]:
                cls = int(members["cls"])
                assert meta["categories"][cls]["id"] == doc["objects"][0]["category_id"], key
            count += 1
print("checked", count, "samples")
)";

TEST(WebDatasetCommand, PythonsTarfileReadsTheShardsAsWebDatasetGroupsThem) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "/usr/bin/python3 is absent: the Python check is skipped";
  TempDir tmp;
  const fs::path labelme = MakeLabelMe(tmp);
  const auto r = RunGraspkit({"convert", labelme.string(), (tmp / "wds").string(), "--to", "webdataset",
                              "--tar-samples", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("converted 3 samples (10 objects) from labelme to webdataset"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(tmp / "wds/shard-000001.tar"));
  WriteText(tmp / "check.py", kPythonCheck);
  const std::string out = (tmp / "python.txt").string();
  const std::string command = "/usr/bin/python3 '" + (tmp / "check.py").string() + "' '" + (tmp / "wds").string() +
                              "' '" + labelme.string() + "' > '" + out + "' 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << testing::ReadText(out);
  EXPECT_EQ(testing::ReadText(out), "checked 3 samples\n");
}

TEST(WebDatasetCommand, ConvertingBackGivesWhatConvertingDirectlyGives) {
  TempDir tmp;
  const fs::path labelme = MakeLabelMe(tmp);
  ASSERT_EQ(RunGraspkit({"convert", labelme.string(), (tmp / "wds").string(), "--to", "webdataset"}).exit_code, 0);
  const auto back = RunGraspkit({"convert", (tmp / "wds").string(), (tmp / "back").string(), "--to", "labelme"});
  ASSERT_EQ(back.exit_code, 0) << back.err;
  EXPECT_NE(back.out.find("converted 3 samples (10 objects) from webdataset to labelme"), std::string::npos)
      << back.out;
  EXPECT_NE(back.out.find("3 images written from the data embedded in their labels"), std::string::npos) << back.out;
  // LabelMe -> LabelMe directly (oriented rectangles' corners are refitted on reading):
  // the trip through the shards adds nothing to that.
  ASSERT_EQ(RunGraspkit({"convert", labelme.string(), (tmp / "direct").string(), "--to", "labelme"}).exit_code, 0);
  EXPECT_EQ(TreeOf(tmp / "back"), TreeOf(tmp / "direct"));
}

constexpr const char* kPipeline = R"(seed: 3
copies: 2
transforms:
  - {type: hflip, p: 0.5}
  - {type: rotate, p: 0.7, degrees: [-10, 10]}
  - {type: gaussian_noise, p: 0.5, std: [2, 8]}
)";

TEST(WebDatasetCommand, AugmentWritesTheSameShardsWithOneAndFourThreadsAndReadsShardsBack) {
  TempDir tmp;
  const fs::path labelme = MakeLabelMe(tmp);
  WriteText(tmp / "p.yaml", kPipeline);
  for (const char* threads : {"1", "4"}) {
    const auto r = RunGraspkit({"augment", labelme.string(), (tmp / ("wds" + std::string(threads))).string(),
                                "--config", (tmp / "p.yaml").string(), "--to", "webdataset", "--tar-samples", "4",
                                "--threads", threads, "--quiet", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"labels_streamed\": true"), std::string::npos) << r.out;
  }
  const auto one = TreeOf(tmp / "wds1");
  EXPECT_EQ(one.size(), 3u) << "6 samples in shards of 4, and dataset.json";
  EXPECT_TRUE(one == TreeOf(tmp / "wds4")) << "byte-identical whatever the thread count";

  // The shards as input: augment again, and convert.
  const auto again = RunGraspkit({"augment", (tmp / "wds1").string(), (tmp / "again").string(), "--config",
                                  (tmp / "p.yaml").string(), "--to", "labelme", "--quiet"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("augmented 6 images into 12"), std::string::npos) << again.out;
  const auto converted = RunGraspkit({"convert", (tmp / "wds1").string(), (tmp / "yolo").string(), "--to", "yolo-seg"});
  ASSERT_EQ(converted.exit_code, 0) << converted.err;
  EXPECT_NE(converted.out.find("converted 6 samples"), std::string::npos) << converted.out;
}

TEST(WebDatasetCommand, BadShardsFailNamingTheTarAndTheMember) {
  TempDir tmp;
  const fs::path labelme = MakeLabelMe(tmp);
  ASSERT_EQ(RunGraspkit({"convert", labelme.string(), (tmp / "wds").string(), "--to", "webdataset"}).exit_code, 0);
  const std::string bytes = *ReadFile(tmp / "wds/shard-000000.tar");
  WriteText(tmp / "wds/shard-000000.tar", bytes.substr(0, 700));
  const auto r = RunGraspkit({"convert", (tmp / "wds").string(), (tmp / "out").string(), "--to", "coco"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("shard-000000.tar:byte 0: the archive is truncated: member 'a.png' needs"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(tmp / "out"));
  const auto size = RunGraspkit({"convert", labelme.string(), (tmp / "x").string(), "--to", "webdataset",
                                 "--tar-size", "lots"});
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_NE(size.err.find("--tar-size: 'lots' is not a size"), std::string::npos) << size.err;
}

TEST(WebDatasetCommand, HelpListsTheFormatAndItsFlags) {
  for (const char* command : {"convert", "augment", "composite"}) {
    const auto r = RunGraspkit({command, "--help"});
    EXPECT_NE(r.out.find("webdataset"), std::string::npos) << command;
    EXPECT_NE(r.out.find("--tar-size"), std::string::npos) << command;
    EXPECT_NE(r.out.find("--tar-samples"), std::string::npos) << command;
  }
  for (const char* command : {"split", "grasps"}) EXPECT_NE(RunGraspkit({command, "--help"}).out.find("webdataset"), std::string::npos) << command;
}

}  // namespace
}  // namespace graspkit::formats
