// SPDX-License-Identifier: MIT
// Reading boxes over frames from wherever they are (MOTChallenge files and folders, or
// any format graspkit reads) and writing tracks back (MOTChallenge results, or the source
// dataset with each object's track_id).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"
#include "formats/format.h"
#include "motion/track_table.h"

namespace graspkit::motion {

// Where the sequences came from; a dataset input is kept so tracks can be written into it.
struct TrackSet {
  std::vector<TrackSequence> sequences;
  std::optional<Dataset> dataset;  // set for a graspkit-format input (one sequence)
};

// Reads, by what `path` is:
//  - a .txt file: MOTChallenge text, one sequence named by the file's stem (or by SEQ
//    for SEQ/gt/gt.txt and SEQ/det/det.txt);
//  - a MOTChallenge sequence folder (seqinfo.ini, gt/gt.txt for truth, det/det.txt for
//    detections): frame count from seqinfo.ini's seqLength;
//  - a folder of such sequence folders (a MOTChallenge split), or of SEQ.txt files
//    (TrackEval's tracker layout, also under data/): one sequence each, sorted by name;
//  - anything else formats::Read reads (options.format to force one): one sequence, a
//    frame per image in the dataset's order (COCO: its image list; folder formats: file
//    names sorted), id = each object's track_id. Truth objects must have one; detections
//    without one get -1. Box = the geometry's enclosing box; centroid of masks and
//    polygons; angle of rotated boxes.
// Fails naming the file and place of a bad row or object.
Result<TrackSet> ReadTracks(const std::filesystem::path& path, MotRole role, const formats::ReadOptions& options,
                            Report& report);

// COCO results (a JSON list of detections naming image ids) over the frames of `frames`
// (a COCO instances file, or any dataset graspkit reads, in its image order): one sequence.
Result<TrackSet> ReadCocoResultTracks(const std::filesystem::path& results, const std::filesystem::path& frames,
                                      const formats::ReadOptions& options, Report& report);

// Writes `tracks` (one per sequence of `set`, same order) to `out` atomically:
//  - format empty or "mot": MOTChallenge results text; a file when there is one sequence
//    and `out` ends in .txt, else a folder of SEQ.txt;
//  - any other graspkit format: the input dataset (set.dataset; from MOT input a dataset
//    of boxes is built, images SEQ/img1/000001.jpg) with track_id set on every object a
//    track took and the others left without one.
Status WriteTracks(const TrackSet& set, const std::vector<TrackSequence>& tracks, const std::filesystem::path& out,
                   const std::string& format, Overwrite overwrite, Report& report);

}  // namespace graspkit::motion
