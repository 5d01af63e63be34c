// SPDX-License-Identifier: MIT
// COCO -> DOTA conversion (formats::Read then formats::Write, images not copied) against
// its floors: (1) loading the same bytes and parsing them with the same parser (simdjson
// DOM) and nothing else; (2) the same plus writing the DOTA label files' bytes with plain
// ofstream (what any writer must at least do). Best of N runs, one thread as the library
// uses for parsing (the DOTA writer itself runs on all cores).
// usage: coco_to_dota_bench INSTANCES.json WORK_DIR [runs=3]
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "bench/formats/coco_bench_clock.h"
#include "core/files.h"
#include "formats/format.h"

namespace fs = std::filesystem;
using graspkit::bench::Clock;
using graspkit::bench::CpuSeconds;
using graspkit::bench::ParseFloor;
using graspkit::bench::Seconds;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: coco_to_dota_bench INSTANCES.json WORK_DIR [runs=3]\n");
    return 2;
  }
  const std::string input = argv[1];
  const fs::path work = argv[2];
  const int runs = argc > 3 ? std::stoi(argv[3]) : 3;
  fs::remove_all(work);
  fs::create_directories(work);
  double floor_parse = 1e9, read = 1e9, write = 1e9, convert = 1e9, floor_write = 1e9;
  double cpu_floor = 1e9, cpu_read = 1e9, cpu_write = 1e9, cpu_floor_write = 1e9;
  size_t samples = 0, objects = 0;
  for (int r = 0; r < runs; ++r) {
    floor_parse = std::min(floor_parse, ParseFloor(input, cpu_floor));
    double cpu = CpuSeconds();

    graspkit::Report report;
    graspkit::formats::ReadOptions read_options;
    read_options.format = graspkit::formats::Format::kCoco;
    const auto start = Clock::now();
    auto dataset = graspkit::formats::Read(input, read_options, report);
    const double t_read = Seconds(start);
    cpu_read = std::min(cpu_read, CpuSeconds() - cpu);
    cpu = CpuSeconds();
    if (!dataset) {
      std::fprintf(stderr, "%s\n", dataset.error().ToString().c_str());
      return 1;
    }
    graspkit::formats::WriteOptions write_options;
    write_options.format = graspkit::formats::Format::kDota;
    write_options.images = graspkit::formats::ImageMode::kNone;
    const fs::path out = work / ("dota" + std::to_string(r));
    const auto write_start = Clock::now();
    auto written = graspkit::formats::Write(*dataset, out, write_options, report);
    const double t_write = Seconds(write_start);
    cpu_write = std::min(cpu_write, CpuSeconds() - cpu);
    if (!written) {
      std::fprintf(stderr, "%s\n", written.error().ToString().c_str());
      return 1;
    }
    read = std::min(read, t_read);
    write = std::min(write, t_write);
    convert = std::min(convert, t_read + t_write);
    samples = dataset->samples.size();
    objects = dataset->ObjectCount();

    // Floor 2: the label files' bytes written again with nothing else.
    std::vector<std::pair<std::string, std::string>> files;
    const auto listed = graspkit::ListFiles(out / "labelTxt", {".txt"});
    for (const fs::path& f : *listed) files.emplace_back(f.filename().string(), *graspkit::ReadFile(f));
    const fs::path plain = work / ("plain" + std::to_string(r));
    cpu = CpuSeconds();
    const auto plain_start = Clock::now();
    fs::create_directories(plain);
    for (const auto& [name, bytes] : files) std::ofstream(plain / name, std::ios::binary) << bytes;
    floor_write = std::min(floor_write, Seconds(plain_start));
    cpu_floor_write = std::min(cpu_floor_write, CpuSeconds() - cpu);
    if (r == 0) std::printf("%s\n", report.ToText().c_str());
  }
  std::printf("COCO -> DOTA, %zu images, %zu objects (best of %d; wall s, CPU s)\n", samples, objects, runs);
  std::printf("  floor 1: load + simdjson parse             %6.3f  %6.3f\n", floor_parse, cpu_floor);
  std::printf("  floor 2: floor 1 + write the label bytes   %6.3f  %6.3f\n", floor_parse + floor_write,
              cpu_floor + cpu_floor_write);
  std::printf("  read COCO into a Dataset                   %6.3f  %6.3f\n", read, cpu_read);
  std::printf("  write DOTA (derive quadrilaterals, files)  %6.3f  %6.3f\n", write, cpu_write);
  std::printf("  convert = read + write                     %6.3f  %6.3f\n", convert, cpu_read + cpu_write);
  std::printf("  ratio to floor 1: wall %.2f, CPU %.2f; to floor 2: wall %.2f, CPU %.2f\n", convert / floor_parse,
              (cpu_read + cpu_write) / cpu_floor, convert / (floor_parse + floor_write),
              (cpu_read + cpu_write) / (cpu_floor + cpu_floor_write));
  fs::remove_all(work);
  return 0;
}
