// SPDX-License-Identifier: MIT
// webdataset shards (github.com/webdataset/webdataset): a folder of POSIX tar files
// shard-000000.tar, shard-000001.tar, ... (formats/tar.h) and a dataset.json beside them.
// docs/formats.md has the whole convention with examples.
//
// Keys: each sample's members share a key, the image's file stem with every '.', '/',
// '\\', control character and byte of invalid UTF-8 replaced by '_' (webdataset splits a
// member name into key and extension at the FIRST dot of its base name, so a key holds
// none); a key already taken (also when it differs only in case) gets "_2", "_3", ... (the
// first free one, in dataset order); an empty stem becomes 000001, ...
//
// Members of a sample, in this order, one after the other:
//   <key>.<ext>   the image file's bytes as they are, ext its extension in lower case
//                 (absent with ImageMode::kNone or when the sample has no image);
//   <key>.json    the sample in graspkit's schema "graspkit-sample/1": all of it (image
//                 path, size, split, source id, attributes, every object with its
//                 category id and name, geometry of any kind, box, area, keypoints,
//                 grasps, flags, ids, score, attributes), lossless;
//   <key>.cls     webdataset's class label: the 0-based index, in dataset.json's
//                 categories, of the first object's category, as decimal text; absent
//                 for samples without objects.
// dataset.json: "graspkit-webdataset/1", the categories (id, name, supercategory,
// attributes), the dataset's attributes, the shard names and sample counts.
//
// Shards: samples in dataset order; a new shard starts before the sample that would take
// the current one past WriteOptions::tar_bytes or tar_samples. Headers are fixed (tar.h),
// so the bytes are the same run to run whatever the thread count. Writing one sample at a
// time (formats/stream_writer.h) keeps each sample's labels and where its image is until
// every sample before it came, then copies the image into the shard (and, with
// ImageMode::kMove, removes the file): memory holds labels, not pixels (only an image
// that exists nowhere but in Sample::embedded_image waits in memory for its turn).
//
// Reading: a folder of .tar files (dataset.json's shard list, else every .tar in name
// order) or one .tar file. Members are grouped into samples as webdataset does
// (consecutive members with the same key); every sample needs its <key>.json; the image
// member the JSON names is read into Sample::embedded_image (Read holds every image in
// memory; the sample source reads each image when its sample is taken). Categories come
// from dataset.json, or, without one, from the ids and names the samples carry. Bad tar
// structure fails naming the tar and the header's byte; a sample without its .json or
// with a bad one fails naming the tar and the member (skipped and counted when lenient).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "formats/registry.h"
#include "formats/sample_sink.h"
#include "formats/sample_source.h"

namespace graspkit::formats {

// The key of every sample (the rule above; six_digit: 000001, 000002, ...).
Result<std::vector<std::string>> WebDatasetKeys(const std::vector<std::string>& image_paths, bool six_digit,
                                                const std::filesystem::path& out);

// "512MB", "1.5GB", "64KiB", "1000" -> bytes (k/M/G/T are powers of 1000, Ki/Mi/Gi/Ti of
// 1024; a trailing B is optional).
Result<uint64_t> ParseByteSize(const std::string& text);

// Registry entry (formats/registry.h).
int DetectWebDataset(const std::filesystem::path& path);
Result<Dataset> ReadWebDataset(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<std::vector<ImagePlacement>> WriteWebDataset(const Dataset& dataset, const WriteTarget& target,
                                                    const WriteOptions& options, Report& report);
Result<std::unique_ptr<SampleSource>> OpenWebDatasetSource(const std::filesystem::path& path,
                                                           const ReadOptions& options, Report& report);
Result<std::unique_ptr<SampleSink>> OpenWebDatasetSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                       const WriteOptions& options);
Capabilities WebDatasetCapabilities();

}  // namespace graspkit::formats
