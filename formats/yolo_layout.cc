// SPDX-License-Identifier: MIT
// YOLO folder layouts, data.yaml and registry entries (formats/yolo.h).
#include <fstream>
#include <map>
#include <set>

#include <tbb/parallel_for.h>

#include "core/files.h"
#include "formats/layout_support.h"
#include "formats/image_size.h"
#include "formats/read_support.h"
#include "formats/sample_sink.h"
#include "formats/sample_source.h"
#include "formats/text_lines.h"
#include "formats/text_numbers.h"
#include "formats/write_support.h"
#include "formats/yolo.h"
#include "formats/yolo_yaml.h"

namespace graspkit::formats {

namespace {

bool IsYaml(const fs::path& p) {
  const std::string ext = LowerExtension(p);
  return ext == ".yaml" || ext == ".yml";
}

// Ultralytics' img2label_paths: the last "images" folder of the path becomes "labels",
// the extension ".txt"; an image outside any images/ folder has its labels beside it.
fs::path LabelPathOf(const fs::path& image) {
  std::vector<fs::path> parts(image.begin(), image.end());
  for (size_t i = parts.size() - 1; i-- > 0;) {
    if (parts[i] != "images") continue;
    fs::path out;
    for (size_t k = 0; k < parts.size(); ++k) out /= (k == i ? fs::path("labels") : parts[k]);
    return out.replace_extension(".txt");
  }
  return fs::path(image).replace_extension(".txt");
}

// data.yaml of a folder: data.yaml, else the one .yaml file in it that names classes or
// splits.
std::optional<fs::path> FindYaml(const fs::path& path) {
  if (!IsDir(path)) return IsYaml(path) ? std::optional<fs::path>(path) : std::nullopt;
  if (fs::exists(path / "data.yaml")) return path / "data.yaml";
  auto files = ListFiles(path, {".yaml", ".yml"});
  if (!files) return std::nullopt;
  std::vector<fs::path> candidates;
  for (const fs::path& f : *files) {
    std::ifstream in(f);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    if (text.find("names") != std::string::npos || text.find("train") != std::string::npos) candidates.push_back(f);
  }
  return candidates.size() == 1 ? std::optional<fs::path>(candidates[0]) : std::nullopt;
}

struct Layout {
  fs::path root;
  std::vector<std::pair<std::string, std::vector<fs::path>>> splits;
  std::vector<std::string> names;
  bool has_names = false;
  Attributes extras;
  std::set<fs::path> flat_sources;  // listed without their subfolders (which are splits)
};

Result<Layout> FindLayout(const fs::path& path, Report& report) {
  Layout layout;
  if (const std::optional<fs::path> yaml = FindYaml(path)) {
    GRASPKIT_TRY(YoloDataYaml data, ReadDataYaml(*yaml, report));
    layout.root = data.root;
    layout.splits = std::move(data.splits);
    layout.names = std::move(data.names);
    layout.has_names = data.has_names;
    layout.extras = std::move(data.extras);
    if (layout.splits.empty()) return Fail("data.yaml names no existing image folder (train, val, test)", *yaml);
    return layout;
  }
  if (!IsDir(path)) return Fail("not a YOLO dataset (a data.yaml, or a folder with images/ and labels/)", path);
  layout.root = path;
  const fs::path images = path / "images";
  if (!IsDir(images) || !IsDir(path / "labels"))
    return Fail("not a YOLO dataset: no data.yaml, and no images/ and labels/ folders", path);
  std::error_code ec;
  std::vector<fs::path> subdirs;
  for (fs::directory_iterator it(images, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec)) subdirs.push_back(it->path());
  std::sort(subdirs.begin(), subdirs.end());
  for (const fs::path& dir : subdirs) layout.splits.push_back({dir.filename().string(), {dir}});
  auto flat = ListFiles(images, {});
  bool flat_images = false;
  if (flat)
    for (const fs::path& f : *flat) flat_images = flat_images || IsImageExtension(LowerExtension(f));
  if (flat_images || subdirs.empty()) {
    layout.splits.insert(layout.splits.begin(), {"", {images}});
    if (!subdirs.empty()) layout.flat_sources.insert(images);
  }
  return layout;
}

// The images a source names: a folder (searched below), or a .txt list of image paths
// relative to the list's folder.
Result<std::vector<fs::path>> ImagesOf(const fs::path& source, Recurse recurse) {
  std::vector<fs::path> images;
  if (IsDir(source)) {
    GRASPKIT_TRY(const std::vector<fs::path> files, ListFiles(source, {}, recurse));
    for (const fs::path& f : files)
      if (IsImageExtension(LowerExtension(f))) images.push_back(f);
    return images;
  }
  GRASPKIT_TRY(const std::string text, ReadFile(source));
  GRASPKIT_RETURN_IF_ERROR(ForEachLine(text, [&](std::string_view line, int) -> Status {
    fs::path p(std::string(Trim(line)));
    if (p.is_relative()) p = source.parent_path() / p;
    images.push_back(p.lexically_normal());
    return {};
  }));
  return images;
}

// The images of a YOLO dataset, by split, and what their labels are parsed with.
struct YoloListing {
  Layout layout;
  Format format = Format::kYolo;
  ReadOptions options;
  std::vector<std::pair<fs::path, std::string>> images;  // image, split
  std::set<fs::path> label_dirs;
  int class_count = 0;  // 0: no names, any index
};

Result<std::unique_ptr<YoloListing>> ListYolo(const fs::path& path, Format format, const ReadOptions& options,
                                              Report& report) {
  auto listing = std::make_unique<YoloListing>();
  listing->format = format;
  listing->options = options;
  GRASPKIT_TRY(listing->layout, FindLayout(path, report));
  Layout& layout = listing->layout;
  if (!options.class_names.empty()) {
    layout.names = options.class_names;
    layout.has_names = true;
  }
  std::set<fs::path> seen;
  int64_t twice = 0;
  for (const auto& [split, sources] : layout.splits) {
    for (const fs::path& source : sources) {
      GRASPKIT_TRY(const std::vector<fs::path> images,
                   ImagesOf(source, layout.flat_sources.count(source) ? Recurse::kNo : Recurse::kYes));
      if (IsDir(source)) listing->label_dirs.insert(LabelPathOf(source / "x").parent_path());
      for (const fs::path& image : images) {
        if (!seen.insert(image).second) {
          ++twice;
          continue;
        }
        listing->images.emplace_back(image, split);
      }
    }
  }
  report.Count("images listed in more than one split (the first kept)", twice);
  listing->class_count = layout.has_names ? static_cast<int>(layout.names.size()) : 0;
  return listing;
}

struct ParsedImage {
  Result<ParsedYoloLabel> label = Fail("not read");
  Sample sample;
};

ParsedImage ParseYoloImage(const YoloListing& listing, size_t i) {
  const auto& [image, split] = listing.images[i];
  ParsedImage out;
  Result<ImageSize> size = ReadImageSize(image);
  if (!size) {
    out.label = tl::unexpected(size.error());
    return out;
  }
  out.sample.image_path = image.lexically_relative(listing.layout.root).generic_string();
  out.sample.width = size->width;
  out.sample.height = size->height;
  out.sample.channels = size->channels;
  out.sample.split = split;
  const fs::path label = LabelPathOf(image);
  std::error_code ec;
  if (!fs::exists(label, ec)) {
    out.label = ParsedYoloLabel{};
    return out;
  }
  Result<std::string> text = ReadFile(label);
  if (!text) {
    out.label = tl::unexpected(text.error());
    return out;
  }
  out.label = ParseYoloLabel(*text, label.string(), listing.format, size->width, size->height, listing.class_count,
                             listing.options.lenient);
  return out;
}

// A parsed image as Read() keeps it, or nullopt when lenient skips it (noted). Adds the
// class indices its objects use to `used`.
Result<std::optional<Sample>> SettleYoloImage(ParsedImage&& parsed, bool lenient, Report& report, std::set<int>& used) {
  GRASPKIT_TRY(const bool readable, KeepOrSkip(parsed.label, lenient, report));
  if (!readable) return std::nullopt;
  for (const Error& e : parsed.label->skipped) NoteSkipped(e, report);
  for (ParsedYoloObject& o : parsed.label->objects) {
    used.insert(o.object.category_id);
    parsed.sample.objects.push_back(std::move(o.object));
  }
  return std::move(parsed.sample);
}

// Reads every image's label in order, giving keep(image index, sample) each sample kept;
// then the categories (every named class, so that indices survive, else the indices
// used) and the count of label files without an image.
template <typename Keep>
Result<Dataset> ReadYoloImages(const YoloListing& listing, Report& report, Keep&& keep) {
  std::set<int> used;
  GRASPKIT_RETURN_IF_ERROR(ParseInChunks(
      listing.images.size(), [&](size_t i) { return ParseYoloImage(listing, i); },
      [&](size_t i, ParsedImage&& parsed) -> Status {
        GRASPKIT_TRY(std::optional<Sample> sample,
                     SettleYoloImage(std::move(parsed), listing.options.lenient, report, used));
        if (sample) keep(i, std::move(*sample));
        return {};
      }));
  Dataset header;
  header.root = listing.layout.root;
  header.attributes = listing.layout.extras;
  if (listing.layout.has_names) {
    for (size_t k = 0; k < listing.layout.names.size(); ++k)
      header.categories.push_back({static_cast<int>(k) + 1, listing.layout.names[k], "", {}});
  } else {
    for (int id : used) header.categories.push_back({id, std::to_string(id - 1), "", {}});
    if (!used.empty()) report.Count("classes named by their index (no data.yaml names, no --classes)",
                                    static_cast<int64_t>(used.size()));
  }
  std::set<fs::path> labels_read;
  for (const auto& [image, split] : listing.images) labels_read.insert(LabelPathOf(image));
  int64_t orphans = 0;
  for (const fs::path& dir : listing.label_dirs) {
    if (!IsDir(dir)) continue;
    auto files = ListFiles(dir, {".txt"}, Recurse::kYes);
    if (!files) continue;
    for (const fs::path& f : *files) orphans += !labels_read.count(f);
  }
  report.Count("label files without an image (left out)", orphans);
  return header;
}

Result<Dataset> ReadVariant(const fs::path& path, Format format, const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(const std::unique_ptr<YoloListing> listing, ListYolo(path, format, options, report));
  std::vector<Sample> samples;
  GRASPKIT_TRY(Dataset dataset,
               ReadYoloImages(*listing, report, [&](size_t, Sample&& sample) { samples.push_back(std::move(sample)); }));
  dataset.samples = std::move(samples);
  return dataset;
}

Result<std::unique_ptr<SampleSource>> OpenVariantSource(const fs::path& path, Format format,
                                                        const ReadOptions& options, Report& report) {
  GRASPKIT_TRY(std::shared_ptr<YoloListing> listing, ListYolo(path, format, options, report));
  auto kept = std::make_shared<std::vector<size_t>>();
  std::vector<std::string> image_paths;
  GRASPKIT_TRY(Dataset header, ReadYoloImages(*listing, report, [&](size_t i, Sample&& sample) {
                 kept->push_back(i);
                 image_paths.push_back(std::move(sample.image_path));
               }));
  return MakeRereadSource(format, std::move(header), std::move(image_paths),
                          [listing, kept](size_t index) -> Result<Sample> {
                            const size_t i = (*kept)[index];
                            Report again;
                            std::set<int> used;
                            GRASPKIT_TRY(std::optional<Sample> sample,
                                         SettleYoloImage(ParseYoloImage(*listing, i), listing->options.lenient,
                                                         again, used));
                            if (!sample) return Fail("the label can no longer be read", listing->images[i].first);
                            return std::move(*sample);
                          });
}

// Which variant the label lines of a dataset show: kYolo for box lines only, kYoloObb
// for 9-10 value lines only, kYoloSeg otherwise; nullopt when no line reads as YOLO.
std::optional<Format> SniffVariant(const fs::path& path) {
  Report ignored;
  Result<Layout> layout = FindLayout(path, ignored);
  if (!layout) return std::nullopt;
  bool boxes = false, quads = false, polygons = false, other = false;
  int sampled = 0;
  std::vector<std::string_view> tokens;
  for (const auto& [split, sources] : layout->splits) {
    for (const fs::path& source : sources) {
      const fs::path labels = IsDir(source) ? LabelPathOf(source / "x").parent_path() : fs::path();
      if (labels.empty() || !IsDir(labels)) continue;
      auto files = ListFiles(labels, {".txt"}, Recurse::kYes);
      if (!files) continue;
      for (const fs::path& f : *files) {
        if (sampled >= 20) break;
        Result<std::string> text = ReadFile(f);
        if (!text || text->empty()) continue;
        ++sampled;
        (void)ForEachLine(*text, [&](std::string_view line, int) -> Status {
          SplitTokens(line, tokens);
          const size_t n = tokens.size();
          if (n == 0 || !ParseInt(tokens[0])) other = true;
          else if (n == 5 || n == 6) boxes = true;
          else if (n == 9 || n == 10) quads = true;
          else if (n >= 7) polygons = true;
          else other = true;
          return {};
        });
      }
    }
  }
  if (other) return std::nullopt;
  if (polygons || (quads && boxes)) return Format::kYoloSeg;
  if (quads) return Format::kYoloObb;
  return Format::kYolo;
}

int DetectVariant(const fs::path& path, Format format) {
  int score = 0;
  if (FindYaml(path)) score = 95;
  else if (IsDir(path) && IsDir(path / "images") && IsDir(path / "labels")) score = 80;
  if (score == 0) return 0;
  Report ignored;
  if (!FindLayout(path, ignored)) return format == Format::kYolo ? score : 0;  // the reader says what is wrong
  const std::optional<Format> variant = SniffVariant(path);
  return variant && *variant == format ? score : 0;
}

}  // namespace

int DetectYolo(const fs::path& path) { return DetectVariant(path, Format::kYolo); }
int DetectYoloSeg(const fs::path& path) { return DetectVariant(path, Format::kYoloSeg); }
int DetectYoloObb(const fs::path& path) { return DetectVariant(path, Format::kYoloObb); }

Result<std::unique_ptr<SampleSource>> OpenYoloSource(const fs::path& path, const ReadOptions& options, Report& report) {
  return OpenVariantSource(path, Format::kYolo, options, report);
}
Result<std::unique_ptr<SampleSource>> OpenYoloSegSource(const fs::path& path, const ReadOptions& options,
                                                        Report& report) {
  return OpenVariantSource(path, Format::kYoloSeg, options, report);
}
Result<std::unique_ptr<SampleSource>> OpenYoloObbSource(const fs::path& path, const ReadOptions& options,
                                                        Report& report) {
  return OpenVariantSource(path, Format::kYoloObb, options, report);
}

Result<Dataset> ReadYolo(const fs::path& path, const ReadOptions& options, Report& report) {
  return ReadVariant(path, Format::kYolo, options, report);
}
Result<Dataset> ReadYoloSeg(const fs::path& path, const ReadOptions& options, Report& report) {
  return ReadVariant(path, Format::kYoloSeg, options, report);
}
Result<Dataset> ReadYoloObb(const fs::path& path, const ReadOptions& options, Report& report) {
  return ReadVariant(path, Format::kYoloObb, options, report);
}

namespace {

// One label file per sample under labels/<split>/; data.yaml at the end, from the splits
// seen. Class indices are fixed at opening: the categories in id order, then (a whole
// dataset) the ids objects use that no category has.
class YoloSink : public SampleSink {
 public:
  YoloSink(const Dataset& header, size_t count, const WriteTarget& target, const WriteOptions& options)
      : header_(HeaderOf(header)), target_(target), options_(options), splits_(count) {
    std::vector<Category> categories = header.categories;
    std::sort(categories.begin(), categories.end(), [](const Category& a, const Category& b) { return a.id < b.id; });
    for (const Category& c : categories) {
      class_index_[c.id] = static_cast<int>(class_names_.size());
      class_names_.push_back(c.name);
    }
    for (const Sample& sample : header.samples)
      for (const Object& object : sample.objects)
        if (!class_index_.count(object.category_id)) {
          class_index_[object.category_id] = static_cast<int>(class_names_.size());
          class_names_.push_back(header.CategoryName(object.category_id));
        }
  }

  Result<std::optional<fs::path>> Add(size_t index, const Sample& sample, const std::string& name,
                                      Report& report) override {
    Sample s;
    s.width = sample.width;
    s.height = sample.height;
    if (s.width <= 0 || s.height <= 0) {
      std::error_code ec;
      const fs::path image = header_.root / sample.image_path;
      Result<ImageSize> size = !sample.embedded_image.empty() ? ImageSizeOf(sample.embedded_image, sample.image_path)
                               : (!sample.image_path.empty() && fs::is_regular_file(image, ec))
                                   ? ReadImageSize(image)
                                   : Result<ImageSize>(Fail("image size unknown: YOLO coordinates are normalised "
                                                            "by it, and the image is not there to measure",
                                                            image));
      if (!size) return tl::unexpected(size.error());
      s.width = size->width;
      s.height = size->height;
    }
    for (const Object& object : sample.objects)
      if (!class_index_.count(object.category_id))
        return Fail("an object's category id " + std::to_string(object.category_id) + " has no category",
                    sample.image_path);
    s.objects = sample.objects;
    const std::string split = sample.split.empty() ? "train" : sample.split;
    GRASPKIT_RETURN_IF_ERROR(WriteFile(target_.staging / "labels" / split / (name + ".txt"),
                                       FormatYoloLabel(s, class_index_, options_.format, report)));
    report.Count("samples without a split written to the train split", sample.split.empty());
    splits_[index] = split;
    if (!HasImage(sample)) return std::nullopt;
    return fs::path("images") / split / (name + ImageExtension(sample));
  }

  Status Finish(Report& report) override {
    std::set<std::string> splits;
    for (const std::optional<std::string>& split : splits_)
      if (split) splits.insert(*split);
    std::vector<std::pair<std::string, std::string>> yaml_splits;
    for (const char* key : {"train", "val", "test"})
      if (splits.count(key)) yaml_splits.emplace_back(key, std::string("images/") + key);
    for (const std::string& split : splits)
      if (split != "train" && split != "val" && split != "test") yaml_splits.emplace_back(split, "images/" + split);
    // Ultralytics requires train and val; the real splits come first so that reading the
    // output back gives every image its own split.
    if (!splits.count("train") && !yaml_splits.empty()) {
      yaml_splits.emplace_back("train", yaml_splits.front().second);
      report.Warn("no train split: data.yaml's train names the " + yaml_splits.front().first +
                  " images (Ultralytics requires train)");
    }
    if (!splits.count("val") && !yaml_splits.empty()) {
      const std::string train = splits.count("train") ? "images/train" : yaml_splits.front().second;
      yaml_splits.emplace_back("val", train);
      report.Warn("no val split: data.yaml's val names the " + fs::path(train).filename().string() +
                  " images (Ultralytics requires val)");
    }
    Attributes extras;
    for (const auto& [key, value] : header_.attributes)
      if (!IsPrivateHintKey(key)) extras[key] = value;
    return WriteFile(target_.staging / "data.yaml", FormatDataYaml(yaml_splits, class_names_, extras));
  }

 private:
  const Dataset header_;
  const WriteTarget target_;
  const WriteOptions options_;
  std::map<int, int> class_index_;
  std::vector<std::string> class_names_;
  std::vector<std::optional<std::string>> splits_;  // of each sample added
};

}  // namespace

Result<std::unique_ptr<SampleSink>> OpenYoloSink(const Dataset& header, size_t count, const WriteTarget& target,
                                                 const WriteOptions& options) {
  return std::make_unique<YoloSink>(header, count, target, options);
}

Result<std::vector<ImagePlacement>> WriteYolo(const Dataset& dataset, const WriteTarget& target,
                                              const WriteOptions& options, Report& report) {
  return WriteThroughSink(OpenYoloSink, dataset, target, options, report);
}

Capabilities YoloCapabilities() {
  Capabilities caps;
  caps.geometry = {GeometryKind::kBox};
  caps.score = true;
  caps.splits = true;
  caps.dataset_attributes = true;
  caps.unused_categories = true;  // data.yaml names every class
  return caps;
}

Capabilities YoloSegCapabilities() {
  Capabilities caps = YoloCapabilities();
  caps.geometry = {GeometryKind::kPolygon};
  caps.polygon_max_rings = 1;
  return caps;
}

Capabilities YoloObbCapabilities() {
  Capabilities caps = YoloSegCapabilities();
  caps.polygon_vertices = 4;
  return caps;
}

}  // namespace graspkit::formats
