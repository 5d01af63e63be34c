// SPDX-License-Identifier: MIT
#include "annotate/image_header.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <sys/stat.h>

namespace graspkit::annotate {
namespace {

// 64-bit hash of a byte run, eight bytes at a time (a multiply-xorshift mix; only for
// telling files apart in one process, never stored).
uint64_t HashBytes(const uint8_t* data, size_t n) {
  uint64_t h = 0x9E3779B97F4A7C15ull ^ n;
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    uint64_t w;
    std::memcpy(&w, data + i, 8);
    h = (h ^ w) * 0xFF51AFD7ED558CCDull;
    h ^= h >> 32;
  }
  for (; i < n; ++i) h = (h ^ data[i]) * 0x100000001B3ull;
  return h ^ (h >> 29);
}

// Random access to the first bytes of an image: a string, or a file read through one
// small window so that seeking past large JPEG segments costs no extra reads.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Copies n bytes at offset into out; false when the file ends first.
  virtual bool Read(uint64_t offset, size_t n, uint8_t* out) = 0;
};

class StringSource : public ByteSource {
 public:
  explicit StringSource(const std::string& bytes) : bytes_(bytes) {}
  bool Read(uint64_t offset, size_t n, uint8_t* out) override {
    if (offset + n > bytes_.size()) return false;
    std::memcpy(out, bytes_.data() + offset, n);
    return true;
  }

 private:
  const std::string& bytes_;
};

class FileSource : public ByteSource {
 public:
  static constexpr size_t kWindow = 4 * 1024;  // holds the SOF of most JPEGs
  explicit FileSource(std::FILE* file) : file_(file) {}

  bool Read(uint64_t offset, size_t n, uint8_t* out) override {
    if (!filled_ || offset < start_ || offset + n > start_ + window_.size()) {
      if (std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0) return false;
      window_.resize(std::max(kWindow, n));
      window_.resize(std::fread(window_.data(), 1, window_.size(), file_));
      start_ = offset;
      if (!filled_ && offset == 0)
        prefix_hash_ = HashBytes(window_.data(), std::min(window_.size(), ImageHeader::kPrefixBytes));
      filled_ = true;
      if (n > window_.size()) return false;
    }
    std::memcpy(out, window_.data() + (offset - start_), n);
    return true;
  }

  uint64_t prefix_hash() const { return prefix_hash_; }

 private:
  std::FILE* file_;
  uint64_t start_ = 0;
  bool filled_ = false;
  uint64_t prefix_hash_ = 0;
  std::vector<uint8_t> window_;
};

uint32_t Be16(const uint8_t* p) { return (uint32_t{p[0]} << 8) | p[1]; }
uint32_t Be32(const uint8_t* p) { return (Be16(p) << 16) | Be16(p + 2); }
uint32_t Le16(const uint8_t* p) { return (uint32_t{p[1]} << 8) | p[0]; }
uint32_t Le32(const uint8_t* p) { return (Le16(p + 2) << 16) | Le16(p); }

// The EXIF orientation tag (0x0112) of IFD0 in an APP1 payload; 1 when absent or odd.
int ExifOrientation(const std::vector<uint8_t>& app1) {
  static const uint8_t kExif[6] = {'E', 'x', 'i', 'f', 0, 0};
  if (app1.size() < 14 || std::memcmp(app1.data(), kExif, 6) != 0) return 1;
  const uint8_t* tiff = app1.data() + 6;
  const size_t size = app1.size() - 6;
  const bool little = tiff[0] == 'I' && tiff[1] == 'I';
  if (!little && !(tiff[0] == 'M' && tiff[1] == 'M')) return 1;
  auto u16 = [&](size_t at) { return little ? Le16(tiff + at) : Be16(tiff + at); };
  auto u32 = [&](size_t at) { return little ? Le32(tiff + at) : Be32(tiff + at); };
  if (u16(2) != 42) return 1;
  const size_t ifd = u32(4);
  if (ifd + 2 > size) return 1;
  const size_t entries = u16(ifd);
  for (size_t i = 0; i < entries; ++i) {
    const size_t at = ifd + 2 + 12 * i;
    if (at + 12 > size) return 1;
    if (u16(at) == 0x0112 && u16(at + 2) == 3) {
      const int value = static_cast<int>(u16(at + 8));
      return value >= 1 && value <= 8 ? value : 1;
    }
  }
  return 1;
}

bool IsStartOfFrame(uint8_t marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

Result<ImageHeader> ParseJpeg(ByteSource& src, const std::string& path) {
  ImageHeader header;
  header.type = ImageType::kJpeg;
  uint64_t pos = 2;
  uint8_t b[8];
  for (;;) {
    if (!src.Read(pos, 2, b)) return Fail("truncated JPEG: no frame header before the end", path);
    if (b[0] != 0xFF) return Fail("corrupt JPEG: expected a marker at byte " + std::to_string(pos), path);
    uint8_t marker = b[1];
    if (marker == 0xFF) {  // fill byte
      ++pos;
      continue;
    }
    pos += 2;
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) continue;  // no length field
    if (marker == 0xD9 || marker == 0xDA)
      return Fail("corrupt JPEG: image data starts before any frame header", path);
    if (!src.Read(pos, 2, b)) return Fail("truncated JPEG: segment length missing", path);
    const uint32_t length = Be16(b);
    if (length < 2) return Fail("corrupt JPEG: segment length below 2 at byte " + std::to_string(pos), path);
    if (IsStartOfFrame(marker)) {
      if (length < 8 || !src.Read(pos + 2, 6, b)) return Fail("truncated JPEG: frame header cut short", path);
      header.height = static_cast<int>(Be16(b + 1));
      header.width = static_cast<int>(Be16(b + 3));
      header.channels = b[5];
      if (header.width == 0 || header.height == 0)
        return Fail("corrupt JPEG: frame header gives size " + std::to_string(header.width) + "x" +
                        std::to_string(header.height), path);
      return header;
    }
    if (marker == 0xE1 && header.exif_orientation == 1) {
      std::vector<uint8_t> payload(length - 2);
      if (!src.Read(pos + 2, payload.size(), payload.data())) return Fail("truncated JPEG: APP1 segment cut short", path);
      header.exif_orientation = ExifOrientation(payload);
    }
    pos += length;
  }
}

Result<ImageHeader> ParsePng(ByteSource& src, const std::string& path) {
  uint8_t b[26];
  if (!src.Read(0, sizeof b, b)) return Fail("truncated PNG: header cut short", path);
  if (std::memcmp(b + 12, "IHDR", 4) != 0) return Fail("corrupt PNG: first chunk is not IHDR", path);
  ImageHeader header;
  header.type = ImageType::kPng;
  header.width = static_cast<int>(Be32(b + 16));
  header.height = static_cast<int>(Be32(b + 20));
  switch (b[25]) {  // colour type; palette images decode to 3 channels
    case 0: header.channels = 1; break;
    case 2: case 3: header.channels = 3; break;
    case 4: header.channels = 2; break;
    case 6: header.channels = 4; break;
    default: return Fail("corrupt PNG: colour type " + std::to_string(b[25]), path);
  }
  if (header.width <= 0 || header.height <= 0)
    return Fail("corrupt PNG: IHDR gives size " + std::to_string(header.width) + "x" + std::to_string(header.height), path);
  return header;
}

Result<ImageHeader> ParseBmp(ByteSource& src, const std::string& path) {
  uint8_t b[30];
  if (!src.Read(0, sizeof b, b)) return Fail("truncated BMP: header cut short", path);
  ImageHeader header;
  header.type = ImageType::kBmp;
  header.width = static_cast<int32_t>(Le32(b + 18));
  const int32_t height = static_cast<int32_t>(Le32(b + 22));  // negative = stored top-down
  header.height = height < 0 ? -height : height;
  header.channels = Le16(b + 28) == 32 ? 4 : 3;
  if (header.width <= 0 || header.height == 0)
    return Fail("corrupt BMP: header gives size " + std::to_string(header.width) + "x" + std::to_string(height), path);
  return header;
}

Result<ImageHeader> Parse(ByteSource& src, const std::string& path) {
  uint8_t magic[8];
  if (!src.Read(0, 2, magic)) return Fail("not an image: file shorter than 2 bytes", path);
  if (magic[0] == 0xFF && magic[1] == 0xD8) return ParseJpeg(src, path);
  if (magic[0] == 'B' && magic[1] == 'M') return ParseBmp(src, path);
  static const uint8_t kPng[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (src.Read(0, 8, magic) && std::memcmp(magic, kPng, 8) == 0) return ParsePng(src, path);
  return Fail("unknown image type (not JPEG, PNG or BMP)", path);
}

}  // namespace

Result<ImageHeader> ParseImageHeader(const std::string& bytes, const std::string& path) {
  StringSource src(bytes);
  Result<ImageHeader> header = Parse(src, path);
  if (header) {
    header->file_bytes = static_cast<int64_t>(bytes.size());
    header->prefix_hash = HashBytes(reinterpret_cast<const uint8_t*>(bytes.data()),
                                    std::min(bytes.size(), ImageHeader::kPrefixBytes));
  }
  return header;
}

Result<ImageHeader> ReadImageHeader(const std::filesystem::path& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return Fail("cannot open image: " + std::string(std::strerror(errno)), path);
  FileSource src(file.get());
  Result<ImageHeader> header = Parse(src, path.string());
  struct stat info;
  if (header && fstat(fileno(file.get()), &info) == 0) header->file_bytes = static_cast<int64_t>(info.st_size);
  if (header) header->prefix_hash = src.prefix_hash();
  return header;
}

const char* ImageTypeName(ImageType type) {
  switch (type) {
    case ImageType::kJpeg: return "jpeg";
    case ImageType::kPng: return "png";
    case ImageType::kBmp: return "bmp";
  }
  return "unknown";
}

}  // namespace graspkit::annotate
