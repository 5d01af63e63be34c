// SPDX-License-Identifier: MIT
// `graspkit scenes`: rendered RGB-D scenes with exact truth, written as a folder:
//
//   images/scene_NNNNNN.png|jpg   colour
//   depth/scene_NNNNNN.png|tiff   registered depth (16-bit millimetres, 0 = no reading; or float metres)
//   masks/scene_NNNNNN.png        visible object ids (8-bit, 0 = table), SceneObject::id
//   labels.json (or labels/)      the visible masks as a dataset (COCO unless `labels` says otherwise)
//   camera.yaml                   the intrinsics (OpenCV FileStorage, as `calib` writes and reads)
//   base_from_camera.json         the camera pose in the robot base frame (as `calib` writes)
//   truth.json                    per object: class, pose, grasp, approach, normal, order, support
//   scenes.graspkit.json          the effective configuration, seed included
//
// The same seed gives byte-identical files whatever the thread count.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "depth/scene.h"
#include "depth/scene_config.h"
#include "depth/scene_render.h"

namespace graspkit::depth {

struct ScenesOptions {
  std::filesystem::path config;  // scenes.yaml; empty = every default
  int64_t count = 10;
  std::optional<uint64_t> seed;
  std::optional<bool> noise;     // replaces noise.model (true = sensor)
  int threads = 0;
  bool progress = false;
  Overwrite overwrite = Overwrite::kNo;
};

Status WriteScenes(const std::filesystem::path& out, const ScenesOptions& options, Report& report);

// Scene `index`'s name: scene_000042.
std::string SceneName(int64_t index);

}  // namespace graspkit::depth
