// SPDX-License-Identifier: MIT
// Board views: the photos of a folder and the board corners found in each.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "calib/board.h"
#include "core/error.h"

namespace graspkit::calib {

// One photo and the corners found in it (empty when the board was not found).
struct View {
  std::string name;  // file stem: "0" for images/0.png
  std::filesystem::path image;
  BoardObservation corners;
};

struct Views {
  std::vector<View> views;  // every photo, in natural name order (2 before 10)
  cv::Size image_size;
  int FoundCount() const;
};

// Image files directly in `dir` (.png .jpg .jpeg .bmp .tif .tiff) whose file name matches
// the shell wildcard `glob` ("*" for all), in natural order.
Result<std::vector<std::filesystem::path>> ListImages(const std::filesystem::path& dir, const std::string& glob = "*");

// Detects the board in every image of ListImages(dir, glob), in parallel. Fails when no
// image matches, an image cannot be read, or the images differ in size.
Result<Views> DetectViews(const std::filesystem::path& dir, const BoardSpec& board, const std::string& glob = "*");

// True when `a` sorts before `b` with digit runs compared as numbers ("2" < "10").
bool NaturalLess(const std::string& a, const std::string& b);

}  // namespace graspkit::calib
