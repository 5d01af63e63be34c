// SPDX-License-Identifier: MIT
// POSIX tar archives, as webdataset shards are (formats/webdataset.h). Private to formats/.
//
// Writing: one ustar header per member (regular files only), and a pax extended header
// ("././@PaxHeader", typeflag 'x') before it only where ustar cannot hold the member: a
// name over 100 bytes or not plain ASCII (its "path" record), a size of 8 GiB or more
// (its "size" record). Every header is the same whatever the machine or the run: mode
// 0644, uid and gid 0, no user or group name, mtime 0; the archive ends with two zero
// blocks.
//
// Reading: ustar, GNU and v7 headers; pax "path" and "size" records and GNU long names
// ('L') apply to the next member; directories, links and pax global headers are skipped.
// Sizes in octal or GNU base-256. A bad checksum, a size that is not a number, a member
// running past the end of the file or an archive without its end blocks fails naming the
// archive and the header's byte offset.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace graspkit::formats::tar {

inline constexpr uint64_t kBlockBytes = 512;
inline constexpr uint64_t kEndBytes = 2 * kBlockBytes;  // the end-of-archive marker

// The bytes a member of `name` holding `size` bytes takes in an archive Writer writes:
// its headers, its data and the padding to the next block.
uint64_t MemberBytes(const std::string& name, uint64_t size);

class Writer {
 public:
  // Creates (replaces) `file`.
  static Result<Writer> Create(const std::filesystem::path& file);
  Writer(Writer&&) noexcept = default;
  Writer& operator=(Writer&&) noexcept = default;
  ~Writer();

  // Appends a member. `name` must be non-empty and hold no NUL.
  Status Add(const std::string& name, std::string_view data);
  // Appends the contents of `source` as member `name`, without holding it in memory.
  Status AddFile(const std::string& name, const std::filesystem::path& source);
  // Writes the end marker and closes the file.
  Status Close();
  // Bytes written so far.
  uint64_t bytes() const { return bytes_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const;
  };
  Writer() = default;
  Status Header(const std::string& name, uint64_t size);
  Status Put(const char* data, size_t n);
  Status Pad(uint64_t size);

  std::filesystem::path path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  uint64_t bytes_ = 0;
};

struct Member {
  std::string name;           // as stored (pax path / GNU long name applied)
  uint64_t header_offset = 0;  // byte offset of its (first) header, for messages
  uint64_t offset = 0;         // byte offset of its data
  uint64_t size = 0;
};

// Reads `n` bytes at `offset` of an archive into `out`; fails when they are not there.
using ReadAt = std::function<Status(uint64_t offset, size_t n, char* out)>;

// The regular-file members of an archive of `size` bytes read through `read`, in order.
// `name` names the archive in errors.
Result<std::vector<Member>> ListMembers(uint64_t size, const ReadAt& read, const std::string& name);
// The same for a file, and for bytes in memory.
Result<std::vector<Member>> ListMembers(const std::filesystem::path& file);
Result<std::vector<Member>> ListMembers(std::string_view archive, const std::string& name);

// The data of `member` of `file` (opened for this call: thread-safe).
Result<std::string> ReadMember(const std::filesystem::path& file, const Member& member);

}  // namespace graspkit::formats::tar
