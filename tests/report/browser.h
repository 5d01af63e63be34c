// SPDX-License-Identifier: MIT
// A page as Debian's chromium (headless) sees it: the DOM after parsing, the console, a
// screenshot. For the report tests; skipped when chromium is not installed.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace graspkit::testing {

// The chromium binary, or empty when none is installed.
std::filesystem::path ChromiumBinary();

struct BrowserLoad {
  bool ok = false;     // chromium ran and printed a document
  std::string dom;     // the serialized DOM (--dump-dom)
  std::vector<std::string> console;  // every console message (errors included)
  std::string log;     // chromium's stderr, for failure messages
};

// Loads `page` in headless chromium at 1200 px wide; writes a full-page screenshot
// (1200 x `screenshot_height` px) to `screenshot` when not empty.
BrowserLoad LoadInChromium(const std::filesystem::path& page, const std::filesystem::path& screenshot,
                           int screenshot_height = 3000);

// Every (data-figure, data-value) pair of the DOM, the value parsed as JSON.
std::vector<std::pair<std::string, nlohmann::ordered_json>> DomFigures(const std::string& dom);

// The value at a page's figure path in `figures` ("stats.AP", "classes[2].AP",
// "info.classes.length" for an array's length); null when absent.
nlohmann::ordered_json FigureAt(const nlohmann::ordered_json& figures, const std::string& path);

// The bytes of every <img src="data:image/jpeg;base64,..."> of the DOM.
std::vector<std::string> DomJpegs(const std::string& dom);

}  // namespace graspkit::testing
