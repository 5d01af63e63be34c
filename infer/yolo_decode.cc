// SPDX-License-Identifier: MIT
#include "infer/yolo_decode.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "infer/onnx_graph.h"

namespace graspkit::infer {
namespace {

float Sigmoid(float x) { return 1.f / (1.f + std::exp(-x)); }
// sigmoid(x) > conf  <=>  x > logit(conf): the filter without an exp per class.
float Logit(float p) {
  if (p <= 0.f) return -INFINITY;
  if (p >= 1.f) return INFINITY;
  return std::log(p / (1.f - p));
}

std::vector<int64_t> Dims(const cv::Mat& m) {
  std::vector<int64_t> d;
  for (int i = 0; i < m.dims; ++i) d.push_back(m.size[i]);
  return d;
}

std::string OutputsText(const std::vector<cv::Mat>& outputs, const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < outputs.size(); ++i) {
    s += fmt::format("{}{} {}", i ? ", " : "", i < names.size() ? names[i] : fmt::format("#{}", i),
                     ShapeText(Dims(outputs[i])));
  }
  return s;
}

// DFL: the expected bin of a softmax over `bins` (<= 64) values spaced `step` floats
// apart, as torch computes it: softmax (exp(v - max) / sum), then the 1x1 convolution
// with weights 0 .. bins-1.
float ExpectedBin(const float* v, int bins, size_t step) {
  float top = v[0];
  for (int b = 1; b < bins; ++b) top = std::max(top, v[b * step]);
  float e[64];
  float sum = 0;
  for (int b = 0; b < bins; ++b) sum += (e[b] = std::exp(v[b * step] - top));
  float expected = 0;
  for (int b = 0; b < bins; ++b) expected += (e[b] / sum) * static_cast<float>(b);
  return expected;
}

// Ultralytics xywh2xyxy, on float32 values.
void SetXyxy(Candidate& c, float cx, float cy, float w, float h) {
  c.x0 = cx - w / 2.f;
  c.y0 = cy - h / 2.f;
  c.x1 = cx + w / 2.f;
  c.y1 = cy + h / 2.f;
}

void DecodeRawLevels(const HeadLayout& layout, const std::vector<cv::Mat>& outputs, int input_height, float conf,
                     std::vector<Candidate>& out, std::vector<float>& coefficients) {
  const float logit_conf = Logit(conf);
  const int bins = layout.reg_max, box_channels = 4 * bins, nc = layout.classes;
  const HeadKind kind = layout.kind();
  int anchor_base = 0;
  for (size_t l = 0; l < layout.levels.size(); ++l) {
    const cv::Mat& map = outputs[static_cast<size_t>(layout.levels[l])];
    const int h = map.size[2], w = map.size[3];
    const size_t plane = static_cast<size_t>(h) * w;
    const float stride = static_cast<float>(input_height) / static_cast<float>(h);
    const float* data = map.ptr<float>();
    const float* extra = layout.extras.empty() ? nullptr : outputs[static_cast<size_t>(layout.extras[l])].ptr<float>();
    for (int i = 0; i < h; ++i) {
      for (int j = 0; j < w; ++j) {
        const size_t cell = static_cast<size_t>(i) * w + j;
        const float* cls = data + box_channels * plane + cell;
        int best = 0;
        float best_logit = cls[0];
        for (int k = 1; k < nc; ++k) {
          if (cls[k * plane] > best_logit) best_logit = cls[k * plane], best = k;
        }
        if (!(best_logit > logit_conf)) continue;
        const float score = Sigmoid(best_logit);
        if (!(score > conf)) continue;
        float d[4];
        for (int s = 0; s < 4; ++s) d[s] = ExpectedBin(data + s * bins * plane + cell, bins, plane);
        const float ax = static_cast<float>(j) + 0.5f, ay = static_cast<float>(i) + 0.5f;
        Candidate c;
        c.score = score;
        c.category = best;
        c.anchor = anchor_base + static_cast<int>(cell);
        if (kind == HeadKind::kObb) {
          const float angle = (Sigmoid(extra[cell]) - 0.25f) * static_cast<float>(std::numbers::pi);
          const float cos = std::cos(angle), sin = std::sin(angle);
          const float xf = (d[2] - d[0]) / 2.f, yf = (d[3] - d[1]) / 2.f;
          c.x0 = (xf * cos - yf * sin + ax) * stride;
          c.y0 = (xf * sin + yf * cos + ay) * stride;
          c.x1 = (d[0] + d[2]) * stride;
          c.y1 = (d[1] + d[3]) * stride;
          c.angle_rad = angle;
        } else {
          const float x0 = ax - d[0], y0 = ay - d[1], x1 = ax + d[2], y1 = ay + d[3];
          SetXyxy(c, (x0 + x1) / 2.f * stride, (y0 + y1) / 2.f * stride, (x1 - x0) * stride, (y1 - y0) * stride);
          if (kind == HeadKind::kSegment) {
            c.anchor = static_cast<int>(out.size());
            for (int m = 0; m < layout.extra_channels; ++m) coefficients.push_back(extra[m * plane + cell]);
          }
        }
        out.push_back(c);
      }
    }
    anchor_base += static_cast<int>(plane);
  }
}

void DecodeYolov8(const HeadLayout& layout, const cv::Mat& flat, float conf, std::vector<Candidate>& out,
                  std::vector<float>& coefficients) {
  const int channels = flat.size[1], n = flat.size[2], nc = layout.classes;
  const float* data = flat.ptr<float>();
  const HeadKind kind = layout.kind();
  for (int a = 0; a < n; ++a) {
    const float* cls = data + 4 * static_cast<size_t>(n) + a;
    int best = 0;
    float score = cls[0];
    for (int k = 1; k < nc; ++k) {
      if (cls[static_cast<size_t>(k) * n] > score) score = cls[static_cast<size_t>(k) * n], best = k;
    }
    if (!(score > conf)) continue;
    const auto at = [&](int row) { return data[static_cast<size_t>(row) * n + a]; };
    Candidate c;
    c.score = score;
    c.category = best;
    c.anchor = a;
    if (kind == HeadKind::kObb) {
      c.x0 = at(0), c.y0 = at(1), c.x1 = at(2), c.y1 = at(3), c.angle_rad = at(channels - 1);
    } else {
      SetXyxy(c, at(0), at(1), at(2), at(3));
      if (kind == HeadKind::kSegment) {
        c.anchor = static_cast<int>(out.size());
        for (int m = 0; m < layout.extra_channels; ++m) coefficients.push_back(at(4 + nc + m));
      }
    }
    out.push_back(c);
  }
}

void DecodeYolov5(const HeadLayout& layout, const cv::Mat& flat, float conf, std::vector<Candidate>& out,
                  std::vector<float>& coefficients) {
  const int n = flat.size[1], row = flat.size[2];
  const float* data = flat.ptr<float>();
  for (int a = 0; a < n; ++a) {
    const float* r = data + static_cast<size_t>(a) * row;
    const float obj = r[4];
    if (!(obj > conf)) continue;
    int best = 0;
    float score = r[5] * obj;
    for (int k = 1; k < layout.classes; ++k) {
      if (r[5 + k] * obj > score) score = r[5 + k] * obj, best = k;
    }
    if (!(score > conf)) continue;
    Candidate c;
    c.score = score;
    c.category = best;
    c.anchor = a;
    SetXyxy(c, r[0], r[1], r[2], r[3]);
    if (layout.extra_channels) {
      c.anchor = static_cast<int>(out.size());
      coefficients.insert(coefficients.end(), r + 5 + layout.classes, r + 5 + layout.classes + layout.extra_channels);
    }
    out.push_back(c);
  }
}

// YOLACT cut before Detect: three [1, P, k] outputs sharing P (loc with k = 4, conf, mask
// coefficients) and channels-last prototypes [1, h, w, nm] with nm = the coefficients' k.
// loc and conf can both have k = 4 (three classes): the names tell them apart when they
// are YOLACT's own (loc, conf), else the one whose rows are probabilities (sum 1) is conf.
std::optional<HeadLayout> RecognizeYolact(const std::vector<cv::Mat>& outputs, const std::vector<std::string>& names) {
  std::vector<int> flat, protos;
  for (size_t i = 0; i < outputs.size(); ++i) (outputs[i].dims == 3 ? flat : protos).push_back(static_cast<int>(i));
  if (flat.size() != 3 || protos.size() != 1) return std::nullopt;
  const int p = outputs[static_cast<size_t>(flat[0])].size[1];
  for (int i : flat) {
    if (outputs[static_cast<size_t>(i)].size[1] != p) return std::nullopt;
  }
  const cv::Mat& proto = outputs[static_cast<size_t>(protos[0])];
  const int nm = proto.size[3];
  HeadLayout layout;
  layout.head = Head::kYolact;
  layout.prototypes = protos[0];
  const auto name_of = [&](int i) { return static_cast<size_t>(i) < names.size() ? names[static_cast<size_t>(i)] : ""; };
  const auto rows_sum_to_one = [&](int i) {
    const cv::Mat& m = outputs[static_cast<size_t>(i)];
    const int k = m.size[2];
    const float* d = m.ptr<float>();
    for (int r = 0; r < std::min(p, 64); ++r) {
      float sum = 0;
      for (int c = 0; c < k; ++c) {
        if (d[r * k + c] < 0) return false;
        sum += d[r * k + c];
      }
      if (std::abs(sum - 1.f) > 1e-3f) return false;
    }
    return true;
  };
  const auto k_of = [&](int i) { return outputs[static_cast<size_t>(i)].size[2]; };
  std::vector<int> rest;
  for (int i : flat) {
    if (name_of(i) == "loc") layout.loc = i;
    else if (name_of(i) == "conf") layout.conf = i;
    else if (name_of(i) == "mask") layout.mask = i;
    else rest.push_back(i);
  }
  if (layout.mask < 0) {
    auto it = std::find_if(rest.begin(), rest.end(), [&](int i) { return k_of(i) == nm && k_of(i) != 4; });
    if (it != rest.end()) layout.mask = *it, rest.erase(it);
  }
  if (layout.conf < 0) {
    auto it = std::find_if(rest.begin(), rest.end(), rows_sum_to_one);
    if (it == rest.end()) it = std::find_if(rest.begin(), rest.end(), [&](int i) { return k_of(i) != 4; });
    if (it != rest.end()) layout.conf = *it, rest.erase(it);
  }
  if (layout.loc < 0 && rest.size() == 1) layout.loc = rest[0];
  if (layout.loc < 0 || layout.conf < 0 || layout.mask < 0) return std::nullopt;
  if (outputs[static_cast<size_t>(layout.loc)].size[2] != 4 || outputs[static_cast<size_t>(layout.mask)].size[2] != nm) {
    return std::nullopt;
  }
  layout.classes = outputs[static_cast<size_t>(layout.conf)].size[2] - 1;
  layout.extra_channels = nm;
  layout.conf_softmax = rows_sum_to_one(layout.conf);
  if (layout.classes < 1) return std::nullopt;
  return layout;
}

// Raw per-level maps: every output 4-D. Levels share a spatial size with their extra map;
// the prototypes are the one output twice as fine as the finest level.
Result<HeadLayout> RecognizeRaw(const std::vector<cv::Mat>& outputs, Head requested, const std::string& found) {
  std::map<std::pair<int, int>, std::vector<int>, std::greater<>> by_size;
  for (size_t i = 0; i < outputs.size(); ++i) by_size[{outputs[i].size[2], outputs[i].size[3]}].push_back(int(i));
  HeadLayout layout;
  layout.raw = true;
  auto it = by_size.begin();
  if (by_size.size() >= 3 && it->second.size() == 1 && std::next(it)->second.size() >= 2 &&
      it->first.first == 2 * std::next(it)->first.first) {
    layout.prototypes = it->second[0];
    ++it;
  }
  for (; it != by_size.end(); ++it) {
    const std::vector<int>& here = it->second;
    if (here.size() > 2) return Fail("raw head maps: more than two outputs of size " + std::to_string(it->first.first) + "x" + std::to_string(it->first.second) + " (" + found + ")");
    int main = here[0], extra = here.size() == 2 ? here[1] : -1;
    if (extra >= 0 && outputs[static_cast<size_t>(extra)].size[1] > outputs[static_cast<size_t>(main)].size[1]) std::swap(main, extra);
    layout.levels.push_back(main);
    if (extra >= 0) layout.extras.push_back(extra);
  }
  if (!layout.extras.empty() && layout.extras.size() != layout.levels.size()) {
    return Fail("raw head maps: some levels have an angle or coefficient map and some do not (" + found + ")");
  }
  const int channels = outputs[static_cast<size_t>(layout.levels[0])].size[1];
  for (int level : layout.levels) {
    if (outputs[static_cast<size_t>(level)].size[1] != channels) return Fail("raw head maps: levels differ in channels (" + found + ")");
  }
  layout.classes = channels - 4 * layout.reg_max;
  if (layout.classes < 1) return Fail(fmt::format("raw head maps of {} channels: fewer than the 64 DFL bins and one class ({})", channels, found));
  layout.extra_channels = layout.extras.empty() ? 0 : outputs[static_cast<size_t>(layout.extras[0])].size[1];
  if (layout.prototypes >= 0) {
    layout.head = Head::kYolov8Seg;
    if (layout.extras.empty()) return Fail("raw head maps with prototypes but no mask coefficients (" + found + ")");
  } else if (layout.extra_channels == 1) {
    layout.head = Head::kYolov8Obb;
  } else if (layout.extra_channels == 0) {
    layout.head = Head::kYolov8;
  } else {
    return Fail(fmt::format("raw head maps with {} extra channels per level and no prototypes ({})", layout.extra_channels, found));
  }
  if (requested != Head::kAuto && requested != layout.head) {
    return Fail(fmt::format("--head {}, but the raw maps are those of {} ({})", HeadName(requested), HeadName(layout.head), found));
  }
  return layout;
}

}  // namespace

const char* HeadName(Head head) {
  switch (head) {
    case Head::kAuto: return "auto";
    case Head::kYolov8: return "yolov8";
    case Head::kYolov8Obb: return "yolov8-obb";
    case Head::kYolov8Seg: return "yolov8-seg";
    case Head::kYolov5: return "yolov5";
    case Head::kYolov5Seg: return "yolov5-seg";
    case Head::kYolact: return "yolact";
    case Head::kSsd: return "ssd";
  }
  return "?";
}

Result<Head> ParseHead(const std::string& name) {
  for (Head h : {Head::kAuto, Head::kYolov8, Head::kYolov8Obb, Head::kYolov8Seg, Head::kYolov5, Head::kYolov5Seg,
                 Head::kYolact, Head::kSsd}) {
    if (name == HeadName(h)) return h;
  }
  if (name == "yolo11") return Head::kYolov8;
  if (name == "yolo11-obb") return Head::kYolov8Obb;
  if (name == "yolo11-seg") return Head::kYolov8Seg;
  return Fail("unknown --head '" + name + "' (auto, yolov8, yolov8-obb, yolov8-seg, yolov5, yolov5-seg, yolact, ssd; yolo11* = yolov8*)");
}

HeadKind HeadLayout::kind() const {
  if (head == Head::kYolact) return HeadKind::kYolact;
  if (head == Head::kYolov8Obb) return HeadKind::kObb;
  if (head == Head::kYolov8Seg || head == Head::kYolov5Seg) return HeadKind::kSegment;
  return HeadKind::kDetect;
}

Result<HeadLayout> RecognizeHead(const std::vector<cv::Mat>& outputs, const std::vector<std::string>& names,
                                 Head requested, int classes_hint, const std::string& task) {
  const std::string found = "outputs: " + OutputsText(outputs, names);
  const auto no_family = [&](const std::string& why) {
    return Fail(fmt::format("the model's outputs match no family graspkit decodes: {} ({}; tried yolov8 / yolo11 "
                            "detect, obb and seg, decoded [1, 4+nc(+extra), N] or raw per-level maps [1, 64+nc, H, W], "
                            "yolov5 [1, N, 5+nc], yolact loc / conf / mask / prototypes, and ssd [1, 1, N, 7])",
                            why, found));
  };
  if (outputs.empty()) return no_family("no outputs");
  for (const cv::Mat& m : outputs) {
    if (m.type() != CV_32F) return no_family("an output is not float32");
    if (m.dims < 3 || m.size[0] != 1) return no_family("outputs must be batch-1 tensors of 3 or 4 dimensions");
  }
  HeadLayout layout;
  const bool detection_output = outputs.size() == 1 && outputs[0].dims == 4 && outputs[0].size[1] == 1 &&
                                outputs[0].size[3] == 7;
  if (detection_output && (requested == Head::kAuto || requested == Head::kSsd)) {
    if (classes_hint < 1) {
      return Fail("an SSD / DetectionOutput model [1, 1, N, 7] does not carry its class count: give --classes (one "
                  "name per label 1 .. N; label 0 is the background) (" + found + ")");
    }
    layout.head = Head::kSsd;
    layout.decoded = 0;
    layout.classes = classes_hint;
    layout.description = fmt::format("ssd DetectionOutput rows (image, label, confidence, box), {} classes ({})",
                                     classes_hint, found);
    return layout;
  }
  if (requested == Head::kSsd) return Fail("--head ssd, but the outputs are not one [1, 1, N, 7] tensor (" + found + ")");
  if (requested == Head::kAuto || requested == Head::kYolact) {
    if (auto yolact = RecognizeYolact(outputs, names)) {
      yolact->description = fmt::format("yolact, {} classes, {} priors{} ({})", yolact->classes,
                                        outputs[static_cast<size_t>(yolact->loc)].size[1],
                                        yolact->conf_softmax ? "" : ", conf logits softmaxed here", found);
      return *yolact;
    }
    if (requested == Head::kYolact) {
      return Fail("--head yolact, but the outputs are not loc [1, P, 4], conf [1, P, 1+nc], mask [1, P, nm] and "
                  "prototypes [1, h, w, nm] (" + found + ")");
    }
  }
  const bool all_4d = std::all_of(outputs.begin(), outputs.end(), [](const cv::Mat& m) { return m.dims == 4; });
  if (all_4d && outputs.size() >= 3) {
    auto raw = RecognizeRaw(outputs, requested, found);
    if (!raw) return no_family(raw.error().message);
    layout = *raw;
  } else {
    int flat = -1, protos = -1;
    for (size_t i = 0; i < outputs.size(); ++i) {
      if (outputs[i].dims == 3 && flat < 0) flat = static_cast<int>(i);
      else if (outputs[i].dims == 4 && protos < 0) protos = static_cast<int>(i);
      else return no_family("more outputs than one prediction tensor and one prototype tensor");
    }
    if (flat < 0) return no_family("no [1, C, N] prediction tensor");
    layout.decoded = flat;
    layout.prototypes = protos;
    const int rows = outputs[static_cast<size_t>(flat)].size[1], cols = outputs[static_cast<size_t>(flat)].size[2];
    const bool v5 = requested == Head::kYolov5 || requested == Head::kYolov5Seg || (requested == Head::kAuto && rows > cols);
    if (v5) {
      layout.head = protos >= 0 ? Head::kYolov5Seg : Head::kYolov5;
      layout.extra_channels = protos >= 0 ? outputs[static_cast<size_t>(protos)].size[1] : 0;
      layout.classes = cols - 5 - layout.extra_channels;
    } else if (protos >= 0) {
      layout.head = Head::kYolov8Seg;
      layout.extra_channels = outputs[static_cast<size_t>(protos)].size[1];
      layout.classes = rows - 4 - layout.extra_channels;
    } else {
      const bool obb = requested == Head::kYolov8Obb ||
                       (requested == Head::kAuto && (task == "obb" || (classes_hint > 0 && rows - 5 == classes_hint)));
      layout.head = obb ? Head::kYolov8Obb : Head::kYolov8;
      layout.extra_channels = obb ? 1 : 0;
      layout.classes = rows - 4 - layout.extra_channels;
    }
    if (requested != Head::kAuto && requested != layout.head) {
      return Fail(fmt::format("--head {} does not fit the outputs ({})", HeadName(requested), found));
    }
    if (layout.classes < 1) return no_family(fmt::format("{} rows leave no class scores", v5 ? cols : rows));
  }
  if (layout.kind() == HeadKind::kSegment) {
    const cv::Mat& p = outputs[static_cast<size_t>(layout.prototypes)];
    if (p.size[1] != layout.extra_channels) {
      return no_family(fmt::format("{} mask coefficients but {} prototypes", layout.extra_channels, p.size[1]));
    }
  }
  layout.description = fmt::format("{}{}, {} classes ({})", HeadName(layout.head),
                                   layout.raw ? " raw per-level maps" : " decoded", layout.classes, found);
  return layout;
}

std::vector<Candidate> DecodeCandidates(const HeadLayout& layout, const std::vector<cv::Mat>& outputs, int input_height,
                                        float conf, std::vector<float>& coefficients) {
  std::vector<Candidate> out;
  coefficients.clear();
  if (layout.raw) {
    DecodeRawLevels(layout, outputs, input_height, conf, out, coefficients);
  } else if (layout.head == Head::kYolov5 || layout.head == Head::kYolov5Seg) {
    DecodeYolov5(layout, outputs[static_cast<size_t>(layout.decoded)], conf, out, coefficients);
  } else {
    DecodeYolov8(layout, outputs[static_cast<size_t>(layout.decoded)], conf, out, coefficients);
  }
  return out;
}

}  // namespace graspkit::infer
