// SPDX-License-Identifier: MIT
#include "core/image_codecs.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

namespace graspkit {
namespace {

// The functions' types, taken from OpenCV's declarations (unevaluated: nothing is linked).
using ImreadFn = decltype(static_cast<cv::Mat (*)(const cv::String&, int)>(&cv::imread));
using ImwriteFn =
    decltype(static_cast<bool (*)(const cv::String&, cv::InputArray, const std::vector<int>&)>(&cv::imwrite));
using ImdecodeFn = decltype(static_cast<cv::Mat (*)(cv::InputArray, int)>(&cv::imdecode));
using ImencodeFn = decltype(static_cast<bool (*)(const cv::String&, cv::InputArray, std::vector<uchar>&,
                                                 const std::vector<int>&)>(&cv::imencode));

struct Codecs {
  ImreadFn imread = nullptr;
  ImwriteFn imwrite = nullptr;
  ImdecodeFn imdecode = nullptr;
  ImencodeFn imencode = nullptr;
};

std::atomic<bool> loaded{false};

template <typename Fn>
Fn Resolve(void* library, const char* symbol, const char* name) {
  void* address = dlsym(library, symbol);
  if (!address)
    throw std::runtime_error(std::string("cannot find ") + name + " in " GRASPKIT_IMGCODECS_SONAME
                             " (an OpenCV other than the one graspkit was built with?)");
  return reinterpret_cast<Fn>(address);
}

thread_local std::string last_failure;

constexpr const char* kNotAnImage = "not a JPEG, PNG, BMP, TIFF or WebP file";

// OpenCV checks an image's size against OPENCV_IO_MAX_IMAGE_PIXELS from its header, before
// allocating; it reads the variable when the library is loaded.
void SetPixelLimit() { ::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", std::to_string(MaxImagePixels()).c_str(), 1); }

// What OpenCV's exception means to a user (its size checks assert).
std::string FailureOf(const cv::Exception& e) {
  if (e.err.find("CV_IO_MAX_IMAGE") != std::string::npos)
    return fmt::format("the image is larger than the limit of {} pixels (GRASPKIT_MAX_IMAGE_PIXELS raises it)",
                       MaxImagePixels());
  return "OpenCV: " + e.err;
}

// Opened once; never closed (OpenCV keeps state in it until exit).
const Codecs& Load() {
  static const Codecs codecs = [] {
    SetPixelLimit();
    void* library = dlopen(GRASPKIT_IMGCODECS_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!library)
      throw std::runtime_error(std::string("cannot open OpenCV's image codecs: ") + dlerror() +
                               " (run scripts/install-deps)");
    // The Itanium C++ ABI names of OpenCV 4's declarations (libstdc++'s new std::string).
    Codecs c;
    c.imread = Resolve<ImreadFn>(library, "_ZN2cv6imreadERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEEi",
                                 "cv::imread");
    c.imwrite = Resolve<ImwriteFn>(
        library,
        "_ZN2cv7imwriteERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEERKNS_11_InputArrayERKSt6vectorIiSaIiEE",
        "cv::imwrite");
    c.imdecode = Resolve<ImdecodeFn>(library, "_ZN2cv8imdecodeERKNS_11_InputArrayEi", "cv::imdecode");
    c.imencode = Resolve<ImencodeFn>(library,
                                     "_ZN2cv8imencodeERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEERKNS_11_"
                                     "InputArrayERSt6vectorIhSaIhEERKSB_IiSaIiEE",
                                     "cv::imencode");
    loaded = true;
    return c;
  }();
  return codecs;
}

constexpr size_t kHeadBytes = 64;  // enough for every header checked here (BMP's is 54)

// Why an uncompressed BMP cannot hold the pixels its header claims ("" when it can): a
// 50-byte file claiming 25,957 x 12,544 pixels had OpenCV allocate 977 MB before reading
// a row (found by fuzz/array_files). Compressed formats cannot be judged by size.
std::string TruncatedBmp(std::string_view head, size_t file_size) {
  if (head.size() < 34 || head.substr(0, 2) != "BM") return "";
  const auto u32 = [&](size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, head.data() + at, 4);
    return v;
  };
  const uint32_t offset = u32(10), compression = u32(30);
  int32_t width = 0, height = 0;
  uint16_t bits = 0;
  std::memcpy(&width, head.data() + 18, 4);
  std::memcpy(&height, head.data() + 22, 4);
  std::memcpy(&bits, head.data() + 28, 2);
  if (compression != 0 || width <= 0 || height == 0 || bits == 0 || bits > 32) return "";
  const uint64_t rows = height < 0 ? uint64_t(-int64_t(height)) : uint64_t(height);
  const uint64_t stride = (uint64_t(width) * bits + 31) / 32 * 4, needed = uint64_t(offset) + stride * rows;
  if (file_size >= needed) return "";
  return fmt::format("truncated: its header claims {} x {} pixels ({} bytes), the file holds {}", width, rows, needed,
                     file_size);
}

// Runs OpenCV's decoding on `head` (the first bytes of a file of `file_size`) and `decode`:
// an empty Mat, and LastImageFailure() saying why, for bytes of other formats, truncated
// uncompressed files and OpenCV's exceptions.
template <typename Decode>
cv::Mat DecodeChecked(std::string_view head, size_t file_size, Decode decode) {
  if (SniffImageExtension(head).empty()) {
    last_failure = kNotAnImage;
    return {};
  }
  if (std::string truncated = TruncatedBmp(head, file_size); !truncated.empty()) {
    last_failure = std::move(truncated);
    return {};
  }
  try {
    return decode();
  } catch (const cv::Exception& e) {
    last_failure = FailureOf(e);
    return {};
  }
}

}  // namespace

cv::Mat ReadImage(const std::string& path, int flags) {
  last_failure.clear();
  char head[kHeadBytes] = {};
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) return {};
  const auto file_size = static_cast<size_t>(file.tellg());
  file.seekg(0);
  file.read(head, sizeof head);
  return DecodeChecked(std::string_view(head, static_cast<size_t>(file.gcount())), file_size,
                       [&] { return Load().imread(path, flags); });
}

bool WriteImage(const std::string& path, cv::InputArray image, const std::vector<int>& params) {
  return Load().imwrite(path, image, params);
}

cv::Mat DecodeImage(cv::InputArray bytes, int flags) {
  // imdecode asserts (throws) on an empty buffer, as some of its decoders do on corrupt
  // data: to every caller both are "not an image" (found by fuzz/image_header_fuzz.cc).
  last_failure.clear();
  if (bytes.empty()) return {};
  const cv::Mat buffer = bytes.getMat();
  if (!buffer.isContinuous()) return {};
  const size_t size = buffer.total() * buffer.elemSize();
  return DecodeChecked(std::string_view(reinterpret_cast<const char*>(buffer.data), std::min(size, kHeadBytes)), size,
                       [&] { return Load().imdecode(buffer, flags); });
}

bool EncodeImage(const std::string& extension, cv::InputArray image, std::vector<uchar>& bytes,
                 const std::vector<int>& params) {
  return Load().imencode(extension, image, bytes, params);
}

bool ImageCodecsLoaded() { return loaded; }

std::string LastImageFailure() { return last_failure; }

size_t MaxImagePixels() {
  static const size_t limit = [] {
    const char* text = std::getenv("GRASPKIT_MAX_IMAGE_PIXELS");
    if (text && *text) {
      char* end = nullptr;
      const unsigned long long value = std::strtoull(text, &end, 10);
      if (*end == '\0' && value > 0) return static_cast<size_t>(value);
    }
    return size_t{1} << 30;
  }();
  return limit;
}

std::string SniffImageExtension(std::string_view b) {
  auto starts = [&](std::string_view signature) { return b.substr(0, signature.size()) == signature; };
  if (starts("\xFF\xD8\xFF")) return ".jpg";
  if (starts("\x89PNG\r\n\x1a\n")) return ".png";
  if (starts("BM")) return ".bmp";
  if (starts(std::string_view("II*\0", 4)) || starts(std::string_view("MM\0*", 4))) return ".tif";
  if (b.size() >= 12 && starts("RIFF") && b.substr(8, 4) == "WEBP") return ".webp";
  return "";
}

}  // namespace graspkit
