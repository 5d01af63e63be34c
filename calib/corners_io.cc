// SPDX-License-Identifier: MIT
#include "calib/corners_io.h"

#include <cmath>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "calib/json_parse.h"
#include "core/files.h"
#include "core/json_text.h"

namespace graspkit::calib {

Result<CornerFile> ReadCorners(const std::filesystem::path& path) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  GRASPKIT_TRY(const nlohmann::json root, ParseJsonText(text, path));
  if (!root.is_object()) return Fail("expected an object with board and views", path, "$");
  if (!root.contains("board") || !root["board"].is_string()) return Fail("missing string \"board\"", path, "$");
  CornerFile out;
  GRASPKIT_TRY(out.board, ParseBoardSpec(root["board"].get<std::string>()).map_error([&](Error e) {
    e.path = path.string();
    e.where = "$.board";
    return e;
  }));
  const size_t corner_count = BoardPoints(out.board).size();
  out.views.image_size = cv::Size(root.value("image_width", 0), root.value("image_height", 0));
  if (!root.contains("views") || !root["views"].is_array()) return Fail("missing list \"views\"", path, "$");
  std::set<std::string> names;
  for (size_t v = 0; v < root["views"].size(); ++v) {
    const nlohmann::json& item = root["views"][v];
    const std::string where = fmt::format("$.views[{}]", v);
    if (!item.is_object() || !item.contains("name") || !item["name"].is_string())
      return Fail("a view needs a string \"name\"", path, where);
    View view;
    view.name = item["name"].get<std::string>();
    if (!names.insert(view.name).second) return Fail(fmt::format("two views are named '{}'", view.name), path, where);
    const nlohmann::json ids = item.value("ids", nlohmann::json::array());
    const nlohmann::json pixels = item.value("pixels", nlohmann::json::array());
    if (!ids.is_array() || !pixels.is_array() || ids.size() != pixels.size())
      return Fail("\"ids\" and \"pixels\" must be lists of the same length", path, where);
    for (size_t k = 0; k < ids.size(); ++k) {
      if (!ids[k].is_number_integer() || ids[k].get<int64_t>() < 0 ||
          ids[k].get<int64_t>() >= static_cast<int64_t>(corner_count))
        return Fail(fmt::format("corner id {} is not in 0..{}", JsonText(ids[k]), corner_count - 1), path,
                    fmt::format("{}.ids[{}]", where, k));
      const nlohmann::json& px = pixels[k];
      if (!px.is_array() || px.size() != 2 || !px[0].is_number() || !px[1].is_number() ||
          !std::isfinite(px[0].get<double>()) || !std::isfinite(px[1].get<double>()))
        return Fail("a pixel must be [u, v] with finite numbers", path, fmt::format("{}.pixels[{}]", where, k));
      view.corners.ids.push_back(ids[k].get<int>());
      view.corners.pixels.emplace_back(px[0].get<double>(), px[1].get<double>());
    }
    out.views.views.push_back(std::move(view));
  }
  return out;
}

std::string CornersJson(const BoardSpec& board, const Views& views) {
  nlohmann::ordered_json root;
  root["board"] = board.text;
  root["image_width"] = views.image_size.width;
  root["image_height"] = views.image_size.height;
  root["views"] = nlohmann::ordered_json::array();
  for (const View& view : views.views) {
    nlohmann::ordered_json pixels = nlohmann::ordered_json::array();
    for (const Eigen::Vector2d& p : view.corners.pixels) pixels.push_back({p.x(), p.y()});
    root["views"].push_back({{"name", view.name}, {"ids", view.corners.ids}, {"pixels", pixels}});
  }
  return root.dump(1) + "\n";
}

}  // namespace graspkit::calib
