// SPDX-License-Identifier: MIT
// Sharded evaluation: `eval --shard K/N --partial PART.json` matches only the images its
// shard holds (core/shard.h: split by the truth images' paths, in EvalSet order) and
// writes what the accumulation needs; `graspkit merge PART...` accumulates the parts of
// every shard into the Report one `eval` run prints, figure for figure (the COCO twelve
// numbers bit for bit).
//
// A part is JSON ("graspkit_eval_partial": 1), written atomically, its doubles in
// round-trip form:
//   config   every option that changes the result, the truth and detections paths as
//            given, a fingerprint (size and hash) of each input that is a file, the class
//            list and the image count: RunHash(config) tells the runs apart
//   shard    ShardRecord: index, count, run hash, [EvalSet image index, key] per image held
//   read     what reading the inputs counted and warned (each shard reads all of them)
//   state    per metric: coco: per kept detection its image, class, rank, score and
//            evaluateImg flags per area range, per class and area range the truths not
//            ignored, per image its regular truths (again per --area-ranges group);
//            voc07/voc/dota: per detection its index, input position, class, score and
//            TP/FP/ignored, per class npos; fscore: the same and the confusion counts;
//            grasp: the per-image results; prediction: the truth samples held and the
//            predictions of them (and, in shard 0, those of no truth sample).
// Every shard reads the whole truth and detections (labels, not pixels); matching, the
// costly part, is split. Not for latency, grasp3d or mot, nor with --plots or --model.
#pragma once

#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/report.h"
#include "core/shard.h"
#include "infer/evaluate.h"

namespace graspkit::infer {

inline constexpr int kEvalPartialVersion = 1;

// Evaluates the images `shard` holds and writes the part to `part` (atomically; an existing
// file is replaced only with options.overwrite). `report` gets what a shard says: the
// reading's counts and the part written.
Status EvaluatePart(const EvalOptions& options, const Shard& shard, const std::filesystem::path& part,
                    Report& report);

// Whether `path` is a file that starts as an evaluation part does (reads its first bytes).
bool IsEvaluationPart(const std::filesystem::path& path);

// The Report one `eval` run over the whole of the parts' inputs prints. Refuses, naming
// the files: a file that is not a part (or of another version), parts of different runs
// (run hashes differ), parts that disagree on the shard count, two parts of one shard,
// missing shards (their indices), parts whose images overlap or leave some out.
// threads: as EvalOptions::threads.
Result<Report> MergeEvaluationParts(const std::vector<std::filesystem::path>& parts, int threads = 0);

}  // namespace graspkit::infer
