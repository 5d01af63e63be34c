// SPDX-License-Identifier: MIT
// `graspkit eval` end to end on small VOC folders and COCO files written here.
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

using testing::RunGraspkit;
using testing::TempDir;
using testing::WriteText;
namespace fs = std::filesystem;

std::string VocObject(const std::string& name, bool difficult, const std::string& score, int x0, int y0, int x1, int y1) {
  std::string s = "<object><name>" + name + "</name><difficult>" + (difficult ? "1" : "0") + "</difficult>";
  if (!score.empty()) s += "<score>" + score + "</score>";
  return s + "<bndbox><xmin>" + std::to_string(x0) + "</xmin><ymin>" + std::to_string(y0) + "</ymin><xmax>" +
         std::to_string(x1) + "</xmax><ymax>" + std::to_string(y1) + "</ymax></bndbox></object>\n";
}

void WriteVoc(const std::filesystem::path& dir, const std::string& objects) {
  WriteText(dir / "Annotations" / "a.xml",
            "<annotation><filename>a.jpg</filename><size><width>400</width><height>300</height><depth>3</depth>"
            "</size>\n" + objects + "</annotation>\n");
}

// Two cups and a box, one more cup difficult; detections hit both cups (one twice), the
// difficult cup and the box.
class EvalCli : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteVoc(dir_ / "gt", VocObject("cup", false, "", 1, 1, 100, 100) + VocObject("cup", false, "", 201, 1, 300, 100) +
                              VocObject("cup", true, "", 1, 151, 50, 200) + VocObject("box", false, "", 301, 151, 350, 200));
    WriteVoc(dir_ / "det", VocObject("cup", false, "0.9", 1, 1, 100, 100) + VocObject("cup", false, "0.8", 2, 1, 100, 100) +
                               VocObject("cup", false, "0.7", 201, 1, 300, 100) +
                               VocObject("cup", false, "0.95", 1, 151, 50, 200) +
                               VocObject("box", false, "0.6", 301, 151, 350, 200));
  }
  std::vector<std::string> Args(const std::string& metric) {
    return {"eval", "--gt", (dir_ / "gt").string(), "--det", (dir_ / "det").string(), "--metric", metric};
  }
  TempDir dir_;
};

TEST_F(EvalCli, Voc07CountsTheDuplicateAndIgnoresTheDifficultCup) {
  auto r = RunGraspkit(Args("voc07"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // cup: TP, FP, TP over 2 -> (6 + 5 * 2/3) / 11; box: 1.
  EXPECT_NE(r.out.find("mAP: 0.9242424242"), std::string::npos) << r.out;
}

TEST_F(EvalCli, VocAllPointArea) {
  auto r = RunGraspkit(Args("voc"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // cup: 0.5 + 0.5 * 2/3; box: 1.
  EXPECT_NE(r.out.find("mAP: 0.9166666667"), std::string::npos) << r.out;
}

TEST_F(EvalCli, VocPerClassDetectionFilesGiveTheSameAps) {
  // The detections of SetUp as py-faster-rcnn writes them (comp4_det_test_<class>.txt).
  WriteText(dir_ / "comp4" / "comp4_det_test_cup.txt",
            "a 0.9 1 1 100 100\na 0.8 2 1 100 100\na 0.7 201 1 300 100\na 0.95 1 151 50 200\n");
  WriteText(dir_ / "comp4" / "comp4_det_test_box.txt", "a 0.6 301 151 350 200\n");
  std::vector<std::string> args = {"eval", "--gt", (dir_ / "gt").string(), "--det", (dir_ / "comp4").string(),
                                   "--metric", "voc07"};
  auto r = RunGraspkit(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("mAP: 0.9242424242"), std::string::npos) << r.out;
  args.back() = "voc";
  r = RunGraspkit(args);
  EXPECT_NE(r.out.find("mAP: 0.9166666667"), std::string::npos) << r.out;
  // One class file alone: the other class has no detections (AP 0).
  args[4] = (dir_ / "comp4" / "comp4_det_test_box.txt").string();
  r = RunGraspkit(args);
  EXPECT_NE(r.out.find("mAP: 0.5000000000"), std::string::npos) << r.out;
  WriteText(dir_ / "comp4" / "comp4_det_test_box.txt", "b 0.6 301 151 350 200\n");
  r = RunGraspkit(args);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (dir_ / "comp4" / "comp4_det_test_box.txt").string() +
                       ":line 1: image id 'b' is not in the ground truth\n");
}

TEST_F(EvalCli, JsonNamesEveryFigure) {
  std::vector<std::string> args = Args("fscore");
  args.push_back("--json");
  auto r = RunGraspkit(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"macro_f\": 0.9"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"best_confidence\": 0.7"), std::string::npos) << r.out;
}

TEST_F(EvalCli, PlotsArePerClassCurvesOrTheConfusionMatrix) {
  std::vector<std::string> args = Args("voc07");
  args.insert(args.end(), {"--plots", (dir_ / "plots").string()});
  auto r = RunGraspkit(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "plots" / "pr_cup.svg"));
  EXPECT_TRUE(fs::exists(dir_ / "plots" / "pr_box.png"));
  args = Args("fscore");
  args.insert(args.end(), {"--plots", (dir_ / "plots").string(), "--overwrite"});
  r = RunGraspkit(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "plots" / "confusion.png"));
  EXPECT_FALSE(fs::exists(dir_ / "plots" / "pr_cup.svg"));
}

TEST_F(EvalCli, ThreadCountDoesNotChangeTheResult) {
  std::vector<std::string> one = Args("coco"), many = Args("coco");
  one.insert(one.end(), {"--threads", "1", "--json"});
  many.insert(many.end(), {"--threads", "2", "--json"});
  auto a = RunGraspkit(one), b = RunGraspkit(many);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST_F(EvalCli, CocoPrintsTheSummaryAndStats) {
  auto r = RunGraspkit(Args("coco"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(" Average Precision  (AP) @[ IoU=0.50      | area=   all | maxDets=100 ] ="), std::string::npos);
  EXPECT_NE(r.out.find("stats: "), std::string::npos);
}

TEST_F(EvalCli, BadOptionsAndInputsFailWithMessages) {
  std::vector<std::string> args = Args("voc07");
  args.insert(args.end(), {"--iou", "1.5"});
  auto r = RunGraspkit(args);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: EvalOptions.iou = 1.5 is outside [0, 1]\n");
  r = RunGraspkit({"eval", "--gt", (dir_ / "gt").string(), "--det", "x", "--metric", "nope"});
  EXPECT_EQ(r.err, "graspkit: error: unknown metric 'nope' (coco, voc07, voc, dota, fscore, grasp, prediction, latency)\n");
  WriteVoc(dir_ / "det", "");
  r = RunGraspkit(Args("voc07"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (dir_ / "det").string() + ": no detections\n");
}

// DOTA: two square planes; one detection on the first, and the diamond inscribed in the
// second (polygon IoU 0.5: a miss for DOTA_devkit's strict > 0.5, a hit at 0.45).
TEST(EvalCliDota, Task1FilesAgainstLabelTxt) {
  TempDir dir;
  WriteText(dir / "gt" / "labelTxt" / "P1.txt",
            "imagesource:test\ngsd:0.5\n0 0 20 0 20 20 0 20 plane 0\n100 0 120 0 120 20 100 20 plane 0\n");
  WriteText(dir / "det" / "Task1_plane.txt", "P1 0.9 0 0 20 0 20 20 0 20\nP1 0.8 110 0 120 10 110 20 100 10\n");
  std::vector<std::string> args = {"eval", "--gt", (dir / "gt").string(), "--det", (dir / "det").string(),
                                   "--metric", "dota"};
  auto r = RunGraspkit(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("mAP: 0.5454545455"), std::string::npos) << r.out;  // recall 0.5 at precision 1
  args.insert(args.end(), {"--iou", "0.45"});
  r = RunGraspkit(args);
  EXPECT_NE(r.out.find("mAP: 1.0000000000"), std::string::npos) << r.out;
}

// Cornell rectangles: truth positives and negatives, predictions as Cornell files without
// scores (an image's first rectangle is its top-1). Image 0's prediction is the positive
// rectangle shifted by 4 px; image 1's is turned 90 degrees, onto a negative rectangle.
TEST(EvalCliGrasp, TopOneCornellPredictionsAgainstPositiveRectangles) {
  TempDir dir;
  for (const char* id : {"pcd0100", "pcd0101"}) {
    cv::imwrite((dir / "gt" / (std::string(id) + "r.png")).string(), cv::Mat(100, 100, CV_8UC3, cv::Scalar(0, 0, 0)));
    WriteText(dir / "gt" / (std::string(id) + "cpos.txt"), "30 40\n70 40\n70 60\n30 60\n");
    WriteText(dir / "gt" / (std::string(id) + "cneg.txt"), "40 30\n40 70\n60 70\n60 30\n");
  }
  WriteText(dir / "pred" / "pcd0100cpos.txt", "34 40\n74 40\n74 60\n34 60\n40 30\n40 70\n60 70\n60 30\n");
  WriteText(dir / "pred" / "pcd0101cpos.txt", "40 30\n40 70\n60 70\n60 30\n");
  std::vector<std::string> args = {"eval", "--gt", (dir / "gt").string(), "--det", (dir / "pred").string(),
                                   "--metric", "grasp", "--json"};
  auto r = RunGraspkit(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json figures = nlohmann::json::parse(r.out).at("result");
  EXPECT_EQ(figures.at("images"), 2);
  EXPECT_EQ(figures.at("successes"), 1);
  EXPECT_DOUBLE_EQ(figures.at("accuracy").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(figures.at("per_image")[0].at("best_iou").get<double>(), 36.0 / 44.0);  // 36x20 of 44x20
  EXPECT_FALSE(figures.at("per_image")[1].at("success").get<bool>());
  // A 90-degree gap passes when any angle is allowed; the IoU of crossed rectangles is 400 / 1200.
  args.insert(args.end(), {"--max-angle", "90"});
  r = RunGraspkit(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("result").at("successes"), 2);
}

// YOLO detections with a confidence column against YOLO truth (100 x 100 images).
TEST(EvalCliYolo, ConfidenceColumnIsTheScore) {
  TempDir dir;
  for (const char* side : {"gt", "det"}) {
    std::filesystem::create_directories(dir / side / "images");
    cv::imwrite((dir / side / "images" / "a.png").string(), cv::Mat(100, 100, CV_8UC3, cv::Scalar(0, 0, 0)));
  }
  // Truth: a cup [10, 30] x [10, 30]; detections: the cup (0.9) and a box on nothing (0.8).
  WriteText(dir / "gt" / "labels" / "a.txt", "0 0.2 0.2 0.2 0.2\n");
  WriteText(dir / "det" / "labels" / "a.txt", "0 0.2 0.2 0.2 0.2 0.9\n1 0.7 0.7 0.2 0.2 0.8\n");
  auto r = RunGraspkit({"eval", "--gt", (dir / "gt").string(), "--det", (dir / "det").string(), "--metric", "fscore",
                        "--classes", "cup", "box", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"overall\": {\n      \"name\": \"all\",\n      \"tp\": 1,\n      \"fp\": 1,"),
            std::string::npos)
      << r.out;
}

TEST(EvalCliPrediction, ErrorsFromSequenceFiles) {
  TempDir dir;
  WriteText(dir / "truth.csv", "sample,step,x,y,angle_deg\ns1,1,10,20,5\ns1,2,12,22,175\n");
  WriteText(dir / "pred.json", R"({"samples": [{"id": "s1", "steps": [{"x": 11, "y": 18, "angle_deg": 7},
                                                                      {"x": 16, "y": 22, "angle_deg": -3}]}]})");
  auto r = RunGraspkit({"eval", "--metric", "prediction", "--gt", (dir / "truth.csv").string(), "--det",
                        (dir / "pred.json").string(), "--cm-per-px", "0.1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"mean_dx_px\": 2.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"mean_dx_cm\": 0.25"), std::string::npos) << r.out;
}

TEST(EvalCliLatency, PrintsStagesAndTotal) {
  TempDir dir;
  WriteText(dir / "t.csv", "image,stage,milliseconds\na,detect,10\nb,detect,20\na,grasp,3\nb,grasp,5\n");
  auto r = RunGraspkit({"eval", "--metric", "latency", "--det", (dir / "t.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("all              total                 2    13.000    25.000    19.000    19.000    24.400"),
            std::string::npos)
      << r.out;
}

// pycocotools' loadRes takes a detection's area from its bbox whenever the first result has
// one, segmentations included. One 30 x 30 truth (900 px², small); a hit and a
// better-scored miss, both 30 x 30 polygons with 40 x 40 boxes (1,600 px², medium). By
// hand: AP = 0.5 (the miss ranks first); APs = 1 with the boxes' areas (the miss lies
// outside the small range and is ignored), 0.5 with the masks' (it counts).
TEST(EvalCliCoco, SegmentationAreaRangesUseTheBoxAreaAsPycocotools) {
  TempDir dir;
  WriteText(dir / "gt.json",
            R"({"images":[{"id":1,"file_name":"a.jpg","width":100,"height":100}],)"
            R"("categories":[{"id":1,"name":"cup"}],)"
            R"("annotations":[{"id":1,"image_id":1,"category_id":1,"iscrowd":0,"area":900,"bbox":[10,10,30,30],)"
            R"("segmentation":[[10,10,40,10,40,40,10,40]]}]})");
  WriteText(dir / "det.json",
            R"([{"image_id":1,"category_id":1,"score":0.95,"bbox":[60,60,40,40],"segmentation":[[60,60,90,60,90,90,60,90]]},)"
            R"({"image_id":1,"category_id":1,"score":0.9,"bbox":[10,10,40,40],"segmentation":[[10,10,40,10,40,40,10,40]]}])");
  const auto stats = [&](const std::string& area) {
    const auto r = RunGraspkit({"eval", "--gt", (dir / "gt.json").string(), "--det", (dir / "det.json").string(),
                                "--metric", "coco", "--iou-type", "segm", "--det-area", area, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["result"]["stats"];
  };
  const auto pycocotools = stats("pycocotools"), shape = stats("shape");
  EXPECT_NEAR(pycocotools["AP"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(pycocotools["APs"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(pycocotools["APm"].get<double>(), -1.0, 1e-12);
  EXPECT_NEAR(shape["AP"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(shape["APs"].get<double>(), 0.5, 1e-12);
}

// Detections exported as a whole COCO dataset (images, annotations with score,
// categories): read as such, automatically, for every metric, with the figures of the
// same detections as a results list.
TEST(EvalCliCoco, DetectionsAsACocoDatasetWithScores) {
  TempDir dir;
  const std::string images = R"("images":[{"id":1,"file_name":"a.jpg","width":100,"height":100}],)"
                             R"("categories":[{"id":1,"name":"cup"}],)";
  WriteText(dir / "gt.json", "{" + images +
                                 R"("annotations":[{"id":1,"image_id":1,"category_id":1,"iscrowd":0,"area":900,)"
                                 R"("bbox":[10,10,30,30]},{"id":2,"image_id":1,"category_id":1,"iscrowd":0,)"
                                 R"("area":400,"bbox":[60,60,20,20]}]})");
  WriteText(dir / "results.json", R"([{"image_id":1,"category_id":1,"score":0.9,"bbox":[11,10,30,30]},)"
                                  R"({"image_id":1,"category_id":1,"score":0.8,"bbox":[50,50,20,20]}])");
  WriteText(dir / "dataset.json", "{" + images +
                                      R"("annotations":[{"id":1,"image_id":1,"category_id":1,"score":0.9,)"
                                      R"("bbox":[11,10,30,30],"area":900,"iscrowd":0},{"id":2,"image_id":1,)"
                                      R"("category_id":1,"score":0.8,"bbox":[50,50,20,20],"area":400,"iscrowd":0}]})");
  for (const char* metric : {"coco", "voc"}) {
    const auto figures = [&](const std::string& det) {
      const auto r = RunGraspkit({"eval", "--gt", (dir / "gt.json").string(), "--det", (dir / det).string(),
                                  "--metric", metric, "--json"});
      EXPECT_EQ(r.exit_code, 0) << metric << " " << det << ": " << r.err;
      return nlohmann::json::parse(r.out.empty() ? "{}" : r.out)["result"];
    };
    const auto list = figures("results.json"), dataset = figures("dataset.json");
    if (std::string(metric) == "coco") {
      EXPECT_EQ(dataset["stats_array"], list["stats_array"]);
      // One hit of two truths, ranked first: precision 1 up to recall 0.5, 51 of the 101 points.
      EXPECT_NEAR(list["stats"]["AP50"].get<double>(), 51.0 / 101, 1e-12);
    } else {
      EXPECT_EQ(dataset["mAP"], list["mAP"]);
    }
  }
}

// A truth mask whose RLE size is not its image's: evaluated at its own size as pycocotools
// does (maskApi's rleIou gives -1 between masks of different sizes: never a match), so the
// detection that covers it in the image's frame is a false positive and the truth a miss.
TEST(EvalCliCoco, TruthMaskOfAnotherSizeNeverMatchesAsInPycocotools) {
  TempDir dir;
  WriteText(dir / "gt.json",
            R"({"images":[{"id":1,"file_name":"a.jpg","width":20,"height":20}],"categories":[{"id":1,"name":"cup"}],)"
            R"("annotations":[{"id":1,"image_id":1,"category_id":1,"iscrowd":0,"area":100,"bbox":[0,0,10,10],)"
            R"("segmentation":{"size":[10,10],"counts":[0,100]}},)"
            R"({"id":2,"image_id":1,"category_id":1,"iscrowd":0,"area":16,"bbox":[12,12,4,4],)"
            R"("segmentation":[[12,12,16,12,16,16,12,16]]}]})");
  WriteText(dir / "det.json", R"([{"image_id":1,"category_id":1,"score":0.9,"segmentation":[[0,0,10,0,10,10,0,10]]},)"
                              R"({"image_id":1,"category_id":1,"score":0.8,"segmentation":[[12,12,16,12,16,16,12,16]]}])");
  const auto r = RunGraspkit({"eval", "--gt", (dir / "gt.json").string(), "--det", (dir / "det.json").string(),
                              "--metric", "coco", "--iou-type", "segm", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = nlohmann::json::parse(r.out);
  // Ranked: the 10 x 10 detection (unmatched: the truth is 10 x 10 pixels of a 10 x 10
  // mask, IoU -1), then the 4 x 4 hit: precision 1/2 at recall 1/2, so 51 points of 0.5.
  EXPECT_NEAR(out["result"]["stats"]["AP50"].get<double>(), 51 * 0.5 / 101, 1e-12) << r.out;
  EXPECT_EQ(out["counts"]["RLE masks whose size differs from their image's (kept at their own size: IoU -1 against "
                          "masks of another size, as pycocotools)"],
            1);
}

// Twenty detections of equal score, the second of them the only hit. Taken in input
// order it ranks second: all-point AP 1/2. numpy's quicksort (py-faster-rcnn's
// np.argsort(-confidence)) puts index 1 at rank 17 of 20 equal values: AP 1/18.
TEST(EvalCliTies, NumpyOrderOfEqualScoresAsPyFasterRcnn) {
  TempDir dir;
  WriteVoc(dir / "gt", VocObject("cup", false, "", 1, 1, 100, 100));
  std::string lines;
  for (int k = 0; k < 20; ++k) {
    const int x = k == 1 ? 1 : 150 + 10 * k;
    lines += "a 0.5 " + std::to_string(x) + " 1 " + std::to_string(x + (k == 1 ? 99 : 5)) + " " + (k == 1 ? "100" : "5") + "\n";
  }
  WriteText(dir / "det" / "cup.txt", lines);
  const auto map = [&](const std::string& ties) {
    const auto r = RunGraspkit({"eval", "--gt", (dir / "gt").string(), "--det", (dir / "det").string(), "--metric",
                                "voc", "--ties", ties, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["result"]["mAP"].get<double>();
  };
  EXPECT_NEAR(map("stable"), 1.0 / 2, 1e-12);
  EXPECT_NEAR(map("numpy"), 1.0 / 18, 1e-12);
}

// Custom area ranges. Truths of 900 px² (hit at IoU 0.9355) and 400 px² (missed; a false
// detection of 400 px² nearby). By hand: mid (500-1000) holds the hit: AP = AR100 = 0.9 (9
// of the 10 IoU thresholds); tiny (0-500) holds the miss and the false detection: 0. COCO's
// own three ranges given as custom ones give the twelve stats' ranged figures.
TEST(EvalCliCoco, CustomAreaRangesAreEvaluatedAsCocoEvaluatesItsOwn) {
  TempDir dir;
  WriteText(dir / "gt.json",
            R"({"images":[{"id":1,"file_name":"a.jpg","width":100,"height":100}],"categories":[{"id":1,"name":"cup"}],)"
            R"("annotations":[{"id":1,"image_id":1,"category_id":1,"iscrowd":0,"area":900,"bbox":[10,10,30,30]},)"
            R"({"id":2,"image_id":1,"category_id":1,"iscrowd":0,"area":400,"bbox":[60,60,20,20]}]})");
  WriteText(dir / "det.json", R"([{"image_id":1,"category_id":1,"score":0.9,"bbox":[11,10,30,30]},)"
                              R"({"image_id":1,"category_id":1,"score":0.8,"bbox":[40,75,20,20]}])");
  const auto eval = [&](const std::string& ranges) {
    const auto r = RunGraspkit({"eval", "--gt", (dir / "gt.json").string(), "--det", (dir / "det.json").string(),
                                "--metric", "coco", "--area-ranges", ranges, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["result"];
  };
  const auto custom = eval("tiny:0:500,mid:500:1000");
  ASSERT_EQ(custom["area_ranges"].size(), 2u);
  EXPECT_EQ(custom["area_ranges"][0]["name"], "tiny");
  EXPECT_NEAR(custom["area_ranges"][0]["AP"].get<double>(), 0, 1e-12);
  EXPECT_NEAR(custom["area_ranges"][1]["AP"].get<double>(), 0.9, 1e-12);
  EXPECT_NEAR(custom["area_ranges"][1]["AR100"].get<double>(), 0.9, 1e-12);
  const auto standard = eval("s:0:1024,m:1024:9216,l:9216:inf");
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(standard["area_ranges"][k]["AP"], standard["stats_array"][3 + k]);
    EXPECT_EQ(standard["area_ranges"][k]["AR100"], standard["stats_array"][9 + k]);
  }
  // Per image at IoU 0.5: the hit, the false one, the missed truth; at 0.95 the hit is
  // not one (IoU 0.9355).
  for (const auto& [iou, tp, fp] : {std::tuple{"0.5", 1, 1}, std::tuple{"0.95", 0, 2}}) {
    const auto r = RunGraspkit({"eval", "--gt", (dir / "gt.json").string(), "--det", (dir / "det.json").string(),
                                "--metric", "coco", "--per-image", iou, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto row = nlohmann::json::parse(r.out)["result"]["per_image"]["images"][0];
    EXPECT_EQ(row["image"], "a.jpg");
    EXPECT_EQ(row["true_positives"], tp) << iou;
    EXPECT_EQ(row["false_positives"], fp) << iou;
    EXPECT_EQ(row["missed"], 2 - tp) << iou;
  }
  const auto bad = RunGraspkit({"eval", "--gt", (dir / "gt.json").string(), "--det", (dir / "det.json").string(),
                                "--metric", "coco", "--area-ranges", "tiny:500:0"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--area-ranges: 'tiny:500:0': needs 0 <= min <= max"), std::string::npos) << bad.err;
}

// COCO keypoints (pycocotools' iouType 'keypoints'), two keypoints, sigmas 0.1. By hand:
// the detection is off by (6, 0) and (0, 8) px on a truth of area 2000, so OKS =
// (exp(-36 / 0.04 / 2000 / 2) + exp(-64 / 0.04 / 2000 / 2)) / 2 = 0.7344: a match at the
// thresholds 0.50 .. 0.70, five of ten. AP = AR = 0.5, AP50 = AR50 = 1, AP75 = AR75 = 0;
// the truth is medium (APm = ARm = 0.5, large -1). A second truth without labelled
// keypoints (num_keypoints 0) is ignored, not missed.
TEST(EvalCliCoco, KeypointsOksAsPycocotools) {
  TempDir dir;
  WriteText(dir / "gt.json",
            R"({"images":[{"id":1,"file_name":"a.jpg","width":100,"height":100}],)"
            R"("categories":[{"id":1,"name":"person","keypoints":["a","b"]}],)"
            R"("annotations":[{"id":1,"image_id":1,"category_id":1,"iscrowd":0,"area":2000,"bbox":[10,10,40,50],)"
            R"("num_keypoints":2,"keypoints":[10,10,2,20,20,2]},)"
            R"({"id":2,"image_id":1,"category_id":1,"iscrowd":0,"area":500,"bbox":[60,60,20,25],)"
            R"("num_keypoints":0,"keypoints":[0,0,0,0,0,0]}]})");
  WriteText(dir / "det.json", R"([{"image_id":1,"category_id":1,"score":0.9,"keypoints":[16,10,1,20,28,1]}])");
  const auto r = RunGraspkit({"eval", "--gt", (dir / "gt.json").string(), "--det", (dir / "det.json").string(),
                              "--metric", "coco", "--iou-type", "keypoints", "--kpt-sigmas", "0.1,0.1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stats = nlohmann::json::parse(r.out)["result"]["stats_array"].get<std::vector<double>>();
  const std::vector<double> expected = {0.5, 1, 0, 0.5, -1, 0.5, 1, 0, 0.5, -1};
  ASSERT_EQ(stats.size(), expected.size()) << r.out;
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(stats[i], expected[i], 1e-12) << "stat " << i;
  const auto wrong = RunGraspkit({"eval", "--gt", (dir / "gt.json").string(), "--det", (dir / "det.json").string(),
                                  "--metric", "coco", "--iou-type", "keypoints"});
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("has 2 keypoints but there are 17 sigmas"), std::string::npos) << wrong.err;
}

}  // namespace
}  // namespace graspkit
