// SPDX-License-Identifier: MIT
// A detection network ready to run: the ONNX file read, repaired and, for YOLOv8-family
// decodes OpenCV 4.6 cannot import, cut at its raw head (infer/onnx_graph.h); imported by
// OpenCV DNN from memory; its family recognised from one forward pass
// (infer/yolo_decode.h); its class names and input size found.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/dnn.hpp>

#include "core/error.h"
#include "core/report.h"
#include "infer/letterbox.h"
#include "infer/yolact.h"
#include "infer/yolo_decode.h"

namespace graspkit::infer {

struct ModelOptions {
  std::filesystem::path model;            // .onnx, or any file cv::dnn::readNet reads (Caffe, TensorFlow, ...)
  std::filesystem::path config;           // readNet's second file (.prototxt, .pbtxt); not for ONNX
  Head head = Head::kAuto;
  int width = 0, height = 0;              // --imgsz; 0 = the export's (must equal it when given)
  std::vector<std::string> class_names;   // --classes; empty = the model's metadata or class0..
  std::optional<Resize> resize;           // default: the family's (letterbox; YOLACT stretch)
  std::optional<std::array<float, 3>> mean, std;  // network channel order; default: the family's (0 / 255)

  Status Validate() const;
};

// What graspkit found in the file and did to it (`infer --check`, the report).
struct ModelFacts {
  std::string producer;
  int64_t opset = 0;
  size_t nodes = 0;
  std::string input_name;
  std::vector<int64_t> input_shape;
  std::vector<std::string> output_texts;  // "output0 [1, 84, 8400]"
  std::string import_as_is;               // OpenCV on the file unchanged: "runs", or where it fails
  int identities_folded = 0;
  std::vector<std::string> cut_at;        // raw head tensors the graph was cut at; empty = not cut
  std::string head;                       // the recognised family
  std::string class_source;               // where the class names came from
};

class Model {
 public:
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;
  ~Model();
  // Fails with the file named on an unreadable or corrupt ONNX file, an input size that
  // is not the export's, outputs of no known family, a class list of the wrong length.
  static Result<Model> Open(const ModelOptions& options, Report& report);

  // Forward pass on `blob` (1 x 3 x H x W); `outputs` receives copies the caller owns.
  // Thread-safe: each call takes a free copy of the network (see SetStreams) or waits.
  void Forward(const cv::Mat& blob, std::vector<cv::Mat>& outputs);
  // Keeps `streams` (>= 1) copies of the network, so that as many forward passes can run
  // at once (each on fewer of OpenCV's threads). Fails if OpenCV cannot import a copy.
  Status SetStreams(int streams);
  int streams() const;

  const InputSpec& input() const { return input_; }
  const HeadLayout& layout() const { return layout_; }
  const std::vector<float>& yolact_priors() const { return priors_; }  // YOLACT only
  const std::vector<std::string>& class_names() const { return class_names_; }
  const ModelFacts& facts() const { return facts_; }
  // The graph as OpenCV imported it (repaired and cut): what `infer --check --export-cut`
  // writes for other OpenCV-based runners.
  const std::string& prepared_onnx() const { return prepared_onnx_; }

 private:
  Model();
  std::unique_ptr<struct NetPool> nets_;
  std::vector<std::string> output_names_;
  InputSpec input_;
  HeadLayout layout_;
  std::vector<std::string> class_names_;
  ModelFacts facts_;
  std::string prepared_onnx_;
  std::vector<float> priors_;
  std::map<std::string, std::string> metadata_;
  std::function<Result<cv::dnn::Net>()> import_copy_;  // another copy of the network, for SetStreams

  Status ImportOnnx(const ModelOptions& options);
  Status ImportWithReadNet(const ModelOptions& options);
  // One warm-up forward pass; the family, the input defaults and the class names.
  Status Recognize(const ModelOptions& options, Report& report);
};

// ModelFacts as text lines ("producer: pytorch 1.13.0", ...).
std::string FactsText(const ModelFacts& facts);

}  // namespace graspkit::infer
