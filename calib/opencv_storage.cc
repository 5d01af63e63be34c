// SPDX-License-Identifier: MIT
#include "calib/opencv_storage.h"

#include <cstdlib>
#include <sstream>

#include <fmt/format.h>
#include <tinyxml2.h>
#include <yaml-cpp/yaml.h>

#include "calib/json_parse.h"

namespace graspkit::calib {
namespace {

namespace fs = std::filesystem;

// A number when the whole text is one, else the text.
nlohmann::json Scalar(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end != begin && *end == '\0') return v;
  return text;
}

Result<nlohmann::json> XmlTree(const std::string& text, const fs::path& path) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    return Fail(fmt::format("not well-formed XML: {}", doc.ErrorStr()), path, fmt::format("line {}", doc.ErrorLineNum()));
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "opencv_storage")
    return Fail("an OpenCV XML file has <opencv_storage> as its root", path);
  nlohmann::json tree = nlohmann::json::object();
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* type = e->Attribute("type_id");
    if (!type || std::string(type) != "opencv-matrix") {
      tree[e->Name()] = Scalar(e->GetText() ? e->GetText() : "");
      continue;
    }
    nlohmann::json m = nlohmann::json::object();
    for (const char* key : {"rows", "cols", "dt"}) {
      const tinyxml2::XMLElement* child = e->FirstChildElement(key);
      if (child && child->GetText()) m[key] = Scalar(child->GetText());
    }
    nlohmann::json data = nlohmann::json::array();
    const tinyxml2::XMLElement* values = e->FirstChildElement("data");
    std::istringstream in(values && values->GetText() ? values->GetText() : "");
    for (std::string word; in >> word;) data.push_back(Scalar(word));
    m["data"] = data;
    tree[e->Name()] = m;
  }
  return tree;
}

Result<nlohmann::json> YamlTree(std::string text, const fs::path& path) {
  // "%YAML:1.0" is OpenCV's own header (YAML's directive is "%YAML 1.0"): a comment here.
  if (text.rfind("%YAML:", 0) == 0) text[0] = '#';
  try {
    return YamlToJson(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    return Fail(e.msg, path, fmt::format("line {}", e.mark.line + 1));
  }
}

}  // namespace

Result<nlohmann::json> ReadOpenCvStorage(const std::string& text, const fs::path& path) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<') return XmlTree(text, path);
  if (first != std::string::npos && text[first] == '{') return ParseJsonText(text, path);
  return YamlTree(text, path);
}

}  // namespace graspkit::calib
