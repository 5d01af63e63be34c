// SPDX-License-Identifier: MIT
#include "tests/kit/test_kit.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <chrono>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace graspkit::testing {

TempDir::TempDir() {
  std::random_device rd;
  for (;;) {
    path_ = fs::temp_directory_path() / ("graspkit-test-" + std::to_string(rd()));
    if (fs::create_directory(path_)) break;
  }
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path SourceDir() { return fs::path(GRASPKIT_SOURCE_DIR); }

fs::path SharedDataDir() {
  const fs::path dir = SourceDir().parent_path() / "shared" / "data";
  std::error_code ec;
  return fs::is_directory(dir, ec) ? dir : fs::path();
}

static std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteText(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
}

CommandResult RunGraspkit(const std::vector<std::string>& args) {
  TempDir tmp;
  std::string command = ShellQuote(GRASPKIT_BINARY);
  for (const std::string& a : args) command += " " + ShellQuote(a);
  command += " >" + ShellQuote((tmp / "out").string()) + " 2>" + ShellQuote((tmp / "err").string()) + " </dev/null";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = ReadText(tmp / "out");
  result.err = ReadText(tmp / "err");
  return result;
}

FaultResult RunGraspkitWithFault(const std::vector<std::string>& args, const FaultOptions& options) {
  TempDir tmp;
  const std::string err_path = (tmp / "err").string();
  std::vector<std::string> argv_strings = {GRASPKIT_BINARY};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(err, 2);
    if (!options.working_dir.empty() && ::chdir(options.working_dir.c_str()) != 0) ::_exit(126);
    if (options.file_size_limit >= 0) {
      const rlimit limit{static_cast<rlim_t>(options.file_size_limit), static_cast<rlim_t>(options.file_size_limit)};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  FaultResult result;
  int status = 0;
  if (options.kill_after_s >= 0) {
    const auto deadline = start + std::chrono::duration<double>(options.kill_after_s);
    for (;;) {
      if (::waitpid(pid, &status, WNOHANG) == pid) break;
      if (std::chrono::steady_clock::now() >= deadline) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  } else {
    ::waitpid(pid, &status, 0);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = ReadText(err_path);
  return result;
}

std::map<std::string, std::string> TreeOf(const fs::path& root) {
  std::map<std::string, std::string> tree;
  std::error_code ec;
  if (fs::is_regular_file(root, ec)) {
    tree[""] = ReadText(root);
    return tree;
  }
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file() || it->is_symlink())
      tree[fs::relative(it->path(), root).string()] = it->is_symlink() ? "-> " + fs::read_symlink(it->path()).string()
                                                                       : ReadText(it->path());
  return tree;
}

}  // namespace graspkit::testing
