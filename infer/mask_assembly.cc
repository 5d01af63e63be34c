// SPDX-License-Identifier: MIT
#include "infer/mask_assembly.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/rle.h"

namespace graspkit::infer {

Mask AssembleMask(const cv::Mat& prototypes, const float* coefficients, const Candidate& box, int input_width,
                  int input_height, const LetterboxMap& map, MaskActivation activation) {
  const bool sigmoid = activation == MaskActivation::kSigmoidFirst;
  const int nm = prototypes.size[1], mh = prototypes.size[2], mw = prototypes.size[3];
  const size_t plane = static_cast<size_t>(mh) * mw;
  // The box at prototype scale, in float32 as the reference scales its tensor.
  const float sx = static_cast<float>(mw) / static_cast<float>(input_width);
  const float sy = static_cast<float>(mh) / static_cast<float>(input_height);
  const float bx0 = box.x0 * sx, bx1 = box.x1 * sx, by0 = box.y0 * sy, by1 = box.y1 * sy;
  cv::Mat logits(mh, mw, CV_32F, cv::Scalar(0));
  const float* protos = prototypes.ptr<float>();
  for (int r = 0; r < mh; ++r) {
    const float row = static_cast<float>(r);
    if (!(row >= by0 && row < by1)) continue;
    float* out = logits.ptr<float>(r);
    for (int c = 0; c < mw; ++c) {
      const float col = static_cast<float>(c);
      if (!(col >= bx0 && col < bx1)) continue;
      const size_t cell = static_cast<size_t>(r) * mw + c;
      float sum = 0;
      for (int k = 0; k < nm; ++k) sum += coefficients[k] * protos[k * plane + cell];
      out[c] = sigmoid ? 1.f / (1.f + std::exp(-sum)) : sum;
    }
  }
  cv::Mat upsampled;
  cv::resize(logits, upsampled, cv::Size(input_width, input_height), 0, 0, cv::INTER_LINEAR);
  cv::Mat binary = upsampled > (sigmoid ? 0.5f : 0.f);  // 255 / 0
  cv::Mat inside = binary(cv::Rect(map.pad_left, map.pad_top, map.resized_width, map.resized_height));
  cv::Mat unit, photo;
  inside.convertTo(unit, CV_32F, 1.0 / 255.0);
  cv::resize(unit, photo, cv::Size(map.photo_width, map.photo_height), 0, 0, cv::INTER_LINEAR);
  return rle::Encode(photo > 0.5f);
}

}  // namespace graspkit::infer
