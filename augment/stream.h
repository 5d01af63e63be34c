// SPDX-License-Identifier: MIT
// Runs a pipeline over many samples in a bounded parallel pipeline (oneTBB): read ->
// decode -> augment each copy -> encode -> write, with at most 2 x threads images in
// flight, so memory does not grow with the number of images. The I/O is the caller's
// (files, or memory in tests).
//
// Deterministic: copy k of an image draws from RandomStream(seed, image_path, k), so the
// output does not depend on the thread count or on the order of the samples.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "augment/pipeline.h"
#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::augment {

struct StreamIo {
  // The file bytes of a sample's image. Called from worker threads.
  std::function<Result<std::string>(const Sample& sample)> read;
  // Stores an output image (encoded as its extension says) for output.image_path.
  // Called from worker threads.
  std::function<Status(const Sample& output, const std::string& bytes)> write;
  // Optional: a before/after pair for the first copy of each of the first
  // StreamOptions::preview inputs. Called from worker threads.
  std::function<Status(const cv::Mat& before, const Sample& input, const cv::Mat& after, const Sample& output)> preview;
  // Optional: samples finished so far, of `total`. Called in order from one thread.
  std::function<void(size_t done, size_t total)> progress;
};

struct StreamOptions {
  int threads = 0;       // worker threads, 0 = all cores; 1..1024 otherwise
  bool lenient = false;  // skip samples that fail (counted) instead of stopping at the first
  int preview = 0;       // inputs that get a preview, >= 0

  Status Validate() const;
};

// The image paths of copies 1..copies of every sample: "dir/stem_aug<k>.ext" beside the
// original, or "dir/stem_aug<k>_<n>.ext" with the smallest n >= 2 that keeps every file
// stem in the output distinct (writers name label files by stem), given that the
// originals' stems are taken. Depends on the set of paths only, not on their order.
// paths[i][k - 1] is copy k of samples[i].
std::vector<std::vector<std::string>> CopyPaths(const std::vector<Sample>& samples, int copies);

// The output samples, in input order (each input's original first when kept, then its
// copies 1..copies). Images are decoded as stored (EXIF orientation not applied); a
// sample whose recorded size differs from its image fails. The input samples are
// consumed as they are done, so labels are held about once, not twice.
Result<std::vector<Sample>> AugmentSamples(const Pipeline& pipeline, std::vector<Sample> samples, const StreamIo& io,
                                           const StreamOptions& options, Report& report);

}  // namespace graspkit::augment
