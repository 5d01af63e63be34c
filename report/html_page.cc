// SPDX-License-Identifier: MIT
#include "report/html_page.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/json_text.h"
#include "formats/base64.h"

namespace graspkit::report {
namespace {

using nlohmann::ordered_json;

// Laptop screens and paper: one column up to 1100 px, figures in a responsive grid,
// nothing split across printed pages.
constexpr const char* kStyle = R"(
:root { --ink: #1d2430; --muted: #5b6472; --line: #d9dde3; --panel: #f5f7fa; --accent: #1f77b4; }
* { box-sizing: border-box; }
body { font: 15px/1.45 -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif; color: var(--ink);
       margin: 0 auto; max-width: 1100px; padding: 24px 28px 48px; }
h1 { font-size: 26px; margin: 0 0 4px; }
h2 { font-size: 20px; margin: 36px 0 12px; padding-bottom: 4px; border-bottom: 2px solid var(--line); }
h3 { font-size: 16px; margin: 20px 0 8px; }
.subtitle { color: var(--muted); margin: 0 0 16px; word-break: break-all; }
nav { background: var(--panel); border-radius: 6px; padding: 8px 14px; margin: 12px 0 8px; }
nav a { margin-right: 16px; color: var(--accent); text-decoration: none; white-space: nowrap; }
table { border-collapse: collapse; margin: 8px 0 16px; font-variant-numeric: tabular-nums; }
th, td { border-bottom: 1px solid var(--line); padding: 4px 10px; text-align: left; vertical-align: top; }
th { background: var(--panel); font-weight: 600; }
td.num { text-align: right; }
table.figures { display: block; overflow-x: auto; max-width: 100%; }
.tiles { display: flex; flex-wrap: wrap; gap: 12px; margin: 12px 0; }
.tile { background: var(--panel); border-radius: 8px; padding: 8px 14px; min-width: 110px; }
.tile .label { color: var(--muted); font-size: 13px; }
.tile .value { font-size: 24px; font-weight: 600; }
.tile .note { color: var(--muted); font-size: 12px; }
figure { margin: 0; break-inside: avoid; }
figcaption { color: var(--muted); font-size: 13px; margin-top: 4px; }
.plots { display: grid; grid-template-columns: repeat(auto-fill, minmax(320px, 1fr)); gap: 16px; }
.plots svg, .wide svg { width: 100%; height: auto; border: 1px solid var(--line); border-radius: 4px; }
.wide { display: grid; grid-template-columns: repeat(auto-fill, minmax(480px, 1fr)); gap: 16px; margin-bottom: 16px; }
pre { background: var(--panel); border-radius: 6px; padding: 10px 12px; overflow-x: auto; font-size: 13px; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(200px, 1fr)); gap: 12px; }
.pairs { display: grid; grid-template-columns: repeat(auto-fill, minmax(480px, 1fr)); gap: 16px; }
.grid img, .pairs img { width: 100%; height: auto; border-radius: 4px; background: #333; }
.warn { color: #9a3412; }
.muted { color: var(--muted); }
@media print { body { max-width: none; padding: 0; } nav { display: none; } h2 { break-after: avoid; } }
)";

// The JSON path of `key` below `path`: "stats.AP", "classes[2].AP".
std::string Child(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string ValueCell(const ordered_json& value, const std::string& path) {
  return fmt::format("<td class=\"num\" data-figure=\"{}\" data-value=\"{}\">{}</td>", EscapeHtml(path),
                     EscapeHtml(JsonText(value)), EscapeHtml(ShownValue(value)));
}

constexpr size_t kMaxRows = 50;  // longer arrays: the first rows, the rest is in --json

bool IsTableOfObjects(const ordered_json& v) {
  if (!v.is_array() || v.empty()) return false;
  for (const auto& item : v)
    if (!item.is_object()) return false;
  return true;
}

}  // namespace

std::string EscapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string ShownValue(const ordered_json& value) {
  if (value.is_number_integer() || value.is_number_unsigned()) return JsonText(value);
  if (value.is_number_float()) {
    const double v = value.get<double>();
    if (!std::isfinite(v)) return JsonText(value);
    return std::abs(v) >= 1e5 ? fmt::format("{:.6g}", v) : fmt::format("{:.4f}", v);
  }
  if (value.is_string()) return value.get<std::string>();
  if (value.is_null()) return "-";
  return JsonText(value);
}

HtmlPage::HtmlPage(std::string title, std::string subtitle) : title_(std::move(title)), subtitle_(std::move(subtitle)) {}

void HtmlPage::Section(const std::string& heading, const std::string& id) {
  contents_.emplace_back(id, heading);
  body_ += fmt::format("<h2 id=\"{}\">{}</h2>\n", EscapeHtml(id), EscapeHtml(heading));
}

void HtmlPage::Paragraph(const std::string& text, const std::string& css_class) {
  body_ += css_class.empty() ? "<p>" : fmt::format("<p class=\"{}\">", EscapeHtml(css_class));
  body_ += EscapeHtml(text) + "</p>\n";
}

void HtmlPage::Table(const std::vector<std::vector<std::string>>& rows, const std::string& id) {
  if (rows.empty()) return;
  body_ += id.empty() ? "<table>\n" : fmt::format("<table id=\"{}\">\n", EscapeHtml(id));
  for (size_t r = 0; r < rows.size(); ++r) {
    body_ += "<tr>";
    for (const std::string& cell : rows[r]) body_ += (r == 0 ? "<th>" : "<td>") + EscapeHtml(cell) + (r == 0 ? "</th>" : "</td>");
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlPage::Tiles(const std::vector<Tile>& tiles) {
  body_ += "<div class=\"tiles\">\n";
  for (const Tile& t : tiles) {
    body_ += fmt::format(
        "<div class=\"tile\"><div class=\"label\">{}</div><div class=\"value\" data-figure=\"{}\" "
        "data-value=\"{}\">{}</div>",
        EscapeHtml(t.label), EscapeHtml(t.path), EscapeHtml(JsonText(t.value)), EscapeHtml(ShownValue(t.value)));
    if (!t.note.empty()) body_ += fmt::format("<div class=\"note\">{}</div>", EscapeHtml(t.note));
    body_ += "</div>\n";
  }
  body_ += "</div>\n";
}

void HtmlPage::FigureTables(const ordered_json& figures, const std::string& root_path) {
  if (!figures.is_object()) return;
  // The scalars of this object in one table of name and value.
  std::string scalars;
  for (const auto& [key, value] : figures.items()) {
    if (value.is_structured() && !(value.is_array() && !value.empty() && !value.front().is_structured())) continue;
    scalars += fmt::format("<tr><th>{}</th>{}</tr>\n", EscapeHtml(key), ValueCell(value, Child(root_path, key)));
  }
  if (!scalars.empty()) body_ += "<table class=\"figures\">\n" + scalars + "</table>\n";
  for (const auto& [key, value] : figures.items()) {
    const std::string path = Child(root_path, key);
    if (value.is_object() && !value.empty()) {
      body_ += fmt::format("<h3>{}</h3>\n", EscapeHtml(path));
      FigureTables(value, path);
    } else if (IsTableOfObjects(value)) {
      std::vector<std::string> columns;  // the scalar keys of every row, in first-seen order
      for (const auto& row : value)
        for (const auto& [k, v] : row.items())
          if (!v.is_structured() && std::find(columns.begin(), columns.end(), k) == columns.end()) columns.push_back(k);
      body_ += fmt::format("<h3>{}</h3>\n<table class=\"figures\">\n<tr>", EscapeHtml(path));
      for (const std::string& c : columns) body_ += "<th>" + EscapeHtml(c) + "</th>";
      body_ += "</tr>\n";
      for (size_t i = 0; i < value.size() && i < kMaxRows; ++i) {
        body_ += "<tr>";
        for (const std::string& c : columns) {
          const auto it = value[i].find(c);
          if (it == value[i].end()) body_ += "<td></td>";
          else if (it->is_string()) body_ += "<td>" + EscapeHtml(it->get<std::string>()) + "</td>";
          else body_ += ValueCell(*it, fmt::format("{}[{}].{}", path, i, c));
        }
        body_ += "</tr>\n";
      }
      body_ += "</table>\n";
      if (value.size() > kMaxRows)
        body_ += fmt::format("<p class=\"muted\">the first {} of {} rows; --json has them all</p>\n", kMaxRows,
                             value.size());
    }
  }
}

void HtmlPage::Svg(const std::string& svg, const std::string& caption, const std::string& id) {
  body_ += id.empty() ? "<figure>" : fmt::format("<figure id=\"{}\">", EscapeHtml(id));
  // The XML declaration-free <svg> element goes in as it is: PlotCanvas escapes its text.
  body_ += svg;
  if (!caption.empty()) body_ += "<figcaption>" + EscapeHtml(caption) + "</figcaption>";
  body_ += "</figure>\n";
}

void HtmlPage::Pictures(const std::vector<Picture>& pictures, const std::string& css_class) {
  body_ += fmt::format("<div class=\"{}\">\n", EscapeHtml(css_class));
  for (const Picture& p : pictures) {
    body_ += p.id.empty() ? "<figure>" : fmt::format("<figure id=\"{}\">", EscapeHtml(p.id));
    body_ += fmt::format("<img src=\"data:image/jpeg;base64,{}\" width=\"{}\" height=\"{}\" alt=\"{}\">",
                         formats::EncodeBase64(p.jpeg), p.width, p.height, EscapeHtml(p.caption));
    body_ += "<figcaption>" + EscapeHtml(p.caption) + "</figcaption></figure>\n";
  }
  body_ += "</div>\n";
}

std::string HtmlPage::Html() const {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<meta name=\"generator\" content=\"graspkit report\">\n";
  html += "<title>" + EscapeHtml(title_) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  html += "<h1>" + EscapeHtml(title_) + "</h1>\n<p class=\"subtitle\">" + EscapeHtml(subtitle_) + "</p>\n";
  if (contents_.size() > 1) {
    html += "<nav>";
    for (const auto& [id, heading] : contents_)
      html += fmt::format("<a href=\"#{}\">{}</a>", EscapeHtml(id), EscapeHtml(heading));
    html += "</nav>\n";
  }
  return html + body_ + "</body>\n</html>\n";
}

Status HtmlPage::Write(const std::filesystem::path& path, Overwrite overwrite) const {
  GRASPKIT_TRY(AtomicOutput out, AtomicOutput::Create(path, overwrite));
  GRASPKIT_RETURN_IF_ERROR(WriteFile(out.staging(), Html()));
  return out.Commit();
}

}  // namespace graspkit::report
