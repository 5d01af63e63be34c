// SPDX-License-Identifier: MIT
#include "tests/kit/test_kit.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/wait.h>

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

}  // namespace graspkit::testing
