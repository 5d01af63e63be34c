// SPDX-License-Identifier: MIT
#include "report/figure_tiles.h"

namespace graspkit::report {

std::vector<HtmlPage::Tile> KeyTiles(const nlohmann::ordered_json& figures, size_t max_tiles) {
  std::vector<HtmlPage::Tile> tiles;
  if (!figures.is_object()) return tiles;
  for (const auto& [key, value] : figures.items())
    if (value.is_number() && tiles.size() < max_tiles) tiles.push_back({key, key, value, ""});
  for (const char* summary : {"stats", "overall", "all", "combined", "pnp_consistency"}) {
    const auto it = figures.find(summary);
    if (it == figures.end() || !it->is_object()) continue;
    for (const auto& [key, value] : it->items())
      if (value.is_number() && tiles.size() < max_tiles) tiles.push_back({key, std::string(summary) + "." + key, value, ""});
    break;
  }
  return tiles;
}

}  // namespace graspkit::report
