// SPDX-License-Identifier: MIT
// ONNX models as `graspkit infer` and `graspkit predict` read them before OpenCV imports
// the result (infer/onnx_graph.h): the protobuf parse, the facts graspkit reports, the
// Identity folding, the search for a YOLOv8-family head, the cut there, the batch and the
// serialization. OpenCV's importer itself is not part of the target (docs/reliability.md).
// Choice bit 0: declare a batch of 4.
#include "fuzz/fuzz_input.h"
#include "infer/onnx_graph.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspkit::infer;
  const auto in = graspkit::fuzz::Split(data, size);
  auto graph = OnnxGraph::Parse(in.bytes, "model.onnx");
  if (!graph) return 0;
  for (const TensorInfo& t : graph->Inputs()) (void)ShapeText(t.shape);
  for (const TensorInfo& t : graph->Outputs()) (void)ShapeText(t.shape);
  (void)graph->Opset();
  (void)graph->Producer();
  (void)graph->NodeCount();
  (void)graph->Metadata();
  graph->FoldIdentityInitializers();
  if (const auto cut = graph->FindRawHead()) {
    std::vector<std::string> outputs = cut->levels;
    outputs.insert(outputs.end(), cut->extras.begin(), cut->extras.end());
    if (!cut->prototypes.empty()) outputs.push_back(cut->prototypes);
    (void)graph->CutAt(outputs);
  }
  if (in.choice & 1) (void)graph->SetBatch(4);
  (void)graph->Serialize();
  return 0;
}
