// SPDX-License-Identifier: MIT
// Board corner observations as JSON, for users with their own detector and for
// `calib simulate`:
//   {"board": "chessboard:9x6:0.03", "image_width": 1280, "image_height": 1024,
//    "views": [{"name": "0", "ids": [0, 1, ...], "pixels": [[u, v], ...]}, ...]}
// ids index the board's corners (board.h); pixels follow OpenCV (centre of the top-left
// pixel at 0, 0). A view with no ids means the board was not found there.
#pragma once

#include <filesystem>
#include <string>

#include "calib/views.h"
#include "core/error.h"

namespace graspkit::calib {

struct CornerFile {
  BoardSpec board;
  Views views;
};

Result<CornerFile> ReadCorners(const std::filesystem::path& path);
std::string CornersJson(const BoardSpec& board, const Views& views);

}  // namespace graspkit::calib
