// SPDX-License-Identifier: MIT
#include "motion/predict_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/dnn.hpp>

#include "infer/onnx_graph.h"

namespace graspkit::motion {

struct PredictModel::Impl {
  cv::dnn::Net net;
  PredictLayout layout;
  int batch = 1, frames = 3;
  cv::Size size;
  cv::Mat masks_blob, mask_blob, centres_blob;
};

PredictModel::PredictModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PredictModel::PredictModel(PredictModel&&) noexcept = default;
PredictModel& PredictModel::operator=(PredictModel&&) noexcept = default;
PredictModel::~PredictModel() = default;
int PredictModel::batch() const { return impl_->batch; }
int PredictModel::frames() const { return impl_->frames; }
cv::Size PredictModel::size() const { return impl_->size; }

Result<PredictLayout> ParsePredictLayout(const std::string& name) {
  if (name == "net1") return PredictLayout::kNet1;
  if (name == "net2") return PredictLayout::kNet2;
  return Fail("unknown network layout '" + name + "' (known: net1, net2)");
}

Result<PredictModel> PredictModel::Load(const std::filesystem::path& onnx, PredictLayout layout, int batch) {
  if (batch < 1) return Fail(fmt::format("batch: value must be at least 1, got {}", batch));
  GRASPKIT_TRY(infer::OnnxGraph graph, infer::OnnxGraph::Load(onnx));
  auto impl = std::make_unique<Impl>();
  impl->layout = layout;
  impl->batch = batch;
  const std::string path = onnx.string();
  const char* wanted = layout == PredictLayout::kNet2 ? "masks [1, T, H, W]" : "centres [1, 1, T, 2] and mask [1, 1, H, W]";
  auto shape_of = [&](const std::string& name) -> std::vector<int64_t> {
    for (const infer::TensorInfo& t : graph.Inputs())
      if (t.name == name) return t.shape;
    return {};
  };
  const std::vector<int64_t> masks = shape_of(layout == PredictLayout::kNet2 ? "masks" : "mask");
  const std::vector<int64_t> centres = shape_of("centres");
  if (masks.size() != 4 || masks[2] < 1 || masks[3] < 1 || (layout == PredictLayout::kNet1 && centres.size() != 4))
    return Fail(fmt::format("the model's inputs are not {}: a {} network is expected",  wanted,
                            layout == PredictLayout::kNet2 ? "net2" : "net1"),
                path);
  impl->frames = static_cast<int>(layout == PredictLayout::kNet2 ? masks[1] : centres[2]);
  impl->size = cv::Size(static_cast<int>(masks[3]), static_cast<int>(masks[2]));
  graph.FoldIdentityInitializers();
  // Only a graph that says it takes any batch gets one: OpenCV 4.6's importer can crash
  // (not throw) on a graph whose reshapes fix the batch it was exported with.
  const auto metadata = graph.Metadata();
  const auto declared = metadata.find("batch");
  if (declared == metadata.end() || declared->second != "any") impl->batch = 1;
  GRASPKIT_RETURN_IF_ERROR(graph.SetBatch(impl->batch));
  const std::string bytes = graph.Serialize();
  try {
    impl->net = cv::dnn::readNetFromONNX(bytes.data(), bytes.size());
  } catch (const cv::Exception& e) {
    return Fail(std::string("OpenCV cannot load the model: ") + e.err, path);
  }
  if (impl->net.empty()) return Fail("OpenCV loaded an empty network", path);
  impl->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  return PredictModel(std::move(impl));
}

namespace {

// plane = (image == label) as 0 / 1 floats, in one pass.
void MaskToPlane(const cv::Mat& image, int label, float* plane) {
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* row = image.ptr<uint8_t>(y);
    float* out = plane + static_cast<size_t>(y) * image.cols;
    for (int x = 0; x < image.cols; ++x) out[x] = row[x] == label ? 1.0f : 0.0f;
  }
}

}  // namespace

std::vector<std::vector<PredictedStep>> PredictModel::Predict(const std::vector<ModelInput>& samples) {
  Impl& m = *impl_;
  const int b = m.batch, t = m.frames, h = m.size.height, w = m.size.width;
  if (samples.empty() || static_cast<int>(samples.size()) > b) throw std::logic_error("PredictModel: 1..batch samples");
  for (const ModelInput& s : samples)
    if (static_cast<int>(s.masks.size()) != t || static_cast<int>(s.centres.size()) != t || s.masks[0].size() != m.size)
      throw std::logic_error("PredictModel: a sample does not fit the model's frames or size");
  if (m.layout == PredictLayout::kNet2) {
    const int shape[] = {b, t, h, w};
    m.masks_blob.create(4, shape, CV_32F);
    const size_t per_sample = static_cast<size_t>(t) * h * w;
    for (size_t n = 0; n < samples.size(); ++n)
      for (int i = 0; i < t; ++i) MaskToPlane(samples[n].masks[i], samples[n].label, m.masks_blob.ptr<float>(static_cast<int>(n), i));
    std::fill(m.masks_blob.ptr<float>() + samples.size() * per_sample, m.masks_blob.ptr<float>() + b * per_sample, 0.0f);
    m.net.setInput(m.masks_blob, "masks");
  } else {
    const int mask_shape[] = {b, 1, h, w};
    m.mask_blob.create(4, mask_shape, CV_32F);
    std::fill(m.mask_blob.ptr<float>() + samples.size() * h * w, m.mask_blob.ptr<float>() + static_cast<size_t>(b) * h * w, 0.0f);
    const int centre_shape[] = {b, 1, t, 2};
    m.centres_blob.create(4, centre_shape, CV_32F);
    m.centres_blob.setTo(0);
    for (size_t n = 0; n < samples.size(); ++n) {
      MaskToPlane(samples[n].masks.back(), samples[n].label, m.mask_blob.ptr<float>(static_cast<int>(n), 0));
      float* c = m.centres_blob.ptr<float>(static_cast<int>(n), 0);
      for (int i = 0; i < t; ++i) {
        c[2 * i] = static_cast<float>(samples[n].centres[i].x / w);
        c[2 * i + 1] = static_cast<float>(samples[n].centres[i].y / h);
      }
    }
    m.net.setInput(m.mask_blob, "mask");
    m.net.setInput(m.centres_blob, "centres");
  }
  const cv::Mat out = m.net.forward();
  const int per_step = m.layout == PredictLayout::kNet2 ? 4 : 2;
  const int k = static_cast<int>(out.total()) / (per_step * b);
  std::vector<std::vector<PredictedStep>> result(samples.size());
  const float* v = out.ptr<float>();
  for (size_t n = 0; n < samples.size(); ++n) {
    const float* s = v + n * k * per_step;
    for (int i = 0; i < k; ++i) {
      PredictedStep step;
      step.p = {s[i * per_step] * w, s[i * per_step + 1] * h};
      if (per_step == 4) step.angle_rad = std::atan2(s[i * 4 + 2], s[i * 4 + 3]) / 2;
      result[n].push_back(step);
    }
  }
  return result;
}

}  // namespace graspkit::motion
