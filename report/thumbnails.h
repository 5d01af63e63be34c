// SPDX-License-Identifier: MIT
// Pictures for a page: drawn images scaled down and encoded as JPEG.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "report/html_page.h"

namespace graspkit::report {

// `image` (BGR) scaled so that its longer side is at most `max_side_px` (never enlarged),
// as a JPEG picture with `caption`.
HtmlPage::Picture Thumbnail(const cv::Mat& image, int max_side_px, int quality, std::string caption);

// `left` and `right` scaled to one height and placed side by side with a small gap.
cv::Mat SideBySide(const cv::Mat& left, const cv::Mat& right);

}  // namespace graspkit::report
