// SPDX-License-Identifier: MIT
#include "report/calib_page.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/files.h"
#include "core/json_text.h"
#include "formats/json_support.h"
#include "report/charts.h"
#include "report/figure_tiles.h"
#include "report/html_page.h"

namespace graspkit::report {
namespace {

using nlohmann::ordered_json;
using infer::PlotCanvas;
using infer::Rgb;

std::string Numbers(const ordered_json& values, const char* format) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : ", ") + fmt::format(fmt::runtime(format), v.get<double>());
  return out;
}

// Every corner's residual as an arrow from its detected pixel, `gain` times longer than the
// error; outlier poses in red.
PlotCanvas ResidualPlot(const ordered_json& per_pose, double& gain_out) {
  double max_u = 1, max_v = 1, rms = 0;
  size_t n = 0;
  for (const auto& pose : per_pose)
    for (const auto& r : pose.value("residuals_px", ordered_json::array())) {
      max_u = std::max(max_u, r[0].get<double>());
      max_v = std::max(max_v, r[1].get<double>());
      if (pose.value("outlier", false)) continue;  // the scale follows the poses that fit
      rms += std::pow(r[2].get<double>(), 2) + std::pow(r[3].get<double>(), 2);
      ++n;
    }
  rms = n ? std::sqrt(rms / n) : 1;
  const double width = 640, scale = width / (max_u * 1.05), height = max_v * 1.05 * scale + 60;
  // Arrows of the RMS error drawn 20 px long on the canvas.
  const double gain = std::max(1.0, std::round(20 / std::max(rms * scale, 1e-9)));
  gain_out = gain;
  PlotCanvas c(static_cast<int>(width), static_cast<int>(height));
  c.Text(Point(width / 2, 24), fmt::format("corner residuals over the image (arrows x{:.0f})", gain), 16, "middle");
  c.Rect(Point(0, 40), Point(max_u * 1.05 * scale, 40 + max_v * 1.05 * scale), Rgb{250, 250, 250},
         Rgb{200, 200, 200});
  for (const auto& pose : per_pose) {
    const bool bad = pose.value("outlier", false);
    const Rgb colour = bad ? Rgb{214, 39, 40} : Rgb{31, 119, 180};
    for (const auto& r : pose.value("residuals_px", ordered_json::array())) {
      const Point a(r[0].get<double>() * scale, 40 + r[1].get<double>() * scale);
      const Point b = a + Point(r[2].get<double>(), r[3].get<double>()) * (gain * scale);
      c.Line(a, b, colour, 1.2);
      c.Rect(a - Point(1, 1), a + Point(1, 1), colour, colour);
    }
  }
  return c;
}

void TransformTable(const ordered_json& t, HtmlPage& page) {
  std::vector<std::vector<std::string>> rows = {{"", "value"}};
  rows.push_back({"convention", t.value("convention", "")});
  if (t.contains("translation_mm")) rows.push_back({"translation (mm)", Numbers(t["translation_mm"], "{:.3f}")});
  if (t.contains("rpy_deg")) rows.push_back({"roll, pitch, yaw (deg)", Numbers(t["rpy_deg"], "{:.4f}")});
  if (t.contains("quaternion_xyzw")) rows.push_back({"quaternion x, y, z, w", Numbers(t["quaternion_xyzw"], "{:.6f}")});
  page.Table(rows);
  if (t.contains("matrix")) {
    std::vector<std::vector<std::string>> m = {{"matrix", "", "", ""}};
    for (const auto& row : t["matrix"]) {
      std::vector<std::string> cells;
      for (const auto& v : row) cells.push_back(fmt::format("{:.6f}", v.get<double>()));
      m.push_back(cells);
    }
    page.Table(m);
  }
}

void HandEyePage(const ordered_json& f, HtmlPage& page) {
  page.Section("Summary", "summary");
  std::vector<HtmlPage::Tile> tiles = {{"reprojection RMS (px)", "rms_reprojection_px", f.value("rms_reprojection_px", ordered_json()), "poses used"},
                                       {"poses used", "poses_used", f["poses_used"], fmt::format("of {}", JsonText(f["poses"]))}};
  if (f.contains("pnp_consistency")) {
    tiles.push_back({"PnP consistency (mm)", "pnp_consistency.mean_mm", f["pnp_consistency"]["mean_mm"], "mean"});
    tiles.push_back({"PnP consistency (deg)", "pnp_consistency.mean_deg", f["pnp_consistency"]["mean_deg"], "mean"});
  }
  // Leave-one-out figures (issue 18): each pose predicted by the solve without it.
  if (f.contains("held_out") && f["held_out"].is_object()) {
    const ordered_json& h = f["held_out"];
    if (h.contains("rms_reprojection_px") && h["rms_reprojection_px"].is_number())
      tiles.push_back({"held-out RMS (px)", "held_out.rms_reprojection_px", h["rms_reprojection_px"], "leave-one-out"});
    tiles.push_back({"held-out PnP (mm)", "held_out.pnp_consistency.mean_mm", h["pnp_consistency"]["mean_mm"], "mean"});
  }
  page.Tiles(tiles);
  if (f.contains("noise_selection") && f["noise_selection"].contains("reason") &&
      !f["noise_selection"]["reason"].get<std::string>().empty())
    page.Paragraph("noise model " + f["noise_selection"].value("model", "") + ": " +
                       f["noise_selection"]["reason"].get<std::string>(),
                   "muted");
  const std::string name = f.value("transform", "");
  if (f.contains(name)) {
    page.Section(name, "transform");
    TransformTable(f[name], page);
    std::vector<std::vector<std::string>> std_rows = {{"standard deviation", "x", "y", "z"}};
    if (f.contains("std_translation_mm")) {
      std::vector<std::string> row = {"translation (mm)"};
      for (const auto& v : f["std_translation_mm"]) row.push_back(fmt::format("{:.3f}", v.get<double>()));
      std_rows.push_back(row);
    }
    if (f.contains("std_rotation_deg")) {
      std::vector<std::string> row = {"rotation (deg)"};
      for (const auto& v : f["std_rotation_deg"]) row.push_back(fmt::format("{:.4f}", v.get<double>()));
      std_rows.push_back(row);
    }
    page.Table(std_rows);
    page.Paragraph(f.value("std_frame", ""), "muted");
    if (f.contains("static_transform_publisher")) page.Raw("<pre>" + EscapeHtml(f["static_transform_publisher"].get<std::string>()) + "</pre>\n");
  }
  const ordered_json& poses = f.value("per_pose", ordered_json::array());
  std::vector<Bar> rms, mm;
  for (const auto& p : poses) {
    const bool bad = p.value("outlier", false);
    const std::string label = p.value("name", "?") + (p.value("used", true) ? "" : " (dropped)");
    if (p.contains("rms_px")) rms.push_back({label, p["rms_px"].get<double>(), bad});
    mm.push_back({label, p.value("pnp_mm", 0.0), bad});
  }
  page.Section("Poses", "poses");
  page.Raw("<div class=\"wide\">\n");
  if (!rms.empty())
    page.Svg(BarChart("reprojection RMS per pose", rms, " px", f.value("rms_reprojection_px", 0.0), "overall").ToSvg(),
             "outliers in red", "pose-rms");
  page.Svg(BarChart("PnP consistency per pose: chain vs. its own PnP", mm, " mm").ToSvg(), "outliers in red", "pose-pnp");
  page.Raw("</div>\n");
  bool any_residuals = false;
  for (const auto& p : poses) any_residuals = any_residuals || p.contains("residuals_px");
  if (any_residuals) {
    double gain = 1;
    const PlotCanvas plot = ResidualPlot(poses, gain);
    page.Raw("<div class=\"wide\">\n");
    page.Svg(plot.ToSvg(),
             fmt::format("each corner's projected minus detected pixel, {:.0f} times longer; outlier poses in red; a "
                         "pattern (a swirl, all one way at the edges) means a model error, noise means noise",
                         gain),
             "residuals");
    page.Raw("</div>\n");
  }
}

void IntrinsicsPage(const ordered_json& f, HtmlPage& page) {
  page.Section("Summary", "summary");
  page.Tiles({{"reprojection RMS (px)", "rms_reprojection_px", f["rms_reprojection_px"], "graspkit (Ceres)"},
              {"OpenCV's RMS (px)", "opencv_rms_reprojection_px", f.value("opencv_rms_reprojection_px", ordered_json()), "calibrateCamera"},
              {"images with the board", "images_with_board", f["images_with_board"], fmt::format("of {}", JsonText(f["images"]))}});
  std::vector<Bar> rms;
  for (const auto& p : f.value("per_image", ordered_json::array()))
    rms.push_back({p.value("name", "?"), p.value("rms_px", 0.0), p.value("outlier", false)});
  page.Section("Images", "images");
  page.Raw("<div class=\"wide\">\n");
  page.Svg(BarChart("reprojection RMS per image", rms, " px", f.value("rms_reprojection_px", 0.0), "overall").ToSvg(),
           "outliers in red", "image-rms");
  page.Raw("</div>\n");
}

}  // namespace

Status WriteCalibPage(const std::filesystem::path& result_json, const PageOptions& options, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  GRASPKIT_TRY(const std::string text, ReadFile(result_json));
  GRASPKIT_RETURN_IF_ERROR(formats::ParseJson(text, result_json.string()));  // its checks and messages
  const ordered_json whole = ordered_json::parse(text);  // in the command's order
  const ordered_json& f = whole.contains("result") && whole["result"].is_object() ? whole["result"] : whole;
  const bool hand_eye = f.contains("per_pose") && f.contains("transform");
  const bool intrinsics = f.contains("per_image") && f.contains("camera") && f.contains("rms_reprojection_px");
  if (!hand_eye && !intrinsics)
    return Fail("not the --json of graspkit calib hand-eye or calib intrinsics (no per_pose and transform, no "
                "per_image and camera)", result_json);
  HtmlPage page(options.title.empty() ? (hand_eye ? "Hand-eye calibration: " + f.value("setup", std::string())
                                                  : "Camera intrinsics: " + f.value("board", std::string()))
                                      : options.title,
                options.command);
  if (hand_eye) HandEyePage(f, page);
  else IntrinsicsPage(f, page);
  if (whole.contains("warnings") && whole["warnings"].is_array() && !whole["warnings"].empty()) {
    page.Section("Warnings", "warnings");
    for (const auto& w : whole["warnings"]) page.Paragraph(w.is_string() ? w.get<std::string>() : JsonText(w), "warn");
  }
  page.Section("All figures", "figures");
  page.Paragraph("What the calib command's --json printed under \"result\" (residual vectors left out).", "muted");
  ordered_json shown = f;
  if (shown.contains("per_pose"))
    for (auto& p : shown["per_pose"]) p.erase("residuals_px");
  page.FigureTables(shown, "");
  GRASPKIT_RETURN_IF_ERROR(page.Write(options.out, options.overwrite));
  report.figures()["page"] = options.out.string();
  report.figures()["kind"] = hand_eye ? "hand-eye" : "intrinsics";
  return {};
}

}  // namespace graspkit::report
