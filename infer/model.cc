// SPDX-License-Identifier: MIT
#include "infer/model.h"

#include <condition_variable>
#include <mutex>
#include <regex>

#include <fmt/format.h>
#include <opencv2/core/utils/logger.hpp>

#include "core/files.h"
#include "infer/onnx_graph.h"

namespace graspkit::infer {
namespace {

// Ultralytics writes its class names as a Python dict: {0: 'person', 1: "o'clock"}.
std::vector<std::string> NamesFromMetadata(const std::string& text) {
  std::vector<std::pair<int, std::string>> found;
  static const std::regex entry(R"((\d+)\s*:\s*(?:'([^']*)'|\"([^\"]*)\"))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) {
    found.emplace_back(std::stoi((*it)[1]), (*it)[2].matched ? (*it)[2].str() : (*it)[3].str());
  }
  std::vector<std::string> names(found.size());
  for (const auto& [index, name] : found) {
    if (index < 0 || static_cast<size_t>(index) >= names.size()) return {};
    names[static_cast<size_t>(index)] = name;
  }
  return names;
}

// Silences OpenCV's own error log while it tries an import, restores it after.
class QuietOpenCv {
 public:
  QuietOpenCv() : level_(cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT)) {}
  ~QuietOpenCv() { cv::utils::logging::setLogLevel(level_); }

 private:
  cv::utils::logging::LogLevel level_;
};

// OpenCV's message without its source locations: "Node [Add@ai.onnx]:(onnx_node!/model.22/Add)
// parse error: (-215:Assertion failed) blob_0.size == blob_1.size in function 'parseBias'".
std::string OpenCvMessage(const std::string& what) {
  std::string m = what;
  const size_t node = m.find("Node [");
  if (node != std::string::npos) m = m.substr(node);
  static const std::regex location(R"(OpenCV\([0-9.]+\) [^ ]+:[0-9]+: error: )");
  m = std::regex_replace(m, location, "");
  for (char& c : m) {
    if (c == '\n') c = ' ';
  }
  while (!m.empty() && (m.back() == ' ' || m.back() == '>')) m.pop_back();
  return m;
}

Result<cv::dnn::Net> Import(const std::string& bytes, const std::string& path) {
  try {
    QuietOpenCv quiet;
    cv::dnn::Net net = cv::dnn::readNetFromONNX(bytes.data(), bytes.size());
    if (net.empty()) return Fail("OpenCV DNN imported an empty network", path);
    return net;
  } catch (const cv::Exception& e) {
    return Fail("OpenCV DNN cannot import the model: " + OpenCvMessage(e.what()), path);
  }
}

}  // namespace

// Copies of the network, each with the buffers its outputs land in; a call to Forward
// takes a free one.
struct NetPool {
  struct Copy {
    cv::dnn::Net net;
    std::vector<cv::Mat> outputs;
  };
  std::vector<std::unique_ptr<Copy>> copies;
  std::vector<Copy*> free;
  std::mutex mutex;
  std::condition_variable freed;

  void Add(cv::dnn::Net net) {
    net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    copies.push_back(std::make_unique<Copy>(Copy{std::move(net), {}}));
    free.push_back(copies.back().get());
  }
  Copy* Take() {
    std::unique_lock lock(mutex);
    freed.wait(lock, [&] { return !free.empty(); });
    Copy* c = free.back();
    free.pop_back();
    return c;
  }
  void Give(Copy* c) {
    {
      std::lock_guard lock(mutex);
      free.push_back(c);
    }
    freed.notify_one();
  }
};

Model::Model() : nets_(std::make_unique<NetPool>()) {}
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;
Model::~Model() = default;

Status Model::SetStreams(int streams) {
  if (streams < 1) return Fail(fmt::format("streams: {} must be >= 1", streams));
  while (static_cast<int>(nets_->copies.size()) < streams) {
    auto net = import_copy_();
    if (!net) return Fail(net.error());
    nets_->Add(std::move(*net));
  }
  return {};
}

int Model::streams() const { return static_cast<int>(nets_->copies.size()); }

Status ModelOptions::Validate() const {
  if (model.empty()) return Fail("ModelOptions.model: no model file given");
  if (width < 0 || height < 0) return Fail(fmt::format("ModelOptions.imgsz: {}x{} must be positive", width, height));
  if ((width == 0) != (height == 0)) return Fail("ModelOptions.imgsz: give both width and height or neither");
  if (std) {
    for (float s : *std) {
      if (!(s > 0)) return Fail(fmt::format("ModelOptions.std: {} must be > 0", s));
    }
  }
  return {};
}

namespace {

// "runs" when one forward pass at width x height goes through, else where it fails.
std::string ForwardVerdict(cv::dnn::Net& net, int width, int height) {
  try {
    QuietOpenCv quiet;
    const int sizes[] = {1, 3, height, width};
    net.setInput(cv::Mat(4, sizes, CV_32F, cv::Scalar(0.5)));
    std::vector<cv::Mat> outputs;
    net.forward(outputs, net.getUnconnectedOutLayersNames());
  } catch (const cv::Exception& e) {
    return "imports, but its forward pass fails: " + OpenCvMessage(e.what());
  }
  return "runs";
}

}  // namespace

Result<Model> Model::Open(const ModelOptions& options, Report& report) {
  if (auto valid = options.Validate(); !valid) return Fail(valid.error());
  Model model;
  const bool onnx = LowerExtension(options.model) == ".onnx";
  GRASPKIT_RETURN_IF_ERROR(onnx ? model.ImportOnnx(options) : model.ImportWithReadNet(options));
  GRASPKIT_RETURN_IF_ERROR(model.Recognize(options, report));
  return model;
}

Status Model::ImportOnnx(const ModelOptions& options) {
  const std::string path = options.model.string();
  auto graph = OnnxGraph::Load(options.model);
  if (!graph) return Fail(graph.error());
  metadata_ = graph->Metadata();
  ModelFacts& facts = facts_;
  facts.producer = graph->Producer();
  facts.opset = graph->Opset();
  facts.nodes = graph->NodeCount();
  for (const TensorInfo& out : graph->Outputs()) facts.output_texts.push_back(out.name + " " + ShapeText(out.shape));
  const std::vector<TensorInfo> inputs = graph->Inputs();
  if (inputs.size() != 1) {
    return Fail(fmt::format("the model has {} inputs; graspkit runs single-image networks with one", inputs.size()), path);
  }
  facts.input_name = inputs[0].name;
  facts.input_shape = inputs[0].shape;
  const std::vector<int64_t>& shape = inputs[0].shape;
  if (shape.size() != 4 || (shape[1] != 3 && shape[1] != -1)) {
    return Fail(fmt::format("the model's input {} is {}, not an image batch [1, 3, H, W]", inputs[0].name,
                            ShapeText(shape)), path);
  }
  const int export_h = static_cast<int>(shape[2]), export_w = static_cast<int>(shape[3]);
  if (export_h <= 0 || export_w <= 0) {
    if (options.width == 0) {
      return Fail(fmt::format("the model's input {} has no fixed size ({}); give --imgsz (OpenCV DNN needs a "
                              "fixed-size export)", inputs[0].name, ShapeText(shape)), path);
    }
  } else if (options.width && (options.width != export_w || options.height != export_h)) {
    return Fail(fmt::format("--imgsz {}x{} is not the export's input size {}x{} (W x H); a network exported at a "
                            "fixed size runs only at that size", options.width, options.height, export_w, export_h), path);
  }
  input_.width = options.width ? options.width : export_w;
  input_.height = options.height ? options.height : export_h;

  facts.identities_folded = graph->FoldIdentityInitializers();
  prepared_onnx_ = graph->Serialize();
  auto net = Import(prepared_onnx_, path);
  facts.import_as_is = net ? ForwardVerdict(*net, input_.width, input_.height) : net.error().message;
  if (const auto cut = graph->FindRawHead()) {
    std::vector<std::string> outputs = cut->levels;
    outputs.insert(outputs.end(), cut->extras.begin(), cut->extras.end());
    if (!cut->prototypes.empty()) outputs.push_back(cut->prototypes);
    if (auto status = graph->CutAt(outputs); !status) return Fail(status.error().message, path);
    facts.cut_at = outputs;
    prepared_onnx_ = graph->Serialize();
    net = Import(prepared_onnx_, path);
  }
  // Without a cut, the network imported to judge the file as it is is the one that runs.
  if (!net) return Fail(net.error());
  for (const auto& name : net->getUnconnectedOutLayersNames()) output_names_.push_back(name);
  nets_->Add(std::move(*net));

  import_copy_ = [bytes = prepared_onnx_, path]() { return Import(bytes, path); };
  return {};
}

// Caffe (.caffemodel + --config .prototxt), TensorFlow (.pb + --config .pbtxt) and the
// other files cv::dnn::readNet knows: no graph to read or repair here, and no input shape:
// --imgsz gives it.
Status Model::ImportWithReadNet(const ModelOptions& options) {
  const std::string path = options.model.string(), config = options.config.string();
  if (options.width == 0) {
    return Fail("a model that is not ONNX carries no input size graspkit can read: give --imgsz", path);
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(options.model, ec)) return Fail("no such model file", path);
  const auto read = [path, config]() -> Result<cv::dnn::Net> {
    try {
      QuietOpenCv quiet;
      cv::dnn::Net net = cv::dnn::readNet(path, config);
      if (net.empty()) return Fail("OpenCV DNN read an empty network", path);
      return net;
    } catch (const cv::Exception& e) {
      return Fail("OpenCV DNN cannot read the model: " + OpenCvMessage(e.what()), path);
    }
  };
  GRASPKIT_TRY(cv::dnn::Net net, read());
  facts_.producer = "cv::dnn::readNet (" + LowerExtension(options.model) + (config.empty() ? "" : " + " + config) + ")";
  facts_.import_as_is = "read by cv::dnn::readNet as it is (graspkit repairs only ONNX graphs)";
  input_.width = options.width;
  input_.height = options.height;
  for (const auto& name : net.getUnconnectedOutLayersNames()) output_names_.push_back(name);
  nets_->Add(std::move(net));
  import_copy_ = read;
  return {};
}

Status Model::Recognize(const ModelOptions& options, Report& report) {
  const std::string path = options.model.string();
  input_.resize = options.resize.value_or(Resize::kLetterbox);
  if (options.mean) input_.mean = *options.mean;
  if (options.std) input_.std = *options.std;
  // One forward pass on a grey image: the output shapes tell the family, and it warms up.
  cv::Mat blob, scratch;
  MakeBlob(cv::Mat(input_.height, input_.width, CV_8UC3, cv::Scalar::all(114)), input_, blob, scratch);
  std::vector<cv::Mat> outputs;
  try {
    QuietOpenCv quiet;
    Forward(blob, outputs);
  } catch (const cv::Exception& e) {
    return Fail(fmt::format("OpenCV DNN imports the model but its forward pass fails at {}x{}: {}", input_.width,
                            input_.height, OpenCvMessage(e.what())), path);
  }
  report.Count("warm-up forward passes (not timed)");
  const auto& metadata = metadata_;
  const auto task = metadata.find("task");
  const int hint = static_cast<int>(options.class_names.size());
  auto layout = RecognizeHead(outputs, output_names_, options.head, hint, task == metadata.end() ? "" : task->second);
  if (!layout) return Fail(layout.error().message, path);
  layout_ = std::move(*layout);
  facts_.head = layout_.description;
  if (layout_.head == Head::kSsd) {
    // As OpenCV's SSD and Faster R-CNN samples feed them: stretched, RGB, raw pixel values.
    if (!options.resize) input_.resize = Resize::kStretch;
    if (!options.std) input_.std = {1.f, 1.f, 1.f};
  }
  if (layout_.head == Head::kYolact) {
    // YOLACT's FastBaseTransform: stretched (no letterbox) in float, its ImageNet
    // statistics (given in BGR there; RGB here, the network's order).
    if (input_.width != input_.height) {
      return Fail(fmt::format("YOLACT runs square inputs; this one is {}x{}", input_.width, input_.height),
                  path);
    }
    if (!options.resize) input_.resize = Resize::kStretch, input_.float_resize = true;
    if (!options.mean) input_.mean = {123.68f, 116.78f, 103.94f};
    if (!options.std) input_.std = {58.40f, 57.12f, 57.38f};
    priors_ = YolactPriors(input_.width);
    const int priors = outputs[static_cast<size_t>(layout_.loc)].size[1];
    if (priors_.size() != 4 * static_cast<size_t>(priors)) {
      return Fail(fmt::format("YOLACT outputs {} priors, but yolact_base_config's priors at {}x{} are {}", priors,
                              input_.width, input_.height, priors_.size() / 4), path);
    }
  }

  const int nc = layout_.classes;
  const auto names = metadata.find("names");
  if (!options.class_names.empty()) {
    if (static_cast<int>(options.class_names.size()) != nc) {
      return Fail(fmt::format("--classes lists {} names but the model has {} classes", options.class_names.size(), nc),
                  path);
    }
    class_names_ = options.class_names;
    facts_.class_source = "--classes";
  } else if (auto from_metadata = names == metadata.end() ? std::vector<std::string>() : NamesFromMetadata(names->second);
             static_cast<int>(from_metadata.size()) == nc) {
    class_names_ = std::move(from_metadata);
    facts_.class_source = "the model's metadata (names)";
  } else {
    for (int k = 0; k < nc; ++k) class_names_.push_back("class" + std::to_string(k));
    facts_.class_source = "none given: class0 .. class" + std::to_string(nc - 1);
  }
  return {};
}

void Model::Forward(const cv::Mat& blob, std::vector<cv::Mat>& outputs) {
  NetPool::Copy* copy = nets_->Take();
  try {
    copy->net.setInput(blob);
    copy->net.forward(copy->outputs, output_names_);
    // The net reuses its output buffers on the next pass: hand out copies.
    outputs.resize(copy->outputs.size());
    for (size_t i = 0; i < copy->outputs.size(); ++i) copy->outputs[i].copyTo(outputs[i]);
  } catch (...) {
    nets_->Give(copy);
    throw;
  }
  nets_->Give(copy);
}

std::string FactsText(const ModelFacts& facts) {
  std::string t;
  t += fmt::format("producer: {}, opset {}, {} nodes\n", facts.producer.empty() ? "?" : facts.producer, facts.opset,
                   facts.nodes);
  t += fmt::format("input: {} {}\n", facts.input_name, ShapeText(facts.input_shape));
  for (const auto& o : facts.output_texts) t += "output: " + o + "\n";
  t += "OpenCV DNN on the file as it is: " + facts.import_as_is + "\n";
  if (facts.identities_folded) t += fmt::format("folded {} Identity nodes of initializers\n", facts.identities_folded);
  if (!facts.cut_at.empty()) {
    t += "cut the graph at the raw head (the decode runs in graspkit): ";
    for (size_t i = 0; i < facts.cut_at.size(); ++i) t += (i ? ", " : "") + facts.cut_at[i];
    t += "\n";
  }
  t += "recognised: " + facts.head + "\n";
  t += "class names: " + facts.class_source + "\n";
  return t;
}

}  // namespace graspkit::infer
