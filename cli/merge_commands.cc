// SPDX-License-Identifier: MIT
// graspkit merge: the parts of a sharded run put back together, or datasets joined.
#include <memory>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "cli/read_flags.h"
#include "formats/io.h"
#include "formats/merge.h"

namespace graspkit::cli {
namespace {

constexpr const char* kMergeFooter =
    "Shards (outputs of a command run with --shard K/N) are recognised by the shard record in\n"
    "their configuration files (PART.graspkit.json): all N must be given, each once, all of\n"
    "the same run (same configuration); the samples go back in the order of the whole run, so\n"
    "the merged dataset is the one a single run writes, byte for byte (its configuration\n"
    "file says it was merged). Other datasets are joined in the order given, in any formats.\n"
    "Categories are unified by name; COCO ids are numbered as one run numbers them; splits\n"
    "are kept. Two images of the same name (outputs name files by it) fail, or with --lenient\n"
    "the first is kept. --class-map renames and drops classes first (YAML: 'old: new',\n"
    "'old: null' drops). Writes DST atomically. docs/scale.md";

struct MergeFlags {
  std::vector<std::string> parts;
  std::string destination, to, class_map;
  std::string images = "copy";
  bool overwrite = false;
  ReadFlags read;
  OutputFlags output;
};

}  // namespace

void RegisterMergeCommands(CLI::App& app) {
  auto flags = std::make_shared<MergeFlags>();
  CLI::App* merge = app.add_subcommand(
      "merge", "Merge the parts of a sharded run (--shard K/N) into the output one run makes, or join datasets");
  merge->footer(kMergeFooter);
  merge->add_option("PART", flags->parts, "Parts: the outputs of the shards, or datasets")->required();
  merge->add_option("--out", flags->destination, "Merged output")->required();
  merge->add_option("--to", flags->to, std::string("Output format (default: the first part's): ") + kFormatList)
      ->check(CLI::IsMember(FormatNames()));
  merge->add_option("--class-map", flags->class_map, "YAML mapping of class renames ('old: new') and drops ('old: null')");
  merge->add_option("--images", flags->images, "Images: copy (default), link (symbolic links) or none (labels only)")
      ->check(CLI::IsMember({"copy", "link", "none"}));
  merge->add_flag("--overwrite", flags->overwrite, "Replace the output if it exists");
  AddReadFlags(*merge, flags->read);
  AddOutputFlags(*merge, flags->output);
  merge->callback([flags] {
    formats::MergeOptions options;
    options.read = ToReadOptions(flags->read);
    if (!flags->to.empty()) options.to = OrDie(formats::ParseFormat(flags->to));
    options.write.images = OrDie(formats::ParseImageMode(flags->images));
    options.write.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    options.write.voc_offset = options.read.voc_offset;
    if (!flags->class_map.empty()) options.classes = OrDie(formats::ReadClassMap(flags->class_map));
    std::vector<std::filesystem::path> parts(flags->parts.begin(), flags->parts.end());
    Report report;
    OrDie(formats::MergeDatasets(parts, flags->destination, options, report));
    PrintReport(report, flags->output);
  });
}

}  // namespace graspkit::cli
