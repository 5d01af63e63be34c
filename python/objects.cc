// SPDX-License-Identifier: MIT
#include "python/objects.h"

#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/rle.h"

namespace graspkit::python {

namespace py = pybind11;

namespace {

py::array_t<double> Points(const std::vector<Point>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  for (size_t i = 0; i < points.size(); ++i) out.mutable_at(i, 0) = points[i].x, out.mutable_at(i, 1) = points[i].y;
  return out;
}

std::vector<Point> PointsFrom(const py::handle& value, const std::string& where) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  const bool empty = a && a.ndim() == 1 && a.size() == 0;
  if (!a || (!(a.ndim() == 2 && a.shape(1) == 2) && !empty))
    throw py::value_error(where + ": points must be an n x 2 array");
  std::vector<Point> out;
  for (py::ssize_t i = 0; a.ndim() == 2 && i < a.shape(0); ++i) out.push_back(Point{a.at(i, 0), a.at(i, 1)});
  return out;
}

std::vector<double> Numbers(const py::handle& value, size_t n, const std::string& where, const char* what) {
  const auto numbers = value.cast<std::vector<double>>();
  if (numbers.size() != n) throw py::value_error(where + ": " + what);
  return numbers;
}

py::array_t<double> Array(std::initializer_list<double> values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

Box BoxFrom(const py::handle& value, const std::string& where) {
  const auto b = Numbers(value, 4, where, "box must be [x0, y0, x1, y1]");
  return Box{b[0], b[1], b[2], b[3]};
}

}  // namespace

void Raise(const Error& error) { throw py::value_error(error.ToString()); }

py::object JsonToPython(const nlohmann::ordered_json& json) { return py::module_::import("json").attr("loads")(json.dump()); }

py::object ReportToPython(const Report& report) {
  py::object out = JsonToPython(report.ToJson());
  out["text"] = report.text();
  return out;
}

// A Python RLE: its compressed counts (bytes or str) or, as frPyObjects takes them, a
// list of uncompressed counts.
Mask MaskFromPython(const py::handle& object) {
  if (!py::isinstance<py::dict>(object)) throw py::type_error("an RLE must be a dict with 'size' and 'counts'");
  const py::dict rle = py::reinterpret_borrow<py::dict>(object);
  if (!rle.contains("size") || !rle.contains("counts")) throw py::value_error("an RLE needs 'size' and 'counts'");
  const auto size = rle["size"].cast<std::vector<int>>();
  if (size.size() != 2 || size[0] < 0 || size[1] < 0) throw py::value_error("an RLE's 'size' must be [height, width]");
  const py::object counts = rle["counts"];
  if (py::isinstance<py::bytes>(counts) || py::isinstance<py::str>(counts)) {
    const std::string text = py::isinstance<py::bytes>(counts) ? std::string(counts.cast<py::bytes>())
                                                                 : counts.cast<std::string>();
    Result<Mask> mask = rle::Decompress(text, size[0], size[1]);
    if (!mask) throw py::value_error(mask.error().ToString());
    return *std::move(mask);
  }
  Mask mask{size[0], size[1], counts.cast<std::vector<uint32_t>>()};
  if (Status ok = rle::Validate(mask); !ok) throw py::value_error(ok.error().ToString());
  return mask;
}

py::dict MaskToPython(const Mask& mask) {
  py::dict rle;
  rle["size"] = py::list(py::make_tuple(mask.height, mask.width));
  rle["counts"] = py::bytes(rle::Compress(mask));
  return rle;
}

py::dict ObjectToPython(const Object& o) {
  py::dict d;
  d["category_id"] = o.category_id;
  std::visit(
      [&](const auto& g) {
        using T = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<T, Box>) {
          d["box"] = Array({g.x0, g.y0, g.x1, g.y1});
        } else if constexpr (std::is_same_v<T, RotatedBox>) {
          d["rbox"] = Array({g.cx, g.cy, g.w, g.h, g.angle_rad});
        } else if constexpr (std::is_same_v<T, Polygon>) {
          py::list rings;
          for (const auto& ring : g.rings) rings.append(Points(ring));
          d["polygon"] = rings;
        } else if constexpr (std::is_same_v<T, Mask>) {
          d["mask"] = MaskToPython(g);
        } else if constexpr (std::is_same_v<T, Polyline>) {
          d["polyline"] = Points(g.points);
        } else if constexpr (std::is_same_v<T, PointSet>) {
          d["points"] = Points(g.points);
          d["visibility"] = g.visibility;
        } else if constexpr (std::is_same_v<T, Circle>) {
          d["circle"] = Array({g.centre.x, g.centre.y, g.radius});
        } else {
          d["grasp"] = Array({g.cx, g.cy, g.opening, g.jaw, g.angle_rad});
        }
      },
      o.geometry);
  if (o.bbox) d["bbox"] = Array({o.bbox->x0, o.bbox->y0, o.bbox->x1, o.bbox->y1});
  if (o.area) d["area"] = *o.area;
  if (o.score) d["score"] = *o.score;
  if (o.keypoints) {
    d["keypoints"] = Points(o.keypoints->points);
    d["keypoint_visibility"] = o.keypoints->visibility;
  }
  if (!o.grasps.empty()) {
    py::array_t<double> grasps({static_cast<py::ssize_t>(o.grasps.size()), py::ssize_t{5}});
    for (size_t i = 0; i < o.grasps.size(); ++i) {
      const Grasp& g = o.grasps[i];
      const double v[5] = {g.cx, g.cy, g.opening, g.jaw, g.angle_rad};
      for (int j = 0; j < 5; ++j) grasps.mutable_at(i, j) = v[j];
    }
    d["grasps"] = grasps;
  }
  d["iscrowd"] = o.iscrowd, d["difficult"] = o.difficult, d["truncated"] = o.truncated, d["occluded"] = o.occluded;
  if (o.group_id) d["group_id"] = *o.group_id;
  if (o.track_id) d["track_id"] = *o.track_id;
  return d;
}

Object ObjectFromPython(const py::handle& handle, const std::string& where) {
  if (!py::isinstance<py::dict>(handle)) throw py::type_error(where + ": an object must be a dict");
  const py::dict d = py::reinterpret_borrow<py::dict>(handle);
  Object o;
  if (!d.contains("category_id")) throw py::value_error(where + ": no category_id");
  o.category_id = d["category_id"].cast<int>();
  int kinds = 0;
  if (d.contains("box")) o.geometry = BoxFrom(d["box"], where), ++kinds;
  if (d.contains("rbox")) {
    const auto r = Numbers(d["rbox"], 5, where, "rbox must be [cx, cy, w, h, angle_rad]");
    o.geometry = RotatedBox{r[0], r[1], r[2], r[3], r[4]}, ++kinds;
  }
  if (d.contains("polygon")) {
    Polygon p;
    for (const py::handle& ring : d["polygon"].cast<py::list>()) p.rings.push_back(PointsFrom(ring, where));
    o.geometry = p, ++kinds;
  }
  if (d.contains("mask")) {
    try {
      o.geometry = MaskFromPython(d["mask"]), ++kinds;
    } catch (const py::error_already_set&) {
      throw;
    } catch (const std::exception& e) {
      throw py::value_error(where + ": mask: " + e.what());
    }
  }
  if (d.contains("polyline")) o.geometry = Polyline{PointsFrom(d["polyline"], where)}, ++kinds;
  if (d.contains("points")) {
    PointSet s{PointsFrom(d["points"], where), {}};
    if (d.contains("visibility")) s.visibility = d["visibility"].cast<std::vector<int>>();
    o.geometry = s, ++kinds;
  }
  if (d.contains("circle")) {
    const auto c = Numbers(d["circle"], 3, where, "circle must be [cx, cy, r]");
    o.geometry = Circle{Point{c[0], c[1]}, c[2]}, ++kinds;
  }
  if (d.contains("grasp")) {
    const auto g = Numbers(d["grasp"], 5, where, "grasp must be [cx, cy, opening, jaw, angle_rad]");
    o.geometry = Grasp{g[0], g[1], g[2], g[3], g[4]}, ++kinds;
  }
  if (kinds != 1)
    throw py::value_error(where + ": an object needs exactly one of box, rbox, polygon, mask, polyline, points, circle, grasp");
  if (d.contains("bbox")) o.bbox = BoxFrom(d["bbox"], where);
  if (d.contains("area")) o.area = d["area"].cast<double>();
  if (d.contains("score")) o.score = d["score"].cast<double>();
  if (d.contains("keypoints")) {
    PointSet k{PointsFrom(d["keypoints"], where), {}};
    if (d.contains("keypoint_visibility")) k.visibility = d["keypoint_visibility"].cast<std::vector<int>>();
    o.keypoints = k;
  }
  if (d.contains("grasps")) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d["grasps"]);
    if (!a || a.ndim() != 2 || a.shape(1) != 5) throw py::value_error(where + ": grasps must be an m x 5 array");
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
      o.grasps.push_back(Grasp{a.at(i, 0), a.at(i, 1), a.at(i, 2), a.at(i, 3), a.at(i, 4)});
  }
  auto flag = [&](const char* key, bool& out) {
    if (d.contains(key)) out = d[key].cast<bool>();
  };
  flag("iscrowd", o.iscrowd), flag("difficult", o.difficult), flag("truncated", o.truncated), flag("occluded", o.occluded);
  if (d.contains("group_id")) o.group_id = d["group_id"].cast<int>();
  if (d.contains("track_id")) o.track_id = d["track_id"].cast<int>();
  return o;
}

py::dict DatasetToPython(const Dataset& dataset) {
  py::dict out;
  out["root"] = dataset.root.string();
  py::list categories;
  for (const Category& c : dataset.categories) {
    py::dict cat;
    cat["id"] = c.id, cat["name"] = c.name, cat["supercategory"] = c.supercategory;
    categories.append(cat);
  }
  out["categories"] = categories;
  py::list samples;
  for (const Sample& s : dataset.samples) {
    py::dict sample;
    sample["image_path"] = s.image_path;
    sample["width"] = s.width, sample["height"] = s.height, sample["split"] = s.split;
    sample["source_id"] = s.source_id ? py::cast(*s.source_id) : py::none();
    py::list objects;
    for (const Object& o : s.objects) objects.append(ObjectToPython(o));
    sample["objects"] = objects;
    samples.append(sample);
  }
  out["samples"] = samples;
  return out;
}

Dataset DatasetFromPython(const py::handle& handle) {
  if (!py::isinstance<py::dict>(handle)) throw py::type_error("a dataset must be a dict (graspkit.read gives one)");
  const py::dict d = py::reinterpret_borrow<py::dict>(handle);
  Dataset dataset;
  if (d.contains("root")) dataset.root = d["root"].cast<std::string>();
  if (d.contains("categories"))
    for (const py::handle& c : d["categories"].cast<py::list>()) {
      const py::dict cat = c.cast<py::dict>();
      Category category;
      category.id = cat["id"].cast<int>();
      category.name = cat["name"].cast<std::string>();
      if (cat.contains("supercategory")) category.supercategory = cat["supercategory"].cast<std::string>();
      dataset.categories.push_back(category);
    }
  if (!d.contains("samples")) throw py::value_error("a dataset needs 'samples'");
  size_t index = 0;
  for (const py::handle& s : d["samples"].cast<py::list>()) {
    const py::dict sample = s.cast<py::dict>();
    const std::string where = "samples[" + std::to_string(index++) + "]";
    Sample out;
    if (!sample.contains("image_path")) throw py::value_error(where + ": no image_path");
    out.image_path = sample["image_path"].cast<std::string>();
    if (sample.contains("width")) out.width = sample["width"].cast<int>();
    if (sample.contains("height")) out.height = sample["height"].cast<int>();
    if (sample.contains("split")) out.split = sample["split"].cast<std::string>();
    if (sample.contains("source_id") && !sample["source_id"].is_none()) out.source_id = sample["source_id"].cast<int64_t>();
    size_t k = 0;
    if (sample.contains("objects"))
      for (const py::handle& o : sample["objects"].cast<py::list>())
        out.objects.push_back(ObjectFromPython(o, where + ".objects[" + std::to_string(k++) + "]"));
    dataset.samples.push_back(std::move(out));
  }
  return dataset;
}

}  // namespace graspkit::python
