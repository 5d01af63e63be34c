// SPDX-License-Identifier: MIT
#include "formats/tar.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <optional>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

namespace graspkit::formats::tar {
namespace {

constexpr size_t kNameBytes = 100;
constexpr uint64_t kMaxOctalSize = 077777777777ull;  // 11 octal digits: 8 GiB - 1
constexpr const char* kPaxName = "././@PaxHeader";

uint64_t Padded(uint64_t size) { return (size + kBlockBytes - 1) / kBlockBytes * kBlockBytes; }

bool IsPlainAscii(const std::string& name) {
  return std::all_of(name.begin(), name.end(), [](char c) { return c >= 0x20 && c < 0x7f; });
}

bool NeedsPax(const std::string& name, uint64_t size) {
  return name.size() > kNameBytes || !IsPlainAscii(name) || size > kMaxOctalSize;
}

// One pax record: "<length> <key>=<value>\n", the length counting itself.
std::string PaxRecord(const std::string& key, const std::string& value) {
  const size_t body = 1 + key.size() + 1 + value.size() + 1;  // " key=value\n"
  size_t length = body + 1;
  while (std::to_string(length).size() + body != length) length = std::to_string(length).size() + body;
  return std::to_string(length) + " " + key + "=" + value + "\n";
}

std::string PaxRecords(const std::string& name, uint64_t size) {
  std::string records;
  if (name.size() > kNameBytes || !IsPlainAscii(name)) records += PaxRecord("path", name);
  if (size > kMaxOctalSize) records += PaxRecord("size", std::to_string(size));
  return records;
}

void Octal(char* field, size_t width, uint64_t value) {
  // width - 1 digits and a NUL, as GNU tar and Python write them.
  const std::string digits = fmt::format("{:0{}o}", value, width - 1);
  std::memcpy(field, digits.data(), width - 1);
  field[width - 1] = '\0';
}

std::array<char, kBlockBytes> MakeHeader(const std::string& name, uint64_t size, char type) {
  std::array<char, kBlockBytes> h{};
  // ustar readers that know no pax see an ASCII name cut to the field.
  std::string shown = name.substr(0, kNameBytes);
  for (char& c : shown)
    if (c < 0x20 || c >= 0x7f) c = '_';
  std::memcpy(h.data(), shown.data(), shown.size());
  Octal(h.data() + 100, 8, 0644);
  Octal(h.data() + 108, 8, 0);
  Octal(h.data() + 116, 8, 0);
  Octal(h.data() + 124, 12, std::min(size, kMaxOctalSize));
  Octal(h.data() + 136, 12, 0);
  h[156] = type;
  std::memcpy(h.data() + 257, "ustar\0" "00", 8);
  Octal(h.data() + 329, 8, 0);
  Octal(h.data() + 337, 8, 0);
  std::memset(h.data() + 148, ' ', 8);
  unsigned sum = 0;
  for (char c : h) sum += static_cast<unsigned char>(c);
  const std::string chksum = fmt::format("{:06o}", sum);
  std::memcpy(h.data() + 148, chksum.data(), 6);
  h[154] = '\0';
  h[155] = ' ';
  return h;
}

}  // namespace

uint64_t MemberBytes(const std::string& name, uint64_t size) {
  uint64_t bytes = kBlockBytes + Padded(size);
  if (NeedsPax(name, size)) bytes += kBlockBytes + Padded(PaxRecords(name, size).size());
  return bytes;
}

void Writer::FileCloser::operator()(std::FILE* f) const {
  if (f) std::fclose(f);
}

Writer::~Writer() = default;

Result<Writer> Writer::Create(const std::filesystem::path& file) {
  Writer w;
  w.path_ = file;
  w.file_.reset(std::fopen(file.c_str(), "wb"));
  if (!w.file_) return Fail(std::string("cannot create the archive: ") + std::strerror(errno), file);
  std::setvbuf(w.file_.get(), nullptr, _IOFBF, 1 << 20);
  return w;
}

Status Writer::Put(const char* data, size_t n) {
  if (n && std::fwrite(data, 1, n, file_.get()) != n)
    return Fail(std::string("cannot write the archive: ") + std::strerror(errno), path_);
  bytes_ += n;
  return {};
}

Status Writer::Pad(uint64_t size) {
  static const std::array<char, kBlockBytes> kZeros{};
  return Put(kZeros.data(), static_cast<size_t>(Padded(size) - size));
}

Status Writer::Header(const std::string& name, uint64_t size) {
  GRASPKIT_CHECK(!name.empty() && name.find('\0') == std::string::npos, "tar member name '" + name + "'");
  if (NeedsPax(name, size)) {
    const std::string records = PaxRecords(name, size);
    GRASPKIT_RETURN_IF_ERROR(Put(MakeHeader(kPaxName, records.size(), 'x').data(), kBlockBytes));
    GRASPKIT_RETURN_IF_ERROR(Put(records.data(), records.size()));
    GRASPKIT_RETURN_IF_ERROR(Pad(records.size()));
  }
  return Put(MakeHeader(name, size, '0').data(), kBlockBytes);
}

Status Writer::Add(const std::string& name, std::string_view data) {
  GRASPKIT_RETURN_IF_ERROR(Header(name, data.size()));
  GRASPKIT_RETURN_IF_ERROR(Put(data.data(), data.size()));
  return Pad(data.size());
}

Status Writer::AddFile(const std::string& name, const std::filesystem::path& source) {
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(source, ec);
  if (ec) return Fail("cannot read the image: " + ec.message(), source);
  std::unique_ptr<std::FILE, FileCloser> in(std::fopen(source.c_str(), "rb"));
  if (!in) return Fail(std::string("cannot read the image: ") + std::strerror(errno), source);
  GRASPKIT_RETURN_IF_ERROR(Header(name, size));
  std::vector<char> buffer(1 << 20);
  uint64_t copied = 0;
  while (copied < size) {
    const size_t n = std::fread(buffer.data(), 1, static_cast<size_t>(std::min<uint64_t>(buffer.size(), size - copied)),
                                in.get());
    if (n == 0) return Fail("the file became shorter while it was copied into " + path_.string(), source);
    GRASPKIT_RETURN_IF_ERROR(Put(buffer.data(), n));
    copied += n;
  }
  return Pad(size);
}

Status Writer::Close() {
  static const std::array<char, kEndBytes> kEnd{};
  GRASPKIT_RETURN_IF_ERROR(Put(kEnd.data(), kEnd.size()));
  std::FILE* f = file_.release();
  if (std::fclose(f) != 0) return Fail(std::string("cannot write the archive: ") + std::strerror(errno), path_);
  return {};
}

namespace {

std::string Field(const char* h, size_t offset, size_t width) {
  const char* begin = h + offset;
  return std::string(begin, std::find(begin, begin + width, '\0'));
}

// An octal number field (leading spaces, then digits, then NUL or spaces), or GNU's
// base-256 (first byte 0x80).
std::optional<uint64_t> Number(const char* h, size_t offset, size_t width) {
  const auto* f = reinterpret_cast<const unsigned char*>(h + offset);
  if (f[0] == 0x80) {
    uint64_t value = 0;
    for (size_t i = 1; i < width; ++i) {
      if (value >> 56) return std::nullopt;
      value = value << 8 | f[i];
    }
    return value;
  }
  size_t i = 0;
  while (i < width && f[i] == ' ') ++i;
  uint64_t value = 0;
  bool digits = false;
  for (; i < width && f[i] >= '0' && f[i] <= '7'; ++i) {
    if (value >> 60) return std::nullopt;
    value = value * 8 + (f[i] - '0');
    digits = true;
  }
  for (; i < width; ++i)
    if (f[i] != ' ' && f[i] != '\0') return std::nullopt;
  if (!digits) return std::nullopt;
  return value;
}

std::string Shown(const char* h, size_t offset, size_t width) {
  return Printable(std::string(h + offset, width).substr(0, Field(h, offset, width).size()));
}

// The pax records that matter here; others are ignored.
Status ParsePax(const std::string& records, std::optional<std::string>& path, std::optional<uint64_t>& size,
                const std::string& archive, const std::string& where) {
  size_t pos = 0;
  while (pos < records.size()) {
    if (records[pos] == '\0') break;  // some writers pad with NULs
    const size_t space = records.find(' ', pos);
    uint64_t length = 0;
    bool ok = space != std::string::npos && space > pos && space - pos <= 20;
    for (size_t i = pos; ok && i < space; ++i) {
      if (records[i] < '0' || records[i] > '9') ok = false;
      else length = length * 10 + static_cast<uint64_t>(records[i] - '0');
    }
    if (!ok || length <= space - pos + 1 || length > records.size() - pos || records[pos + length - 1] != '\n')
      return Fail("a pax extended header record is malformed", archive, where);
    const std::string record = records.substr(space + 1, pos + length - 1 - (space + 1));
    const size_t eq = record.find('=');
    if (eq == std::string::npos) return Fail("a pax extended header record has no '='", archive, where);
    const std::string key = record.substr(0, eq), value = record.substr(eq + 1);
    if (key == "path") {
      path = value;
    } else if (key == "size") {
      uint64_t n = 0;
      bool digits = !value.empty() && value.size() <= 19;
      for (char c : value) {
        if (c < '0' || c > '9') digits = false;
        else n = n * 10 + static_cast<uint64_t>(c - '0');
      }
      if (!digits) return Fail("pax size record '" + Printable(value) + "' is not a number", archive, where);
      size = n;
    }
    pos += length;
  }
  return {};
}

}  // namespace

Result<std::vector<Member>> ListMembers(uint64_t total, const ReadAt& read, const std::string& archive) {
  std::vector<Member> members;
  std::optional<std::string> next_path;
  std::optional<uint64_t> next_size;
  uint64_t next_header = 0;  // where the pending extended header began
  bool pending = false;
  std::array<char, kBlockBytes> h{};
  uint64_t offset = 0;
  while (true) {
    const std::string where = fmt::format("byte {}", offset);
    if (offset + kBlockBytes > total) {
      if (offset == total && offset != 0 && !pending)
        return Fail(fmt::format("the archive ends after {} bytes without its end-of-archive blocks (truncated?)", total),
                    archive);
      return Fail(fmt::format("the archive is truncated: a header needs {} bytes, the file ends after {}",
                              kBlockBytes, total - std::min(total, offset)),
                  archive, where);
    }
    GRASPKIT_RETURN_IF_ERROR(read(offset, kBlockBytes, h.data()));
    if (std::all_of(h.begin(), h.end(), [](char c) { return c == 0; })) {
      if (pending) return Fail("an extended header is not followed by a member", archive, where);
      break;  // end of archive
    }
    const std::optional<uint64_t> stored_sum = Number(h.data(), 148, 8);
    unsigned sum = 0;
    int signed_sum = 0;
    for (size_t i = 0; i < kBlockBytes; ++i) {
      const char c = i >= 148 && i < 156 ? ' ' : h[i];
      sum += static_cast<unsigned char>(c);
      signed_sum += static_cast<signed char>(c);
    }
    const std::string name_field = Shown(h.data(), 0, kNameBytes);
    if (!stored_sum || (*stored_sum != sum && static_cast<int64_t>(*stored_sum) != signed_sum))
      return Fail(fmt::format("not a tar header (checksum field '{}', the header sums to {:o}; member '{}')",
                              Shown(h.data(), 148, 8), sum, name_field),
                  archive, where);
    const std::optional<uint64_t> size_field = Number(h.data(), 124, 12);
    if (!size_field)
      return Fail(fmt::format("member '{}': the size field '{}' is not an octal number", name_field,
                              Shown(h.data(), 124, 12)),
                  archive, where);
    const char type = h[156];
    const bool ustar = std::memcmp(h.data() + 257, "ustar", 5) == 0;
    const bool posix = ustar && h[262] == '\0';
    std::string name = Field(h.data(), 0, kNameBytes);
    if (posix) {
      const std::string prefix = Field(h.data(), 345, 155);
      if (!prefix.empty()) name = prefix + "/" + name;
    }
    uint64_t size = *size_field;
    if ((type == '0' || type == '\0' || type == '7') && next_size) size = *next_size;
    const uint64_t data = offset + kBlockBytes;
    if (size > total - std::min(total, data))
      return Fail(fmt::format("the archive is truncated: member '{}' needs {} bytes, the file ends {} bytes after its "
                              "header",
                              Printable(next_path.value_or(name)), size, total - std::min(total, data)),
                  archive, where);
    if (type == 'x' || type == 'L' || type == 'g') {
      if (size > (1u << 20))
        return Fail(fmt::format("an extended header of {} bytes (more than 1 MiB)", size), archive, where);
      std::string body(static_cast<size_t>(size), '\0');
      GRASPKIT_RETURN_IF_ERROR(read(data, body.size(), body.data()));
      if (!pending) next_header = offset;
      if (type == 'x') {
        GRASPKIT_RETURN_IF_ERROR(ParsePax(body, next_path, next_size, archive, where));
        pending = true;
      } else if (type == 'L') {
        next_path = body.substr(0, body.find('\0'));
        pending = true;
      }
    } else {
      if (type == '0' || type == '\0' || type == '7') {
        Member m;
        m.name = next_path.value_or(name);
        m.header_offset = pending ? next_header : offset;
        m.offset = data;
        m.size = size;
        members.push_back(std::move(m));
      }
      // Directories, links, devices: nothing to read.
      next_path.reset();
      next_size.reset();
      pending = false;
    }
    offset = data + Padded(size);
  }
  return members;
}

Result<std::vector<Member>> ListMembers(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Fail(std::string("cannot open the archive: ") + std::strerror(errno), file);
  const off_t end = ::lseek(fd, 0, SEEK_END);
  const ReadAt read = [&](uint64_t offset, size_t n, char* out) -> Status {
    size_t done = 0;
    while (done < n) {
      const ssize_t got = ::pread(fd, out + done, n - done, static_cast<off_t>(offset + done));
      if (got <= 0) return Fail("cannot read the archive", file, fmt::format("byte {}", offset + done));
      done += static_cast<size_t>(got);
    }
    return {};
  };
  Result<std::vector<Member>> members = end < 0 ? Fail("cannot read the archive", file)
                                                : ListMembers(static_cast<uint64_t>(end), read, file.string());
  ::close(fd);
  return members;
}

Result<std::vector<Member>> ListMembers(std::string_view archive, const std::string& name) {
  return ListMembers(
      archive.size(),
      [&](uint64_t offset, size_t n, char* out) -> Status {
        if (offset + n > archive.size()) return Fail("read past the end", name);
        std::memcpy(out, archive.data() + offset, n);
        return {};
      },
      name);
}

Result<std::string> ReadMember(const std::filesystem::path& file, const Member& member) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Fail(std::string("cannot open the archive: ") + std::strerror(errno), file);
  std::string data(static_cast<size_t>(member.size), '\0');
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t got = ::pread(fd, data.data() + done, data.size() - done, static_cast<off_t>(member.offset + done));
    if (got <= 0) {
      ::close(fd);
      return Fail("cannot read member '" + Printable(member.name) + "' (the archive changed or is truncated)", file,
                  fmt::format("byte {}", member.header_offset));
    }
    done += static_cast<size_t>(got);
  }
  ::close(fd);
  return data;
}

}  // namespace graspkit::formats::tar
