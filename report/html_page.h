// SPDX-License-Identifier: MIT
// One self-contained HTML page: styles inline, plots as inline SVG, pictures as embedded
// JPEG, no script and nothing fetched, so that it opens offline, mails as one file and
// prints. Every figure shown from a command's --json carries the exact JSON value in a
// data-value attribute, named by data-figure (its JSON path), so that a test can compare
// the page with the command's output.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"

namespace graspkit::report {

// `text` with &, <, >, " and ' escaped, for element text and attribute values.
std::string EscapeHtml(const std::string& text);

class HtmlPage {
 public:
  // `subtitle`: what the page is about (the command, the inputs), under the title.
  HtmlPage(std::string title, std::string subtitle);

  void Section(const std::string& heading, const std::string& id);
  void Paragraph(const std::string& text, const std::string& css_class = "");
  // A table of text cells; the first row is the header.
  void Table(const std::vector<std::vector<std::string>>& rows, const std::string& id = "");
  // Key figures as tiles: name, the value shown rounded, the exact JSON value in
  // data-value, `path` in data-figure.
  struct Tile {
    std::string label, path;
    nlohmann::ordered_json value;
    std::string note;  // under the value, may be empty
  };
  void Tiles(const std::vector<Tile>& tiles);
  // Every number of `figures` (a JSON object, its arrays of objects as tables) with its
  // path: what --json printed under "result".
  void FigureTables(const nlohmann::ordered_json& figures, const std::string& root_path);
  // Inline SVG inside a figure with a caption; `svg` is a whole <svg> element.
  void Svg(const std::string& svg, const std::string& caption, const std::string& id = "");
  // Pictures in a grid: JPEG bytes, each with a caption.
  struct Picture {
    std::string jpeg, caption, id;
    int width = 0, height = 0;  // of the thumbnail, px
  };
  void Pictures(const std::vector<Picture>& pictures, const std::string& css_class = "grid");
  void Raw(const std::string& html) { body_ += html; }

  std::string Html() const;
  // The page as `path`, atomically (refused when it exists, unless overwrite).
  Status Write(const std::filesystem::path& path, Overwrite overwrite) const;

 private:
  std::string title_, subtitle_, body_;
  std::vector<std::pair<std::string, std::string>> contents_;  // section id, heading
};

// A JSON number as the page shows it: integers as they are, others with 4 decimals.
std::string ShownValue(const nlohmann::ordered_json& value);

}  // namespace graspkit::report
