// SPDX-License-Identifier: MIT
// VOC and roLabelImg datasets read for lint: one read and one formats::ParseVocXml per
// file (without the attributes lint never checks), places kept, ImageSets/Main lists
// checked for samples in two splits.
#include <algorithm>
#include <cctype>
#include <optional>
#include <string_view>
#include <unordered_map>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "annotate/io_support.h"
#include "annotate/lint_raw.h"
#include "annotate/lint_source_formats.h"
#include "core/files.h"
#include "formats/image_folder.h"
#include "formats/voc.h"

namespace graspkit::annotate {
namespace {

namespace fs = std::filesystem;

struct FileRead {
  Result<formats::ParsedXml> parsed = Fail("not read");
  std::vector<Finding> raw;
  std::string image_path;
  Result<ImageHeader> header = Fail("not read");
  std::vector<std::string> places;  // of the parsed objects
  std::string stem;                 // of the annotation file: the sample's id in split lists
};

// Calls visit(word, number) with the first blank-separated word of every line of `text`
// that has one (what getline and >> give, without a stream per line).
template <typename Visit>
void ForEachFirstWord(std::string_view text, Visit visit) {
  const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  std::string word;
  int number = 1;
  for (size_t start = 0; start < text.size(); ++number) {
    const size_t end = std::min(text.find('\n', start), text.size());
    size_t i = start;
    while (i < end && blank(text[i])) ++i;
    size_t j = i;
    while (j < end && !blank(text[j])) ++j;
    if (j > i) {
      word.assign(text.data() + i, j - i);
      visit(word, number);
    }
    start = end + 1;
  }
}

int SplitPriority(const std::string& split) {
  static const std::vector<std::string> kOrder = {"train", "val", "test"};
  auto it = std::find(kOrder.begin(), kOrder.end(), split);
  if (it != kOrder.end()) return static_cast<int>(it - kOrder.begin());
  return split == "trainval" ? 4 : 3;
}

// ImageSets/Main/<split>.txt lists (per-class <class>_<split>.txt flag files excepted):
// each sample takes the first of train, val, test, other lists, trainval naming it; an
// id in two lists other than trainval, or without annotation file, is a finding.
void ReadSplitLists(const fs::path& root, const std::vector<std::string>& ids, LintSource& source) {
  const fs::path dir = root / "ImageSets" / "Main";
  if (!IsDir(dir)) return;
  Result<std::vector<fs::path>> files = ListFiles(dir, {".txt"});
  if (!files) {
    source.findings.push_back(RejectedByReader(files.error(), root));
    return;
  }
  std::vector<std::pair<std::string, fs::path>> lists;
  for (const fs::path& file : *files) {
    const std::string stem = file.stem().string();
    const size_t underscore = stem.rfind('_');
    if (underscore != std::string::npos && source.dataset.FindCategory(stem.substr(0, underscore))) continue;
    lists.emplace_back(stem, file);
  }
  std::stable_sort(lists.begin(), lists.end(),
                   [](const auto& a, const auto& b) { return SplitPriority(a.first) < SplitPriority(b.first); });
  std::unordered_map<std::string, size_t> index;
  for (size_t i = 0; i < ids.size(); ++i) index.emplace(ids[i], i);
  struct Listed {
    std::string split, file;
    int line = 0;
  };
  std::unordered_map<std::string, Listed> first;
  for (const auto& [split, file] : lists) {
    const std::string reported = ReportedPath(file, root);
    Result<std::string> text = ReadFile(file);
    if (!text) {
      source.findings.push_back(RejectedByReader(text.error(), root));
      continue;
    }
    ForEachFirstWord(*text, [&](const std::string& id, int number) {
      auto sample = index.find(id);
      if (sample == index.end()) {
        source.findings.push_back(Finding{Severity::kWarning, "split-unknown-id", reported, "line " + std::to_string(number),
                                          "'" + id + "' has no annotation file", false});
        return;
      }
      if (split == "trainval") return;
      auto [it, fresh] = first.emplace(id, Listed{split, reported, number});
      if (fresh) {
        source.dataset.samples[sample->second].split = split;
      } else if (it->second.split != split) {
        source.findings.push_back(Finding{
            Severity::kError, "sample-in-two-splits", reported, "line " + std::to_string(number),
            fmt::format("'{}' is also in {} ({} line {})", id, it->second.split, it->second.file, it->second.line), false});
      }
    });
  }
}

}  // namespace

Result<LintSource> ReadXmlForLint(const fs::path& path, formats::Format format, formats::VocOffset offset) {
  LintSource source;
  source.format = format;
  source.path = path;
  Dataset& dataset = source.dataset;
  fs::path images_dir;
  std::vector<fs::path> files;
  const bool voc_tree = IsDir(path / "Annotations");
  if (!IsDir(path)) {
    dataset.root = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    images_dir = dataset.root;
    files = {path};
  } else {
    dataset.root = path;
    images_dir = voc_tree ? path / "JPEGImages" : path;
  }
  // The two folders are listed at once (each listing waits on the file system).
  std::optional<formats::ImageNames> images;
  Result<std::vector<fs::path>> listed = files;
  tbb::parallel_invoke([&] { images.emplace(images_dir); },
                       [&] {
                         if (files.empty()) listed = ListFiles(voc_tree ? path / "Annotations" : path, {".xml"});
                       });
  GRASPKIT_TRY(files, std::move(listed));
  if (files.empty()) return Fail("no .xml annotation files", voc_tree ? path / "Annotations" : path);

  // Reported names: the files sit in one folder, so one prefix serves them all.
  const std::string prefix_of_files = files.size() == 1 ? std::string() : ReportedPath(files[0].parent_path(), dataset.root);
  std::vector<std::string> reported(files.size());
  for (size_t i = 0; i < files.size(); ++i)
    reported[i] = files.size() == 1 ? ReportedPath(files[i], dataset.root)
                  : prefix_of_files.empty() || prefix_of_files == "." ? files[i].filename().string()
                                                                      : prefix_of_files + "/" + files[i].filename().string();
  const fs::path prefix = images_dir.lexically_relative(dataset.root);
  auto image_path_of = [&](const formats::ParsedXml& file, const std::string& annotation_stem) {
    const std::string image = images->Resolve(file.filename, annotation_stem).name;
    return (prefix.empty() || prefix == ".") ? image : (prefix / image).generic_string();
  };
  std::vector<FileRead> reads(files.size());
  tbb::parallel_for(size_t{0}, files.size(), [&](size_t i) {
    reads[i].stem = files[i].stem().string();
    Result<std::string> bytes = ReadFile(files[i]);
    if (!bytes) {
      reads[i].parsed = tl::unexpected(bytes.error());
      return;
    }
    CheckXmlPrologue(*bytes, reported[i], reads[i].raw);
    // Lint checks no attribute: the parser need not build them.
    reads[i].parsed = formats::ParseVocXml(*bytes, files[i].string(), offset, /*lenient=*/true, formats::VocExtras::kDrop);
    if (!reads[i].parsed) return;
    // The image header in the same pass, while this file is being handled.
    const formats::ParsedXml& file = *reads[i].parsed;
    reads[i].image_path = image_path_of(file, reads[i].stem);
    reads[i].header = ReadImageHeader(dataset.root / reads[i].image_path);
    reads[i].places.reserve(file.sample.objects.size());
    for (size_t k = 0; k < file.sample.objects.size(); ++k) reads[i].places.push_back(file.ObjectWhere(k));
  });

  dataset.samples.reserve(files.size());
  source.label_file.reserve(files.size());
  source.image_where.reserve(files.size());
  source.object_where.reserve(files.size());
  source.image_headers.reserve(files.size());
  std::vector<std::string> ids;
  ids.reserve(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    FileRead& read = reads[i];
    source.findings.insert(source.findings.end(), read.raw.begin(), read.raw.end());
    if (!read.parsed) {
      source.findings.push_back(RejectedByReader(read.parsed.error(), dataset.root));
      continue;
    }
    formats::ParsedXml& file = *read.parsed;
    for (const Error& e : file.skipped) source.findings.push_back(RejectedByReader(e, dataset.root));
    Sample sample = std::move(file.sample);
    sample.image_path = std::move(read.image_path);
    source.image_headers.push_back(std::move(read.header));
    // ids in first-seen order, as the reader gives them
    for (size_t k = 0; k < sample.objects.size(); ++k)
      sample.objects[k].category_id = dataset.AddCategory(file.class_names[k]);
    source.label_file.push_back(std::move(reported[i]));
    source.image_where.push_back("annotation/filename");
    source.object_where.push_back(std::move(read.places));
    ids.push_back(std::move(read.stem));
    dataset.samples.push_back(std::move(sample));
  }
  if (voc_tree) ReadSplitLists(dataset.root, ids, source);
  return source;
}

}  // namespace graspkit::annotate
