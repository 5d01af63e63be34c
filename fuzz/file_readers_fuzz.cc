// SPDX-License-Identifier: MIT
// The formats readers that take a path rather than bytes: YOLO's data.yaml
// (formats/yolo_yaml.h), the VOC indexed-PNG masks (formats/indexed_png.h) and DOTA Task1
// detection files read against a fixed truth (formats/dota.h). Choice bits 0-1: the
// reader; bit 2: lenient (Task1).
#include "core/report.h"
#include "formats/dota.h"
#include "formats/indexed_png.h"
#include "formats/yolo_yaml.h"
#include "fuzz/fuzz_input.h"

namespace {

const graspkit::Dataset& Truth() {
  static const graspkit::Dataset truth = [] {
    graspkit::Dataset d;
    for (const char* name : {"plane", "small-vehicle"}) {
      graspkit::Category c;
      c.id = static_cast<int>(d.categories.size()) + 1;
      c.name = name;
      d.categories.push_back(c);
    }
    for (const char* name : {"P0001.png", "P0002.png"}) {
      graspkit::Sample s;
      s.image_path = name;
      s.width = 800;
      s.height = 600;
      d.samples.push_back(s);
    }
    return d;
  }();
  return truth;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspkit::formats;
  using graspkit::fuzz::WriteInput;
  const auto in = graspkit::fuzz::Split(data, size);
  graspkit::Report report;
  ReadOptions options;
  options.lenient = in.choice & 4;
  switch (in.choice & 3) {
    case 0: (void)ReadDataYaml(WriteInput(in.bytes, "data.yaml"), report); break;
    case 1: (void)ReadIndexedPng(WriteInput(in.bytes, "2007_000032.png")); break;
    default: (void)ReadDotaTask1(WriteInput(in.bytes, "Task1_plane.txt"), Truth(), options, report);
  }
  return 0;
}
