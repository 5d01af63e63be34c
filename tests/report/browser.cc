// SPDX-License-Identifier: MIT
#include "tests/report/browser.h"

#include <cstdlib>
#include <regex>

#include "formats/base64.h"
#include "tests/kit/test_kit.h"

namespace graspkit::testing {
namespace {

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string Unescape(std::string s) {
  const std::pair<const char*, const char*> entities[] = {{"&quot;", "\""}, {"&#39;", "'"}, {"&lt;", "<"},
                                                          {"&gt;", ">"},   {"&amp;", "&"}};
  for (const auto& [from, to] : entities)
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1)) s.replace(at, std::string(from).size(), to);
  return s;
}

// Runs chromium headless on `page` with `mode` (--dump-dom or --screenshot=...), stdout and
// stderr to files in `tmp`.
int Chromium(const std::filesystem::path& page, const std::string& mode, const TempDir& tmp, int height) {
  const std::string command =
      "timeout 120 " + Quote(ChromiumBinary().string()) + " --headless=new --no-sandbox --disable-gpu --hide-scrollbars" +
      " --no-first-run --user-data-dir=" + Quote((tmp / "profile").string()) + " --enable-logging=stderr --v=0" +
      " --window-size=1200," + std::to_string(height) + " " + mode + " " +
      Quote("file://" + std::filesystem::absolute(page).string()) + " >" + Quote((tmp / "out").string()) + " 2>>" +
      Quote((tmp / "err").string()) + " </dev/null";
  return std::system(command.c_str());
}

}  // namespace

std::filesystem::path ChromiumBinary() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (std::filesystem::exists(candidate)) return candidate;
  return {};
}

BrowserLoad LoadInChromium(const std::filesystem::path& page, const std::filesystem::path& screenshot,
                           int screenshot_height) {
  BrowserLoad load;
  TempDir tmp;
  WriteText(tmp / "err", "");
  const int status = Chromium(page, "--dump-dom", tmp, 2000);
  load.dom = ReadText(tmp / "out");
  if (!screenshot.empty()) {
    std::filesystem::create_directories(screenshot.parent_path());
    Chromium(page, "--screenshot=" + Quote(screenshot.string()), tmp, screenshot_height);
  }
  load.log = ReadText(tmp / "err");
  // Console messages: "[...:INFO:CONSOLE:12] "message", source: file:///... (12)".
  const std::regex console(R"(:CONSOLE[:(][^\]]*\] (.*))");
  for (std::sregex_iterator it(load.log.begin(), load.log.end(), console), end; it != end; ++it)
    load.console.push_back((*it)[1]);
  load.ok = status == 0 && load.dom.find("</html>") != std::string::npos;
  return load;
}

// Scanned by hand: libstdc++'s std::regex recurses once per character matched, and an
// <img> tag carries 100 KB of base64.
std::vector<std::pair<std::string, nlohmann::ordered_json>> DomFigures(const std::string& dom) {
  std::vector<std::pair<std::string, nlohmann::ordered_json>> out;
  const std::string figure = "data-figure=\"", value = "data-value=\"";
  for (size_t at = dom.find(figure); at != std::string::npos; at = dom.find(figure, at + 1)) {
    const size_t start = dom.rfind('<', at), end = dom.find('>', at);
    const std::string tag = dom.substr(start, end - start);
    const size_t name = tag.find(figure) + figure.size(), v = tag.find(value);
    if (v == std::string::npos) continue;
    const size_t v0 = v + value.size();
    out.emplace_back(Unescape(tag.substr(name, tag.find('"', name) - name)),
                     nlohmann::ordered_json::parse(Unescape(tag.substr(v0, tag.find('"', v0) - v0))));
  }
  return out;
}

nlohmann::ordered_json FigureAt(const nlohmann::ordered_json& figures, const std::string& path) {
  const nlohmann::ordered_json* at = &figures;
  size_t pos = 0;
  while (pos < path.size()) {
    if (path[pos] == '.') ++pos;
    if (path[pos] == '[') {
      const size_t close = path.find(']', pos);
      const size_t index = std::stoul(path.substr(pos + 1, close - pos - 1));
      if (!at->is_array() || index >= at->size()) return nullptr;
      at = &(*at)[index];
      pos = close + 1;
      continue;
    }
    const size_t end = path.find_first_of(".[", pos);
    const std::string key = path.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? path.size() : end;
    if (key == "length" && at->is_array()) return at->size();
    if (!at->is_object() || !at->contains(key)) return nullptr;
    at = &(*at)[key];
  }
  return *at;
}

std::vector<std::string> DomJpegs(const std::string& dom) {
  std::vector<std::string> out;
  const std::string src = "src=\"data:image/jpeg;base64,";
  for (size_t at = dom.find(src); at != std::string::npos; at = dom.find(src, at + 1)) {
    const size_t begin = at + src.size();
    const auto bytes = formats::DecodeBase64(std::string_view(dom).substr(begin, dom.find('"', begin) - begin));
    out.push_back(bytes ? *bytes : std::string());
  }
  return out;
}

}  // namespace graspkit::testing
