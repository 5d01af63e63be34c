// SPDX-License-Identifier: MIT
// graspkit.mask's kernels (python/graspkit/mask.py gives them pycocotools.mask's calling
// conventions): RLEs as pycocotools' dicts {'size': [h, w], 'counts': bytes}, masks as
// h x w x n uint8 arrays in column-major (Fortran) order, all through core/rle.h.
#include "python/bindings.h"
#include "python/objects.h"

#include <algorithm>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/rle.h"
#include "infer/box_iou.h"

namespace graspkit::python {

namespace py = pybind11;

namespace {

std::vector<Mask> MasksFromPython(const py::list& objects) {
  std::vector<Mask> masks;
  masks.reserve(objects.size());
  for (const py::handle& o : objects) masks.push_back(MaskFromPython(o));
  return masks;
}

py::list MasksToPython(const std::vector<Mask>& masks) {
  py::list out;
  for (const Mask& m : masks) out.append(MaskToPython(m));
  return out;
}

using FortranBytes = py::array_t<uint8_t, py::array::f_style | py::array::forcecast>;

// h x w x n, any nonzero inside: runs along the column-major memory are the RLE's counts.
py::list Encode(const FortranBytes& masks) {
  if (masks.ndim() != 3) throw py::value_error("encode takes an h x w x n array");
  const int h = static_cast<int>(masks.shape(0)), w = static_cast<int>(masks.shape(1));
  const size_t n = static_cast<size_t>(masks.shape(2)), pixels = static_cast<size_t>(h) * w;
  std::vector<Mask> out(n);
  const uint8_t* data = masks.data();
  {
    py::gil_scoped_release free;
    for (size_t k = 0; k < n; ++k) {
      const uint8_t* p = data + k * pixels;
      Mask& m = out[k];
      m.height = h, m.width = w;
      bool inside = false;
      uint32_t run = 0;
      for (size_t i = 0; i < pixels; ++i) {
        if ((p[i] != 0) != inside) m.counts.push_back(run), run = 0, inside = !inside;
        ++run;
      }
      m.counts.push_back(run);
    }
  }
  return MasksToPython(out);
}

py::array Decode(const py::list& objects) {
  const std::vector<Mask> masks = MasksFromPython(objects);
  const int h = masks.empty() ? 0 : masks[0].height, w = masks.empty() ? 0 : masks[0].width;
  for (const Mask& m : masks)
    if (m.height != h || m.width != w) throw py::value_error("decode: the RLEs differ in size");
  FortranBytes out({static_cast<py::ssize_t>(h), static_cast<py::ssize_t>(w), static_cast<py::ssize_t>(masks.size())});
  uint8_t* data = out.mutable_data();
  const size_t pixels = static_cast<size_t>(h) * w;
  py::gil_scoped_release free;
  for (size_t k = 0; k < masks.size(); ++k) {
    uint8_t* p = data + k * pixels;
    size_t at = 0;
    uint8_t value = 0;
    for (uint32_t run : masks[k].counts) {
      std::fill(p + at, p + at + run, value);
      at += run, value ^= 1;
    }
  }
  return out;
}

py::array_t<uint32_t> Area(const py::list& objects) {
  const std::vector<Mask> masks = MasksFromPython(objects);
  py::array_t<uint32_t> out(static_cast<py::ssize_t>(masks.size()));
  for (size_t k = 0; k < masks.size(); ++k) out.mutable_at(k) = static_cast<uint32_t>(rle::Area(masks[k]));
  return out;
}

// x, y, w, h of each mask's pixels (pycocotools' rleToBbox; an empty mask gives zeros).
std::vector<std::array<double, 4>> Bboxes(const std::vector<Mask>& masks) {
  std::vector<std::array<double, 4>> boxes;
  for (const Mask& m : masks) {
    const Box b = rle::BoundingBox(m);
    boxes.push_back({b.x0, b.y0, b.Width(), b.Height()});
  }
  return boxes;
}

py::array_t<double> ToBbox(const py::list& objects) {
  const auto boxes = Bboxes(MasksFromPython(objects));
  py::array_t<double> out({static_cast<py::ssize_t>(boxes.size()), py::ssize_t{4}});
  for (size_t k = 0; k < boxes.size(); ++k)
    for (int j = 0; j < 4; ++j) out.mutable_at(k, j) = boxes[k][j];
  return out;
}

py::dict Merge(const py::list& objects, bool intersect) {
  const std::vector<Mask> masks = MasksFromPython(objects);
  if (masks.empty()) return MaskToPython(Mask{});
  for (const Mask& m : masks)
    if (m.height != masks[0].height || m.width != masks[0].width) throw py::value_error("merge: the RLEs differ in size");
  return MaskToPython(rle::Merge(masks, intersect ? rle::MergeOp::kIntersection : rle::MergeOp::kUnion));
}

// pycocotools' bbIou for every pair: o[d * g_count + g].
void BoxIou(const std::vector<std::array<double, 4>>& dt, const std::vector<std::array<double, 4>>& gt,
            const std::vector<uint8_t>& crowd, double* o) {
  for (size_t d = 0; d < dt.size(); ++d) {
    const infer::Xywh D{dt[d][0], dt[d][1], dt[d][2], dt[d][3]};
    for (size_t g = 0; g < gt.size(); ++g)
      o[d * gt.size() + g] = infer::CocoBoxIou(D, infer::Xywh{gt[g][0], gt[g][1], gt[g][2], gt[g][3]}, crowd[g]);
  }
}

std::vector<uint8_t> CrowdFlags(const std::vector<int>& iscrowd, size_t gt) {
  if (iscrowd.size() != gt) throw py::value_error("iou: iscrowd must have one flag per ground truth");
  return std::vector<uint8_t>(iscrowd.begin(), iscrowd.end());
}

py::array_t<double> IouBoxes(const py::array_t<double, py::array::c_style | py::array::forcecast>& dt,
                             const py::array_t<double, py::array::c_style | py::array::forcecast>& gt,
                             const std::vector<int>& iscrowd) {
  auto rows = [](const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
    if (a.ndim() != 2 || a.shape(1) != 4) throw py::value_error("iou: boxes must be n x 4 (x, y, w, h)");
    std::vector<std::array<double, 4>> out(static_cast<size_t>(a.shape(0)));
    for (size_t i = 0; i < out.size(); ++i)
      for (int j = 0; j < 4; ++j) out[i][j] = a.at(i, j);
    return out;
  };
  const auto d = rows(dt), g = rows(gt);
  const auto crowd = CrowdFlags(iscrowd, g.size());
  py::array_t<double> out({static_cast<py::ssize_t>(d.size()), static_cast<py::ssize_t>(g.size())});
  BoxIou(d, g, crowd, out.mutable_data());
  return out;
}

// pycocotools' rleIou: boxes first (no overlap: 0), -1 for masks of different sizes.
py::array_t<double> IouMasks(const py::list& dt_objects, const py::list& gt_objects, const std::vector<int>& iscrowd) {
  const std::vector<Mask> dt = MasksFromPython(dt_objects), gt = MasksFromPython(gt_objects);
  const auto crowd = CrowdFlags(iscrowd, gt.size());
  py::array_t<double> out({static_cast<py::ssize_t>(dt.size()), static_cast<py::ssize_t>(gt.size())});
  double* o = out.mutable_data();
  py::gil_scoped_release free;
  BoxIou(Bboxes(dt), Bboxes(gt), crowd, o);
  for (size_t g = 0; g < gt.size(); ++g) {
    for (size_t d = 0; d < dt.size(); ++d) {
      double& value = o[d * gt.size() + g];
      if (!(value > 0)) continue;
      if (dt[d].height != gt[g].height || dt[d].width != gt[g].width) {
        value = -1;
        continue;
      }
      const double i = rle::IntersectionArea(dt[d], gt[g]);
      const double da = rle::Area(dt[d]);
      value = i == 0 ? 0 : i / (crowd[g] ? da : da + rle::Area(gt[g]) - i);
    }
  }
  return out;
}

py::list FromBoxes(const py::array_t<double, py::array::c_style | py::array::forcecast>& boxes, int h, int w) {
  if (boxes.ndim() != 2 || boxes.shape(1) != 4) throw py::value_error("frBbox: boxes must be n x 4 (x, y, w, h)");
  std::vector<Mask> out;
  for (py::ssize_t i = 0; i < boxes.shape(0); ++i) {
    const double x = boxes.at(i, 0), y = boxes.at(i, 1);
    out.push_back(rle::FromBox(Box{x, y, x + boxes.at(i, 2), y + boxes.at(i, 3)}, h, w));
  }
  return MasksToPython(out);
}

py::list FromPolygons(const std::vector<std::vector<double>>& polygons, int h, int w) {
  std::vector<Mask> out;
  for (const std::vector<double>& flat : polygons) {
    std::vector<Point> ring;
    for (size_t i = 0; i + 1 < flat.size(); i += 2) ring.push_back(Point{flat[i], flat[i + 1]});
    out.push_back(rle::FromRing(ring, h, w));
  }
  return MasksToPython(out);
}

py::list FromUncompressed(const py::list& objects) { return MasksToPython(MasksFromPython(objects)); }

}  // namespace

void BindMask(py::module_& m) {
  m.def("mask_encode", &Encode, py::arg("masks"), "RLEs of the h x w x n masks (nonzero = inside)");
  m.def("mask_decode", &Decode, py::arg("rles"), "The RLEs as an h x w x n uint8 array (Fortran order)");
  m.def("mask_area", &Area, py::arg("rles"), "Pixel counts (uint32)");
  m.def("mask_to_bbox", &ToBbox, py::arg("rles"), "n x 4 boxes [x, y, w, h] of the masks' pixels");
  m.def("mask_merge", &Merge, py::arg("rles"), py::arg("intersect") = false, "Union (or intersection) of the RLEs");
  m.def("mask_iou_boxes", &IouBoxes, py::arg("dt"), py::arg("gt"), py::arg("iscrowd"), "pycocotools' bbIou");
  m.def("mask_iou_rles", &IouMasks, py::arg("dt"), py::arg("gt"), py::arg("iscrowd"), "pycocotools' rleIou");
  m.def("mask_from_boxes", &FromBoxes, py::arg("boxes"), py::arg("h"), py::arg("w"), "pycocotools' frBbox");
  m.def("mask_from_polygons", &FromPolygons, py::arg("polygons"), py::arg("h"), py::arg("w"), "pycocotools' frPoly");
  m.def("mask_from_uncompressed", &FromUncompressed, py::arg("rles"), "pycocotools' frUncompressedRLE");
}

}  // namespace graspkit::python
