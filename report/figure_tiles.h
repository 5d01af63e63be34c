// SPDX-License-Identifier: MIT
// The headline numbers of a command's figures, as tiles at the top of its page.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "report/html_page.h"

namespace graspkit::report {

// The numbers at the top level of `figures`, then those of its summary object ("stats"
// of coco, "overall" of fscore, "all" of grasp3d, "combined" of mot, "pnp_consistency" of
// calib), at most `max_tiles`, each with its JSON path.
std::vector<HtmlPage::Tile> KeyTiles(const nlohmann::ordered_json& figures, size_t max_tiles = 8);

}  // namespace graspkit::report
