// SPDX-License-Identifier: MIT
#include "formats/layout_support.h"

#include <fstream>
#include <system_error>

#include "formats/read_support.h"

namespace graspkit::formats {

bool IsDir(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec);
}

std::string ReadHead(const std::filesystem::path& file, size_t bytes) {
  std::ifstream in(file, std::ios::binary);
  std::string head(bytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  const size_t read = static_cast<size_t>(in.gcount());
  head.resize(read);
  if (read == bytes)
    if (const size_t last = head.rfind('\n'); last != std::string::npos) head.resize(last);
  return head;
}

Status MakeFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Fail("cannot create folder: " + ec.message(), dir);
  return {};
}

Result<bool> KeepOrSkip(const Status& status, bool lenient, Report& report) {
  if (status) return true;
  if (!lenient) return tl::unexpected(status.error());
  NoteSkipped(status.error(), report);
  return false;
}

}  // namespace graspkit::formats
