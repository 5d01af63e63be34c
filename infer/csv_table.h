// SPDX-License-Identifier: MIT
// The small CSV files the evaluator reads (timing logs, grasp-point sequences): a header
// line naming the columns, then comma-separated fields (no quoting; blank lines and lines
// starting with '#' are skipped; fields are trimmed).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"

namespace graspkit::infer {

struct CsvRow {
  int line = 0;  // 1-based line in the file
  std::vector<std::string> fields;
};

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;

  // Index of column `name`, or -1.
  int Column(const std::string& name) const;
  // Fails naming the file when a required column is absent.
  Result<int> RequireColumn(const std::string& name) const;
  // The field as a finite number, or an error naming file, line and column.
  Result<double> Number(const CsvRow& row, int column) const;
};

// Fails on an unreadable or empty file and on rows whose field count differs from the
// header's.
Result<CsvTable> ReadCsv(const std::filesystem::path& path);

}  // namespace graspkit::infer
