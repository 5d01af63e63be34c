// SPDX-License-Identifier: MIT
// The line-based label files: DOTA labelTxt, YOLO (detect, seg, OBB), Cornell and
// Jacquard grasp lists and the box lists grasping labs use (MOTChallenge tracks:
// mot_text_fuzz.cc). Choice: bits 0-2 the reader, bit 3 lenient (where the reader has
// it), bit 4 a class count.
#include "formats/dota.h"
#include "formats/grasp_lists.h"
#include "formats/yolo.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspkit::formats;
  const auto in = graspkit::fuzz::Split(data, size);
  const bool lenient = in.choice & 8;
  const int classes = (in.choice & 16) ? 3 : 0;
  int nan_blocks = 0;
  switch (in.choice & 7) {
    case 0: (void)ParseDotaLabel(in.bytes, "P0001.txt", lenient); break;
    case 1: (void)ParseYoloLabel(in.bytes, "a.txt", Format::kYolo, 640, 480, classes, lenient); break;
    case 2: (void)ParseYoloLabel(in.bytes, "a.txt", Format::kYoloSeg, 1, 1, classes, lenient); break;
    case 3: (void)ParseYoloLabel(in.bytes, "a.txt", Format::kYoloObb, 4000, 3, classes, lenient); break;
    case 4: (void)ParseCornellRectangles(in.bytes, "pcd0100cpos.txt", nan_blocks); break;
    case 5: (void)ParseJacquardGrasps(in.bytes, "0_grasps.txt"); break;
    default: (void)ParseBoxList(in.bytes, "boxes.txt");
  }
  return 0;
}
