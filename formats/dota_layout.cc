// SPDX-License-Identifier: MIT
// DOTA folder layouts and registry entry (formats/dota.h).
#include <fstream>
#include <map>
#include <optional>

#include <tbb/parallel_for.h>

#include "core/files.h"
#include "formats/layout_support.h"
#include "formats/dota.h"
#include "formats/image_folder.h"
#include "formats/read_support.h"
#include "formats/sample_sink.h"
#include "formats/text_lines.h"
#include "formats/text_numbers.h"
#include "formats/write_support.h"

namespace graspkit::formats {

namespace {

// One folder of label files and the folder of their images.
struct DotaPart {
  fs::path labels;
  fs::path images;
  std::string split;
  std::vector<fs::path> files;
};

// Whether the first lines of a text file read as DOTA (headers or 9-10 field lines whose
// first 8 fields are numbers and 9th is not); an empty file is kEmpty.
enum class Sniffed { kDota, kOther, kEmpty };
Sniffed SniffDota(const fs::path& file) {
  const std::string head = ReadHead(file);
  bool any = false, bad = false;
  std::vector<std::string_view> tokens;
  (void)ForEachLine(head, [&](std::string_view line, int) -> Status {
    const std::string_view t = Trim(line);
    if (t.rfind("imagesource:", 0) == 0 || t.rfind("gsd:", 0) == 0) return {};
    SplitTokens(line, tokens);
    bool ok = tokens.size() == 9 || tokens.size() == 10;
    for (size_t i = 0; ok && i < 8; ++i) ok = ParseDouble(tokens[i]).has_value();
    ok = ok && !ParseDouble(tokens[8]).has_value();
    any = any || ok;
    bad = bad || !ok;
    return {};
  });
  if (bad) return Sniffed::kOther;
  return any ? Sniffed::kDota : Sniffed::kEmpty;
}

Result<std::vector<DotaPart>> FindParts(const fs::path& path, fs::path& root) {
  std::vector<DotaPart> parts;
  if (!IsDir(path)) {
    const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    const bool tree = folder.filename() == "labelTxt";
    root = tree ? (folder.parent_path().empty() ? fs::path(".") : folder.parent_path()) : folder;
    parts.push_back({folder, tree ? root / "images" : folder, "", {path}});
    return parts;
  }
  root = path;
  // <root>/labelTxt (samples without a split) and <root>/<split>/labelTxt, both allowed.
  if (IsDir(path / "labelTxt")) parts.push_back({path / "labelTxt", path / "images", "", {}});
  std::error_code ec;
  std::vector<fs::path> subdirs;
  for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec) && IsDir(it->path() / "labelTxt")) subdirs.push_back(it->path());
  std::sort(subdirs.begin(), subdirs.end());
  for (const fs::path& dir : subdirs) parts.push_back({dir / "labelTxt", dir / "images", dir.filename().string(), {}});
  if (parts.empty()) parts.push_back({path, path, "", {}});
  size_t total = 0;
  for (DotaPart& part : parts) {
    GRASPKIT_TRY(part.files, ListFiles(part.labels, {".txt"}));
    total += part.files.size();
  }
  if (total == 0) return Fail("no DOTA label files (labelTxt/*.txt)", path);
  return parts;
}

struct ParsedFile {
  Result<ParsedDotaLabel> label = Fail("not read");
  Sample sample;
  Report report;
};

// The label files of a DOTA dataset and where their images are.
struct DotaFiles {
  fs::path root;
  std::vector<DotaPart> parts;
  std::vector<std::pair<const DotaPart*, const fs::path*>> files;  // into parts
  std::map<const DotaPart*, ImageFolder> images;
};

Result<std::unique_ptr<DotaFiles>> FindFiles(const fs::path& path) {
  auto found = std::make_unique<DotaFiles>();
  GRASPKIT_TRY(found->parts, FindParts(path, found->root));
  for (const DotaPart& part : found->parts) {
    for (const fs::path& file : part.files) found->files.emplace_back(&part, &file);
    found->images.emplace(&part, ImageFolder(part.images));
  }
  return found;
}

ParsedFile ParseDotaFile(const DotaFiles& found, size_t i, bool lenient) {
  const auto [part, file] = found.files[i];
  ParsedFile out;
  Result<std::string> text = ReadFile(*file);
  if (!text) {
    out.label = tl::unexpected(text.error());
    return out;
  }
  out.label = ParseDotaLabel(*text, file->string(), lenient);
  if (!out.label) return out;
  const std::string stem = file->stem().string();
  const std::string image = found.images.at(part).Find(stem).value_or(stem + ".png");
  out.sample.image_path = (part->images / image).lexically_relative(found.root).generic_string();
  out.sample.split = part->split;
  out.sample.attributes = std::move(out.label->attributes);
  if (Status size = FillImageSize(out.sample, found.root / out.sample.image_path, out.report); !size)
    out.label = tl::unexpected(size.error());
  return out;
}

// A parsed file as Read() keeps it: its sample with categories, or nullopt when lenient
// skips it (noted).
Result<std::optional<Sample>> SettleDotaFile(ParsedFile&& file, const fs::path& path, ClassResolver& classes,
                                             bool lenient, Report& report) {
  GRASPKIT_TRY(const bool readable, KeepOrSkip(file.label, lenient, report));
  if (!readable) return std::nullopt;
  report.Merge(file.report);
  for (const Error& e : file.label->skipped) NoteSkipped(e, report);
  for (ParsedDotaObject& o : file.label->objects) {
    Result<std::optional<int>> id = classes.Resolve(o.class_name, path.string(), [&] { return LinePlace(o.line); });
    if (!id) {
      if (!lenient) return tl::unexpected(id.error());
      NoteSkipped(id.error(), report);
      continue;
    }
    if (!*id) continue;
    o.object.category_id = **id;
    file.sample.objects.push_back(std::move(o.object));
  }
  return std::move(file.sample);
}

// Settles every file in order, giving keep(file index, sample) each sample kept.
template <typename Keep>
Status ReadDotaFiles(const DotaFiles& found, const ReadOptions& options, ClassResolver& classes, Report& report,
                     Keep&& keep) {
  return ParseInChunks(
      found.files.size(), [&](size_t i) { return ParseDotaFile(found, i, options.lenient); },
      [&](size_t i, ParsedFile&& file) -> Status {
        GRASPKIT_TRY(std::optional<Sample> sample,
                     SettleDotaFile(std::move(file), *found.files[i].second, classes, options.lenient, report));
        if (sample) keep(i, std::move(*sample));
        return {};
      });
}

// What a streaming DOTA source keeps: the files and the settled classes.
struct DotaScan {
  ReadOptions options;
  std::unique_ptr<DotaFiles> found;
  std::optional<ScannedClasses> classes;
  std::vector<size_t> kept;  // file index of each sample
};

}  // namespace

int DetectDota(const fs::path& path) {
  if (!IsDir(path)) return LowerExtension(path) == ".txt" && SniffDota(path) == Sniffed::kDota ? 40 : 0;
  fs::path labels;
  int score = 0;
  if (IsDir(path / "labelTxt")) {
    labels = path / "labelTxt";
    score = 90;
  } else {
    std::error_code ec;
    // The entry's own type first: a folder of 10,000 label files is not probed 10,000 times.
    for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_directory(ec) && IsDir(it->path() / "labelTxt")) {
        labels = it->path() / "labelTxt";
        score = 85;
        break;
      }
    if (labels.empty()) {
      labels = path;
      score = 55;
    }
  }
  auto files = ListFiles(labels, {".txt"});
  if (!files || files->empty()) return 0;
  // A labelTxt folder is evidence enough (a malformed line is the reader's to report); a
  // plain folder of .txt files needs files that read as DOTA.
  if (score > 55) return score;
  bool seen = false;
  for (size_t i = 0, sampled = 0; i < files->size() && sampled < 5; ++i) {
    const Sniffed sniffed = SniffDota((*files)[i]);
    if (sniffed == Sniffed::kOther) return 0;
    if (sniffed == Sniffed::kEmpty) continue;
    seen = true;
    ++sampled;
  }
  return seen ? score : 0;
}

Result<Dataset> ReadDota(const fs::path& path, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const std::unique_ptr<DotaFiles> found, FindFiles(path));
  Dataset dataset;
  dataset.root = found->root;
  ClassResolver classes(options.class_names, dataset);
  GRASPKIT_RETURN_IF_ERROR(ReadDotaFiles(*found, options, classes, report, [&](size_t, Sample&& sample) {
    dataset.samples.push_back(std::move(sample));
  }));
  return dataset;
}

Result<std::unique_ptr<SampleSource>> OpenDotaSource(const fs::path& path, const ReadOptions& options,
                                                     Report& report) {
  auto scan = std::make_shared<DotaScan>();
  scan->options = options;
  GRASPKIT_TRY(scan->found, FindFiles(path));
  scan->classes.emplace(options.class_names);
  std::vector<std::string> image_paths;
  GRASPKIT_RETURN_IF_ERROR(ReadDotaFiles(*scan->found, options, scan->classes->resolver(), report,
                                         [&](size_t i, Sample&& sample) {
    scan->kept.push_back(i);
    image_paths.push_back(std::move(sample.image_path));
  }));
  Dataset header = scan->classes->categories();
  header.root = scan->found->root;
  return MakeRereadSource(Format::kDota, std::move(header), std::move(image_paths), [scan](size_t index) -> Result<Sample> {
    const size_t i = scan->kept[index];
    const fs::path& file = *scan->found->files[i].second;
    ParsedFile parsed = ParseDotaFile(*scan->found, i, scan->options.lenient);
    return scan->classes->SettleAgain(file, [&](ClassResolver& classes, Report& again) {
      return SettleDotaFile(std::move(parsed), file, classes, scan->options.lenient, again);
    });
  });
}

namespace {

// One label file per sample under <split>/labelTxt/; nothing about the whole dataset.
class DotaSink : public SampleSink {
 public:
  DotaSink(const Dataset& header, const WriteTarget& target) : header_(HeaderOf(header)), target_(target) {}

  Result<std::optional<fs::path>> Add(size_t, const Sample& sample, const std::string& name, Report& report) override {
    const fs::path dir = sample.split.empty() ? fs::path() : fs::path(sample.split);
    GRASPKIT_RETURN_IF_ERROR(
        WriteFile(target_.staging / dir / "labelTxt" / (name + ".txt"), FormatDotaLabel(sample, header_, report)));
    int64_t unwritten_attributes = 0;
    for (const auto& [key, value] : sample.attributes)
      unwritten_attributes += key != "imagesource" && key != "gsd" && !IsPrivateHintKey(key);
    report.Count("samples' attributes dropped (not representable in DOTA)", unwritten_attributes);
    if (!HasImage(sample)) return std::nullopt;
    return dir / "images" / (name + ImageExtension(sample));
  }

  // An empty dataset is still a DOTA folder.
  Status Finish(Report&) override {
    std::error_code ec;
    if (fs::exists(target_.staging, ec)) return {};
    return MakeFolder(target_.staging / "labelTxt");
  }

 private:
  const Dataset header_;
  const WriteTarget target_;
};

}  // namespace

Result<std::unique_ptr<SampleSink>> OpenDotaSink(const Dataset& header, size_t, const WriteTarget& target,
                                                 const WriteOptions&) {
  return std::make_unique<DotaSink>(header, target);
}

Result<std::vector<ImagePlacement>> WriteDota(const Dataset& dataset, const WriteTarget& target,
                                              const WriteOptions& options, Report& report) {
  return WriteThroughSink(OpenDotaSink, dataset, target, options, report);
}

Capabilities DotaCapabilities() {
  Capabilities caps;
  caps.geometry = {GeometryKind::kPolygon};
  caps.polygon_max_rings = 1;
  caps.polygon_vertices = 4;
  caps.difficult = true;
  caps.sample_attributes = true;  // imagesource and gsd; the writer counts the others
  caps.splits = true;
  return caps;
}

}  // namespace graspkit::formats
