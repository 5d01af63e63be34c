// SPDX-License-Identifier: MIT
#include "cli/read_flags.h"

#include "cli/cli_util.h"
#include "formats/io.h"
#include "formats/read_support.h"
#include "formats/webdataset.h"

namespace graspkit::cli {

const char* const kFormatList =
    "voc, rolabelimg, labelme, dota, coco, yolo, yolo-seg, yolo-obb, cornell, jacquard, boxlist, webdataset";

std::vector<std::string> FormatNames() {
  std::vector<std::string> names;
  for (formats::Format f : formats::AllFormats()) names.push_back(formats::FormatName(f));
  return names;
}

void AddReadFlags(CLI::App& command, ReadFlags& flags) {
  command.add_option("--from", flags.from, std::string("Input format (detected when omitted): ") + kFormatList)
      ->check(CLI::IsMember(FormatNames()));
  command.add_option("--classes", flags.classes,
                     "Class list file, one name per line: fixes category ids (1..N in list order) and makes "
                     "other class names an error; a line __ignore__ leaves objects so labelled out");
  command.add_option("--voc-offset", flags.voc_offset, "VOC <bndbox> integers: one (1-based, default) or zero")
      ->check(CLI::IsMember({"one", "zero"}));
  command.add_flag("--lenient", flags.lenient, "Skip bad records (counted, first reasons shown) instead of failing");
}

formats::ReadOptions ToReadOptions(const ReadFlags& flags) {
  formats::ReadOptions options;
  if (!flags.from.empty()) options.format = OrDie(formats::ParseFormat(flags.from));
  if (!flags.classes.empty()) options.class_names = OrDie(formats::ReadClassNames(flags.classes));
  options.voc_offset = OrDie(formats::ParseVocOffset(flags.voc_offset));
  options.lenient = flags.lenient;
  return options;
}

void AddTarFlags(CLI::App& command, TarFlags& flags) {
  command.add_option("--tar-size", flags.size,
                     "webdataset output: most bytes per shard, headers included (512MB, 2GiB, ...; k/M/G are powers of "
                     "1000, Ki/Mi/Gi of 1024); a sample larger than that gets a shard of its own")
      ->capture_default_str();
  command.add_option("--tar-samples", flags.samples, "webdataset output: most samples per shard (default 0: no limit)");
}

void ApplyTarFlags(const TarFlags& flags, formats::WriteOptions& options) {
  Result<uint64_t> bytes = formats::ParseByteSize(flags.size);
  if (!bytes) Die("--tar-size: " + bytes.error().message, 2);
  options.tar_bytes = *bytes;
  options.tar_samples = flags.samples;
}

}  // namespace graspkit::cli
