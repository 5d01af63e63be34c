// SPDX-License-Identifier: MIT
// webdataset shards (formats/webdataset.h): keys, the writer and the reader; the sample
// JSON is formats/sample_json.h.
#include "formats/webdataset.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/files.h"
#include "formats/json_support.h"
#include "formats/layout_support.h"
#include "formats/read_support.h"
#include "formats/sample_json.h"
#include "formats/tar.h"
#include "formats/write_support.h"

namespace graspkit::formats {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr const char* kDatasetSchema = "graspkit-webdataset/1";
constexpr const char* kDatasetFile = "dataset.json";

// The length of the valid UTF-8 sequence starting at text[i], or 0.
size_t Utf8Length(const std::string& text, size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if (n == 0 || i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return 0;
  return n;
}

// The stem with what cannot be in a key replaced by '_'.
std::string KeyOf(const std::string& stem) {
  std::string key;
  for (size_t i = 0; i < stem.size();) {
    const size_t n = Utf8Length(stem, i);
    const auto c = static_cast<unsigned char>(stem[i]);
    if (n == 0 || (n == 1 && (c < 0x20 || c == 0x7f || c == '.' || c == '/' || c == '\\'))) {
      key += '_';
      i += n == 0 ? 1 : n;
      continue;
    }
    key.append(stem, i, n);
    i += n;
  }
  return key;
}

// Dumped compactly; text that is not UTF-8 fails (JSON cannot hold it).
Result<std::string> Dump(const ordered_json& doc, int indent, const std::string& what) {
  try {
    return doc.dump(indent);
  } catch (const json::exception& e) {
    return Fail(what + " cannot be written as JSON: " + e.what());
  }
}

std::string ShardName(size_t index) { return fmt::format("shard-{:06d}.tar", index); }

// ---------------------------------------------------------------------------------------
// Writing.

struct PendingSample {
  std::string key;
  std::string image_member;  // empty: no image
  fs::path image_file;       // the image on disk, or empty when image_bytes holds it
  std::string image_bytes;
  std::string json;
  std::string cls;  // empty: none
};

class WebDatasetSink : public SampleSink {
 public:
  WebDatasetSink(const Dataset& header, const WriteTarget& target, const WriteOptions& options)
      : header_(HeaderOf(header)), target_(target), options_(options) {
    for (size_t i = 0; i < header_.categories.size(); ++i) class_index_.emplace(header_.categories[i].id, i);
  }

  Result<std::optional<fs::path>> Add(size_t index, const Sample& s, const std::string& key, Report& report) override {
    PendingSample p;
    p.key = key;
    if (options_.images != ImageMode::kNone && HasImage(s)) {
      std::string ext = FoldCase(ImageExtension(s));
      if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
      p.image_member = key + "." + KeyOf(ext);
      if (ImageFromLabels(ImageSource(header_.root, s))) {
        p.image_bytes = s.embedded_image;
        report.Count("images written from the data embedded in their labels");
      } else {
        p.image_file = ImageSource(header_.root, s);
        report.Count(options_.images == ImageMode::kLink ? "images copied (a tar cannot hold links)"
                     : options_.images == ImageMode::kMove ? "images written"
                                                           : "images copied");
      }
    } else if (options_.images == ImageMode::kNone && !s.embedded_image.empty()) {
      report.Count("embedded images not written (--images none)");
    }
    GRASPKIT_TRY(p.json, Dump(SampleJson(s, header_, key, p.image_member), -1,
                              "sample " + std::to_string(index + 1) + " ('" + Printable(s.image_path) + "')"));
    p.json += '\n';
    if (!s.objects.empty()) {
      auto it = class_index_.find(s.objects.front().category_id);
      if (it != class_index_.end()) p.cls = std::to_string(it->second);
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!status_) return tl::unexpected(status_.error());
    pending_.emplace(index, std::move(p));
    while (!pending_.empty() && pending_.begin()->first == next_) {
      status_ = WriteFirstPending();
      if (!status_) return tl::unexpected(status_.error());
      ++next_;
    }
    return std::nullopt;  // the image is in the shard already, or will be
  }

  Status Finish(Report&) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    GRASPKIT_RETURN_IF_ERROR(status_);
    while (!pending_.empty()) GRASPKIT_RETURN_IF_ERROR(WriteFirstPending());
    if (tar_) {
      GRASPKIT_RETURN_IF_ERROR(tar_->Close());
      tar_.reset();
    }
    ordered_json doc;
    doc["schema"] = kDatasetSchema;
    ordered_json categories = ordered_json::array();
    for (const Category& c : header_.categories) {
      ordered_json category = {{"id", c.id}, {"name", c.name}};
      if (!c.supercategory.empty()) category["supercategory"] = c.supercategory;
      if (!c.attributes.empty()) category["attributes"] = AttributesJson(c.attributes);
      categories.push_back(std::move(category));
    }
    doc["categories"] = std::move(categories);
    doc["attributes"] = AttributesJson(header_.attributes);
    doc["samples"] = samples_;
    ordered_json shards = ordered_json::array();
    for (size_t i = 0; i < shard_samples_.size(); ++i)
      shards.push_back({{"name", ShardName(i)}, {"samples", shard_samples_[i]}});
    doc["shards"] = std::move(shards);
    GRASPKIT_TRY(const std::string text, Dump(doc, 2, "the dataset's categories and attributes"));
    return WriteFile(target_.staging / kDatasetFile, text + "\n");
  }

 private:
  // Appends the first pending sample to the current shard, starting a new shard first when
  // it would pass a limit. Called with mutex_ held.
  Status WriteFirstPending() {
    auto first = pending_.begin();
    PendingSample p = std::move(first->second);
    pending_.erase(first);
    uint64_t image_size = p.image_bytes.size();
    if (!p.image_member.empty() && !p.image_file.empty()) {
      std::error_code ec;
      image_size = fs::file_size(p.image_file, ec);
      if (ec) return Fail("cannot read the image: " + ec.message(), p.image_file);
    }
    uint64_t bytes = tar::MemberBytes(p.key + ".json", p.json.size());
    if (!p.image_member.empty()) bytes += tar::MemberBytes(p.image_member, image_size);
    if (!p.cls.empty()) bytes += tar::MemberBytes(p.key + ".cls", p.cls.size());
    if (tar_ && shard_samples_.back() > 0) {
      const bool too_big = options_.tar_bytes > 0 && tar_->bytes() + bytes + tar::kEndBytes > options_.tar_bytes;
      const bool too_many = options_.tar_samples > 0 && shard_samples_.back() >= options_.tar_samples;
      if (too_big || too_many) {
        GRASPKIT_RETURN_IF_ERROR(tar_->Close());
        tar_.reset();
      }
    }
    if (!tar_) {
      GRASPKIT_TRY(tar::Writer writer, tar::Writer::Create(target_.staging / ShardName(shard_samples_.size())));
      tar_.emplace(std::move(writer));
      shard_samples_.push_back(0);
    }
    if (!p.image_member.empty()) {
      if (p.image_file.empty()) {
        GRASPKIT_RETURN_IF_ERROR(tar_->Add(p.image_member, p.image_bytes));
      } else {
        GRASPKIT_RETURN_IF_ERROR(tar_->AddFile(p.image_member, p.image_file));
        std::error_code ec;
        if (options_.images == ImageMode::kMove) fs::remove(p.image_file, ec);  // the caller's own file
      }
    }
    GRASPKIT_RETURN_IF_ERROR(tar_->Add(p.key + ".json", p.json));
    if (!p.cls.empty()) GRASPKIT_RETURN_IF_ERROR(tar_->Add(p.key + ".cls", p.cls));
    ++shard_samples_.back();
    ++samples_;
    return {};
  }

  const Dataset header_;  // no samples
  const WriteTarget target_;
  const WriteOptions options_;
  std::unordered_map<int, size_t> class_index_;  // category id -> index in header_.categories

  std::mutex mutex_;
  Status status_;  // the first failure; every later call returns it
  std::map<size_t, PendingSample> pending_;  // added, waiting for the samples before them
  size_t next_ = 0;                          // the index written next when it comes
  std::optional<tar::Writer> tar_;
  std::vector<int64_t> shard_samples_;  // samples in each shard so far
  int64_t samples_ = 0;
};

// ---------------------------------------------------------------------------------------
// Reading.

// A sample's members in a shard: webdataset's grouping of consecutive members by key.
struct SampleRef {
  size_t tar = 0;
  std::string key;
  tar::Member json;
  std::vector<tar::Member> others;
};

// webdataset's split: the key is the name up to the first dot of its base name.
std::pair<std::string, std::string> KeyAndExtension(const std::string& name) {
  const size_t slash = name.rfind('/');
  const size_t dot = name.find('.', slash == std::string::npos ? 0 : slash + 1);
  if (dot == std::string::npos) return {name, ""};
  return {name.substr(0, dot), name.substr(dot + 1)};
}

struct Shards {
  fs::path root;
  std::vector<fs::path> tars;
  std::optional<Dataset> header;  // from dataset.json
};

struct DatasetFile {
  Dataset header;
  std::optional<std::vector<std::string>> shards;
};

Result<DatasetFile> ReadDatasetFile(const fs::path& file) {
  GRASPKIT_TRY(const std::string bytes, ReadFile(file));
  GRASPKIT_TRY(const json doc, ParseJson(bytes, file.string()));
  const std::string name = file.string();
  GRASPKIT_RETURN_IF_ERROR(ExpectType(doc, json::value_t::object, name, "$"));
  if (doc.value("schema", "") != kDatasetSchema)
    return Fail(std::string("not a graspkit webdataset description ($.schema is not ") + kDatasetSchema + ")", file);
  DatasetFile out;
  Dataset& header = out.header;
  if (doc.contains("categories")) {
    const json& categories = doc["categories"];
    GRASPKIT_RETURN_IF_ERROR(ExpectType(categories, json::value_t::array, name, "$.categories"));
    std::unordered_set<int> ids;
    for (size_t i = 0; i < categories.size(); ++i) {
      const std::string where = fmt::format("$.categories[{}]", i);
      const json& c = categories[i];
      GRASPKIT_RETURN_IF_ERROR(ExpectType(c, json::value_t::object, name, where));
      Category category;
      if (!c.contains("id") || !c.contains("name")) return Fail("a category needs an id and a name", file, where);
      GRASPKIT_TRY(const int64_t id, ExpectInteger(c["id"], name, where + ".id"));
      if (id < INT32_MIN || id > INT32_MAX) return Fail("the id does not fit in 32 bits", file, where + ".id");
      category.id = static_cast<int>(id);
      if (!ids.insert(category.id).second) return Fail(fmt::format("category id {} given twice", id), file, where);
      GRASPKIT_RETURN_IF_ERROR(ExpectType(c["name"], json::value_t::string, name, where + ".name"));
      category.name = c["name"].get<std::string>();
      if (c.contains("supercategory")) {
        GRASPKIT_RETURN_IF_ERROR(ExpectType(c["supercategory"], json::value_t::string, name, where + ".supercategory"));
        category.supercategory = c["supercategory"].get<std::string>();
      }
      if (c.contains("attributes")) {
        GRASPKIT_RETURN_IF_ERROR(ExpectType(c["attributes"], json::value_t::object, name, where + ".attributes"));
        for (const auto& [key, value] : c["attributes"].items()) category.attributes.emplace(key, value);
      }
      header.categories.push_back(std::move(category));
    }
  }
  if (doc.contains("attributes")) {
    GRASPKIT_RETURN_IF_ERROR(ExpectType(doc["attributes"], json::value_t::object, name, "$.attributes"));
    for (const auto& [key, value] : doc["attributes"].items()) header.attributes.emplace(key, value);
  }
  if (doc.contains("shards")) {
    const json& shards = doc["shards"];
    GRASPKIT_RETURN_IF_ERROR(ExpectType(shards, json::value_t::array, name, "$.shards"));
    out.shards.emplace();
    for (size_t i = 0; i < shards.size(); ++i) {
      const std::string where = fmt::format("$.shards[{}].name", i);
      if (!shards[i].is_object() || !shards[i].contains("name") || !shards[i]["name"].is_string())
        return Fail("a shard is {\"name\": ..., \"samples\": ...}", file, fmt::format("$.shards[{}]", i));
      const std::string shard = shards[i]["name"].get<std::string>();
      if (const std::string why = UnsafeFileNameReason(shard); !why.empty())
        return Fail("shard name '" + Printable(shard) + "': " + why, file, where);
      out.shards->push_back(shard);
    }
  }
  return out;
}

Result<Shards> ShardsOf(const fs::path& path) {
  Shards shards;
  std::error_code ec;
  if (!fs::is_directory(path, ec)) {
    shards.root = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    shards.tars = {path};
    return shards;
  }
  shards.root = path;
  if (fs::is_regular_file(path / kDatasetFile, ec)) {
    GRASPKIT_TRY(DatasetFile file, ReadDatasetFile(path / kDatasetFile));
    shards.header = std::move(file.header);
    if (file.shards) {
      for (const std::string& name : *file.shards) shards.tars.push_back(path / name);
      for (const fs::path& tar : shards.tars)
        if (!fs::is_regular_file(tar, ec)) return Fail("a shard dataset.json lists is missing", tar);
      return shards;
    }
  }
  GRASPKIT_TRY(shards.tars, ListFiles(path, {".tar"}));
  if (shards.tars.empty() && !shards.header) return Fail("no .tar shards", path);
  return shards;
}

// What reading keeps of each shard and sample.
struct Scan {
  Shards shards;
  std::vector<SampleRef> refs;
};

Result<Scan> ScanShards(const fs::path& path, bool lenient, Report& report) {
  Scan scan;
  GRASPKIT_TRY(scan.shards, ShardsOf(path));
  std::vector<Result<std::vector<tar::Member>>> listed(scan.shards.tars.size(), std::vector<tar::Member>());
  tbb::parallel_for(size_t{0}, listed.size(), [&](size_t i) { listed[i] = tar::ListMembers(scan.shards.tars[i]); });
  for (size_t t = 0; t < listed.size(); ++t) {
    if (!listed[t]) return tl::unexpected(listed[t].error());
    const std::string tar = scan.shards.tars[t].string();
    const std::vector<tar::Member>& members = *listed[t];
    for (size_t i = 0; i < members.size();) {
      const std::string key = KeyAndExtension(members[i].name).first;
      SampleRef ref;
      ref.tar = t;
      ref.key = key;
      bool has_json = false;
      size_t j = i;
      for (; j < members.size() && KeyAndExtension(members[j].name).first == key; ++j) {
        if (KeyAndExtension(members[j].name).second == "json" && !has_json) {
          ref.json = members[j];
          has_json = true;
        } else {
          ref.others.push_back(members[j]);
        }
      }
      if (!has_json) {
        std::string names;
        for (size_t k = i; k < j; ++k) names += (names.empty() ? "" : ", ") + Printable(members[k].name);
        const Error e{"sample '" + Printable(key) + "' has no " + Printable(key) + ".json (its members: " + names + ")",
                      tar, fmt::format("member {}", Printable(members[i].name))};
        if (!lenient) return Fail(e);
        report.Count("webdataset samples without their .json skipped");
        report.Warn(e.ToString());
      } else {
        scan.refs.push_back(std::move(ref));
      }
      i = j;
    }
  }
  return scan;
}

// Parses the JSON of `ref` and, with `image`, reads its image into the sample.
Result<ParsedSample> LoadSample(const Scan& scan, const SampleRef& ref, bool image) {
  const fs::path& tar = scan.shards.tars[ref.tar];
  GRASPKIT_TRY(const std::string bytes, tar::ReadMember(tar, ref.json));
  GRASPKIT_TRY(ParsedSample parsed, ParseSampleJson(bytes, tar.string(), Printable(ref.json.name), ref.key));
  if (!parsed.image_member.empty()) {
    auto it = std::find_if(ref.others.begin(), ref.others.end(),
                           [&](const tar::Member& m) { return m.name == parsed.image_member; });
    if (it == ref.others.end())
      return Fail("names its image '" + Printable(parsed.image_member) + "', which is not among the sample's members",
                  tar, "member " + Printable(ref.json.name) + ", $.image");
    if (image) {
      GRASPKIT_TRY(parsed.sample.embedded_image, tar::ReadMember(tar, *it));
    }
  }
  return parsed;
}

// Category ids and names checked against dataset.json's (or, without one, against each
// other, the categories then made from them).
class Categories {
 public:
  explicit Categories(const std::optional<Dataset>& header) : fixed_(header.has_value()) {
    if (header)
      for (const Category& c : header->categories) names_.emplace(c.id, c.name);
  }
  Status Check(const ParsedSample& parsed, const std::string& tar, const std::string& member) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (size_t k = 0; k < parsed.categories.size(); ++k) {
      const int id = parsed.sample.objects[k].category_id;
      const std::string& name = parsed.categories[k];
      auto it = names_.find(id);
      if (it == names_.end()) {
        if (fixed_)
          return Fail(fmt::format("category id {} ('{}') is not in dataset.json", id, Printable(name)), tar,
                      fmt::format("member {}, $.objects[{}].category_id", member, k));
        names_.emplace(id, name);
      } else if (it->second != name) {
        return Fail(fmt::format("category id {} is '{}' here but '{}' {}", id, Printable(name), Printable(it->second),
                                fixed_ ? "in dataset.json" : "in an earlier sample"),
                    tar, fmt::format("member {}, $.objects[{}].category", member, k));
      }
    }
    return {};
  }
  std::vector<Category> Made() const {
    std::vector<Category> out;
    for (const auto& [id, name] : names_) out.push_back(Category{id, name, "", {}});
    return out;
  }

 private:
  bool fixed_;
  std::mutex mutex_;
  std::map<int, std::string> names_;
};

Status CheckReadOptions(const ReadOptions& options, const fs::path& path) {
  if (!options.class_names.empty())
    return Fail("webdataset shards carry their categories: a class list (--classes) cannot be applied", path);
  return {};
}

void CountIgnored(const Scan& scan, const std::vector<std::string>& image_members, Report& report) {
  int64_t ignored = 0;
  for (size_t i = 0; i < scan.refs.size(); ++i)
    for (const tar::Member& m : scan.refs[i].others)
      if (m.name != image_members[i] && KeyAndExtension(m.name).second != "cls") ++ignored;
  report.Count("tar members other than a sample's image, .json and .cls ignored", ignored);
}

}  // namespace

Result<std::vector<std::string>> WebDatasetKeys(const std::vector<std::string>& image_paths, bool six_digit,
                                                const fs::path& out) {
  (void)out;  // keys never fail; the signature is the registry's
  std::vector<std::string> natural(image_paths.size());
  std::unordered_set<std::string> naturals;  // folded
  for (size_t i = 0; i < image_paths.size(); ++i) {
    natural[i] = six_digit ? "" : KeyOf(PortableStem(image_paths[i]));
    if (natural[i].empty()) natural[i] = fmt::format("{:06d}", i + 1);
    naturals.insert(FoldCase(natural[i]));
  }
  std::vector<std::string> keys(image_paths.size());
  std::unordered_set<std::string> taken;  // folded
  for (size_t i = 0; i < image_paths.size(); ++i) {
    std::string key = natural[i];
    if (!taken.insert(FoldCase(key)).second) {
      for (int n = 2;; ++n) {
        key = natural[i] + "_" + std::to_string(n);
        const std::string folded = FoldCase(key);
        if (!naturals.count(folded) && taken.insert(folded).second) break;
      }
    }
    keys[i] = std::move(key);
  }
  return keys;
}

Result<uint64_t> ParseByteSize(const std::string& text) {
  size_t end = 0;
  while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.')) ++end;
  std::string unit = text.substr(end);
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();
  static const std::map<std::string, double> kUnits = {
      {"", 1},      {"k", 1e3},          {"K", 1e3},          {"M", 1e6},          {"G", 1e9},
      {"T", 1e12},  {"Ki", 1024.0},      {"Mi", 1048576.0},   {"Gi", 1073741824.0}, {"Ti", 1099511627776.0},
  };
  auto it = kUnits.find(unit);
  double number = 0;
  bool ok = end > 0 && it != kUnits.end();
  if (ok) {
    try {
      size_t used = 0;
      number = std::stod(text.substr(0, end), &used);
      ok = used == end;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  const double bytes = number * (ok ? it->second : 0);
  if (!ok || !std::isfinite(bytes) || bytes < 1 || bytes > 1e18)
    return Fail("'" + text + "' is not a size (give bytes, or a number with k, M, G, T, Ki, Mi, Gi or Ti, as 512MB "
                "or 2GiB)");
  return static_cast<uint64_t>(std::llround(bytes));
}

int DetectWebDataset(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    if (fs::is_regular_file(path / kDatasetFile, ec)) {
      std::ifstream in(path / kDatasetFile, std::ios::binary);
      std::string head(4096, '\0');
      in.read(head.data(), static_cast<std::streamsize>(head.size()));
      head.resize(static_cast<size_t>(in.gcount()));
      if (head.find(kDatasetSchema) != std::string::npos) return 100;
    }
    return SomeFiles(path, ".tar", 1).empty() ? 0 : 60;
  }
  return LowerExtension(path) == ".tar" ? 90 : 0;
}

Result<Dataset> ReadWebDataset(const fs::path& path, const ReadOptions& options, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(CheckReadOptions(options, path));
  GRASPKIT_TRY(const Scan scan, ScanShards(path, options.lenient, report));
  std::vector<Result<ParsedSample>> parsed(scan.refs.size(), Fail("not read"));
  tbb::parallel_for(size_t{0}, scan.refs.size(), [&](size_t i) { parsed[i] = LoadSample(scan, scan.refs[i], true); });
  Dataset dataset = scan.shards.header.value_or(Dataset());
  dataset.root = scan.shards.root;
  Categories categories(scan.shards.header);
  std::vector<std::string> image_members(scan.refs.size());
  for (size_t i = 0; i < parsed.size(); ++i) {
    const SampleRef& ref = scan.refs[i];
    if (parsed[i]) image_members[i] = parsed[i]->image_member;
    Status checked = parsed[i] ? categories.Check(*parsed[i], scan.shards.tars[ref.tar].string(),
                                                  Printable(ref.json.name))
                               : Status(tl::unexpected(parsed[i].error()));
    if (!checked) {
      if (!options.lenient) return tl::unexpected(checked.error());
      report.Count("webdataset samples with a bad .json skipped");
      report.Warn(checked.error().ToString());
      continue;
    }
    dataset.samples.push_back(std::move(parsed[i]->sample));
  }
  if (!scan.shards.header) dataset.categories = categories.Made();
  CountIgnored(scan, image_members, report);
  return dataset;
}

Result<std::unique_ptr<SampleSource>> OpenWebDatasetSource(const fs::path& path, const ReadOptions& options,
                                                           Report& report) {
  GRASPKIT_RETURN_IF_ERROR(CheckReadOptions(options, path));
  GRASPKIT_TRY(Scan scanned, ScanShards(path, options.lenient, report));
  auto scan = std::make_shared<Scan>(std::move(scanned));
  std::vector<Result<ParsedSample>> parsed(scan->refs.size(), Fail("not read"));
  tbb::parallel_for(size_t{0}, scan->refs.size(), [&](size_t i) { parsed[i] = LoadSample(*scan, scan->refs[i], false); });
  Categories categories(scan->shards.header);
  std::vector<SampleRef> kept;
  std::vector<std::string> image_paths, image_members(parsed.size());
  for (size_t i = 0; i < parsed.size(); ++i) {
    const SampleRef& ref = scan->refs[i];
    if (parsed[i]) image_members[i] = parsed[i]->image_member;
    Status checked = parsed[i] ? categories.Check(*parsed[i], scan->shards.tars[ref.tar].string(),
                                                  Printable(ref.json.name))
                               : Status(tl::unexpected(parsed[i].error()));
    if (!checked) {
      if (!options.lenient) return tl::unexpected(checked.error());
      report.Count("webdataset samples with a bad .json skipped");
      report.Warn(checked.error().ToString());
      continue;
    }
    kept.push_back(ref);
    image_paths.push_back(parsed[i]->sample.image_path);
  }
  CountIgnored(*scan, image_members, report);
  scan->refs = std::move(kept);
  Dataset header = scan->shards.header.value_or(Dataset());
  header.root = scan->shards.root;
  if (!scan->shards.header) header.categories = categories.Made();
  return MakeRereadSource(Format::kWebDataset, std::move(header), std::move(image_paths),
                          [scan](size_t index) -> Result<Sample> {
                            GRASPKIT_TRY(ParsedSample parsed, LoadSample(*scan, scan->refs[index], true));
                            return std::move(parsed.sample);
                          });
}

Result<std::unique_ptr<SampleSink>> OpenWebDatasetSink(const Dataset& header, size_t, const WriteTarget& target,
                                                       const WriteOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(MakeFolder(target.staging));
  return std::make_unique<WebDatasetSink>(header, target, options);
}

Result<std::vector<ImagePlacement>> WriteWebDataset(const Dataset& dataset, const WriteTarget& target,
                                                    const WriteOptions& options, Report& report) {
  return WriteThroughSink(OpenWebDatasetSink, dataset, target, options, report, WebDatasetKeys);
}

Capabilities WebDatasetCapabilities() {
  Capabilities caps;
  caps.geometry = {GeometryKind::kBox,     GeometryKind::kRotatedBox, GeometryKind::kPolygon, GeometryKind::kMask,
                   GeometryKind::kPolyline, GeometryKind::kPointSet,  GeometryKind::kCircle,  GeometryKind::kGrasp};
  caps.difficult = caps.truncated = caps.occluded = caps.iscrowd = true;
  caps.group_id = caps.track_id = caps.score = caps.keypoints = caps.grasps = true;
  caps.object_attributes = caps.sample_attributes = caps.dataset_attributes = caps.category_attributes = true;
  caps.unused_categories = caps.splits = caps.image_data = caps.bbox = true;
  return caps;
}

}  // namespace graspkit::formats
