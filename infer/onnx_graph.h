// SPDX-License-Identifier: MIT
// An ONNX model as a graph graspkit can read and repair before OpenCV 4.6 imports it
// (libonnx's protobuf classes stay inside this file pair).
//
// Repairs, each measured on this machine (docs/infer.md):
//  - Identity nodes of initializers (torch's de-duplicated weights) are folded into copies
//    of the initializer: OpenCV 4.6 cannot import them.
//  - The YOLOv8 / YOLO11 decode step (anchor points, DFL, strides: the ops 4.6 fails on) is
//    cut off: the graph's outputs become the raw per-level head tensors, found by
//    structure (the Concat joining each level's box and class convolutions, the extra
//    convolutions of OBB angles or mask coefficients, the prototypes), and graspkit
//    decodes them in C++ (infer/yolo_decode.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

namespace onnx {
class ModelProto;
}

namespace graspkit::infer {

struct TensorInfo {
  std::string name;
  std::vector<int64_t> shape;  // -1 for a dimension the file leaves open or symbolic
};
std::string ShapeText(const std::vector<int64_t>& shape);  // "[1, 84, 8400]"

// Where the decode step of a YOLOv8-family head starts: the raw tensors, per level in
// stride order (finest first).
struct RawHeadCut {
  std::vector<std::string> levels;  // [1, 4*reg_max + nc, H, W]: box bins then class logits
  std::vector<std::string> extras;  // [1, ne, H, W]: OBB angle logits (ne 1) or mask coefficients (32); may be empty
  std::string prototypes;           // segmentation prototypes [1, 32, H/4, W/4]; empty otherwise
  int box_channels = 0;             // 4 * reg_max (64 for reg_max 16)
  int classes = 0;
  int extra_channels = 0;
};

class OnnxGraph {
 public:
  // Fails with the file named on a missing, empty, truncated or non-ONNX file.
  static Result<OnnxGraph> Load(const std::filesystem::path& path);
  static Result<OnnxGraph> Parse(const std::string& bytes, const std::string& path);
  OnnxGraph(OnnxGraph&&) noexcept;
  OnnxGraph& operator=(OnnxGraph&&) noexcept;
  ~OnnxGraph();

  std::vector<TensorInfo> Inputs() const;  // graph inputs that are not initializers
  std::vector<TensorInfo> Outputs() const;
  int64_t Opset() const;  // of the default domain; 0 when unstated
  std::string Producer() const;  // "pytorch 1.13.0"
  size_t NodeCount() const;
  std::map<std::string, std::string> Metadata() const;  // metadata_props (Ultralytics: names, imgsz, task, stride)

  // Folds Identity nodes whose input is an initializer; returns how many.
  int FoldIdentityInitializers();
  // The raw head of a YOLOv8-family decode, when the graph has one.
  std::optional<RawHeadCut> FindRawHead() const;
  // Makes `outputs` the graph's outputs (each with a shape in its value info, as OpenCV's
  // importer requires) and drops every node and initializer they do not need.
  Status CutAt(const std::vector<std::string>& outputs);

  // Declares `batch` as the first dimension of every graph input. OpenCV 4.6 fixes the
  // batch of some layers (an LSTM's internal reshape) from the declared input shapes at
  // import, so a graph exported for one sample runs many per forward pass only when its
  // inputs say so (and its reshapes use -1 for the batch). Fails on an input without a shape.
  Status SetBatch(int64_t batch);

  std::string Serialize() const;

 private:
  explicit OnnxGraph(std::unique_ptr<onnx::ModelProto> model);
  std::unique_ptr<onnx::ModelProto> model_;
};

}  // namespace graspkit::infer
