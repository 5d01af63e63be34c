// SPDX-License-Identifier: MIT
#include "annotate/split.h"

#include <map>

#include <fmt/format.h>

#include "annotate/io_support.h"
#include "core/files.h"
#include "formats/io.h"

namespace graspkit::annotate {
namespace {

namespace fs = std::filesystem;

// Text files written together: every target is claimed (refused if it exists without
// overwrite) before any is written, then all are renamed into place.
class FileSet {
 public:
  explicit FileSet(Overwrite overwrite) : overwrite_(overwrite) {}
  void Add(fs::path file, std::string text) { files_.emplace_back(std::move(file), std::move(text)); }
  Status Commit(Report& report) {
    std::vector<AtomicOutput> outputs;
    for (const auto& [file, text] : files_) {
      std::error_code ec;
      fs::create_directories(file.parent_path(), ec);
      GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(file, overwrite_));
      outputs.push_back(std::move(output));
    }
    for (size_t i = 0; i < files_.size(); ++i) GRASPKIT_RETURN_IF_ERROR(WriteFile(outputs[i].staging(), files_[i].second));
    nlohmann::ordered_json written = nlohmann::ordered_json::array();
    for (size_t i = 0; i < files_.size(); ++i) {
      GRASPKIT_RETURN_IF_ERROR(outputs[i].Commit());
      written.push_back(files_[i].first.generic_string());
    }
    report.figures()["files_written"] = written;
    report.Count("split files written", static_cast<int64_t>(files_.size()));
    return {};
  }

 private:
  Overwrite overwrite_;
  std::vector<std::pair<fs::path, std::string>> files_;
};

// ImageSets/Main lists of a VOC tree, flags as the VOC devkit defines them.
void VocLists(const Dataset& dataset, const SplitPlan& plan, const fs::path& root, FileSet& files) {
  std::vector<std::vector<size_t>> members(plan.names.size());
  for (size_t i = 0; i < dataset.samples.size(); ++i) members[plan.split_of_sample[i]].push_back(i);
  std::vector<std::pair<std::string, std::vector<size_t>>> lists;
  for (size_t j = 0; j < plan.names.size(); ++j) lists.emplace_back(plan.names[j], members[j]);
  auto named = [&](const std::string& name) {
    for (size_t j = 0; j < plan.names.size(); ++j)
      if (plan.names[j] == name) return static_cast<int>(j);
    return -1;
  };
  if (named("train") >= 0 && named("val") >= 0 && named("trainval") < 0) {
    std::vector<size_t> both;
    for (size_t i = 0; i < dataset.samples.size(); ++i)
      if (plan.split_of_sample[i] == named("train") || plan.split_of_sample[i] == named("val")) both.push_back(i);
    lists.emplace_back("trainval", both);
  }
  const fs::path dir = root / "ImageSets" / "Main";
  for (const auto& [split, samples] : lists) {
    std::string list;
    for (size_t i : samples) list += dataset.samples[i].Stem() + "\n";
    files.Add(dir / (split + ".txt"), list);
    for (const Category& category : dataset.categories) {
      if (!UnsafeFileNameReason(category.name).empty()) continue;
      std::string flags;
      for (size_t i : samples) {
        int flag = -1;
        for (const Object& o : dataset.samples[i].objects)
          if (o.category_id == category.id) flag = std::max(flag, o.difficult ? 0 : 1);
        flags += fmt::format("{} {:2d}\n", dataset.samples[i].Stem(), flag);
      }
      files.Add(dir / (category.name + "_" + split + ".txt"), flags);
    }
  }
}

Status WriteCocoSplits(const Dataset& dataset, const SplitPlan& plan, const fs::path& dir, const SplitOutput& output,
                       Report& report) {
  for (size_t j = 0; j < plan.names.size(); ++j) {
    const formats::WriteOptions write =
        WriteOptionsFor(formats::Format::kCoco, output.out.empty() ? formats::ImageMode::kNone : output.images,
                        output.overwrite, formats::VocOffset::kOneBased);
    Report local;
    GRASPKIT_RETURN_IF_ERROR(
        formats::Write(SplitSubset(dataset, plan, static_cast<int>(j)), dir / ("instances_" + plan.names[j] + ".json"),
                       write, local));
    report.Merge(local);
  }
  return {};
}

}  // namespace

Dataset SplitSubset(const Dataset& dataset, const SplitPlan& plan, int index) {
  Dataset subset;
  subset.root = dataset.root;
  subset.categories = dataset.categories;
  subset.attributes = dataset.attributes;
  for (size_t i = 0; i < dataset.samples.size(); ++i) {
    if (plan.split_of_sample[i] != index) continue;
    subset.samples.push_back(dataset.samples[i]);
    subset.samples.back().split = plan.names[index];
  }
  return subset;
}

Result<SplitPlan> Split(const fs::path& path, const formats::ReadOptions& read, const SplitOptions& options,
                        const SplitOutput& output, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  formats::ReadOptions reading = read;
  if (!reading.format) {
    GRASPKIT_TRY(reading.format, formats::Detect(path));
  }
  const formats::Format format = *reading.format;
  GRASPKIT_TRY(Dataset dataset, formats::Read(path, reading, report));
  GRASPKIT_TRY(SplitPlan plan, PlanSplit(dataset, options));
  for (size_t i = 0; i < dataset.samples.size(); ++i) dataset.samples[i].split = plan.names[plan.split_of_sample[i]];
  DescribePlan(plan, report);
  report.figures()["seed"] = options.seed;

  if (!output.out.empty()) {
    const formats::Format to = output.to.value_or(format);
    if (to == formats::Format::kCoco) {
      GRASPKIT_RETURN_IF_ERROR(WriteCocoSplits(dataset, plan, output.out, output, report));
    } else {
      const formats::WriteOptions write = WriteOptionsFor(to, output.images, output.overwrite, read.voc_offset);
      nlohmann::ordered_json config = formats::ToJson(write);
      config["split"] = {{"ratios", options.ratios},   {"names", plan.names}, {"stratify", options.stratify},
                         {"group_by", options.group_by}, {"seed", options.seed}};
      GRASPKIT_RETURN_IF_ERROR(formats::WriteWithConfig(dataset, output.out, write, config, report));
    }
    return plan;
  }

  const bool voc_tree = (format == formats::Format::kVoc || format == formats::Format::kRoLabelImg) &&
                        IsDir(path) && IsDir(path / "Annotations");
  if (format == formats::Format::kCoco) {
    GRASPKIT_RETURN_IF_ERROR(WriteCocoSplits(dataset, plan, IsDir(path) ? path : path.parent_path(), output, report));
    return plan;
  }
  FileSet files(output.overwrite);
  if (voc_tree) {
    VocLists(dataset, plan, path, files);
  } else {
    const fs::path& root = dataset.root;
    std::vector<std::string> lists(plan.names.size());
    for (size_t i = 0; i < dataset.samples.size(); ++i)
      lists[plan.split_of_sample[i]] += dataset.samples[i].image_path + "\n";
    for (size_t j = 0; j < plan.names.size(); ++j) files.Add(root / "splits" / (plan.names[j] + ".txt"), lists[j]);
  }
  GRASPKIT_RETURN_IF_ERROR(files.Commit(report));
  return plan;
}

}  // namespace graspkit::annotate
