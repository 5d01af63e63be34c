// SPDX-License-Identifier: MIT
// The list formats of grasping labs: Cornell grasp rectangles, Jacquard grasps and the
// one-line-per-image box list.
//
// Cornell (pcdNNNNcpos.txt / pcdNNNNcneg.txt beside pcdNNNNr.png): 4 lines "x y" per
// rectangle. Each rectangle is an Object whose geometry is a Grasp, of category
// "positive" (cpos) or "negative" (cneg), read as GG-CNN does (core/angle_conventions.h
// GraspFromCornell: edge p0 -> p1 is the closing direction and its length the opening,
// p1 -> p2 the jaw, centre = mean of the corners); a quadrilateral that is not a rectangle
// is fitted so, and written back as the exact rectangle. A block of 4 lines with a NaN in
// it is skipped whole (some Cornell files have such blocks) and counted.
//
// Jacquard (<id>_grasps.txt beside <id>_RGB.png): one grasp per line, "x;y;theta;
// opening;jaw", theta in degrees clockwise on screen as stored (GraspFromJacquard).
// Each line is a Grasp object of category "grasp"; rows repeated for several jaw sizes
// stay separate objects.
//
// Writing either: objects with Grasp geometry, and the grasps objects carry
// (Object::grasps), become rectangles/lines; Cornell writes category "negative" to cneg,
// everything else to cpos. Samples whose image is not named as the format names it are
// renamed (pcdNNNN, counted); other geometry is dropped (counted).
//
// Box list (one file, one line per image): "<image> <class> x1 y1 x2 y2 <class> x1 ...",
// corners in graspkit's pixel frame (top-left, bottom-right; no VOC shift), blank-
// separated; images relative to the list's folder. A folder of such lists is read with
// one split per file (train.txt -> "train"); the writer writes <split>.txt per split, and
// boxes.txt for samples without one.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "formats/registry.h"

namespace graspkit::formats {

// Cornell rectangles of one file as grasps; NaN blocks skipped (`nan_blocks` counts them).
// Fails with the file and line on a line that is not two numbers or a file that ends
// inside a rectangle.
Result<std::vector<Grasp>> ParseCornellRectangles(std::string_view text, const std::string& file, int& nan_blocks);
std::string FormatCornellRectangles(const std::vector<Grasp>& grasps);

// Jacquard lines. Fails with the file and line on a line that is not 5 numbers separated
// by ';', or whose opening or jaw is not positive.
Result<std::vector<Grasp>> ParseJacquardGrasps(std::string_view text, const std::string& file);
std::string FormatJacquardGrasps(const std::vector<Grasp>& grasps);

struct BoxListEntry {
  std::string image;
  std::vector<std::pair<std::string, Box>> boxes;  // class name, box
  int line = 0;
};
// Fails with the file and line on fields that do not come in (class x1 y1 x2 y2) groups
// after the image, a corner that is not a finite number, or a box of zero or negative size.
Result<std::vector<BoxListEntry>> ParseBoxList(std::string_view text, const std::string& file);
std::string FormatBoxListLine(const Sample& sample, const std::string& image, const Dataset& dataset,
                              Report& report);

// Registry entries (formats/registry.h).
int DetectCornell(const std::filesystem::path& path);
Result<Dataset> ReadCornell(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<std::vector<ImagePlacement>> WriteCornell(const Dataset& dataset, const WriteTarget& target,
                                                 const WriteOptions& options, Report& report);
Capabilities CornellCapabilities();

int DetectJacquard(const std::filesystem::path& path);
Result<Dataset> ReadJacquard(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<std::vector<ImagePlacement>> WriteJacquard(const Dataset& dataset, const WriteTarget& target,
                                                  const WriteOptions& options, Report& report);
Capabilities JacquardCapabilities();

int DetectBoxList(const std::filesystem::path& path);
Result<Dataset> ReadBoxList(const std::filesystem::path& path, const ReadOptions& options, Report& report);
Result<std::vector<ImagePlacement>> WriteBoxList(const Dataset& dataset, const WriteTarget& target,
                                                 const WriteOptions& options, Report& report);
Capabilities BoxListCapabilities();

}  // namespace graspkit::formats
