// SPDX-License-Identifier: MIT
#include "formats/derive.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

#include <opencv2/core.hpp>

#include "core/angle_conventions.h"
#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::formats {
namespace {

const char* Plural(GeometryKind kind) {
  switch (kind) {
    case GeometryKind::kBox: return "boxes";
    case GeometryKind::kRotatedBox: return "rotated boxes";
    case GeometryKind::kPolygon: return "polygons";
    case GeometryKind::kMask: return "masks";
    case GeometryKind::kPolyline: return "polylines";
    case GeometryKind::kPointSet: return "point sets";
    case GeometryKind::kCircle: return "circles";
    case GeometryKind::kGrasp: return "grasps";
  }
  return "objects";
}

// One way to represent an object in another kind, tried in order of precision. `make`
// returns nullopt when it does not apply (no image size to rasterise into).
struct Candidate {
  GeometryKind kind;  // of what `make` returns: candidates the format cannot hold are not made
  std::function<std::optional<Geometry>()> make;
  std::string how;  // follows "<n> <source kind plural>": "written as boxes (enclosing)"
};

bool SizeKnown(const Sample& sample) { return sample.width > 0 && sample.height > 0; }

// The candidates refer to `object`'s geometry: use them while it lives.
std::vector<Candidate> CandidatesFor(const Object& object, const Sample& sample) {
  const Geometry& g = object.geometry;
  const bool sized = SizeKnown(sample);
  const int h = sample.height, w = sample.width;
  auto enclosing_box = [&object, &g]() -> std::optional<Geometry> {
    return object.bbox ? *object.bbox : BoundingBox(g);
  };
  const std::string box_how = object.bbox ? "written as boxes (their stored bbox)" : "written as boxes (enclosing)";
  auto box_polygon = [enclosing_box]() -> std::optional<Geometry> {
    return PolygonOf(std::get<Box>(*enclosing_box()));
  };
  std::vector<Candidate> out;
  switch (KindOf(g)) {
    case GeometryKind::kBox: {
      const Box& b = std::get<Box>(g);
      out.push_back({GeometryKind::kRotatedBox,
                     [&b] { return Geometry(Canonical(RotatedBox{(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2,
                                                                 b.Width(), b.Height(), 0})); },
                     "written as rotated boxes (exact)"});
      out.push_back({GeometryKind::kPolygon, [&b] { return Geometry(PolygonOf(b)); }, "written as polygons (exact)"});
      out.push_back({GeometryKind::kMask, [&b, sized, h, w]() -> std::optional<Geometry> {
                       if (!sized) return std::nullopt;
                       return rle::FromBox(b, h, w);
                     },
                     "rasterised to masks"});
      break;
    }
    case GeometryKind::kRotatedBox: {
      const RotatedBox& r = std::get<RotatedBox>(g);
      out.push_back({GeometryKind::kPolygon, [&r] { return Geometry(PolygonOf(r)); }, "written as polygons (exact)"});
      out.push_back({GeometryKind::kMask, [&r, sized, h, w]() -> std::optional<Geometry> {
                       if (!sized) return std::nullopt;
                       return rle::FromPolygon(PolygonOf(r), h, w);
                     },
                     "rasterised to masks"});
      out.push_back({GeometryKind::kBox, enclosing_box, box_how});
      out.push_back({GeometryKind::kPolygon, box_polygon, "written as quadrilaterals (enclosing box)"});
      break;
    }
    case GeometryKind::kPolygon: {
      const Polygon& p = std::get<Polygon>(g);
      out.push_back({GeometryKind::kPolygon, [&p] { return Geometry(Polygon{{BridgeRings(p)}}); },
                     "joined into one ring (zero-width bridges)"});
      out.push_back({GeometryKind::kMask, [&p, sized, h, w]() -> std::optional<Geometry> {
                       if (!sized) return std::nullopt;
                       return rle::FromPolygon(p, h, w);
                     },
                     "rasterised to masks"});
      out.push_back({GeometryKind::kRotatedBox, [&p] { return Geometry(MinAreaRect(p)); },
                     "written as rotated boxes (minimum-area)"});
      out.push_back({GeometryKind::kPolygon, [&p] { return Geometry(PolygonOf(MinAreaRect(p))); },
                     "written as quadrilaterals (minimum-area rectangle)"});
      out.push_back({GeometryKind::kBox, enclosing_box, box_how});
      out.push_back({GeometryKind::kPolygon, box_polygon, "written as quadrilaterals (enclosing box)"});
      break;
    }
    case GeometryKind::kMask: {
      const Mask& m = std::get<Mask>(g);
      out.push_back({GeometryKind::kPolygon, [&m] { return Geometry(rle::ToPolygon(m)); }, "traced to polygons"});
      out.push_back({GeometryKind::kPolygon, [&m] { return Geometry(Polygon{{BridgeRings(rle::ToPolygon(m))}}); },
                     "traced to one-ring polygons (zero-width bridges)"});
      out.push_back({GeometryKind::kRotatedBox, [&m] { return Geometry(MinAreaRect(m)); },
                     "written as rotated boxes (minimum-area)"});
      out.push_back({GeometryKind::kPolygon, [&m] { return Geometry(PolygonOf(MinAreaRect(m))); },
                     "written as quadrilaterals (minimum-area rectangle)"});
      out.push_back({GeometryKind::kBox, enclosing_box, box_how});
      out.push_back({GeometryKind::kPolygon, box_polygon, "written as quadrilaterals (enclosing box)"});
      break;
    }
    case GeometryKind::kCircle: {
      const Circle& c = std::get<Circle>(g);
      const std::string gon = std::to_string(kCirclePolygonVertices) + "-gon";
      out.push_back({GeometryKind::kPolygon, [&c] { return Geometry(PolygonOf(c, kCirclePolygonVertices)); },
                     "approximated by " + gon + " polygons"});
      out.push_back({GeometryKind::kMask, [&c, sized, h, w]() -> std::optional<Geometry> {
                       if (!sized) return std::nullopt;
                       return rle::FromPolygon(PolygonOf(c, kCirclePolygonVertices), h, w);
                     },
                     "rasterised to masks (as " + gon + "s)"});
      const RotatedBox square{c.centre.x, c.centre.y, 2 * c.radius, 2 * c.radius, 0};
      out.push_back({GeometryKind::kRotatedBox, [square] { return Geometry(square); },
                     "written as rotated boxes (enclosing square)"});
      out.push_back({GeometryKind::kBox, enclosing_box, box_how});
      out.push_back({GeometryKind::kPolygon, box_polygon, "written as quadrilaterals (enclosing square)"});
      break;
    }
    case GeometryKind::kGrasp: {
      const Grasp& gr = std::get<Grasp>(g);
      out.push_back({GeometryKind::kRotatedBox,
                     [&gr] { return Geometry(Canonical(RotatedBox{gr.cx, gr.cy, gr.opening, gr.jaw, gr.angle_rad})); },
                     "written as rotated boxes (their rectangle)"});
      out.push_back({GeometryKind::kPolygon, [&gr] {
                       const auto c = Corners(gr);
                       return Geometry(Polygon{{std::vector<Point>(c.begin(), c.end())}});
                     },
                     "written as polygons (their rectangle)"});
      out.push_back({GeometryKind::kBox, enclosing_box, box_how});
      break;
    }
    case GeometryKind::kPolyline:
    case GeometryKind::kPointSet:
      break;  // a line or a point set has no faithful area form: dropped when not held
  }
  return out;
}

// Squared distance between two points.
double Distance2(const Point& a, const Point& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

}  // namespace

bool IsPrivateHintKey(const std::string& key) {
  const size_t colon = key.find(':');
  return colon != std::string::npos && colon > 0;
}

bool Capabilities::Holds(GeometryKind kind) const {
  return std::find(geometry.begin(), geometry.end(), kind) != geometry.end();
}

bool Capabilities::Holds(const Geometry& g) const {
  if (!Holds(KindOf(g))) return false;
  if (const Polygon* p = std::get_if<Polygon>(&g)) {
    if (p->rings.empty()) return false;
    if (polygon_max_rings > 0 && static_cast<int>(p->rings.size()) > polygon_max_rings) return false;
    if (polygon_vertices > 0)
      for (const auto& ring : p->rings)
        if (static_cast<int>(ring.size()) != polygon_vertices) return false;
  }
  return true;
}

std::vector<Point> BridgeRings(const Polygon& polygon) {
  std::vector<Point> merged;
  for (const auto& ring : polygon.rings) {
    if (ring.empty()) continue;
    if (merged.empty()) {
      merged = ring;
      continue;
    }
    // Closest pair (i in merged, j in ring): walk to ring[j], around the ring, and back.
    size_t best_i = 0, best_j = 0;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < merged.size(); ++i)
      for (size_t j = 0; j < ring.size(); ++j)
        if (const double d = Distance2(merged[i], ring[j]); d < best) best = d, best_i = i, best_j = j;
    std::vector<Point> next(merged.begin(), merged.begin() + static_cast<std::ptrdiff_t>(best_i) + 1);
    for (size_t k = 0; k <= ring.size(); ++k) next.push_back(ring[(best_j + k) % ring.size()]);
    next.insert(next.end(), merged.begin() + static_cast<std::ptrdiff_t>(best_i), merged.end());
    merged = std::move(next);
  }
  return merged;
}

std::optional<Geometry> DeriveGeometry(const Object& object, const Sample& sample, const Capabilities& caps,
                                       const std::string& format, Report& report) {
  if (caps.Holds(object.geometry)) return object.geometry;
  const GeometryKind kind = KindOf(object.geometry);
  const bool may_rasterise = caps.mask_sources.empty() ||
                             std::find(caps.mask_sources.begin(), caps.mask_sources.end(), kind) != caps.mask_sources.end();
  for (const Candidate& candidate : CandidatesFor(object, sample)) {
    if (!caps.Holds(candidate.kind)) continue;
    if (candidate.kind == GeometryKind::kMask && !may_rasterise) continue;
    std::optional<Geometry> g = candidate.make();
    if (!g || !caps.Holds(*g)) continue;
    report.Count(std::string(Plural(kind)) + " " + candidate.how);
    return g;
  }
  report.Count(std::string(Plural(kind)) + " not representable in " + format + ": dropped");
  return std::nullopt;
}

namespace {

void DropFlag(bool held, bool& flag, const std::string& what, const std::string& format, Report& report) {
  if (held || !flag) return;
  flag = false;
  report.Count(what + " dropped (not representable in " + format + ")");
}

bool IsForeignHint(const std::string& key, const std::string& own_prefix) {
  return IsPrivateHintKey(key) && key.rfind(own_prefix, 0) != 0;
}

// The attributes a format keeps: its own hints always, real ones when `held`; other
// formats' hints never. Dropping real ones is counted.
Attributes KeptAttributes(const Attributes& in, bool held, const std::string& own_prefix, const std::string& what,
                          const std::string& format, Report& report) {
  Attributes out;
  bool dropped = false;
  for (const auto& [key, value] : in) {
    if (IsForeignHint(key, own_prefix)) continue;
    if (!IsPrivateHintKey(key) && !held) {
      dropped = true;
      continue;
    }
    out.emplace_hint(out.end(), key, value);
  }
  if (dropped) report.Count(what + " dropped (not representable in " + format + ")");
  return out;
}

bool AttributesFit(const Attributes& attributes, bool held, const std::string& own_prefix) {
  for (const auto& [key, value] : attributes) {
    if (IsForeignHint(key, own_prefix)) return false;
    if (!held && !IsPrivateHintKey(key)) return false;
  }
  return true;
}

bool ObjectFits(const Object& o, const Capabilities& caps, const std::string& own_prefix) {
  return caps.Holds(o.geometry) && (caps.bbox || !o.bbox) && (caps.difficult || !o.difficult) && (caps.truncated || !o.truncated) &&
         (caps.occluded || !o.occluded) && (caps.iscrowd || !o.iscrowd) && (caps.group_id || !o.group_id) &&
         (caps.track_id || !o.track_id) && (caps.score || !o.score) && (caps.keypoints || !o.keypoints) &&
         (caps.grasps || o.grasps.empty()) && AttributesFit(o.attributes, caps.object_attributes, own_prefix);
}

size_t MaskCount(const Sample& s) {
  return std::count_if(s.objects.begin(), s.objects.end(),
                       [](const Object& o) { return std::holds_alternative<Mask>(o.geometry); });
}

bool MasksOverlap(const Sample& s) {
  if (MaskCount(s) < 2) return false;
  cv::Mat covered(s.height, s.width, CV_8UC1, cv::Scalar(0));
  for (const Object& o : s.objects) {
    const Mask* mask = std::get_if<Mask>(&o.geometry);
    if (!mask || mask->height != s.height || mask->width != s.width) continue;
    const cv::Mat pixels = rle::Decode(*mask);
    if (cv::countNonZero(pixels & covered)) return true;
    covered |= pixels;
  }
  return false;
}

// Takes from each mask the pixels of the masks after it, as painting them in order into
// one label image does; a mask left without pixels becomes its box.
void MakeMasksExclusive(Sample& s, const std::string& format, Report& report) {
  if (MaskCount(s) < 2) return;
  cv::Mat covered(s.height, s.width, CV_8UC1, cv::Scalar(0));
  int64_t pixels = 0, emptied = 0;
  for (size_t k = s.objects.size(); k-- > 0;) {
    Object& o = s.objects[k];
    const Mask* mask = std::get_if<Mask>(&o.geometry);
    if (!mask || mask->height != s.height || mask->width != s.width) continue;
    cv::Mat pixels_of = rle::Decode(*mask);
    const cv::Mat hidden = pixels_of & covered;
    covered |= pixels_of;
    const int n = cv::countNonZero(hidden);
    if (n == 0) continue;
    pixels += n;
    pixels_of.setTo(0, hidden);
    if (cv::countNonZero(pixels_of) == 0) {
      o.geometry = o.bbox ? Geometry(*o.bbox) : Geometry(rle::BoundingBox(*mask));
      ++emptied;
    } else {
      o.geometry = rle::Encode(pixels_of);
    }
  }
  report.Count("mask pixels covered by a later object (one label image in " + format + ")", pixels);
  report.Count("masks covered whole by later objects, written as their boxes", emptied);
}

// webdataset holds graspkit's model whole, other formats' hints included (every key
// starts with the empty prefix), so that a trip through it loses nothing.
std::string OwnPrefix(Format target) {
  return target == Format::kWebDataset ? std::string() : std::string(FormatName(target)) + ":";
}

}  // namespace

bool FitsAlready(const Dataset& dataset, const Capabilities& caps, Format target) {
  const std::string own_prefix = OwnPrefix(target);
  if (!AttributesFit(dataset.attributes, caps.dataset_attributes, own_prefix)) return false;
  std::set<int> used;
  for (const Sample& s : dataset.samples) {
    if (!caps.splits && !s.split.empty()) return false;
    if (caps.masks_exclusive && MasksOverlap(s)) return false;
    if (!AttributesFit(s.attributes, caps.sample_attributes, own_prefix)) return false;
    for (const Object& o : s.objects) {
      if (!ObjectFits(o, caps, own_prefix)) return false;
      used.insert(o.category_id);
    }
  }
  for (const Category& c : dataset.categories) {
    if (!caps.category_attributes && (!c.supercategory.empty() || !c.attributes.empty())) return false;
    if (!caps.unused_categories && !used.count(c.id)) return false;
  }
  return true;
}

Dataset PrepareHeader(const Dataset& dataset, const Capabilities& caps, Format target, Report& report) {
  const std::string format = DisplayName(target);
  Dataset out;
  out.root = dataset.root;
  out.attributes = KeptAttributes(dataset.attributes, caps.dataset_attributes, OwnPrefix(target), "datasets' attributes",
                                  format, report);
  out.categories = dataset.categories;
  for (Category& c : out.categories) {
    if (caps.category_attributes) continue;
    if (!c.supercategory.empty() || !c.attributes.empty()) {
      c.supercategory.clear();
      c.attributes.clear();
      report.Count("categories' supercategory and attributes dropped (not representable in " + format + ")");
    }
  }
  return out;
}

Sample PrepareSample(const Sample& in, const Capabilities& caps, Format target, Report& report) {
  const std::string format = DisplayName(target);
  const std::string own_prefix = OwnPrefix(target);
  Sample s;
  s.image_path = in.image_path;
  s.width = in.width;
  s.height = in.height;
  s.channels = in.channels;
  s.source_id = in.source_id;
  s.embedded_image = in.embedded_image;
  if (caps.splits) {
    s.split = in.split;
  } else if (!in.split.empty()) {
    report.Count("sample splits dropped (not representable in " + format + ")");
  }
  s.attributes = KeptAttributes(in.attributes, caps.sample_attributes, own_prefix, "samples' attributes", format,
                                report);
  s.objects.reserve(in.objects.size());
  for (const Object& object : in.objects) {
    std::optional<Geometry> g = DeriveGeometry(object, in, caps, format, report);
    if (!g) continue;
    Object o;
    o.category_id = object.category_id;
    o.geometry = std::move(*g);
    if (caps.bbox) o.bbox = object.bbox;
    if (caps.mask_keeps_box && !o.bbox && std::holds_alternative<Mask>(o.geometry))
      o.bbox = BoundingBox(object.geometry);
    o.area = object.area;
    o.difficult = object.difficult;
    o.truncated = object.truncated;
    o.occluded = object.occluded;
    o.iscrowd = object.iscrowd;
    DropFlag(caps.difficult, o.difficult, "difficult flags", format, report);
    DropFlag(caps.truncated, o.truncated, "truncated flags", format, report);
    DropFlag(caps.occluded, o.occluded, "occluded flags", format, report);
    DropFlag(caps.iscrowd, o.iscrowd, "crowd flags", format, report);
    if (caps.group_id) o.group_id = object.group_id;
    else if (object.group_id) report.Count("group ids dropped (not representable in " + format + ")");
    if (caps.track_id) o.track_id = object.track_id;
    else if (object.track_id) report.Count("track ids dropped (not representable in " + format + ")");
    if (caps.score) o.score = object.score;
    else if (object.score) report.Count("scores dropped (not representable in " + format + ")");
    if (caps.keypoints) o.keypoints = object.keypoints;
    else if (object.keypoints) report.Count("keypoint sets dropped (not representable in " + format + ")");
    if (caps.grasps) o.grasps = object.grasps;
    else report.Count("grasps on objects dropped (not representable in " + format + ")",
                      static_cast<int64_t>(object.grasps.size()));
    o.attributes = KeptAttributes(object.attributes, caps.object_attributes, own_prefix, "objects' attributes",
                                  format, report);
    s.objects.push_back(std::move(o));
  }
  if (caps.masks_exclusive) MakeMasksExclusive(s, format, report);
  return s;
}

Dataset PrepareForWrite(const Dataset& dataset, const Capabilities& caps, Format target, Report& report) {
  Dataset out = PrepareHeader(dataset, caps, target, report);
  const std::string format = DisplayName(target);
  out.samples.reserve(dataset.samples.size());
  for (const Sample& in : dataset.samples) out.samples.push_back(PrepareSample(in, caps, target, report));
  if (!caps.unused_categories) {
    std::set<int> used;
    for (const Sample& s : out.samples)
      for (const Object& o : s.objects) used.insert(o.category_id);
    const size_t before = out.categories.size();
    std::erase_if(out.categories, [&](const Category& c) { return !used.count(c.id); });
    report.Count("categories without objects dropped (not representable in " + format + ")",
                 static_cast<int64_t>(before - out.categories.size()));
  }
  return out;
}

}  // namespace graspkit::formats
