// SPDX-License-Identifier: MIT
#include "annotate/lint_images.h"

#include <algorithm>
#include <map>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "annotate/image_header.h"
#include "core/files.h"
#include "core/image_codecs.h"

namespace graspkit::annotate {
namespace {

namespace fs = std::filesystem;

std::string Size(int w, int h) { return fmt::format("{}x{}", w, h); }

// Header checks of one sample; returns its findings.
std::vector<Finding> CheckOne(const LintSource& source, size_t i, bool decode, ImageFacts& facts) {
  const Sample& s = source.dataset.samples[i];
  std::vector<Finding> out;
  auto add = [&](Severity severity, const char* code, const std::string& message) {
    out.push_back(Finding{severity, code, source.label_file[i], source.image_where[i], message, false});
  };
  Result<ImageHeader> header = Fail("no image");
  std::error_code ec;
  if (!s.image_path.empty()) {
    facts.file = source.dataset.root / s.image_path;
    // One open; the file's existence is asked only on failure.
    const bool read = i < source.image_headers.size() && source.image_headers[i].has_value();
    header = read ? *source.image_headers[i] : ReadImageHeader(facts.file);
    if (!header && !fs::exists(facts.file, ec)) facts.file.clear();
  }
  if (facts.file.empty() && !s.embedded_image.empty()) {
    header = ParseImageHeader(s.embedded_image, source.label_file[i] + " (imageData)");
  } else if (facts.file.empty()) {
    add(Severity::kError, "image-missing",
        s.image_path.empty() ? std::string("the label names no image") : "image '" + s.image_path + "' does not exist");
    return out;
  }
  if (!header) {
    add(Severity::kError, "image-unreadable", "image '" + s.image_path + "': " + header.error().message);
    return out;
  }
  if (decode && !facts.file.empty() && ReadImage(facts.file.string(), cv::IMREAD_UNCHANGED).empty()) {
    add(Severity::kError, "image-unreadable", "image '" + s.image_path + "' has a valid header but does not decode");
    return out;
  }
  facts.readable = true;
  facts.file_bytes = facts.file.empty() ? -1 : header->file_bytes;
  facts.prefix_hash = header->prefix_hash;
  const int stored_w = header->width, stored_h = header->height;
  const int shown_w = header->DisplayedWidth(), shown_h = header->DisplayedHeight();
  const bool declared = s.width > 0 && s.height > 0;
  facts.width = declared ? s.width : shown_w;
  facts.height = declared ? s.height : shown_h;
  auto turn = [&] { return fmt::format("EXIF orientation {}", header->exif_orientation); };  // for messages only
  if (declared && (s.width != stored_w || s.height != stored_h) && (s.width != shown_w || s.height != shown_h)) {
    add(Severity::kError, "image-size-mismatch",
        fmt::format("the label says {} but image '{}' is {}{}", Size(s.width, s.height), s.image_path,
                    Size(stored_w, stored_h),
                    header->QuarterTurned() ? " (" + Size(shown_w, shown_h) + " as its " + turn() + " shows it)" : ""));
  } else if (header->QuarterTurned()) {
    const std::string labels =
        !declared ? "readers disagree on which one the labels refer to"
        : s.width == stored_w && s.height == stored_h
            ? "the labels match the stored pixels, so readers that apply EXIF (OpenCV imread, LabelMe) see the objects "
              "turned"
            : "the labels match the turned view, so readers that ignore EXIF see the objects in the wrong place";
    add(Severity::kWarning, "exif-rotated",
        fmt::format("image '{}' is stored {} but its {} displays it {}: {}", s.image_path, Size(stored_w, stored_h), turn(),
                    Size(shown_w, shown_h), labels));
  }
  return out;
}

// `file` as lexically_normal gives it, without building the normal form when the path
// has no "." or ".." part and no empty one (the usual case: nothing to normalise).
std::string NormalKey(const fs::path& file) {
  std::string text = file.generic_string();
  for (size_t start = 0; start <= text.size();) {
    const size_t end = std::min(text.find('/', start), text.size());
    const std::string_view part(text.data() + start, end - start);
    if (part == "." || part == ".." || (part.empty() && start > 0)) return file.lexically_normal().generic_string();
    start = end + 1;
  }
  return text;
}

bool SameBytes(const fs::path& a, const fs::path& b) {
  Result<std::string> x = ReadFile(a), y = ReadFile(b);
  return x && y && *x == *y;
}

}  // namespace

std::vector<ImageFacts> CheckImages(const LintSource& source, bool decode, std::vector<Finding>& out) {
  const size_t n = source.dataset.samples.size();
  std::vector<ImageFacts> facts(n);
  std::vector<std::vector<Finding>> found(n);
  tbb::parallel_for(size_t{0}, n, [&](size_t i) { found[i] = CheckOne(source, i, decode, facts[i]); });
  for (auto& f : found) out.insert(out.end(), f.begin(), f.end());
  return facts;
}

void CheckDuplicateImages(const LintSource& source, const std::vector<ImageFacts>& facts, std::vector<Finding>& out) {
  // Distinct files by size; one image path used by two samples is not a duplicate file.
  std::map<std::pair<int64_t, uint64_t>, std::vector<size_t>> by_size;
  std::unordered_set<std::string> seen;
  for (size_t i = 0; i < facts.size(); ++i) {
    if (facts[i].file.empty() || facts[i].file_bytes <= 0) continue;
    if (!seen.insert(NormalKey(facts[i].file)).second) continue;
    by_size[{facts[i].file_bytes, facts[i].prefix_hash}].push_back(i);
  }
  for (const auto& [fingerprint, samples] : by_size) {
    if (samples.size() < 2) continue;
    std::vector<size_t> originals;  // first sample of each distinct content
    for (size_t i : samples) {
      size_t original = i;
      for (size_t o : originals)
        if (SameBytes(facts[o].file, facts[i].file)) {
          original = o;
          break;
        }
      if (original == i) {
        originals.push_back(i);
        continue;
      }
      const Sample& a = source.dataset.samples[original];
      const Sample& b = source.dataset.samples[i];
      const bool across = a.split != b.split && !a.split.empty() && !b.split.empty();
      out.push_back(Finding{
          across ? Severity::kError : Severity::kWarning, "duplicate-image", source.label_file[i], source.image_where[i],
          across ? fmt::format("image '{}' ({}) has the same content as '{}' ({}): one picture on both sides of the split",
                               b.image_path, b.split, a.image_path, a.split)
                 : fmt::format("image '{}' has the same content as '{}'", b.image_path, a.image_path),
          false});
    }
  }
}

}  // namespace graspkit::annotate
