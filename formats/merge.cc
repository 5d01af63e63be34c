// SPDX-License-Identifier: MIT
#include "formats/merge.h"

#include <algorithm>
#include <atomic>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <yaml-cpp/yaml.h>

#include "core/files.h"
#include "core/shard.h"
#include "formats/io.h"
#include "formats/write_support.h"

namespace graspkit::formats {
namespace {

// A part's shard record (core/shard.h ShardRecord).
struct ShardOf {
  int index = 0, count = 1;
  std::string run;
  std::unordered_map<std::string, size_t> position_of_stem;  // output index of each image, by file stem
  std::vector<size_t> positions;                              // the output indices, ascending
  std::unordered_map<size_t, std::string> key_at;             // the image path of each output index
  std::vector<std::string> categories;                        // the run's category names, in order
  bool whole_files = false;  // "merge": "files": the part holds whole files of the run's output
};

struct Part {
  fs::path path;
  nlohmann::ordered_json config;  // null when the part has none
  std::optional<ShardOf> shard;
  Dataset dataset;
  Report report;
};

std::string StemOf(const std::string& image_path) {
  Sample sample;
  sample.image_path = image_path;
  return sample.Stem();
}

// The part's configuration file (formats/io.h ConfigPathFor) and the shard record in it.
Status ReadPartConfig(Part& part) {
  const fs::path config_path = ConfigPathFor(part.path);
  std::error_code ec;
  if (!fs::is_regular_file(config_path, ec)) return {};
  GRASPKIT_TRY(const std::string text, ReadFile(config_path));
  part.config = nlohmann::ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (part.config.is_discarded() || !part.config.is_object())
    return Fail("not a graspkit configuration (expected a JSON object)", config_path);
  const auto record = part.config.find("shard");
  if (record == part.config.end()) return {};
  const nlohmann::ordered_json& r = *record;
  const auto bad = [&](const std::string& what) { return Fail("bad shard record: " + what, config_path, "$.shard"); };
  if (!r.is_object() || !r.contains("index") || !r.contains("count") || !r.contains("run") || !r.contains("items") ||
      !r["index"].is_number_integer() || !r["count"].is_number_integer() || !r["run"].is_string() ||
      !r["items"].is_array())
    return bad("expected {index, count, run, items}");
  ShardOf shard;
  shard.index = r["index"].get<int>();
  shard.count = r["count"].get<int>();
  shard.run = r["run"].get<std::string>();
  if (Status valid = Shard{shard.index, shard.count}.Validate(); !valid) return bad(valid.error().message);
  for (const nlohmann::ordered_json& item : r["items"]) {
    if (!item.is_array() || item.size() != 2 || !item[0].is_number_unsigned() || !item[1].is_string())
      return bad("an item is not [output index, image path]");
    shard.position_of_stem.emplace(StemOf(item[1].get<std::string>()), item[0].get<size_t>());
    shard.positions.push_back(item[0].get<size_t>());
    shard.key_at.emplace(item[0].get<size_t>(), item[1].get<std::string>());
  }
  std::sort(shard.positions.begin(), shard.positions.end());
  if (r.contains("categories")) {
    if (!r["categories"].is_array()) return bad("categories is not a list of names");
    for (const nlohmann::ordered_json& name : r["categories"]) {
      if (!name.is_string()) return bad("categories is not a list of names");
      shard.categories.push_back(name.get<std::string>());
    }
  }
  shard.whole_files = r.contains("merge") && r["merge"] == "files";
  part.shard = std::move(shard);
  return {};
}

// All parts shards of one run, each once; or none a shard.
Status CheckShards(const std::vector<Part>& parts) {
  const Part* first_shard = nullptr;
  const Part* first_plain = nullptr;
  for (const Part& part : parts) {
    if (part.shard && !first_shard) first_shard = &part;
    if (!part.shard && !first_plain) first_plain = &part;
  }
  if (!first_shard) return {};
  if (first_plain)
    return Fail(fmt::format("merge: {} is a shard but {} is not (its configuration has no shard record): merge the "
                            "shards of one run, or datasets none of which is a shard",
                            first_shard->path.string(), first_plain->path.string()));
  const ShardOf& reference = *first_shard->shard;
  std::vector<const Part*> by_index(static_cast<size_t>(reference.count), nullptr);
  for (const Part& part : parts) {
    const ShardOf& shard = *part.shard;
    if (shard.run != reference.run)
      return Fail(fmt::format("merge: parts of different runs: {} (run {}) and {} (run {}); their configurations differ",
                              first_shard->path.string(), reference.run, part.path.string(), shard.run));
    if (shard.count != reference.count)
      return Fail(fmt::format("merge: {} is shard {} of {} but {} is shard {} of {}", first_shard->path.string(),
                              reference.index, reference.count, part.path.string(), shard.index, shard.count));
    const Part*& seen = by_index[static_cast<size_t>(shard.index)];
    if (seen)
      return Fail(fmt::format("merge: shard {} of {} given twice: {} and {}", shard.index, shard.count,
                              seen->path.string(), part.path.string()));
    seen = &part;
  }
  std::vector<std::string> missing;
  for (size_t k = 0; k < by_index.size(); ++k)
    if (!by_index[k]) missing.push_back(std::to_string(k));
  if (!missing.empty()) {
    std::string list;
    for (size_t i = 0; i < missing.size() && i < 20; ++i) list += (i ? ", " : "") + missing[i];
    if (missing.size() > 20) list += fmt::format(" and {} more", missing.size() - 20);
    return Fail(fmt::format("merge: {} of the {} shards missing: {}", missing.size(), reference.count, list));
  }
  return {};
}

// The configuration of a merge of shards: the run's, with its counts summed over the parts.
nlohmann::ordered_json MergedShardConfig(const std::vector<Part>& parts) {
  nlohmann::ordered_json config = parts.front().config;
  config.erase("shard");
  if (config.contains("counts")) {
    nlohmann::ordered_json counts = nlohmann::ordered_json::object();
    for (const Part& part : parts) {
      const auto it = part.config.find("counts");
      if (it == part.config.end() || !it->is_object()) continue;
      for (const auto& [what, n] : it->items()) {
        if (!n.is_number_integer()) continue;
        counts[what] = (counts.contains(what) ? counts[what].get<int64_t>() : 0) + n.get<int64_t>();
      }
    }
    config["counts"] = std::move(counts);
  }
  config["merged"] = {{"shards", parts.size()}, {"run", parts.front().shard->run}};
  return config;
}

// Unifies categories by name over the parts (after the class map), remapping objects.
Status UnifyCategories(std::vector<Part>& parts, const ClassMap& classes, Dataset& merged, Report& report) {
  int64_t dropped = 0, renamed = 0;
  for (Part& part : parts) {
    std::unordered_map<int, std::optional<int>> id_of;  // part id -> merged id, nullopt = dropped
    for (const Category& category : part.dataset.categories) {
      std::string name = category.name;
      if (const auto d = classes.drop.find(name); d != classes.drop.end() && d->second) {
        id_of[category.id] = std::nullopt;
        continue;
      }
      if (const auto r = classes.rename.find(name); r != classes.rename.end()) {
        name = r->second;
        ++renamed;
      }
      if (const Category* known = merged.FindCategory(name)) {
        id_of[category.id] = known->id;
        continue;
      }
      Category added = category;
      added.name = name;
      if (merged.FindCategory(added.id)) {
        int next = 1;
        for (const Category& c : merged.categories) next = std::max(next, c.id + 1);
        added.id = next;
      }
      id_of[category.id] = added.id;
      merged.categories.push_back(std::move(added));
    }
    for (Sample& sample : part.dataset.samples) {
      std::vector<Object> kept;
      kept.reserve(sample.objects.size());
      for (Object& object : sample.objects) {
        const auto it = id_of.find(object.category_id);
        if (it != id_of.end() && !it->second) {
          ++dropped;
          continue;
        }
        if (it != id_of.end()) object.category_id = *it->second;
        kept.push_back(std::move(object));
      }
      sample.objects = std::move(kept);
    }
  }
  report.Count("objects dropped by the class map", dropped);
  report.Count("classes renamed by the class map", renamed);
  return {};
}

// The files of the shards' samples, by path relative to the parts: the files named by a
// sample of one part and by no file of another (a sample's labels, masks, image) are byte
// for byte the whole run's. The others (split and class lists) are about the whole
// dataset and are written anew.
Result<std::vector<std::pair<std::string, size_t>>> OwnFiles(const std::vector<Part>& parts,
                                                            const std::unordered_map<std::string, size_t>& part_of_stem) {
  std::unordered_map<std::string, std::optional<size_t>> owner;
  for (size_t p = 0; p < parts.size(); ++p) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(parts[p].path, ec); !ec && it != fs::end(it); it.increment(ec)) {
      if (!it->is_regular_file(ec) && !it->is_symlink(ec)) continue;
      const auto [entry, fresh] = owner.emplace(it->path().lexically_relative(parts[p].path).generic_string(), p);
      if (!fresh) entry->second.reset();
    }
    if (ec) return Fail("cannot list the part: " + ec.message(), parts[p].path);
  }
  std::vector<std::pair<std::string, size_t>> own;
  for (auto& [path, part] : owner) {
    if (!part) continue;
    const auto sample = part_of_stem.find(fs::path(path).stem().string());
    if (sample != part_of_stem.end() && sample->second == *part) own.emplace_back(path, *part);
  }
  std::sort(own.begin(), own.end());
  return own;
}

// Puts the parts' own files into the staged output: over what the writer wrote (labels),
// or as `images` says where it wrote nothing (the images, written with none).
Status PlaceOwnFiles(const std::vector<Part>& parts, const std::vector<std::pair<std::string, size_t>>& own,
                     ImageMode images, const fs::path& staging, Report& report) {
  std::vector<Status> results(own.size());
  std::atomic<int64_t> kept{0}, placed{0};
  tbb::parallel_for(size_t{0}, own.size(), [&](size_t i) {
    const fs::path source = parts[own[i].second].path / own[i].first;
    const fs::path dest = staging / own[i].first;
    std::error_code ec;
    const bool written = fs::exists(fs::symlink_status(dest, ec));
    if (!written && images == ImageMode::kNone) return;
    fs::create_directories(dest.parent_path(), ec);
    if (!written && images == ImageMode::kLink) {
      fs::create_symlink(fs::absolute(source).lexically_normal(), dest, ec);
    } else {
      // A hard link where the file system allows: the same bytes, none copied, and the
      // merged output stays whole when the parts are deleted.
      if (written) fs::remove(dest, ec);
      fs::create_hard_link(source, dest, ec);
      if (ec) {
        ec.clear();
        fs::copy_file(source, dest, fs::copy_options::overwrite_existing, ec);
      }
    }
    if (ec) results[i] = Fail("cannot place the shard's file: " + ec.message(), dest);
    (written ? kept : placed) += 1;
  });
  for (const Status& status : results)
    if (!status) return status;
  report.Count("label files taken from the shards as they are", kept.load());
  report.Count(images == ImageMode::kLink ? "images linked" : "images copied (hard links where the file system allows)",
               placed.load());
  return {};
}

// Copies every file under `folders` into `staging`, each file in one folder only.
Result<int64_t> CopyDisjointFiles(const std::vector<fs::path>& folders, const fs::path& staging) {
  std::unordered_map<std::string, size_t> folder_of;
  int64_t files = 0;
  for (size_t p = 0; p < folders.size(); ++p) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(folders[p], ec); !ec && it != fs::end(it); it.increment(ec)) {
      if (!it->is_regular_file(ec)) continue;
      const std::string relative = it->path().lexically_relative(folders[p]).generic_string();
      const auto [seen, fresh] = folder_of.emplace(relative, p);
      if (!fresh)
        return Fail(fmt::format("merge: the file {} is in {} and in {}", relative, folders[seen->second].string(),
                                folders[p].string()));
      const fs::path dest = staging / relative;
      fs::create_directories(dest.parent_path(), ec);
      fs::create_hard_link(it->path(), dest, ec);  // as in PlaceOwnFiles
      if (ec) {
        ec.clear();
        fs::copy_file(it->path(), dest, ec);
      }
      if (ec) return Fail("cannot copy the shard's file: " + ec.message(), dest);
      ++files;
    }
    if (ec) return Fail("cannot list the part: " + ec.message(), folders[p]);
  }
  return files;
}

// The shards of a run whose parts hold whole files of its output (sequences' packed
// shards): every file of every part.
Status MergeFiles(const std::vector<Part>& parts, const fs::path& out, Overwrite overwrite, Report& report) {
  GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(out, overwrite));
  GRASPKIT_RETURN_IF_ERROR(output.MakeDirectory());
  GRASPKIT_TRY(AtomicOutput config_output, AtomicOutput::Create(ConfigPathFor(out), Overwrite::kYes));
  std::vector<fs::path> folders;
  for (const Part& part : parts) folders.push_back(part.path);
  GRASPKIT_TRY(const int64_t files, CopyDisjointFiles(folders, output.staging()));
  GRASPKIT_RETURN_IF_ERROR(WriteFile(config_output.staging(), MergedShardConfig(parts).dump(2) + "\n"));
  GRASPKIT_RETURN_IF_ERROR(output.Commit());
  GRASPKIT_RETURN_IF_ERROR(config_output.Commit());
  report.figures()["parts"] = parts.size();
  report.figures()["shards"] = true;
  report.figures()["files"] = files;
  report.text() += fmt::format("merged {} shards of run {} ({} files) into {}\n", parts.size(),
                               parts.front().shard->run, files, out.string());
  return {};
}

// Gathers the folders the shards keep beside their datasets into one beside `out`.
Status MergeCompanions(const std::vector<Part>& parts, const fs::path& out, Report& report) {
  for (const std::string suffix : {".stacking"}) {
    std::vector<fs::path> folders;
    for (const Part& part : parts) {
      std::error_code ec;
      if (fs::is_directory(PathBeside(part.path, suffix), ec)) folders.push_back(PathBeside(part.path, suffix));
    }
    if (folders.empty()) continue;
    GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(PathBeside(out, suffix), Overwrite::kYes));
    GRASPKIT_RETURN_IF_ERROR(output.MakeDirectory());
    GRASPKIT_TRY(const int64_t files, CopyDisjointFiles(folders, output.staging()));
    GRASPKIT_RETURN_IF_ERROR(output.Commit());
    report.text() += fmt::format("{} files of the shards' {} folders gathered in {}\n", files, suffix,
                                 PathBeside(out, suffix).string());
  }
  return {};
}

}  // namespace

Result<ClassMap> ReadClassMap(const fs::path& path) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return Fail("not YAML: " + e.msg, path, fmt::format("line {}", e.mark.line + 1));
  }
  if (!root.IsMap()) return Fail("a class map is a YAML mapping 'old: new' (or 'old: null' to drop)", path);
  ClassMap map;
  for (const auto& entry : root) {
    const std::string where = fmt::format("line {}", entry.first.Mark().line + 1);
    if (!entry.first.IsScalar()) return Fail("a class name must be a plain value", path, where);
    const std::string from = entry.first.Scalar();
    if (entry.second.IsNull()) {
      map.drop[from] = true;
    } else if (entry.second.IsScalar() && !entry.second.Scalar().empty()) {
      map.rename[from] = entry.second.Scalar();
    } else {
      return Fail(fmt::format("class '{}': expected a new name or null", Printable(from)), path, where);
    }
  }
  return map;
}

nlohmann::ordered_json PartShardRecord(const Shard& shard, const nlohmann::ordered_json& config,
                                       std::span<const std::pair<size_t, std::string>> items, const Dataset& header) {
  nlohmann::ordered_json record = ShardRecord(shard, config, items);
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  for (const Category& category : header.categories) names.push_back(category.name);
  record["categories"] = std::move(names);
  return record;
}

void KeepShard(const Shard& shard, Dataset& dataset, nlohmann::ordered_json& config, Report& report) {
  if (shard.whole()) return;
  std::vector<std::string> keys;
  keys.reserve(dataset.samples.size());
  for (const Sample& sample : dataset.samples) keys.push_back(sample.image_path);
  std::vector<std::pair<size_t, std::string>> items;
  std::vector<Sample> mine;
  for (size_t i : shard.Select(keys)) {
    items.emplace_back(i, dataset.samples[i].image_path);
    mine.push_back(std::move(dataset.samples[i]));
  }
  const size_t all = dataset.samples.size();
  dataset.samples = std::move(mine);
  config["shard"] = PartShardRecord(shard, config, items, dataset);
  report.figures()["shard"] = shard.ToString();
  report.text() += fmt::format("shard {}: {} of the {} samples\n", shard.ToString(), dataset.samples.size(), all);
}

Status MergeDatasets(std::span<const fs::path> paths, const fs::path& out, const MergeOptions& options,
                     Report& report) {
  std::vector<Part> parts;
  int64_t configs = 0;
  for (const fs::path& path : paths) {
    // A glob such as part-* also names each part's configuration file.
    if (IsConfigPath(path)) {
      ++configs;
      continue;
    }
    Part& part = parts.emplace_back();
    part.path = path.has_filename() ? path : path.parent_path();
    GRASPKIT_RETURN_IF_ERROR(ReadPartConfig(part));
  }
  if (parts.empty()) return Fail("merge: no parts given");
  report.Count("configuration files given as parts skipped (each part's own is read beside it)", configs);
  GRASPKIT_RETURN_IF_ERROR(CheckShards(parts));
  const bool shards = parts.front().shard.has_value();
  if (shards)
    std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.shard->index < b.shard->index; });
  if (shards && parts.front().shard->whole_files) return MergeFiles(parts, out, options.write.overwrite, report);

  std::vector<Status> read(parts.size());
  tbb::parallel_for(size_t{0}, parts.size(), [&](size_t i) {
    Result<Dataset> dataset = Read(parts[i].path, options.read, parts[i].report);
    if (dataset) {
      parts[i].dataset = std::move(*dataset);
    } else {
      read[i] = Fail(dataset.error());
    }
  });
  for (size_t i = 0; i < parts.size(); ++i) {
    if (!read[i]) return read[i];
    report.Merge(parts[i].report);
  }
  GRASPKIT_TRY(const Format first_format, Detect(parts.front().path));
  const Format from = options.read.format.value_or(first_format);

  Dataset merged;
  merged.root = parts.front().dataset.root;
  merged.attributes = parts.front().dataset.attributes;
  GRASPKIT_RETURN_IF_ERROR(UnifyCategories(parts, options.classes, merged, report));

  // Every sample with its part's root and its place in the output.
  struct Placed {
    size_t position;
    fs::path image_file;
    Sample sample;
  };
  std::vector<Placed> placed;
  std::unordered_map<std::string, size_t> part_of_stem;  // only stems of one part
  std::unordered_set<std::string> shared_stems;
  int64_t duplicates = 0;
  for (size_t p = 0; p < parts.size(); ++p) {
    std::vector<Sample>& samples = parts[p].dataset.samples;
    // Formats that name images by their place (Cornell's pcd0000r, Jacquard) write a
    // shard's samples in the run's order under new names: placed by that order.
    const bool by_order =
        shards && samples.size() == parts[p].shard->positions.size() &&
        std::any_of(samples.begin(), samples.end(), [&](const Sample& sample) {
          return !parts[p].shard->position_of_stem.count(sample.Stem());
        });
    for (size_t i = 0; i < samples.size(); ++i) {
      Sample& sample = samples[i];
      const std::string stem = sample.Stem();
      if (!shared_stems.count(stem)) {
        const auto [seen, fresh] = part_of_stem.emplace(stem, p);
        if (!fresh && !shards) {
          if (!options.read.lenient)
            return Fail(fmt::format("merge: the image '{}' is in {} and in {} (outputs name files by it; with "
                                    "--lenient the first is kept)",
                                    Printable(sample.image_path), parts[seen->second].path.string(),
                                    parts[p].path.string()));
          ++duplicates;
          continue;
        }
        if (!fresh) {  // shards renamed by place: no file of theirs is reused
          shared_stems.insert(stem);
          part_of_stem.erase(seen);
        }
      }
      size_t position = placed.size();
      fs::path image_file = ImageSource(parts[p].dataset.root, sample);
      if (by_order) {
        position = parts[p].shard->positions[i];
        sample.image_path = parts[p].shard->key_at.at(position);  // the name the writer numbered it by
      } else if (shards) {
        const auto it = parts[p].shard->position_of_stem.find(stem);
        if (it == parts[p].shard->position_of_stem.end())
          return Fail(fmt::format("merge: the image '{}' is not one its shard record lists", Printable(sample.image_path)),
                      parts[p].path);
        position = it->second;
      }
      placed.push_back({position, std::move(image_file), std::move(sample)});
    }
    samples.clear();
  }
  report.Count("images left out: a part before had an image of the same name", duplicates);
  if (shards) {
    // The run's order of categories, whatever classes each shard saw.
    const std::vector<std::string>& order = parts.front().shard->categories;
    const auto rank = [&order](const Category& c) {
      return static_cast<size_t>(std::find(order.begin(), order.end(), c.name) - order.begin());
    };
    std::stable_sort(merged.categories.begin(), merged.categories.end(),
                     [&](const Category& a, const Category& b) { return rank(a) < rank(b); });
  }
  std::stable_sort(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) { return a.position < b.position; });
  std::vector<fs::path> image_files;
  image_files.reserve(placed.size());
  merged.samples.reserve(placed.size());
  for (Placed& p : placed) {
    image_files.push_back(std::move(p.image_file));
    merged.samples.push_back(std::move(p.sample));
  }
  placed.clear();

  WriteOptions write = options.write;
  write.format = options.to.value_or(from);
  nlohmann::ordered_json config;
  if (shards) {
    config = MergedShardConfig(parts);
  } else {
    config["command"] = "merge";
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const Part& part : parts) list.push_back(part.path.string());
    config["parts"] = std::move(list);
    config["read"] = ToJson(options.read);
    config["write"] = ToJson(write);
  }
  // Shards of one run written in their own format and layout: their own files are reused
  // as they are (a label file read and written again can differ in its last digit).
  BeforeCommit reuse;
  std::vector<std::pair<std::string, size_t>> own;
  const bool folders = std::all_of(parts.begin(), parts.end(), [](const Part& part) {
    std::error_code ec;
    return fs::is_directory(part.path, ec);
  });
  // Webdataset's own files are tars of many samples: written anew (its JSON reads back
  // exactly, so the bytes are the run's all the same).
  if (shards && folders && write.format == from && write.format != Format::kWebDataset && shared_stems.empty() &&
      options.classes.rename.empty() && options.classes.drop.empty()) {
    GRASPKIT_TRY(own, OwnFiles(parts, part_of_stem));
    reuse = [&](const fs::path& staging, Report& placed) {
      return PlaceOwnFiles(parts, own, options.write.images, staging, placed);
    };
    write.images = ImageMode::kNone;
  }
  Report write_report;
  GRASPKIT_RETURN_IF_ERROR(WriteWithImageFiles(merged, image_files, out, write, config, reuse, write_report));
  if (shards) GRASPKIT_RETURN_IF_ERROR(MergeCompanions(parts, out, report));
  report.figures()["parts"] = parts.size();
  report.figures()["shards"] = shards;
  report.figures()["samples"] = merged.samples.size();
  report.figures()["categories"] = merged.categories.size();
  report.Merge(write_report);
  report.text() += fmt::format("merged {} {} ({} images, {} objects, {} classes) into {} ({})\n", parts.size(),
                               shards ? fmt::format("shards of run {}", parts.front().shard->run) : std::string("datasets"),
                               merged.samples.size(), merged.ObjectCount(), merged.categories.size(), out.string(),
                               FormatName(write.format));
  return {};
}

}  // namespace graspkit::formats
