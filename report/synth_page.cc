// SPDX-License-Identifier: MIT
#include "report/synth_page.h"

#include <atomic>
#include <map>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "annotate/draw.h"
#include "core/files.h"
#include "core/json_text.h"
#include "core/progress.h"
#include "formats/convert.h"
#include "formats/io.h"
#include "formats/json_support.h"
#include "report/figure_tiles.h"
#include "report/html_page.h"
#include "report/thumbnails.h"

namespace graspkit::report {
namespace {

using nlohmann::ordered_json;
namespace fs = std::filesystem;

// How the run read its input, from the "read" object of DST.graspkit.json.
Result<formats::ReadOptions> ReadOptionsOf(const ordered_json& read) {
  formats::ReadOptions options;
  if (!read.is_object()) return options;
  if (read.contains("format") && read["format"].is_string()) {
    GRASPKIT_TRY(options.format, formats::ParseFormat(read["format"].get<std::string>()));
  }
  if (read.contains("voc_offset") && read["voc_offset"].is_string()) {
    GRASPKIT_TRY(options.voc_offset, formats::ParseVocOffset(read["voc_offset"].get<std::string>()));
  }
  if (read.contains("class_names") && read["class_names"].is_array())
    for (const auto& n : read["class_names"])
      if (n.is_string()) options.class_names.push_back(n.get<std::string>());
  options.lenient = read.value("lenient", false);
  return options;
}

cv::Mat Drawn(const Dataset& dataset, const Sample& sample, std::atomic<int64_t>& missing) {
  bool absent = false;
  cv::Mat image = annotate::LoadSampleImage(dataset, sample, absent);
  missing += absent;
  Report ignored;
  annotate::DrawSample(image, dataset, sample, nullptr, annotate::DrawOptions{}, ignored);
  return image;
}

// augment names copy k of <stem> "<stem>_aug<k>": the source sample of each output sample.
std::map<size_t, size_t> SourceOf(const Dataset& output, const Dataset& source) {
  std::map<std::string, size_t> by_stem;
  for (size_t i = 0; i < source.samples.size(); ++i) by_stem.emplace(source.samples[i].Stem(), i);
  std::map<size_t, size_t> out;
  for (size_t o = 0; o < output.samples.size(); ++o) {
    const std::string stem = output.samples[o].Stem();
    const size_t at = stem.rfind("_aug");
    if (at == std::string::npos || at + 4 >= stem.size() ||
        stem.find_first_not_of("0123456789", at + 4) != std::string::npos)
      continue;
    const auto it = by_stem.find(stem.substr(0, at));
    if (it != by_stem.end()) out.emplace(o, it->second);
  }
  return out;
}

}  // namespace

Status WriteSynthPage(const SynthPageInputs& in, const PageOptions& options, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  ThreadLimit thread_limit(options.threads);
  const fs::path config_path = formats::ConfigPathFor(in.output);
  GRASPKIT_TRY(const std::string config_text, ReadFile(config_path));
  GRASPKIT_RETURN_IF_ERROR(formats::ParseJson(config_text, config_path.string()));  // its checks and messages
  const ordered_json config = ordered_json::parse(config_text);
  const std::string command = config.value("command", "");
  if (command != "augment" && command != "composite")
    return Fail("not the configuration of an augment or composite output (command: '" + command + "')", config_path);
  formats::ReadOptions output_read;
  if (config.contains("write") && config["write"].contains("format")) {
    GRASPKIT_TRY(output_read.format, formats::ParseFormat(config["write"]["format"].get<std::string>()));
  }
  Report info;
  GRASPKIT_TRY(const Dataset output, formats::Read(in.output, output_read, info));
  formats::Describe(output, info);
  Dataset source;
  std::map<size_t, size_t> pairs;
  if (command == "augment") {
    const fs::path source_path = in.source.empty() ? fs::path(config.value("source", "")) : in.source;
    GRASPKIT_TRY(const formats::ReadOptions read, ReadOptionsOf(config.value("read", ordered_json())));
    Report ignored;
    GRASPKIT_TRY(source, formats::Read(source_path, read, ignored));
    pairs = SourceOf(output, source);
  }

  HtmlPage page(options.title.empty() ? (command == "augment" ? "Augmented: " : "Composite scenes: ") +
                                            in.output.filename().string()
                                      : options.title,
                options.command);
  page.Section("Summary", "summary");
  std::vector<HtmlPage::Tile> tiles = {{"images", "info.samples", info.figures()["samples"], "written"},
                                       {"objects", "info.objects", info.figures()["objects"], "written"}};
  if (command == "augment") {
    tiles.push_back({"source images", "source.samples", ordered_json(source.samples.size()), ""});
    tiles.push_back({"source objects", "source.objects", ordered_json(source.ObjectCount()), ""});
  }
  page.Tiles(tiles);
  const ordered_json counts = config.value("counts", ordered_json::object());
  if (!counts.empty()) {
    page.Paragraph("What the run counted (DST.graspkit.json's counts, as the command printed them):", "muted");
    page.FigureTables(counts, "counts");
  }

  // Pictures: augment, the first pairs in output order; composite, the first scenes.
  std::vector<size_t> shown;
  for (size_t o = 0; o < output.samples.size() && shown.size() < size_t(options.max_images); ++o)
    if (command == "composite" || pairs.count(o)) shown.push_back(o);
  std::vector<HtmlPage::Picture> pictures(shown.size());
  std::atomic<int64_t> missing{0};
  {
    ProgressBar bar("pictures", int64_t(shown.size()), options.progress);
    tbb::parallel_for(size_t(0), shown.size(), [&](size_t k) {
      const Sample& out = output.samples[shown[k]];
      cv::Mat after = Drawn(output, out, missing);
      if (command == "augment") {
        const Sample& before = source.samples[pairs.at(shown[k])];
        pictures[k] = Thumbnail(SideBySide(Drawn(source, before, missing), after), 2 * options.thumb_px,
                                options.jpeg_quality,
                                fmt::format("{} ({} objects) -> {} ({} objects)", before.image_path,
                                            before.objects.size(), out.image_path, out.objects.size()));
      } else {
        pictures[k] = Thumbnail(after, options.thumb_px, options.jpeg_quality,
                                fmt::format("{} ({} objects)", out.image_path, out.objects.size()));
      }
      pictures[k].id = fmt::format("picture-{}", k);
      bar.Tick();
    });
  }
  page.Section(command == "augment" ? "Before and after" : "Scenes", "pictures");
  page.Paragraph(command == "augment"
                     ? fmt::format("{} of the {} augmented images, each beside the input it came from (left), labels "
                                   "drawn as graspkit draw draws them.", pictures.size(), pairs.size())
                     : fmt::format("{} of the {} scenes, labels drawn as graspkit draw draws them.", pictures.size(),
                                   output.samples.size()),
                 "muted");
  page.Pictures(pictures, command == "augment" ? "pairs" : "grid");
  page.Section("Configuration", "configuration");
  ordered_json effective = config;
  effective.erase("counts");
  page.Raw("<pre>" + EscapeHtml(JsonText(effective, 2)) + "</pre>\n");
  page.Section("All figures", "figures");
  page.Paragraph("What graspkit info --json prints of the output, under \"result\".", "muted");
  page.FigureTables(info.figures(), "info");
  GRASPKIT_RETURN_IF_ERROR(page.Write(options.out, options.overwrite));
  report.figures()["page"] = options.out.string();
  report.figures()["info"] = info.figures();
  report.figures()["counts"] = counts;
  report.Count("pictures drawn", int64_t(pictures.size()));
  report.Count("images missing (drawn on a blank canvas)", missing);
  return {};
}

}  // namespace graspkit::report
