// SPDX-License-Identifier: MIT
// Photometric operations on 8-bit images (1, 3 or 4 channels; colour images are BGR as
// OpenCV reads them; an alpha channel is left as it is). They change pixels only, never
// geometry, so labels need nothing. Each is deterministic given its arguments.
#pragma once

#include <cstdint>

#include <opencv2/core/mat.hpp>

namespace graspkit::augment {

// Gaussian blur with standard deviation sigma_px; the kernel spans +-3 sigma.
void GaussianBlur(cv::Mat& image, double sigma_px);
// Blur along a line `length_px` long at angle_rad (clockwise from +x), as a camera moving
// during the exposure.
void MotionBlur(cv::Mat& image, int length_px, double angle_rad);
// Adds zero-mean Gaussian noise of standard deviation `stddev` (intensity units, 0..255),
// independently per channel or the same for all; `seed` fixes the noise (splitmix64
// bits through a 4096-quantile table of the normal distribution, rounded to whole
// intensity steps: the same bytes on every platform).
void AddGaussianNoise(cv::Mat& image, double stddev, bool per_channel, uint64_t seed);
// v -> contrast * (v - m) + m + brightness * 255, with m the image's mean intensity.
void AdjustBrightnessContrast(cv::Mat& image, double brightness, double contrast);
// v -> 255 * (v / 255)^gamma.
void AdjustGamma(cv::Mat& image, double gamma);
// Hue shifted by hue_deg (degrees on the colour wheel), saturation and value scaled.
// A grey image takes the value factor only.
void JitterHsv(cv::Mat& image, double hue_deg, double saturation, double value);
// Encodes as JPEG at `quality` (1..100) and decodes again.
void RecompressJpeg(cv::Mat& image, int quality);
// Grey levels (ITU-R 601 luma) in every colour channel; the channel count is kept.
void ToGrayscale(cv::Mat& image);

}  // namespace graspkit::augment
