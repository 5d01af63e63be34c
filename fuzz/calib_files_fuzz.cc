// SPDX-License-Identifier: MIT
// The files `calib` reads (calib/*_io.h): camera intrinsics (OpenCV FileStorage YAML,
// XML and JSON, ROS camera_info, plain maps), robot and target poses (YAML, CSV, JSON),
// 3-D points, transforms and board corner files. They take paths, so the bytes are
// written to a file first (fuzz_input.h). Choice bits 0-3: the reader and extension;
// bit 4: millimetres; bit 5: quaternions w first.
#include "calib/camera_io.h"
#include "calib/corners_io.h"
#include "calib/points_io.h"
#include "calib/pose_io.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspkit::calib;
  using graspkit::fuzz::WriteInput;
  const auto in = graspkit::fuzz::Split(data, size);
  PoseFormat poses;
  poses.unit = (in.choice & 16) ? LengthUnit::kMillimetre : LengthUnit::kMetre;
  poses.order = (in.choice & 32) ? QuaternionOrder::kWxyz : QuaternionOrder::kXyzw;
  switch (in.choice & 15) {
    case 0: (void)ReadCamera(WriteInput(in.bytes, "camera.yaml")); break;
    case 1: (void)ReadCamera(WriteInput(in.bytes, "camera.xml")); break;
    case 2: (void)ReadCamera(WriteInput(in.bytes, "camera.json")); break;
    case 3: (void)ReadPoses(WriteInput(in.bytes, "poses.yaml"), poses); break;
    case 4: (void)ReadPoses(WriteInput(in.bytes, "poses.csv"), poses); break;
    case 5: (void)ReadPoses(WriteInput(in.bytes, "poses.json"), poses); break;
    case 6: (void)ReadPoints(WriteInput(in.bytes, "points.csv"), poses.unit); break;
    case 7: (void)ReadPoints(WriteInput(in.bytes, "points.json"), poses.unit); break;
    case 8: (void)ReadPoints(WriteInput(in.bytes, "points.yaml"), poses.unit); break;
    case 9: (void)ReadTransform(WriteInput(in.bytes, "transform.yaml")); break;
    case 10: (void)ReadTransform(WriteInput(in.bytes, "transform.json")); break;
    default: (void)ReadCorners(WriteInput(in.bytes, "corners.json"));
  }
  return 0;
}
