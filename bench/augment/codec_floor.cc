// SPDX-License-Identifier: MIT
// The floor of `graspkit augment`: read, decode and re-encode (JPEG quality 95) every
// image of a folder with OpenCV and nothing else, on THREADS threads.
// usage: augment_codec_floor IN_FOLDER OUT_FOLDER THREADS

#include <chrono>
#include <cstdlib>
#include <iostream>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "core/memory.h"
#include "core/files.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: augment_codec_floor IN_FOLDER OUT_FOLDER THREADS\n";
    return 2;
  }
  graspkit::KeepFreedMemory();  // as `graspkit augment` and `graspkit grasp` run
  const auto files = graspkit::ListFiles(argv[1], {".jpg"});
  if (!files) return 1;
  std::filesystem::create_directories(argv[2]);
  const auto start = std::chrono::steady_clock::now();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::atoi(argv[3]));
  tbb::parallel_for(size_t{0}, files->size(), [&](size_t i) {
    const auto bytes = graspkit::ReadFile((*files)[i]);
    const cv::Mat image = cv::imdecode(cv::Mat(1, static_cast<int>(bytes->size()), CV_8U, const_cast<char*>(bytes->data())),
                                       cv::IMREAD_UNCHANGED);
    std::vector<uint8_t> out;
    cv::imencode(".jpg", image, out, {cv::IMWRITE_JPEG_QUALITY, 95});
    (void)graspkit::WriteFile(std::filesystem::path(argv[2]) / (*files)[i].filename(), std::string(out.begin(), out.end()));
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << fmt::format("floor: {} images in {:.3f} s = {:.1f} images/s\n", files->size(), seconds, files->size() / seconds);
  return 0;
}
