// SPDX-License-Identifier: MIT
// Runs a pipeline over many samples in a bounded parallel pipeline (oneTBB): take a
// sample -> read -> decode -> augment each copy -> encode -> write -> put the outputs,
// with at most 2 x threads images in flight, so memory does not grow with the number of
// images. Where samples come from and go, and the I/O, are the caller's (files, or
// memory in tests).
//
// Deterministic: copy k of an image draws from RandomStream(seed, image_path, k), so the
// output does not depend on the thread count or on the order of the samples.
#pragma once

#include <functional>
#include <optional>
#include <span>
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

// Where AugmentStream takes its inputs and puts its outputs, by index: both called from
// worker threads, each index once. Output o of input i has index i x OutputsPerInput + o
// (the original first when kept, then copies 1..copies).
struct SampleFlow {
  std::span<const std::string> image_paths;  // of every input, in order (the copies are named from them)
  // The inputs to augment, ascending (a shard's, core/shard.h); unset: every input. The
  // output indices stay those of the whole run.
  std::optional<std::span<const size_t>> inputs;
  std::function<Result<Sample>(size_t input)> take;
  std::function<Status(size_t output, Sample sample)> put;
};

// The outputs each input gives: its original when kept, and its copies.
size_t OutputsPerInput(const PipelineConfig& config);

// The image paths of copies 1..copies of every input: "dir/stem_aug<k>.ext" beside the
// original, or "dir/stem_aug<k>_<n>.ext" with the smallest n >= 2 that keeps every file
// stem in the output distinct (writers name label files by stem), given that the
// originals' stems are taken. Depends on the set of paths only, not on their order.
// paths[i][k - 1] is copy k of input i.
std::vector<std::vector<std::string>> CopyPaths(std::span<const std::string> image_paths, int copies);

// The image path of every output, by output index.
std::vector<std::string> OutputImagePaths(std::span<const std::string> image_paths, const PipelineConfig& config);

// Augments the inputs of `flow`, at most 2 x threads images in flight; the first
// options.preview of them get a preview. Images are
// decoded as stored (EXIF orientation not applied); a sample whose recorded size differs
// from its image fails (with options.lenient: it is skipped, counted, and none of its
// outputs is put).
Status AugmentStream(const Pipeline& pipeline, const SampleFlow& flow, const StreamIo& io, const StreamOptions& options,
                     Report& report);

// AugmentStream over samples in memory: the outputs, in output order.
Result<std::vector<Sample>> AugmentSamples(const Pipeline& pipeline, std::vector<Sample> samples, const StreamIo& io,
                                           const StreamOptions& options, Report& report);

}  // namespace graspkit::augment
