// SPDX-License-Identifier: MIT
// The ONNX graph reader on damaged files: truncated anywhere or with bytes changed, it
// refuses with a message or reads a graph it can inspect and cut, and never crashes.
#include <random>

#include <gtest/gtest.h>

#include "infer/onnx_graph.h"
#include "tests/kit/test_kit.h"

namespace graspkit::infer {
namespace {

std::string ModelBytes() { return testing::ReadText(testing::SourceDir() / "tests/infer/models/yolov8-seg.onnx"); }

// Everything Model::Open does with a graph before OpenCV sees it.
void Inspect(OnnxGraph& graph) {
  (void)graph.Inputs();
  (void)graph.Outputs();
  (void)graph.Metadata();
  graph.FoldIdentityInitializers();
  if (const auto cut = graph.FindRawHead()) {
    std::vector<std::string> outputs = cut->levels;
    outputs.insert(outputs.end(), cut->extras.begin(), cut->extras.end());
    (void)graph.CutAt(outputs);
  }
  (void)graph.Serialize();
}

TEST(OnnxGraph, FindsTheSegmentationHeadOfAStockExport) {
  auto graph = OnnxGraph::Parse(ModelBytes(), "seg.onnx");
  ASSERT_TRUE(graph) << graph.error().ToString();
  const auto cut = graph->FindRawHead();
  ASSERT_TRUE(cut);
  EXPECT_EQ(cut->levels.size(), 3u);
  EXPECT_EQ(cut->extras.size(), 3u);
  EXPECT_EQ(cut->box_channels, 64);
  EXPECT_EQ(cut->classes, 2);
  EXPECT_EQ(cut->extra_channels, 32);
  EXPECT_EQ(cut->prototypes, "output1");
}

TEST(OnnxGraph, TruncatedAnywhereIsRefusedOrReadSafely) {
  const std::string bytes = ModelBytes();
  int refused = 0;
  for (size_t k = 1; k <= 64; ++k) {
    auto graph = OnnxGraph::Parse(bytes.substr(0, bytes.size() * k / 65), "cut.onnx");
    if (!graph) {
      ++refused;
      EXPECT_NE(graph.error().message.find("ONNX"), std::string::npos) << graph.error().message;
      continue;
    }
    Inspect(*graph);
  }
  EXPECT_GT(refused, 32);
}

TEST(OnnxGraph, ChangedBytesAreRefusedOrReadSafely) {
  const std::string bytes = ModelBytes();
  std::mt19937 random(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::string damaged = bytes;
    for (int k = 0; k < 8; ++k) damaged[random() % damaged.size()] = static_cast<char>(random());
    auto graph = OnnxGraph::Parse(damaged, "damaged.onnx");
    if (graph) Inspect(*graph);
  }
}

TEST(OnnxGraph, CutAtATensorNoNodeMakesIsRefused) {
  auto graph = OnnxGraph::Parse(ModelBytes(), "seg.onnx");
  ASSERT_TRUE(graph);
  const auto status = graph->CutAt({"no_such_tensor"});
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().message, "cannot cut the graph at 'no_such_tensor': no node makes that tensor");
}

}  // namespace
}  // namespace graspkit::infer
