// SPDX-License-Identifier: MIT
#include "augment/npy.h"

#include <cstdio>
#include <memory>
#include <regex>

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
    return Fail("cannot write file (disk full?)", path);
  if (std::fclose(file.release()) != 0) return Fail("cannot write file (disk full?)", path);
  return {};
}

Result<NpyArray> ReadNpy(const std::filesystem::path& path) {
  GRASPKIT_TRY(std::string bytes, ReadFile(path));
  if (bytes.size() < 10 || bytes.compare(0, 6, kMagic, 6) != 0) return Fail("not a .npy file", path);
  const size_t length = static_cast<uint8_t>(bytes[8]) | static_cast<size_t>(static_cast<uint8_t>(bytes[9])) << 8;
  if (bytes[6] != 1 || bytes.size() < 10 + length) return Fail("not a version 1.0 .npy file", path);
  const std::string dict = bytes.substr(10, length);
  static const std::regex kDict(R"(\{'descr': '\|u1', 'fortran_order': False, 'shape': \(([0-9, ]*)\), \}\s*)");
  std::smatch match;
  if (!std::regex_match(dict, match, kDict)) return Fail("not a C-order uint8 array: " + dict, path, "header");
  NpyArray array;
  const std::string dims = match[1];
  for (size_t pos = 0; pos < dims.size();) {
    const size_t end = dims.find(',', pos);
    const std::string item = dims.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (item.find_first_not_of(' ') != std::string::npos) array.shape.push_back(std::stoll(item));
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  const size_t n = static_cast<size_t>(Elements(array.shape));
  if (bytes.size() != 10 + length + n)
    return Fail(fmt::format("holds {} bytes of data, its shape needs {}", bytes.size() - 10 - length, n), path);
  array.offset = 10 + length;  // the elements stay where the file put them: no copy of a 50 MB shard
  array.bytes = std::move(bytes);
  return array;
}

}  // namespace graspkit::augment
