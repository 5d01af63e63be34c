// SPDX-License-Identifier: MIT
// graspkit merge: the parts of a sharded run put back together (datasets, sequence shards,
// evaluation parts), or datasets joined.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "cli/read_flags.h"
#include "core/files.h"
#include "core/json_text.h"
#include "formats/io.h"
#include "formats/merge.h"
#include "infer/eval_partial.h"

namespace graspkit::cli {
namespace {

constexpr const char* kMergeFooter =
    "Evaluation parts (eval --shard K/N --partial PART.json): prints the report one eval over\n"
    "the whole run prints, the same figures to the last bit (--out: also as JSON).\n\n"
    "Dataset shards (outputs of a command run with --shard K/N) are recognised by the shard\n"
    "record in their configuration files (PART.graspkit.json): all N must be given, each once,\n"
    "all of the same run (same configuration); the samples go back in the order of the whole\n"
    "run, so the merged dataset is the one a single run writes, byte for byte (its\n"
    "configuration file says it was merged). Sequence shards: their files gathered. Other\n"
    "datasets are joined in the order given, in any formats. Categories are unified by name;\n"
    "COCO ids are numbered as one run numbers them; splits are kept. Two images of the same\n"
    "name (outputs name files by it) fail, or with --lenient the first is kept. --class-map\n"
    "renames and drops classes first (YAML: 'old: new', 'old: null' drops). Writes --out\n"
    "atomically; a configuration file given as a part (a part-* glob) is skipped.\n"
    "docs/scale.md";

struct MergeFlags {
  std::vector<std::string> parts;
  std::string destination, to, class_map;
  std::string images = "copy";
  bool overwrite = false;
  int threads = 0;
  ReadFlags read;
  OutputFlags output;
};

void MergeEvaluations(const MergeFlags& flags) {
  std::vector<std::filesystem::path> parts(flags.parts.begin(), flags.parts.end());
  const Report report = OrDie(infer::MergeEvaluationParts(parts, flags.threads));
  if (!flags.destination.empty()) {
    // The figures, as eval --json prints them.
    auto staged = OrDie(AtomicOutput::Create(flags.destination, flags.overwrite ? Overwrite::kYes : Overwrite::kNo));
    OrDie(WriteFile(staged.staging(), JsonText(report.ToJson(), 2) + "\n"));
    OrDie(staged.Commit());
  }
  PrintReport(report, flags.output);
}

void MergeDatasets(const MergeFlags& flags) {
  if (flags.destination.empty()) Die("merge: --out is required to merge datasets");
  formats::MergeOptions options;
  options.read = ToReadOptions(flags.read);
  if (!flags.to.empty()) options.to = OrDie(formats::ParseFormat(flags.to));
  options.write.images = OrDie(formats::ParseImageMode(flags.images));
  options.write.overwrite = flags.overwrite ? Overwrite::kYes : Overwrite::kNo;
  options.write.voc_offset = options.read.voc_offset;
  if (!flags.class_map.empty()) options.classes = OrDie(formats::ReadClassMap(flags.class_map));
  std::vector<std::filesystem::path> parts(flags.parts.begin(), flags.parts.end());
  Report report;
  OrDie(formats::MergeDatasets(parts, flags.destination, options, report));
  PrintReport(report, flags.output);
}

}  // namespace

void RegisterMergeCommands(CLI::App& app) {
  auto flags = std::make_shared<MergeFlags>();
  CLI::App* merge = app.add_subcommand(
      "merge", "Put back together what the shards of one run wrote (--shard K/N): datasets, sequence shards and "
               "evaluation parts, exactly as one run makes them; or join datasets");
  merge->footer(kMergeFooter);
  merge->add_option("PART", flags->parts, "Every shard's part, in any order (or the datasets to join)")->required();
  merge->add_option("--out", flags->destination,
                    "Merged output (datasets: required; evaluation parts: also write the report as JSON)");
  merge->add_option("--to", flags->to, std::string("Output format (default: the first part's): ") + kFormatList)
      ->check(CLI::IsMember(FormatNames()));
  merge->add_option("--class-map", flags->class_map, "YAML mapping of class renames ('old: new') and drops ('old: null')");
  merge->add_option("--images", flags->images, "Images: copy (default), link (symbolic links) or none (labels only)")
      ->check(CLI::IsMember({"copy", "link", "none"}));
  merge->add_flag("--overwrite", flags->overwrite, "Replace the output if it exists");
  merge->add_option("--threads", flags->threads, "Worker threads (0 = one per core); results do not depend on it")
      ->check(CLI::Range(0, 1024));
  AddReadFlags(*merge, flags->read);
  AddOutputFlags(*merge, flags->output);
  merge->callback([flags] {
    const auto is_part = [](const std::string& part) { return infer::IsEvaluationPart(part); };
    const size_t evaluations = static_cast<size_t>(std::count_if(flags->parts.begin(), flags->parts.end(), is_part));
    if (evaluations == flags->parts.size()) return MergeEvaluations(*flags);
    if (evaluations > 0) {
      const auto part = std::find_if(flags->parts.begin(), flags->parts.end(), is_part);
      const auto other = std::find_if_not(flags->parts.begin(), flags->parts.end(), is_part);
      Die("merge: " + *other + " is not an evaluation part but " + *part +
          " is (merge the parts of one eval run, or datasets)");
    }
    MergeDatasets(*flags);
  });
}

}  // namespace graspkit::cli
