// SPDX-License-Identifier: MIT
#include "core/files.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include <dirent.h>
#include <signal.h>
#include <stdio.h>  // renameat2
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace graspkit {

// POSIX calls, not streams: one open, fstat and read for the thousands of small label
// files a dataset has.
Result<std::string> ReadFile(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) return Fail("file not found", path);
    return Fail(std::string("cannot open file: ") + std::strerror(errno), path);
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    return Fail(S_ISDIR(info.st_mode) ? "cannot read file: it is a folder" : "cannot read file", path);
  }
  std::string bytes(static_cast<size_t>(info.st_size), '\0');
  size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      return Fail(std::string("cannot read file: ") + std::strerror(error), path);
    }
    if (n == 0) break;  // shrank while being read
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  bytes.resize(got);
  return bytes;
}

namespace {

// write(2) until every byte is out.
bool WriteAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// Writes `count` byte runs to `path`. POSIX calls, not streams: writers make thousands of
// small files, and the folders are created only when the first open says they are missing.
Status WriteRuns(const fs::path& path, const std::string_view* runs, size_t count) {
  constexpr int kFlags = O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC;
  int fd = ::open(path.c_str(), kFlags, 0666);
  if (fd < 0 && errno == ENOENT && path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    fd = ::open(path.c_str(), kFlags, 0666);
  }
  if (fd < 0) return Fail(std::string("cannot create file: ") + std::strerror(errno), path);
  bool written = true;
  for (size_t i = 0; i < count && written; ++i) written = WriteAll(fd, runs[i].data(), runs[i].size());
  const int error = errno;
  if (::close(fd) != 0 || !written) return Fail(std::string("cannot write file: ") + std::strerror(written ? errno : error), path);
  return {};
}

}  // namespace

Status WriteFile(const fs::path& path, const std::string& bytes) {
  const std::string_view run(bytes);
  return WriteRuns(path, &run, 1);
}

Status WriteFileParts(const fs::path& path, const std::vector<std::string>& parts) {
  const std::vector<std::string_view> runs(parts.begin(), parts.end());
  return WriteRuns(path, runs.data(), runs.size());
}

std::string LowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string PortableStem(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (name == "." || name == "..") return name;
  const size_t dot = name.rfind('.');
  if (dot != std::string::npos && dot > 0) name.resize(dot);
  return name;
}

std::string UnsafeFileNameReason(const std::string& name) {
  if (name.empty()) return "it is empty";
  if (name == "." || name == "..") return "it is '" + name + "'";
  for (const char ch : name) {
    if (ch == '/' || ch == '\\') return std::string("it contains '") + ch + "'";
    if (ch == '\0') return "it contains a NUL byte";
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) return "it contains a control character";
  }
  return "";
}

std::string FoldCase(std::string name) {
  for (char& ch : name)
    if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
  return name;
}

namespace {

// Whether `name` ends in one of `extensions` (lower case, with the dot), compared without
// case and without building a string.
bool HasExtension(std::string_view name, const std::vector<std::string>& extensions) {
  if (extensions.empty()) return true;
  const size_t dot = name.rfind('.');
  if (name == ".." || dot == std::string_view::npos || dot == 0) return false;
  const std::string_view ext = name.substr(dot);
  return std::any_of(extensions.begin(), extensions.end(), [&](const std::string& wanted) {
    return wanted.size() == ext.size() && std::equal(ext.begin(), ext.end(), wanted.begin(), [](char a, char b) {
             return std::tolower(static_cast<unsigned char>(a)) == b;
           });
  });
}

// What a listed entry is. Links are followed to files but not to folders, as
// std::filesystem's directory iterators do.
enum class EntryKind { kFile, kFolder, kOther };
EntryKind KindOf(DIR* listing, const dirent& entry) {
  if (entry.d_type == DT_REG) return EntryKind::kFile;
  if (entry.d_type == DT_DIR) return EntryKind::kFolder;
  if (entry.d_type != DT_LNK && entry.d_type != DT_UNKNOWN) return EntryKind::kOther;
  struct stat info {};
  if (::fstatat(::dirfd(listing), entry.d_name, &info, AT_SYMLINK_NOFOLLOW) != 0) return EntryKind::kOther;
  if (S_ISREG(info.st_mode)) return EntryKind::kFile;
  if (S_ISDIR(info.st_mode)) return EntryKind::kFolder;
  if (S_ISLNK(info.st_mode) && ::fstatat(::dirfd(listing), entry.d_name, &info, 0) == 0 && S_ISREG(info.st_mode))
    return EntryKind::kFile;
  return EntryKind::kOther;
}

// Calls visit(entry) for every entry of an open folder but "." and ".." until it returns
// false; the error number when reading the folder failed, else 0. readdir, not
// directory_iterator, which builds a path and an entry for every name (20,000 names of a
// VOC tree: 31 ms where readdir takes 9).
template <typename Visit>
int ForEachEntry(DIR* listing, Visit visit) {
  for (;;) {
    errno = 0;  // readdir's end and its failure both return null; only errno tells them apart
    const dirent* entry = ::readdir(listing);
    if (!entry) return errno;
    const std::string_view name(entry->d_name);
    if (name == "." || name == "..") continue;
    if (!visit(*entry)) return 0;
  }
}

// `dir`'s text ending in '/', to which names are appended.
std::string FolderPrefix(const fs::path& dir) {
  std::string folder = dir.native();
  if (folder.empty() || folder.back() != '/') folder += '/';
  return folder;
}

Result<DIR*> OpenFolder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Fail("not a folder", dir);
  DIR* listing = ::opendir(dir.c_str());
  if (!listing) return Fail(std::string("cannot list folder: ") + std::strerror(errno), dir);
  return listing;
}

// WalkFiles below the open `listing` of `folder` (its text, ending in '/'), which it
// closes; false when `visit` stopped the walk. Unreadable subfolders are skipped.
bool WalkFolder(DIR* listing, std::string& folder,
                const std::function<bool(const std::string&, std::string_view)>& visit) {
  const size_t length = folder.size();
  bool going = true;
  ForEachEntry(listing, [&](const dirent& entry) {
    const EntryKind kind = KindOf(listing, entry);
    if (kind == EntryKind::kFile) {
      going = visit(folder, entry.d_name);
    } else if (kind == EntryKind::kFolder) {
      folder += entry.d_name;
      folder += '/';
      if (DIR* sub = ::opendir(folder.c_str())) going = WalkFolder(sub, folder, visit);
      folder.resize(length);
    }
    return going;
  });
  ::closedir(listing);
  return going;
}

}  // namespace

Status WalkFiles(const fs::path& dir, const std::function<bool(const std::string& folder, std::string_view name)>& visit) {
  GRASPKIT_TRY(DIR* listing, OpenFolder(dir));
  std::string folder = FolderPrefix(dir);
  WalkFolder(listing, folder, visit);
  return {};
}

Result<std::vector<std::string>> ListNames(const fs::path& dir, const std::vector<std::string>& extensions) {
  GRASPKIT_TRY(DIR* listing, OpenFolder(dir));
  std::vector<std::string> names;
  const int error = ForEachEntry(listing, [&](const dirent& entry) {
    // the name first: the kind may take a stat
    if (HasExtension(entry.d_name, extensions) && KindOf(listing, entry) == EntryKind::kFile)
      names.emplace_back(entry.d_name);
    return true;
  });
  ::closedir(listing);
  if (error != 0) return Fail(std::string("cannot list folder: ") + std::strerror(error), dir);
  // Files of one folder: their names order them as path's part-by-part compare does.
  std::sort(names.begin(), names.end());
  return names;
}

Result<std::vector<fs::path>> ListFiles(const fs::path& dir, const std::vector<std::string>& extensions,
                                        Recurse recurse) {
  std::vector<std::string> found;
  if (recurse == Recurse::kNo) {
    GRASPKIT_TRY(found, ListNames(dir, extensions));
    const std::string folder = FolderPrefix(dir);
    for (std::string& name : found) name.insert(0, folder);
  } else {
    GRASPKIT_RETURN_IF_ERROR(WalkFiles(dir, [&](const std::string& folder, std::string_view name) {
      if (HasExtension(name, extensions)) found.push_back(folder + std::string(name));
      return true;
    }));
    // Path order (part by part): the text's order with '/' below every other character.
    auto rank = [](char c) { return c == '/' ? 0 : static_cast<unsigned char>(c) + 1; };
    std::sort(found.begin(), found.end(), [&](const std::string& a, const std::string& b) {
      return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(),
                                          [&](char x, char y) { return rank(x) < rank(y); });
    });
  }
  std::vector<fs::path> files;
  files.reserve(found.size());
  for (std::string& f : found) files.emplace_back(std::move(f));
  return files;
}

AtomicOutput::AtomicOutput(fs::path target, fs::path staging, Overwrite overwrite)
    : target_(std::move(target)), staging_(std::move(staging)), overwrite_(overwrite) {}

AtomicOutput::AtomicOutput(AtomicOutput&& other) noexcept
    : target_(std::move(other.target_)),
      staging_(std::move(other.staging_)),
      overwrite_(other.overwrite_),
      committed_(other.committed_) {
  other.committed_ = true;  // the moved-from object owns nothing
}

AtomicOutput& AtomicOutput::operator=(AtomicOutput&& other) noexcept {
  if (this != &other) {
    std::error_code ec;
    if (!committed_) fs::remove_all(staging_, ec);
    target_ = std::move(other.target_);
    staging_ = std::move(other.staging_);
    overwrite_ = other.overwrite_;
    committed_ = other.committed_;
    other.committed_ = true;
  }
  return *this;
}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

namespace {

// What a staging path's name starts with: ".<target name>.partial-".
std::string StagingPrefix(const fs::path& target) {
  fs::path name = target.filename();
  if (name.empty() || name == "." || name == "..") name = "output";
  std::string prefix = ".";  // (in steps: GCC 12 warns falsely on "." + string)
  prefix += name.string();
  prefix += ".partial-";
  return prefix;
}

// This machine's name, in staging names: a process number means something only on the
// machine that made it (outputs on a shared file system are written from many).
const std::string& HostName() {
  static const std::string host = [] {
    char buffer[256] = {};
    if (::gethostname(buffer, sizeof buffer - 1) != 0) return std::string("host");
    return std::string(buffer);
  }();
  return host;
}

// Removes the staging paths that killed runs on this machine left beside `target`
// (".<name>.partial-<pid>-<n>@<host>" whose process no longer runs). Live runs' staging,
// and other machines', are left alone.
void RemoveStaleStaging(const fs::path& parent, const fs::path& target) {
  const std::string prefix = StagingPrefix(target);
  const std::string host = "@" + HostName();
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const size_t at = name.find('@', prefix.size());
    if (at == std::string::npos || name.compare(at, host.size(), host) != 0) continue;
    if (name.size() != at + host.size() && name.compare(at + host.size(), std::string::npos, ".old") != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    const bool alive = pid == ::getpid() || (pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM));
    if (alive) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

// rename(2) with RENAME_NOREPLACE or RENAME_EXCHANGE: 0, or the errno. EINVAL means the
// file system cannot do it (then the caller falls back to plain renames).
int RenameAtomically(const fs::path& from, const fs::path& to, unsigned int flags) {
  return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags) == 0 ? 0 : errno;
}


// The target's folder, created, checked writable (refused now, before any work, rather
// than at the first file written), and cleared of killed runs' staging.
Result<fs::path> PrepareParent(const fs::path& target) {
  std::error_code ec;
  fs::path parent = target.parent_path();
  if (parent.empty()) parent = ".";
  fs::create_directories(parent, ec);
  if (ec) return Fail("cannot create folder: " + ec.message(), parent);
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    return Fail(std::string("cannot write in this folder: ") + std::strerror(errno), parent);
  RemoveStaleStaging(parent, target);
  return parent;
}

// ".<name>.partial-<pid>-<tag><n>@<host>" in `parent`: unique within this process, and what
// RemoveStaleStaging recognises.
fs::path FreshStagingPath(const fs::path& parent, const fs::path& target, const std::string& tag) {
  static std::atomic<int> counter{0};
  return parent / fmt::format("{}{}-{}{}@{}", StagingPrefix(target), ::getpid(), tag, counter++, HostName());
}

}  // namespace

Result<fs::path> ScratchPathBeside(const fs::path& target, const std::string& tag) {
  if (target.empty()) return Fail("empty output path");
  GRASPKIT_TRY(const fs::path parent, PrepareParent(target));
  return FreshStagingPath(parent, target, tag);
}

Result<AtomicOutput> AtomicOutput::Create(const fs::path& target, Overwrite overwrite) {
  std::error_code ec;
  if (target.empty()) return Fail("empty output path");
  if (fs::exists(target, ec) && overwrite == Overwrite::kNo)
    return Fail("output exists (use --overwrite to replace it)", target);
  GRASPKIT_TRY(const fs::path parent, PrepareParent(target));
  const fs::path staging = FreshStagingPath(parent, target, "");
  fs::remove_all(staging, ec);
  return AtomicOutput(target, staging, overwrite);
}

Status AtomicOutput::MakeDirectory() const {
  std::error_code ec;
  fs::create_directories(staging_, ec);
  if (ec) return Fail("cannot create folder: " + ec.message(), staging_);
  return {};
}

Status AtomicOutput::Commit() {
  std::error_code ec;
  if (!fs::exists(staging_, ec)) return Fail("nothing was written", target_);
  const bool exists = fs::exists(target_, ec);
  if (exists && overwrite_ == Overwrite::kNo) return Fail("output appeared while writing", target_);
  // One system call each way, so that a kill at any moment leaves the old output or the
  // new one, and of two runs racing for a new target exactly one wins.
  const int error = RenameAtomically(staging_, target_, exists ? RENAME_EXCHANGE : RENAME_NOREPLACE);
  if (error == 0) {
    if (exists) fs::remove_all(staging_, ec);  // now the old output
    committed_ = true;
    return {};
  }
  if (error == EEXIST) return Fail("output appeared while writing", target_);
  if (error == ENOENT && exists) return Fail("output vanished while writing", target_);
  if (error != EINVAL && error != ENOSYS)
    return Fail(std::string("cannot move output into place: ") + std::strerror(error), target_);
  // A file system without renameat2's flags: two renames, the old output moved aside first
  // so that a failure in between never loses both.
  if (exists) {
    const fs::path old = staging_.string() + ".old";
    fs::rename(target_, old, ec);
    if (ec) return Fail("cannot replace output: " + ec.message(), target_);
    fs::rename(staging_, target_, ec);
    if (ec) {
      std::error_code ignored;
      fs::rename(old, target_, ignored);
      return Fail("cannot move output into place: " + ec.message(), target_);
    }
    fs::remove_all(old, ec);
  } else {
    fs::rename(staging_, target_, ec);
    if (ec) return Fail("cannot move output into place: " + ec.message(), target_);
  }
  committed_ = true;
  return {};
}

}  // namespace graspkit
