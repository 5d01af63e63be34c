// SPDX-License-Identifier: MIT
#include "motion/predict_model.h"

#include <cmath>

#include <opencv2/dnn.hpp>

namespace graspkit::motion {

struct PredictModel::Impl {
  cv::dnn::Net net;
  PredictLayout layout;
  cv::Mat masks_blob, mask_blob, centres_blob;
  std::vector<std::string> outputs;
};

PredictModel::PredictModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PredictModel::PredictModel(PredictModel&&) noexcept = default;
PredictModel& PredictModel::operator=(PredictModel&&) noexcept = default;
PredictModel::~PredictModel() = default;
PredictLayout PredictModel::layout() const { return impl_->layout; }

Result<PredictLayout> ParsePredictLayout(const std::string& name) {
  if (name == "net1") return PredictLayout::kNet1;
  if (name == "net2") return PredictLayout::kNet2;
  return Fail("unknown network layout '" + name + "' (known: net1, net2)");
}

Result<PredictModel> PredictModel::Load(const std::filesystem::path& onnx, PredictLayout layout) {
  auto impl = std::make_unique<Impl>();
  impl->layout = layout;
  try {
    impl->net = cv::dnn::readNetFromONNX(onnx.string());
  } catch (const cv::Exception& e) {
    return Fail(std::string("OpenCV cannot load the model: ") + e.err, onnx.string());
  }
  if (impl->net.empty()) return Fail("OpenCV loaded an empty network", onnx.string());
  impl->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl->outputs = impl->net.getUnconnectedOutLayersNames();
  return PredictModel(std::move(impl));
}

std::vector<PredictedStep> PredictModel::Predict(const std::vector<cv::Mat>& masks, const std::vector<Point>& centres) {
  Impl& m = *impl_;
  const int t = static_cast<int>(masks.size());
  const int h = masks[0].rows, w = masks[0].cols;
  std::vector<PredictedStep> steps;
  if (m.layout == PredictLayout::kNet2) {
    const int shape[] = {1, t, h, w};
    m.masks_blob.create(4, shape, CV_32F);
    for (int i = 0; i < t; ++i) {
      cv::Mat plane(h, w, CV_32F, m.masks_blob.ptr<float>(0, i));
      masks[i].convertTo(plane, CV_32F, 1.0 / 255);
    }
    m.net.setInput(m.masks_blob, "masks");
  } else {
    const int mask_shape[] = {1, 1, h, w};
    m.mask_blob.create(4, mask_shape, CV_32F);
    cv::Mat plane(h, w, CV_32F, m.mask_blob.ptr<float>(0, 0));
    masks.back().convertTo(plane, CV_32F, 1.0 / 255);
    const int centre_shape[] = {1, 1, t, 2};
    m.centres_blob.create(4, centre_shape, CV_32F);
    float* c = m.centres_blob.ptr<float>();
    for (int i = 0; i < t; ++i) {
      c[2 * i] = static_cast<float>(centres[i].x / w);
      c[2 * i + 1] = static_cast<float>(centres[i].y / h);
    }
    m.net.setInput(m.mask_blob, "mask");
    m.net.setInput(m.centres_blob, "centres");
  }
  const cv::Mat out = m.net.forward();
  const int per_step = m.layout == PredictLayout::kNet2 ? 4 : 2;
  const int k = static_cast<int>(out.total()) / per_step;
  const float* v = out.ptr<float>();
  for (int i = 0; i < k; ++i) {
    PredictedStep step;
    step.p = {v[i * per_step] * w, v[i * per_step + 1] * h};
    if (per_step == 4) step.angle_rad = std::atan2(v[i * 4 + 2], v[i * 4 + 3]) / 2;
    steps.push_back(step);
  }
  return steps;
}

}  // namespace graspkit::motion
