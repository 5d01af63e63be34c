// SPDX-License-Identifier: MIT
#include "calib/views.h"

#include <algorithm>
#include <cctype>
#include <fnmatch.h>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/files.h"
#include "core/image_codecs.h"

namespace graspkit::calib {

namespace fs = std::filesystem;

int Views::FoundCount() const {
  return static_cast<int>(std::count_if(views.begin(), views.end(), [](const View& v) { return !v.corners.empty(); }));
}

bool NaturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t i_end = i, j_end = j;
      while (i_end < a.size() && std::isdigit(static_cast<unsigned char>(a[i_end]))) ++i_end;
      while (j_end < b.size() && std::isdigit(static_cast<unsigned char>(b[j_end]))) ++j_end;
      std::string x = a.substr(i, i_end - i), y = b.substr(j, j_end - j);
      x.erase(0, std::min(x.find_first_not_of('0'), x.size()));
      y.erase(0, std::min(y.find_first_not_of('0'), y.size()));
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = i_end;
      j = j_end;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

Result<std::vector<fs::path>> ListImages(const fs::path& dir, const std::string& glob) {
  GRASPKIT_TRY(std::vector<fs::path> files, ListFiles(dir, {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"}));
  std::erase_if(files, [&](const fs::path& f) { return ::fnmatch(glob.c_str(), f.filename().c_str(), 0) != 0; });
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return NaturalLess(a.filename().string(), b.filename().string()); });
  return files;
}

Result<Views> DetectViews(const fs::path& dir, const BoardSpec& board, const std::string& glob) {
  GRASPKIT_TRY(const std::vector<fs::path> files, ListImages(dir, glob));
  if (files.empty())
    return Fail(glob == "*" ? "no images (.png .jpg .jpeg .bmp .tif .tiff) in the folder"
                            : "no images (.png .jpg .jpeg .bmp .tif .tiff) match '" + glob + "'",
                dir);
  Views out;
  out.views.resize(files.size());
  std::vector<cv::Size> sizes(files.size());
  tbb::parallel_for(size_t{0}, files.size(), [&](size_t k) {
    View& view = out.views[k];
    view.image = files[k];
    view.name = files[k].stem().string();
    const cv::Mat image = ReadImage(files[k].string(), cv::IMREAD_GRAYSCALE);
    if (image.empty()) return;
    sizes[k] = image.size();
    view.corners = DetectBoard(board, image);
  });
  for (size_t k = 0; k < files.size(); ++k) {
    if (sizes[k].empty()) return Fail("cannot read image", files[k]);
    if (k > 0 && sizes[k] != sizes[0])
      return Fail(fmt::format("image is {} x {}, the first image ({}) is {} x {}", sizes[k].width, sizes[k].height,
                              files[0].filename().string(), sizes[0].width, sizes[0].height),
                  files[k]);
  }
  out.image_size = sizes[0];
  return out;
}

}  // namespace graspkit::calib
