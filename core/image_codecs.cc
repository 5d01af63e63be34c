// SPDX-License-Identifier: MIT
#include "core/image_codecs.h"

#include <dlfcn.h>

#include <atomic>
#include <mutex>
#include <stdexcept>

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

// Opened once; never closed (OpenCV keeps state in it until exit).
const Codecs& Load() {
  static const Codecs codecs = [] {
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

}  // namespace

cv::Mat ReadImage(const std::string& path, int flags) { return Load().imread(path, flags); }

bool WriteImage(const std::string& path, cv::InputArray image, const std::vector<int>& params) {
  return Load().imwrite(path, image, params);
}

cv::Mat DecodeImage(cv::InputArray bytes, int flags) {
  // imdecode asserts (throws) on an empty buffer, as some of its decoders do on corrupt
  // data: to every caller both are "not an image" (found by fuzz/image_header_fuzz.cc).
  if (bytes.empty()) return {};
  try {
    return Load().imdecode(bytes, flags);
  } catch (const cv::Exception&) {
    return {};
  }
}

bool EncodeImage(const std::string& extension, cv::InputArray image, std::vector<uchar>& bytes,
                 const std::vector<int>& params) {
  return Load().imencode(extension, image, bytes, params);
}

bool ImageCodecsLoaded() { return loaded; }

}  // namespace graspkit
