// SPDX-License-Identifier: MIT
// Speed of graspkit predict's parts, apart from reading and writing files (RESULTS.md):
//
//   predict_bench physics SEQUENCES [COPIES]  each physics baseline over every object of a
//       graspkit sequences folder (observed from the masks, read once), the items repeated
//       COPIES times (200,000 sequences from 2,000), on 1 thread and on all cores
//   predict_bench model ONNX net1|net2 [BATCH] [SAMPLES]  forward passes of one network on
//       fixed inputs, one thread, batch 1 and BATCH, samples per second
#include <chrono>
#include <numeric>
#include <thread>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <tbb/parallel_for.h>

#include "augment/mask_grasp.h"
#include "augment/npy.h"
#include "core/files.h"
#include "motion/predict.h"
#include "motion/predict_model.h"

#include <nlohmann/json.hpp>

using namespace graspkit;
using Clock = std::chrono::steady_clock;

namespace {

double Seconds(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Every object of every shard, observed from its masks as graspkit predict observes it.
std::vector<motion::PredictItem> LoadItems(const std::string& folder) {
  std::vector<motion::PredictItem> items;
  const auto files = ListFiles(folder, {".json"});  // kept: a range-for over *ListFiles(...) would dangle
  for (const auto& path : *files) {
    if (path.filename().string().rfind("shard_", 0) != 0) continue;
    const nlohmann::json labels = nlohmann::json::parse(*ReadFile(path));
    const augment::NpyArray array = *augment::ReadNpy(path.parent_path() / labels["masks"].get<std::string>());
    const int t = static_cast<int>(array.shape[1]), h = static_cast<int>(array.shape[2]), w = static_cast<int>(array.shape[3]);
    for (const auto& s : labels["samples"]) {
      motion::PredictItem item;
      item.id = s["id"];
      item.group = s["sample"];
      for (int i = 0; i < t; ++i) {
        const cv::Mat frame(h, w, CV_8U, const_cast<uint8_t*>(array.data()) + (s["index"].get<size_t>() * t + i) * h * w);
        const auto grasps = augment::GraspsFromLabels(frame, s["object"].get<int>());
        if (const auto& g = grasps[s["object"].get<int>()])
          item.observed.push_back({s["frames"][i]["t_s"].get<double>(), {g->grasp.cx, g->grasp.cy}, g->grasp.angle_rad});
      }
      for (const auto& step : s["steps"]) item.future_t_s.push_back(step["t_s"]);
      if (!item.observed.empty()) items.push_back(std::move(item));
    }
  }
  return items;
}

int Physics(const std::string& folder, int copies) {
  const std::vector<motion::PredictItem> base = LoadItems(folder);
  std::vector<motion::PredictItem> items;
  items.reserve(base.size() * copies);
  for (int c = 0; c < copies; ++c)
    for (const motion::PredictItem& item : base) {
      items.push_back(item);
      items.back().group += '/';  // (not "/" + to_string: GCC 12 warns falsely, -Wrestrict)
      items.back().group += std::to_string(c);
    }
  std::printf("%zu sequences\n", items.size());
  for (auto method : {motion::PredictMethod::kConstantVelocity, motion::PredictMethod::kConstantAcceleration,
                      motion::PredictMethod::kKalman, motion::PredictMethod::kCircle}) {
    motion::PredictOptions options;
    options.method = method;
    double best1 = 1e9, best2 = 1e9;
    for (int repeat = 0; repeat < 3; ++repeat) {
      auto start = Clock::now();
      const auto steps = motion::PredictPhysics(items, options);
      best1 = std::min(best1, Seconds(start));
      // All cores: the items cut into chunks at group boundaries.
      const size_t chunk = 4096;
      start = Clock::now();
      tbb::parallel_for(size_t{0}, (items.size() + chunk - 1) / chunk, [&](size_t c) {
        const std::vector<motion::PredictItem> part(items.begin() + c * chunk,
                                                    items.begin() + std::min(items.size(), (c + 1) * chunk));
        motion::PredictPhysics(part, options);
      });
      best2 = std::min(best2, Seconds(start));
      (void)steps;
    }
    std::printf("%-7s 1 thread %.3f s   all cores %.3f s   (%.2f us per sequence on all cores)\n",
                motion::PredictMethodName(method), best1, best2, 1e6 * best2 / items.size());
  }
  return 0;
}

// A 20 x 10 px rectangle moving right, in the model's frames.
motion::ModelInput FixedInput(const motion::PredictModel& model) {
  motion::ModelInput input;
  for (int i = 0; i < model.frames(); ++i) {
    cv::Mat mask = cv::Mat::zeros(model.size(), CV_8U);
    mask(cv::Rect(40 + 6 * i, 50, 20, 10)).setTo(255);
    input.masks.push_back(mask);
    input.centres.push_back({50.0 + 6 * i, 55});
  }
  return input;
}

int Model(const std::string& onnx, const std::string& layout_name, int batch, int samples) {
  cv::setNumThreads(1);
  const motion::PredictLayout layout = *motion::ParsePredictLayout(layout_name);
  for (int b : {1, batch}) {
    auto model = motion::PredictModel::Load(onnx, layout, b);
    if (!model) {
      std::printf("%s\n", model.error().ToString().c_str());
      return 1;
    }
    const std::vector<motion::ModelInput> inputs(model->batch(), FixedInput(*model));
    model->Predict(inputs);  // warm up
    const auto start = Clock::now();
    int done = 0;
    while (done < samples) {
      model->Predict(inputs);
      done += model->batch();
    }
    std::printf("%s batch %d, 1 thread: %.0f samples/s\n", layout_name.c_str(), model->batch(), done / Seconds(start));
  }
  // Forward passes alone on every core, one single-threaded network each: the most any
  // runner of this model through OpenCV DNN gets out of the machine.
  const int workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  std::vector<int> done(workers, 0);
  const auto start = Clock::now();
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&, w] {
      auto model = motion::PredictModel::Load(onnx, layout, batch);
      const std::vector<motion::ModelInput> inputs(model->batch(), FixedInput(*model));
      while (done[w] < samples) {
        model->Predict(inputs);
        done[w] += model->batch();
      }
    });
  for (auto& t : pool) t.join();
  std::printf("%s batch %d, %d single-threaded networks: %.0f samples/s (forward passes only)\n", layout_name.c_str(), batch,
              workers, std::accumulate(done.begin(), done.end(), 0) / Seconds(start));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "physics" && argc >= 3) return Physics(argv[2], argc > 3 ? std::atoi(argv[3]) : 100);
  if (mode == "model" && argc >= 4)
    return Model(argv[2], argv[3], argc > 4 ? std::atoi(argv[4]) : 16, argc > 5 ? std::atoi(argv[5]) : 2000);
  std::fprintf(stderr, "usage: predict_bench physics SEQUENCES [COPIES] | model ONNX net1|net2 [BATCH] [SAMPLES]\n");
  return 2;
}
