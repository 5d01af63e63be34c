// SPDX-License-Identifier: MIT
// How the COCO-style matcher measures overlap: one model per --iou-type, built once per
// evaluation so that per-object work (box extraction, rasterising polygons, building
// polygons) happens once, not once per pair.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/error.h"
#include "infer/eval_set.h"

namespace graspkit::infer {

enum class IouType { kBbox, kSegm, kRbox, kPolygon, kKeypoints };
const char* IouTypeName(IouType type);  // "bbox", "segm", "rbox", "polygon", "keypoints"

class IouModel {
 public:
  virtual ~IouModel() = default;
  // Areas used for COCO's area ranges: a truth's stored `area` when it has one (COCO
  // instances: the mask area), else its area in this model; a detection's area in this
  // model (pycocotools loadRes: w * h for boxes, the pixel count for masks).
  virtual double TruthArea(int truth) const = 0;
  virtual double DetectionArea(int detection) const = 0;
  // Truths the matcher treats as ignored beyond crowds and area ranges (keypoints: a truth
  // without labelled keypoints, as pycocotools' num_keypoints == 0).
  virtual bool TruthIgnored(int /*truth*/) const { return false; }
  // out[d * truths.size() + g] = IoU of detections[d] with truths[g] (indices into the
  // EvalSet); for a crowd truth, intersection over the detection's area.
  virtual void Compute(std::span<const int> detections, std::span<const int> truths, double* out) const = 0;
};

// Axis-aligned boxes exactly as pycocotools' bbIou (no +1) over EvalObject::box: the
// stored bbox when there is one, else the geometry's enclosing box.
std::unique_ptr<IouModel> MakeBoxIouModel(const EvalSet& set);

// Masks exactly as pycocotools' rleIou: every geometry rasterised to a COCO RLE at its
// image's size (polygons by pycocotools' frPoly, core/rle.h), a box-IoU prefilter, then
// exact run merging; masks of another size than their partner's give -1. Fails when an
// image has no size and a geometry there is not a mask.
Result<std::unique_ptr<IouModel>> MakeMaskIouModel(const EvalSet& set);

// Exact polygon IoU (DOTA_devkit's polyiou over the outlines: rotated boxes by their
// corners, polygons by their first ring), for COCO-style matching of rotated boxes or
// polygons without rasterising.
std::unique_ptr<IouModel> MakePolygonIouModel(const EvalSet& set);

// Object keypoint similarity exactly as pycocotools' computeOks: per labelled keypoint
// exp(-d^2 / (2 s^2 (area + eps))) with s = 2 sigma, averaged; a truth without labelled
// keypoints measures the distance outside its box enlarged by its size on each side and
// is ignored by the matcher (num_keypoints == 0). `sigmas`: one per keypoint; empty = the
// 17 of COCO's person. Fails on a keypoint count other than the sigmas'.
Result<std::unique_ptr<IouModel>> MakeOksIouModel(const EvalSet& set, const std::vector<double>& sigmas);
const std::vector<double>& CocoPersonSigmas();

// The model for `type` (kKeypoints: MakeOksIouModel with COCO's person sigmas).
Result<std::unique_ptr<IouModel>> MakeIouModel(const EvalSet& set, IouType type,
                                               const std::vector<double>& sigmas = {});

}  // namespace graspkit::infer
