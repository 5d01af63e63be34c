// SPDX-License-Identifier: MIT
// Commands of the formats library: convert, info.
#include <memory>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "cli/read_flags.h"
#include "formats/convert.h"
#include "formats/io.h"
#include "formats/read_support.h"

namespace graspkit::cli {
namespace {

constexpr const char* kConventions =
    "Conventions: coordinates are pixels in the continuous frame (origin at the top-left\n"
    "corner of the top-left pixel, x right, y down). VOC <bndbox> integers are 1-based\n"
    "inclusive by default (--voc-offset one); --voc-offset zero reads and writes them as\n"
    "they stand (labelme2voc, Datumaro). roLabelImg angles are radians in [0, pi), clockwise\n"
    "on screen. Rotated boxes are kept as w >= h, angle in [-pi/2, pi/2). Geometry a format\n"
    "cannot hold is derived (counted in the output) and fields it cannot carry are dropped\n"
    "(counted); nothing is lost silently.";

struct ConvertFlags {
  std::string source, destination, to;
  std::string images = "copy";
  std::string out_voc_offset;
  bool overwrite = false;
  bool six_digit_names = false;
  bool embed_image_data = false;
  bool recompute_area = false;
  std::string rle = "as-coco";
  std::string shard;
  ReadFlags read;
  TarFlags tar;
  OutputFlags output;
};

void RegisterConvert(CLI::App& app) {
  auto flags = std::make_shared<ConvertFlags>();
  CLI::App* convert = app.add_subcommand("convert", "Convert a labelled dataset from one format to another");
  convert->footer(std::string("Writes DST atomically (nothing appears unless everything was written) and the\n"
                              "effective options to DST.graspkit.json.\n\n") +
                  kConventions);
  convert->add_option("SRC", flags->source, "Input dataset: a folder or a label file")->required();
  convert->add_option("DST", flags->destination, "Output dataset (a folder for voc, rolabelimg, labelme)")->required();
  convert->add_option("--to", flags->to, std::string("Output format: ") + kFormatList)
      ->required()
      ->check(CLI::IsMember(FormatNames()));
  AddReadFlags(*convert, flags->read);
  convert->add_option("--images", flags->images, "Images: copy (default), link (symbolic links) or none (labels only)")
      ->check(CLI::IsMember({"copy", "link", "none"}));
  convert->add_option("--out-voc-offset", flags->out_voc_offset,
                      "VOC <bndbox> integers written: one or zero (default: as --voc-offset)")
      ->check(CLI::IsMember({"one", "zero"}));
  convert->add_flag("--overwrite", flags->overwrite, "Replace DST if it exists");
  convert->add_flag("--six-digit-names", flags->six_digit_names,
                    "Rename images and labels 000001, 000002, ... in input order (voc, rolabelimg, labelme)");
  convert->add_flag("--embed-image-data", flags->embed_image_data, "LabelMe output: embed each image as imageData");
  convert->add_flag("--recompute-area", flags->recompute_area,
                    "COCO output: write each annotation's area computed from its geometry (polygon area, mask pixel "
                    "count, box area) instead of the area read with it; objects read without one always get it");
  convert->add_option("--rle", flags->rle,
                      "COCO output: masks as run lengths as-coco (default: crowd regions uncompressed as COCO's own "
                      "ground truth, others compressed), compressed (pycocotools' strings everywhere) or "
                      "uncompressed (integer lists everywhere)")
      ->check(CLI::IsMember({"as-coco", "compressed", "uncompressed"}));
  AddTarFlags(*convert, flags->tar);
  AddShardFlag(*convert, flags->shard);
  AddOutputFlags(*convert, flags->output);
  convert->callback([flags] {
    formats::ConvertOptions options;
    options.shard = ShardFromFlag(flags->shard);
    options.read = ToReadOptions(flags->read);
    options.write.format = OrDie(formats::ParseFormat(flags->to));
    options.write.images = OrDie(formats::ParseImageMode(flags->images));
    options.write.overwrite = flags->overwrite ? Overwrite::kYes : Overwrite::kNo;
    options.write.voc_offset = flags->out_voc_offset.empty() ? options.read.voc_offset
                                                             : OrDie(formats::ParseVocOffset(flags->out_voc_offset));
    options.write.six_digit_names = flags->six_digit_names;
    options.write.embed_image_data = flags->embed_image_data;
    options.write.recompute_area = flags->recompute_area;
    options.write.coco_rle = OrDie(formats::ParseCocoRle(flags->rle));
    ApplyTarFlags(flags->tar, options.write);
    Report report;
    OrDie(formats::Convert(flags->source, flags->destination, options, report));
    PrintReport(report, flags->output);
  });
}

struct InfoFlags {
  std::string path;
  ReadFlags read;
  OutputFlags output;
};

void RegisterInfo(CLI::App& app) {
  auto flags = std::make_shared<InfoFlags>();
  CLI::App* info = app.add_subcommand(
      "info", "Describe a labelled dataset: samples, objects, per-class counts, objects per image, geometry "
              "kinds, image sizes, splits, flags");
  info->footer(kConventions);
  info->add_option("PATH", flags->path, "Dataset: a folder or a label file")->required();
  AddReadFlags(*info, flags->read);
  AddOutputFlags(*info, flags->output);
  info->callback([flags] {
    Report report;
    OrDie(formats::Info(flags->path, ToReadOptions(flags->read), report));
    PrintReport(report, flags->output);
  });
}

}  // namespace

void RegisterFormatsCommands(CLI::App& app) {
  RegisterConvert(app);
  RegisterInfo(app);
}

}  // namespace graspkit::cli
