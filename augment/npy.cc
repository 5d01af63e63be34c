// SPDX-License-Identifier: MIT
#include "augment/npy.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "core/files.h"

namespace graspkit::augment {

namespace {

constexpr char kMagic[] = "\x93NUMPY";

int64_t Elements(const std::vector<int64_t>& shape) {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

}  // namespace

std::string NpyHeader(const std::vector<int64_t>& shape) {
  std::string dims;  // Python's tuple: "(3,)" for one axis, "(2, 3)" for more
  for (size_t i = 0; i < shape.size(); ++i) dims += (i ? ", " : "") + std::to_string(shape[i]);
  if (shape.size() == 1) dims += ",";
  std::string dict = "{'descr': '|u1', 'fortran_order': False, 'shape': (" + dims + "), }";
  // magic (6) + version (2) + length (2) + dict + padding + '\n' is a multiple of 64.
  const size_t unpadded = 10 + dict.size() + 1;
  dict += std::string((64 - unpadded % 64) % 64, ' ') + "\n";
  std::string header(kMagic, 6);
  header += '\x01';
  header += '\x00';
  header += static_cast<char>(dict.size() & 0xff);
  header += static_cast<char>(dict.size() >> 8);
  return header + dict;
}

Status WriteNpy(const std::filesystem::path& path, const std::vector<int64_t>& shape, const uint8_t* data) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) return Fail("cannot write file", path);
  const std::string header = NpyHeader(shape);
  const size_t bytes = static_cast<size_t>(Elements(shape));
  if (std::fwrite(header.data(), 1, header.size(), file.get()) != header.size() ||
      std::fwrite(data, 1, bytes, file.get()) != bytes)
    return Fail(std::string("cannot write file: ") + std::strerror(errno), path);
  if (std::fclose(file.release()) != 0) return Fail(std::string("cannot write file: ") + std::strerror(errno), path);
  return {};
}

namespace {

// The file's bytes mapped read-only, unmapped when the last owner goes.
Result<std::pair<std::shared_ptr<const uint8_t>, size_t>> MapFile(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return Fail(std::string("cannot open: ") + std::strerror(errno), path);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || st.st_size < 0) {
    ::close(fd);
    return Fail("cannot read the file's size", path);
  }
  const size_t size = static_cast<size_t>(st.st_size);
  if (size == 0) {
    ::close(fd);
    return Fail("not a .npy file (empty)", path);
  }
  void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (p == MAP_FAILED) return Fail(std::string("cannot map: ") + std::strerror(errno), path);
  std::shared_ptr<const uint8_t> mapping(static_cast<const uint8_t*>(p),
                                         [size](const uint8_t* q) { ::munmap(const_cast<uint8_t*>(q), size); });
  return std::make_pair(std::move(mapping), size);
}

}  // namespace

Result<NpyArray> ReadNpy(const std::filesystem::path& path) {
  GRASPKIT_TRY(auto mapped, MapFile(path));
  const std::string_view bytes(reinterpret_cast<const char*>(mapped.first.get()), mapped.second);
  if (bytes.size() < 10 || bytes.compare(0, 6, std::string_view(kMagic, 6)) != 0) return Fail("not a .npy file", path);
  const size_t length = static_cast<uint8_t>(bytes[8]) | static_cast<size_t>(static_cast<uint8_t>(bytes[9])) << 8;
  if (bytes[6] != 1 || bytes.size() < 10 + length) return Fail("not a version 1.0 .npy file", path);
  const std::string dict(bytes.substr(10, length));
  // The one dict graspkit writes (NpyHeader), read without std::regex: libstdc++'s recurses
  // once per character and a 64 KiB header overflowed the stack.
  constexpr std::string_view kStart = "{'descr': '|u1', 'fortran_order': False, 'shape': (", kEnd = "), }";
  const size_t close = dict.find(')');
  if (dict.compare(0, kStart.size(), kStart) != 0 || close == std::string::npos ||
      dict.compare(close, kEnd.size(), kEnd) != 0 ||
      dict.find_first_not_of(" \t\r\n", close + kEnd.size()) != std::string::npos ||
      dict.find_first_not_of("0123456789, ", kStart.size()) != close)
    return Fail("not a C-order uint8 array: " + Printable(dict.substr(0, 200)), path, "header");
  NpyArray array;
  // Each axis checked against what the file holds, so that no product overflows.
  const std::string dims = dict.substr(kStart.size(), close - kStart.size());
  const size_t available = bytes.size() - 10 - length;
  size_t n = 1;
  for (size_t pos = 0; pos < dims.size();) {
    size_t end = dims.find(',', pos);
    if (end == std::string::npos) end = dims.size();
    const size_t first = dims.find_first_not_of(' ', pos);
    if (first < end) {
      const size_t last = dims.find_last_not_of(' ', end - 1);
      int64_t axis = 0;
      const auto [ptr, ec] = std::from_chars(dims.data() + first, dims.data() + last + 1, axis);
      if (ec != std::errc() || ptr != dims.data() + last + 1)
        return Fail("the shape (" + dims + ") is not a tuple of whole numbers", path, "header");
      array.shape.push_back(axis);
      const size_t size = static_cast<size_t>(axis);
      n = size == 0 || n == 0 ? 0 : (n > available / size ? available + 1 : n * size);
    }
    pos = end + 1;
  }
  if (available != n)
    return Fail(fmt::format("holds {} bytes of data, its shape ({}) needs {}", available, dims,
                            n > available ? "more" : std::to_string(n)), path);
  array.offset = 10 + length;  // the elements stay where the file is mapped
  array.file_size = mapped.second;
  array.file = std::move(mapped.first);
  return array;
}

}  // namespace graspkit::augment
