// SPDX-License-Identifier: MIT
// `graspkit report dataset`: the page of a labelled dataset. Its numbers are what
// `graspkit info` and `graspkit lint` print (the same calls, formats::Describe and
// annotate::Lint); its pictures are the images the findings concern and an even sample
// of the whole dataset, labels drawn as `graspkit draw` draws them.
#pragma once

#include <filesystem>

#include "annotate/lint.h"
#include "core/error.h"
#include "core/report.h"
#include "formats/format.h"
#include "report/page_options.h"

namespace graspkit::report {

struct DatasetPageInputs {
  std::filesystem::path path;  // the dataset: a folder or a label file
  formats::ReadOptions read;
  annotate::LintOptions lint;  // its format, class names and offset follow `read`
};

// Writes the page to page.out; `report` gets the figures of info and lint (under "info"
// and "lint", as their --json print them) and the page's counts.
Status WriteDatasetPage(const DatasetPageInputs& in, const PageOptions& page, Report& report);

}  // namespace graspkit::report
