// SPDX-License-Identifier: MIT
// The floor a conversion is measured against: read every label file's bytes and parse
// them, on all cores with oneTBB as graspkit's readers do, and nothing else. With the
// parsers graspkit's readers use (the default: formats::ScanXml for .xml, formats::ParseJson
// for .json, simdjson copied into nlohmann's tree) or with the reference libraries they
// replaced (tinyxml2, nlohmann-json's own parser).
//
// usage: parse_floor FOLDER EXT [graspkit|reference]   (EXT = xml or json; prints files, bytes, seconds)
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>
#include <tinyxml2.h>

#include "core/files.h"
#include "formats/json_support.h"
#include "formats/xml_scan.h"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: parse_floor FOLDER EXT [graspkit|reference]\n");
    return 2;
  }
  const bool reference = argc == 4 && std::string(argv[3]) == "reference";
  const auto start = std::chrono::steady_clock::now();
  const std::string ext = std::string(".") + argv[2];
  auto files = graspkit::ListFiles(argv[1], {ext});
  if (!files) {
    std::fprintf(stderr, "parse_floor: %s\n", files.error().ToString().c_str());
    return 1;
  }
  std::atomic<size_t> bytes{0}, elements{0};
  tbb::parallel_for(size_t{0}, files->size(), [&](size_t i) {
    const auto text = graspkit::ReadFile((*files)[i]);
    if (!text) return;
    bytes += text->size();
    if (ext == ".xml" && !reference) {
      const auto scanned = graspkit::formats::ScanXml(*text);
      if (scanned) {
        elements += 1;
        return;
      }
    }
    if (ext == ".json" && !reference) {
      elements += graspkit::formats::ParseJson(*text, (*files)[i].string()).has_value();
      return;
    }
    if (ext == ".xml") {  // the reference parser, and graspkit's fallback when the scanner gives up
      tinyxml2::XMLDocument doc;
      doc.Parse(text->data(), text->size());
      elements += doc.RootElement() != nullptr;
    } else {
      elements += nlohmann::json::parse(*text).size();
    }
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu files, %zu bytes, %.3f s\n", files->size(), bytes.load(), seconds);
  return elements == 0;
}
