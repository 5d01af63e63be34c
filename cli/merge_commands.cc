// SPDX-License-Identifier: MIT
// `graspkit merge`: puts the parts that shards of one run wrote back together. This build
// merges evaluation parts (eval --shard K/N --partial PART.json) only.
#include <memory>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "core/files.h"
#include "core/json_text.h"
#include "infer/eval_partial.h"

namespace graspkit::cli {
namespace {

struct MergeFlags {
  std::vector<std::string> parts;
  std::string out;
  bool overwrite = false;
  int threads = 0;
  OutputFlags output;
};

void RunMerge(const MergeFlags& flags) {
  std::vector<std::filesystem::path> parts;
  for (const std::string& part : flags.parts) {
    if (!infer::IsEvaluationPart(part))
      Die("merge: " + part + " is not an evaluation part (dataset merging is not in this build)");
    parts.emplace_back(part);
  }
  const Report report = OrDie(infer::MergeEvaluationParts(parts, flags.threads));
  if (!flags.out.empty()) {
    // The figures, as eval --json prints them.
    auto staged = OrDie(AtomicOutput::Create(flags.out, flags.overwrite ? Overwrite::kYes : Overwrite::kNo));
    OrDie(WriteFile(staged.staging(), JsonText(report.ToJson(), 2) + "\n"));
    OrDie(staged.Commit());
  }
  PrintReport(report, flags.output);
}

}  // namespace

void RegisterMergeCommands(CLI::App& app) {
  auto flags = std::make_shared<MergeFlags>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Put back together what the shards of one run wrote (--shard K/N). Evaluation parts (eval --partial): prints "
      "the report one eval over the whole run prints, the same figures to the last bit; refuses parts of different "
      "runs, missing or repeated shards, naming the files.");
  cmd->add_option("parts", flags->parts, "Every shard's part (eval --partial PART.json), in any order")->required();
  cmd->add_option("--out", flags->out, "Also write the report as JSON (what --json prints) to this file (atomic)");
  cmd->add_flag("--overwrite", flags->overwrite, "Replace an existing --out");
  cmd->add_option("--threads", flags->threads, "Worker threads (0 = one per core); results do not depend on it")
      ->capture_default_str();
  AddOutputFlags(*cmd, flags->output);
  cmd->callback([flags] { RunMerge(*flags); });
}

}  // namespace graspkit::cli
