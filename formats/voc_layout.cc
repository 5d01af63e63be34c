// SPDX-License-Identifier: MIT
#include "formats/voc_layout.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/files.h"
#include "formats/image_folder.h"
#include "formats/image_size.h"
#include "formats/layout_support.h"
#include "formats/read_support.h"
#include "formats/sample_sink.h"
#include "formats/sample_source.h"
#include "formats/text_numbers.h"
#include "formats/voc_segmentation.h"
#include "formats/write_support.h"

namespace graspkit::formats {
namespace {

struct XmlLayout {
  fs::path root;        // Dataset::root
  fs::path images_dir;  // where <filename> is looked up
  std::vector<fs::path> files;
  bool voc_tree = false;  // Annotations/ + JPEGImages/ + ImageSets/
};

Result<XmlLayout> FindLayout(const fs::path& path) {
  XmlLayout layout;
  if (!IsDir(path)) {
    layout.root = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    layout.images_dir = layout.root;
    layout.files = {path};
    return layout;
  }
  layout.root = path;
  fs::path annotations = path;
  if (IsDir(path / "Annotations")) {
    layout.voc_tree = true;
    annotations = path / "Annotations";
    layout.images_dir = path / "JPEGImages";
  } else {
    layout.images_dir = path;
  }
  GRASPKIT_TRY(layout.files, ListFiles(annotations, {".xml"}));
  if (layout.files.empty()) return Fail("no .xml annotation files", annotations);
  return layout;
}

bool Sniff(const fs::path& file, bool& typed) {
  std::ifstream in(file, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (head.find("<annotation") == std::string::npos) return false;
  typed = typed || head.find("<robndbox>") != std::string::npos || head.find("<type>") != std::string::npos;
  return true;
}

// ---- splits -------------------------------------------------------------------------

const std::vector<std::string> kMainSplits = {"train", "val", "test"};

int SplitPriority(const std::string& split) {
  auto it = std::find(kMainSplits.begin(), kMainSplits.end(), split);
  if (it != kMainSplits.end()) return static_cast<int>(it - kMainSplits.begin());
  return split == "trainval" ? 4 : 3;
}

struct ClassFlagFile {
  std::string class_name;
  fs::path path;
};

// The per-class flag of each class a sample has, as ImageSets/Main/<class>_<split>.txt
// holds it: 1 when some object of the class is not difficult, 0 when all are (a class
// the sample lacks is -1, and not in the map).
using ClassFlags = std::map<int, int>;  // category id -> flag

ClassFlags ClassFlagsOf(const Sample& sample) {
  ClassFlags flags;
  for (const Object& o : sample.objects) {
    auto [it, fresh] = flags.emplace(o.category_id, o.difficult ? 0 : 1);
    if (!fresh) it->second = std::max(it->second, o.difficult ? 0 : 1);
  }
  return flags;
}

int FlagOf(const ClassFlags& flags, int category) {
  auto it = flags.find(category);
  return it == flags.end() ? -1 : it->second;
}

// What the split lists need of a written sample: its name, split, and class flags.
struct XmlRecord {
  std::string name;
  std::string split;
  ClassFlags flags;
  bool segmented = false;  // has segmentation images
};

// ImageSets/Main/<split>.txt and <class>_<split>.txt, for the classes some sample has.
Status WriteSplits(const fs::path& staging, const Dataset& header, const std::vector<const XmlRecord*>& records,
                   Report& report) {
  std::map<std::string, std::vector<const XmlRecord*>> members;
  std::set<int> used;
  for (const XmlRecord* r : records) {
    if (!r->split.empty()) members[r->split].push_back(r);
    for (const auto& [id, flag] : r->flags) used.insert(id);
  }
  if (members.empty()) return {};
  if (!members.count("trainval") && (members.count("train") || members.count("val"))) {
    std::vector<const XmlRecord*>& both = members["trainval"];
    for (const XmlRecord* r : records)
      if (r->split == "train" || r->split == "val") both.push_back(r);
  }
  const fs::path dir = staging / "ImageSets" / "Main";
  int64_t unusable = 0;
  for (const auto& [split, samples] : members) {
    if (!UnsafeFileNameReason(split).empty()) {
      ++unusable;
      continue;
    }
    std::string list;
    for (const XmlRecord* r : samples) list += r->name + "\n";
    GRASPKIT_RETURN_IF_ERROR(WriteFile(dir / (split + ".txt"), list));
    for (const Category& category : header.categories) {
      if (!used.count(category.id)) continue;
      if (!UnsafeFileNameReason(category.name).empty()) {
        ++unusable;
        continue;
      }
      std::string flags;
      for (const XmlRecord* r : samples) {
        flags += fmt::format("{} {:2d}\n", r->name, FlagOf(r->flags, category.id));
      }
      GRASPKIT_RETURN_IF_ERROR(WriteFile(dir / (category.name + "_" + split + ".txt"), flags));
    }
  }
  report.Count("ImageSets/Main files not written (the class or split name is not a file name)", unusable);
  return {};
}

// The image's own size against <size>: fills an absent size, fails on a mismatch (with
// lenient: keeps the label's size and counts it).
Status CheckSize(ParsedXml& parsed, const fs::path& image, const std::string& path, bool lenient, Report& report) {
  GRASPKIT_TRY(const ImageSize actual, ReadImageSize(image));
  Sample& sample = parsed.sample;
  if (sample.width == 0 && sample.height == 0) {
    sample.width = actual.width;
    sample.height = actual.height;
    if (sample.channels == 0) sample.channels = actual.channels;
    report.Count("image sizes read from the image files (no <size> in the annotation)");
    return {};
  }
  if (sample.width == actual.width && sample.height == actual.height) return {};
  if (!lenient)
    return Fail(fmt::format("<size> {}x{} does not match the image file {} ({}x{} pixels)", sample.width,
                            sample.height, image.filename().string(), actual.width, actual.height),
                path, "annotation/size (line " + std::to_string(parsed.size_line) + ")");
  report.Count("annotation sizes that disagree with their image files (the annotation's kept)");
  return {};
}

// Reads ImageSets/Main (else ImageSets/Segmentation) for the samples with annotation
// stems `ids`: splits[i] is sample i's split (train, val, test before other lists,
// trainval last); per-class flag files (classes from `categories`) are checked against
// class_flags[sample] and disagreements counted.
Status ReadVocSplitLists(const fs::path& root, const std::vector<std::string>& ids, const Dataset& categories,
                         const std::vector<ClassFlags>& class_flags, std::vector<std::string>& splits,
                         Report& report) {
  splits.assign(ids.size(), std::string());
  fs::path dir = root / "ImageSets" / "Main";
  if (!IsDir(dir)) dir = root / "ImageSets" / "Segmentation";
  if (!IsDir(dir)) return {};
  GRASPKIT_TRY(const std::vector<fs::path> files, ListFiles(dir, {".txt"}));
  std::unordered_map<std::string, size_t> index;
  for (size_t i = 0; i < ids.size(); ++i) index.emplace(ids[i], i);

  std::vector<std::pair<std::string, fs::path>> lists;
  std::vector<ClassFlagFile> flag_files;
  for (const fs::path& file : files) {
    const std::string stem = file.stem().string();
    const size_t underscore = stem.rfind('_');
    if (underscore != std::string::npos && categories.FindCategory(stem.substr(0, underscore)))
      flag_files.push_back({stem.substr(0, underscore), file});
    else
      lists.emplace_back(stem, file);
  }
  std::stable_sort(lists.begin(), lists.end(),
                   [](const auto& a, const auto& b) { return SplitPriority(a.first) < SplitPriority(b.first); });
  std::vector<int> priority(ids.size(), -1);
  int64_t unknown = 0, twice = 0;
  for (const auto& [split, file] : lists) {
    GRASPKIT_TRY(const std::string text, ReadFile(file));
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
      std::istringstream tokens(line);
      std::string id;
      if (!(tokens >> id)) continue;
      auto it = index.find(id);
      if (it == index.end()) {
        ++unknown;
        continue;
      }
      std::string& sample_split = splits[it->second];
      const int p = SplitPriority(split);
      if (sample_split.empty()) {
        sample_split = split;
        priority[it->second] = p;
      } else if (p < 4 && priority[it->second] < 4 && sample_split != split) {
        ++twice;
      }
    }
  }
  report.Count("split list entries without an annotation file (ImageSets/" + dir.filename().string() + ")", unknown);
  report.Count("samples listed in more than one split (the first of train, val, test kept)", twice);

  // Per-class flags are derived from the annotations; say when a file disagrees.
  int64_t disagree = 0;
  for (const ClassFlagFile& flags : flag_files) {
    const int category = categories.FindCategory(flags.class_name)->id;
    GRASPKIT_TRY(const std::string text, ReadFile(flags.path));
    std::istringstream lines(text);
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
      std::istringstream tokens(line);
      std::string id, flag_text;
      if (!(tokens >> id)) continue;
      tokens >> flag_text;
      const std::optional<int64_t> flag = ParseInt(flag_text);
      if (!flag || *flag < -1 || *flag > 1)
        return Fail("expected the flag 1, -1 or 0 after the image id, got '" + flag_text + "'", flags.path,
                    "line " + std::to_string(number));
      auto it = index.find(id);
      if (it == index.end()) continue;
      disagree += FlagOf(class_flags[it->second], category) != *flag ? 1 : 0;
    }
  }
  report.Count("per-class split flags that disagree with the annotations (ImageSets/Main)", disagree);
  return {};
}

}  // namespace

Status ReadVocSplits(const fs::path& root, const std::vector<std::string>& ids, Dataset& dataset, Report& report) {
  std::vector<ClassFlags> flags;
  flags.reserve(dataset.samples.size());
  for (const Sample& sample : dataset.samples) flags.push_back(ClassFlagsOf(sample));
  std::vector<std::string> splits;
  GRASPKIT_RETURN_IF_ERROR(ReadVocSplitLists(root, ids, dataset, flags, splits, report));
  for (size_t i = 0; i < splits.size(); ++i)
    if (!splits[i].empty()) dataset.samples[i].split = std::move(splits[i]);
  return {};
}

int DetectXmlDataset(const fs::path& path, XmlDialect dialect) {
  std::vector<fs::path> candidates;
  int base = 0;
  if (dialect == XmlDialect::kVoc && IsSegmentationOnlyFolder(path)) return 85;
  if (!IsDir(path)) {
    if (LowerExtension(path) != ".xml") return 0;
    candidates = {path};
    base = 50;
  } else {
    const bool tree = IsDir(path / "Annotations");
    candidates = SomeFiles(tree ? path / "Annotations" : path, ".xml", 5);
    if (candidates.empty()) return 0;
    base = tree ? 90 : 60;
  }
  bool typed = false, any = false;
  for (const fs::path& file : candidates) any = Sniff(file, typed) || any;
  if (!any) return 0;
  if (dialect == XmlDialect::kRoLabelImg) return typed ? base + 5 : 0;
  return base;
}

namespace {

// The annotation files of a layout and how their samples are read.
struct XmlFiles {
  XmlLayout layout;
  std::optional<ImageNames> images;
  fs::path image_prefix;
  bool object_masks = false;
  ReadOptions options;
};

Result<std::unique_ptr<XmlFiles>> FindXmlFiles(const fs::path& path, const ReadOptions& options) {
  auto found = std::make_unique<XmlFiles>();
  GRASPKIT_TRY(found->layout, FindLayout(path));
  found->images.emplace(found->layout.images_dir);
  found->image_prefix = found->layout.images_dir.lexically_relative(found->layout.root);
  found->object_masks = found->layout.voc_tree && HasSegmentationObjects(found->layout.root);
  found->options = options;
  return found;
}

struct XmlFile {
  Result<ParsedXml> parsed = Fail("not read");
  Report report;
};

XmlFile ParseXmlFile(const XmlFiles& found, size_t i) {
  const XmlLayout& layout = found.layout;
  const std::string file = layout.files[i].string();
  XmlFile out;
  Result<std::string> bytes = ReadFile(layout.files[i]);
  if (!bytes) {
    out.parsed = tl::unexpected(bytes.error());
    return out;
  }
  out.parsed = ParseVocXml(*bytes, file, found.options.voc_offset, found.options.lenient);
  if (!out.parsed) return out;
  Sample& sample = out.parsed->sample;
  const ImageNames::Found image = found.images->Resolve(out.parsed->filename, layout.files[i].stem().string());
  const fs::path& prefix = found.image_prefix;
  sample.image_path = (prefix.empty() || prefix == ".") ? image.name : (prefix / image.name).generic_string();
  if (image.exists) {
    Status size = CheckSize(*out.parsed, layout.root / sample.image_path, file, found.options.lenient, out.report);
    if (!size) {
      out.parsed = tl::unexpected(size.error());
      return out;
    }
  }
  if (!found.object_masks) return out;
  Status masks = AttachSegmentationMasks(layout.root, layout.files[i].stem().string(), *out.parsed, out.report);
  if (!masks) out.parsed = tl::unexpected(masks.error());
  return out;
}

Result<std::optional<Sample>> SettleXmlFile(XmlFile&& file, const fs::path& path, ClassResolver& classes,
                                            bool lenient, Report& report, int64_t& ignored) {
  return SettleParsedFile(file.parsed, file.report, path.string(), classes, lenient, report, ignored,
                          [&](size_t k) { return file.parsed->ObjectWhere(k); });
}

// Settles every file in order, giving keep(file index, sample) each sample kept.
template <typename Keep>
Status ReadXmlFiles(const XmlFiles& found, ClassResolver& classes, Report& report, Keep&& keep) {
  int64_t ignored = 0;
  const std::vector<fs::path>& files = found.layout.files;
  GRASPKIT_RETURN_IF_ERROR(ParseInChunks(
      files.size(), [&](size_t i) { return ParseXmlFile(found, i); },
      [&](size_t i, XmlFile&& file) -> Status {
        GRASPKIT_TRY(std::optional<Sample> sample,
                     SettleXmlFile(std::move(file), files[i], classes, found.options.lenient, report, ignored));
        if (sample) keep(i, std::move(*sample));
        return {};
      }));
  report.Count(std::string("objects labelled ") + kIgnoreLabel + " left out", ignored);
  return {};
}

// What a streaming source keeps of a VOC tree: the files kept, their splits, the classes.
struct XmlScan {
  std::unique_ptr<XmlFiles> found;
  std::optional<ScannedClasses> classes;
  std::vector<size_t> kept;         // file index of each sample
  std::vector<std::string> splits;  // of each sample
};

}  // namespace

Result<Dataset> ReadXmlDataset(const fs::path& path, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const std::unique_ptr<XmlFiles> found, FindXmlFiles(path, options));
  Dataset dataset;
  dataset.root = found->layout.root;
  ClassResolver classes(options.class_names, dataset);
  std::vector<std::string> ids;
  GRASPKIT_RETURN_IF_ERROR(ReadXmlFiles(*found, classes, report, [&](size_t i, Sample&& sample) {
    ids.push_back(found->layout.files[i].stem().string());
    dataset.samples.push_back(std::move(sample));
  }));
  if (found->layout.voc_tree) GRASPKIT_RETURN_IF_ERROR(ReadVocSplits(found->layout.root, ids, dataset, report));
  return dataset;
}

Result<std::unique_ptr<SampleSource>> OpenXmlSource(const fs::path& path, Format format, const ReadOptions& options,
                                                    Report& report) {
  auto scan = std::make_shared<XmlScan>();
  GRASPKIT_TRY(scan->found, FindXmlFiles(path, options));
  scan->classes.emplace(options.class_names);
  std::vector<std::string> ids, image_paths;
  std::vector<ClassFlags> flags;  // what the split lists are checked against
  GRASPKIT_RETURN_IF_ERROR(ReadXmlFiles(*scan->found, scan->classes->resolver(), report, [&](size_t i, Sample&& sample) {
    scan->kept.push_back(i);
    ids.push_back(scan->found->layout.files[i].stem().string());
    image_paths.push_back(std::move(sample.image_path));
    flags.push_back(ClassFlagsOf(sample));
  }));
  if (scan->found->layout.voc_tree) {
    GRASPKIT_RETURN_IF_ERROR(
        ReadVocSplitLists(scan->found->layout.root, ids, scan->classes->categories(), flags, scan->splits, report));
  } else {
    scan->splits.assign(ids.size(), std::string());
  }
  Dataset header = scan->classes->categories();
  header.root = scan->found->layout.root;
  return MakeRereadSource(format, std::move(header), std::move(image_paths), [scan](size_t index) -> Result<Sample> {
    const size_t i = scan->kept[index];
    const fs::path& file = scan->found->layout.files[i];
    XmlFile parsed = ParseXmlFile(*scan->found, i);
    GRASPKIT_TRY(Sample sample, scan->classes->SettleAgain(file, [&](ClassResolver& classes, Report& again) {
      int64_t ignored = 0;
      return SettleXmlFile(std::move(parsed), file, classes, scan->found->options.lenient, again, ignored);
    }));
    sample.split = scan->splits[index];
    return sample;
  });
}

namespace {

// Annotations/<name>.xml (and for VOC the segmentation images) as each sample comes; the
// split and segmentation lists at the end.
class XmlSink : public SampleSink {
 public:
  XmlSink(const Dataset& header, size_t count, const WriteTarget& target, const WriteOptions& options,
          XmlDialect dialect)
      : header_(HeaderOf(header)), target_(target), options_(options), dialect_(dialect), records_(count) {
    class_index_ = SegmentationClassIndices(header_, class_names_);
  }

  Result<std::optional<fs::path>> Add(size_t index, const Sample& s, const std::string& name, Report& report) override {
    const std::string xml = FormatVocXml(s, header_, name + ImageExtension(s), dialect_, options_.voc_offset, report);
    GRASPKIT_RETURN_IF_ERROR(WriteFile(target_.staging / "Annotations" / (name + ".xml"), xml));
    XmlRecord record{name, s.split, ClassFlagsOf(s), false};
    if (dialect_ == XmlDialect::kVoc) {
      GRASPKIT_TRY(record.segmented, WriteSegmentationImagesOf(s, class_index_, name, target_.staging, report));
    }
    records_[index] = std::move(record);
    if (options_.six_digit_names) report.Count("images renamed to six-digit names");
    if (!HasImage(s)) return std::nullopt;
    return fs::path("JPEGImages") / (name + ImageExtension(s));
  }

  Status Finish(Report& report) override {
    std::vector<const XmlRecord*> added;
    std::vector<SegmentedSample> segmented;
    for (size_t i = 0; i < records_.size(); ++i) {
      if (!records_[i]) continue;
      added.push_back(&*records_[i]);
      if (records_[i]->segmented) segmented.push_back({records_[i]->name, records_[i]->split});
    }
    GRASPKIT_RETURN_IF_ERROR(WriteSplits(target_.staging, header_, added, report));
    return WriteSegmentationLists(segmented, class_names_, target_.staging);
  }

 private:
  const Dataset header_;
  const WriteTarget target_;
  const WriteOptions options_;
  const XmlDialect dialect_;
  std::map<int, int> class_index_;
  std::vector<std::string> class_names_;
  std::vector<std::optional<XmlRecord>> records_;  // of each sample added (one element each: Add runs in parallel)
};

}  // namespace

Result<std::unique_ptr<SampleSink>> OpenXmlSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                const WriteOptions& options, XmlDialect dialect) {
  std::error_code ec;
  fs::create_directories(target.staging / "Annotations", ec);
  if (ec) return Fail("cannot create folder: " + ec.message(), target.staging / "Annotations");
  return std::make_unique<XmlSink>(header, count, target, options, dialect);
}

}  // namespace graspkit::formats
