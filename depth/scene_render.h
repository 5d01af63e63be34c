// SPDX-License-Identifier: MIT
// Ray casting of a scene through a pinhole camera: per pixel centre the nearest surface
// of the table plane or an object, giving the colour (flat colour, or the table texture,
// with Lambertian shading), the exact depth along the optical axis and the id of the
// object seen. With a projector baseline it also marks the pixels whose surface point the
// projector cannot see (the shadows a structured-light or stereo sensor cannot measure).
#pragma once

#include <opencv2/core.hpp>

#include "depth/camera_rays.h"
#include "depth/scene.h"
#include "depth/scene_config.h"

namespace graspkit::depth {

struct RenderedScene {
  cv::Mat colour;  // CV_8UC3, BGR
  cv::Mat depth;   // CV_32F, metres along the optical axis; 0 where nothing is hit
  cv::Mat ids;     // CV_16U, object id (SceneObject::id), 0 = table
  cv::Mat shadow;  // CV_8U, 255 where the projector cannot see the point; empty without a baseline
};

// `texture` is the table texture (empty = the flat table colour).
RenderedScene RenderScene(const Scene& scene, const SceneConfig& config, const CameraRays& rays,
                          const Eigen::Isometry3d& base_from_camera, const cv::Mat& texture, double projector_baseline_m);

}  // namespace graspkit::depth
