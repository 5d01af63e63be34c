// SPDX-License-Identifier: MIT
#include "infer/csv_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "core/files.h"

namespace graspkit::infer {
namespace {

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

int CsvTable::Column(const std::string& name) const {
  auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : int(it - header.begin());
}

Result<int> CsvTable::RequireColumn(const std::string& name) const {
  const int c = Column(name);
  if (c < 0) return Fail(fmt::format("no column '{}' in the header ({})", name, fmt::join(header, ",")), path, "line 1");
  return c;
}

Result<double> CsvTable::Number(const CsvRow& row, int column) const {
  const std::string& s = row.fields[column];
  double v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    return Fail(fmt::format("{} '{}' is not a finite number", header[column], s), path,
                fmt::format("line {}", row.line));
  return v;
}

Result<CsvTable> ReadCsv(const std::filesystem::path& path) {
  GRASPKIT_TRY(std::string text, ReadFile(path));
  CsvTable table;
  table.path = path.string();
  std::stringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    std::vector<std::string> fields = Split(trimmed);
    if (table.header.empty()) {
      table.header = std::move(fields);
      continue;
    }
    if (fields.size() != table.header.size())
      return Fail(fmt::format("{} fields where the header has {}", fields.size(), table.header.size()), path,
                  fmt::format("line {}", number));
    table.rows.push_back(CsvRow{number, std::move(fields)});
  }
  if (table.header.empty()) return Fail("empty file (a header line is needed)", path);
  return table;
}

}  // namespace graspkit::infer
