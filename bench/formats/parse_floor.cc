// SPDX-License-Identifier: MIT
// The floor a conversion is measured against: read every label file's bytes and parse
// them, on all cores with oneTBB as graspkit's readers do, and nothing else. With the
// parsers graspkit's readers use (the default: formats::ScanXml for .xml, formats::ParseJson
// for .json, simdjson copied into nlohmann's tree; for EXT = coco, the .json files parsed
// by simdjson's DOM, which the COCO reader walks) or with the reference libraries they
// replaced (tinyxml2, nlohmann-json's own parser).
//
// With --write-each OUT it also writes one label file of BYTES bytes into OUT for every
// image (every file read; for coco, every entry of "images"), with core::WriteFile as
// graspkit's writers do: the least a conversion to a format of one label file per image
// (YOLO, DOTA) pays, since it must create those files.
//
// usage: parse_floor FOLDER EXT [graspkit|reference] [--write-each OUT [BYTES=200]]
//   (EXT = xml, json or coco; prints files, bytes, seconds; for coco the reference parser is
//   nlohmann-json's)
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <simdjson.h>
#include <tbb/parallel_for.h>
#include <tinyxml2.h>

#include "core/files.h"
#include "formats/json_support.h"
#include "formats/xml_scan.h"

namespace {

// Parses one file's text; false when the parser rejects it.
bool Parse(const std::string& text, const std::string& file, const std::string& ext, bool reference) {
  if (ext == "xml" && !reference && graspkit::formats::ScanXml(text)) return true;
  if (ext == "json" && !reference) return graspkit::formats::ParseJson(text, file).has_value();
  if (ext == "xml") {  // the reference parser, and graspkit's fallback when the scanner gives up
    tinyxml2::XMLDocument doc;
    doc.Parse(text.data(), text.size());
    return doc.RootElement() != nullptr;
  }
  return !nlohmann::json::parse(text, nullptr, false).is_discarded();
}

}  // namespace

int main(int argc, char** argv) {
  auto usage = [] {
    std::fprintf(stderr, "usage: parse_floor FOLDER EXT [graspkit|reference] [--write-each OUT [BYTES=200]]\n");
    return 2;
  };
  if (argc < 3) return usage();
  const std::string ext = argv[2];
  bool reference = false;
  std::filesystem::path write_each;
  size_t label_bytes = 200;
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "graspkit" || arg == "reference") {
      reference = arg == "reference";
    } else if (arg == "--write-each" && i + 1 < argc) {
      write_each = argv[++i];
      if (i + 1 < argc) label_bytes = std::stoul(argv[++i]);
    } else {
      return usage();
    }
  }
  const std::string label = std::string(label_bytes > 0 ? label_bytes - 1 : 0, '0') + "\n";
  auto write_label = [&](const std::string& stem) {
    if (!write_each.empty() && !graspkit::WriteFile(write_each / (stem + ".txt"), label)) std::abort();
  };

  const auto start = std::chrono::steady_clock::now();
  if (!write_each.empty()) std::filesystem::create_directories(write_each);
  auto files = graspkit::ListFiles(argv[1], {ext == "coco" ? ".json" : "." + ext});
  if (!files) {
    std::fprintf(stderr, "parse_floor: %s\n", files.error().ToString().c_str());
    return 1;
  }
  std::atomic<size_t> bytes{0}, parsed{0};
  if (ext == "coco") {  // one file, its images written on all cores
    for (const auto& file : *files) {
      if (reference) {  // nlohmann-json's parser, which the COCO reader replaced
        const auto text = graspkit::ReadFile(file);
        if (!text) continue;
        const nlohmann::json root = nlohmann::json::parse(*text, nullptr, false);
        if (root.is_discarded() || !root.contains("images")) continue;
        bytes += text->size();
        parsed += 1;
        tbb::parallel_for(size_t{0}, root["images"].size(), [&](size_t i) { write_label(fmt::format("{:012}", i)); });
        continue;
      }
      simdjson::padded_string text;
      simdjson::dom::parser parser;
      simdjson::dom::element root;
      simdjson::dom::array images;
      if (simdjson::padded_string::load(file.string()).get(text) || parser.parse(text).get(root) ||
          root["images"].get_array().get(images))
        continue;
      bytes += text.size();
      parsed += 1;
      tbb::parallel_for(size_t{0}, images.size(), [&](size_t i) { write_label(fmt::format("{:012}", i)); });
    }
  } else {
    tbb::parallel_for(size_t{0}, files->size(), [&](size_t i) {
      const auto text = graspkit::ReadFile((*files)[i]);
      if (!text) return;
      bytes += text->size();
      write_label((*files)[i].stem().string());
      parsed += Parse(*text, (*files)[i].string(), ext, reference);
    });
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu files, %zu bytes, %.3f s\n", files->size(), bytes.load(), seconds);
  return parsed == 0;
}
