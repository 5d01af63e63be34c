// SPDX-License-Identifier: MIT
// Faults injected into the real binary (docs/reliability.md): every command that writes
// data killed with SIGKILL early, in the middle and at the end; a file-size limit (disk
// full); unwritable destinations; two processes writing one destination. After each, the
// destination holds the old output, none, or the complete new one, never a part.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "tests/kit/test_kit.h"
#include "tests/reliability/commands.h"

namespace graspkit::testing {
namespace {

// What sits beside `out` that a run left: staging and scratch paths (".<name>.*").
std::vector<std::string> Leftovers(const fs::path& out) {
  std::vector<std::string> found;
  std::string prefix = ".";  // (built in steps: GCC 12 warns falsely on "." + string)
  prefix += out.filename().string();
  prefix += ".";
  for (const auto& entry : fs::directory_iterator(out.parent_path()))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) found.push_back(entry.path().filename().string());
  return found;
}

// The output as a test compares it: the tree, or "" for "absent".
using Tree = std::map<std::string, std::string>;
Tree StateOf(const fs::path& out) { return fs::exists(out) ? TreeOf(out) : Tree{}; }

void MakeOldOutput(const fs::path& out, bool file_output) {
  if (file_output) {
    WriteText(out, "old output\n");
  } else {
    WriteText(out / "old.txt", "old output\n");
  }
}

class KilledMidRun : public ::testing::TestWithParam<WritingCommand> {};

TEST_P(KilledMidRun, LeavesTheOldOutputOrNoneOrTheWholeNewOne) {
  const WritingCommand& command = GetParam();
  TempDir tmp;
  const fs::path reference = tmp / "reference";
  const FaultResult full = RunGraspkitWithFault(command.args(reference.string()), {});
  ASSERT_EQ(full.exit_code, command.exit_code) << full.err;
  const Tree whole = TreeOf(reference);
  ASSERT_FALSE(whole.empty());

  // Kill points over the run's length (the last ones near the final rename), each with and
  // without an old output to replace.
  const std::vector<double> fractions = {0.0, 0.05, 0.15, 0.3, 0.5, 0.7, 0.85, 0.95, 1.0, 1.1};
  int killed = 0;
  for (size_t k = 0; k < fractions.size(); ++k) {
    const bool with_old = k % 2 == 1;
    const fs::path out = tmp / ("out" + std::to_string(k));
    if (with_old) MakeOldOutput(out, command.file_output);
    const Tree old = StateOf(out);
    std::vector<std::string> args = command.args(out.string());
    if (with_old) args.push_back("--overwrite");
    FaultOptions fault;
    fault.kill_after_s = full.seconds * fractions[k];
    const FaultResult run = RunGraspkitWithFault(args, fault);
    killed += run.killed;
    const Tree after = StateOf(out);
    SCOPED_TRACE(command.name + " killed after " + std::to_string(fault.kill_after_s) + " s" +
                 (with_old ? ", replacing an old output" : ""));
    if (run.killed) {
      EXPECT_TRUE(after == old || after == whole) << "a part of an output: " << after.size() << " files";
    } else {
      EXPECT_EQ(run.exit_code, command.exit_code) << run.err;
      EXPECT_TRUE(after == whole);
    }
    // The rerun needs no tricks: without --overwrite when nothing is there, and what the
    // killed run left beside the output is gone afterwards.
    std::vector<std::string> rerun = command.args(out.string());
    if (fs::exists(out)) rerun.push_back("--overwrite");
    const FaultResult again = RunGraspkitWithFault(rerun, {});
    EXPECT_EQ(again.exit_code, command.exit_code) << again.err;
    EXPECT_TRUE(StateOf(out) == whole);
    EXPECT_EQ(Leftovers(out), std::vector<std::string>{});
  }
  // Kills at 0 and 5 % of the run land before its end on every machine.
  EXPECT_GE(killed, 2);
}

std::string NameOf(const ::testing::TestParamInfo<WritingCommand>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Commands, KilledMidRun, ::testing::ValuesIn(WritingCommands()), NameOf);

class DiskFull : public ::testing::TestWithParam<WritingCommand> {};

// RLIMIT_FSIZE makes every write past the limit fail (EFBIG), as a full disk fails it
// (ENOSPC): the message names the file being written, the exit code is 1, nothing is left.
TEST_P(DiskFull, ClearErrorAndNoOutput) {
  const WritingCommand& command = GetParam();
  TempDir tmp;
  const fs::path out = tmp / "out";
  FaultOptions fault;
  fault.file_size_limit = 2000;  // below every output's largest file
  const FaultResult run = RunGraspkitWithFault(command.args(out.string()), fault);
  EXPECT_FALSE(run.killed);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("graspkit: error: " + tmp.path().string()), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(Leftovers(out), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(Commands, DiskFull, ::testing::ValuesIn(WritingCommands()), NameOf);

TEST(UnwritableDestination, RefusedBeforeAnyWork) {
  TempDir tmp;
  const WritingCommand& augment = WritingCommands()[1];
  // /proc takes no new folders, whoever runs the test (root included).
  FaultResult run = RunGraspkitWithFault(augment.args("/proc/graspkit-test/out"), {});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind("graspkit: error: /proc/graspkit-test: cannot create folder: ", 0), 0u) << run.err;
  // A parent that is a file.
  WriteText(tmp / "file", "x");
  run = RunGraspkitWithFault(augment.args((tmp / "file" / "out").string()), {});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("cannot create folder: Not a directory"), std::string::npos) << run.err;
  // A folder without write permission (root may write anywhere: then nothing to check).
  fs::create_directory(tmp / "locked");
  fs::permissions(tmp / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0) {
    run = RunGraspkitWithFault(augment.args((tmp / "locked" / "out").string()), {});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("cannot write in this folder: Permission denied"), std::string::npos) << run.err;
  }
  fs::permissions(tmp / "locked", fs::perms::owner_all);
  // An existing output without --overwrite.
  fs::create_directory(tmp / "exists");
  run = RunGraspkitWithFault(augment.args((tmp / "exists").string()), {});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("exists"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::is_empty(tmp / "exists"));
}

// An image deleted while the run reads the others: named in the error (exit 1, nothing
// written), or skipped and counted with --lenient.
TEST(VanishingInput, AnImageDeletedDuringTheRunIsNamed) {
  TempDir tmp;
  const fs::path labelme = SourceDir() / "samples" / "tabletop" / "labelme";
  auto args = [&](const fs::path& in, const fs::path& out, bool lenient) {
    std::vector<std::string> a = {"augment", in.string(), out.string(), "--config",
                                  (SourceDir() / "samples" / "sorting_paper.yaml").string(), "--copies", "30",
                                  "--threads", "2", "--quiet"};
    if (lenient) a.push_back("--lenient");
    return a;
  };
  fs::copy(labelme, tmp / "reference-in", fs::copy_options::recursive);
  const FaultResult reference = RunGraspkitWithFault(args(tmp / "reference-in", tmp / "reference", false), {});
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  int named = 0;
  int k = 0;
  for (const double fraction : {0.1, 0.25, 0.4}) {
    for (const bool lenient : {false, true}) {
      const fs::path in = tmp / ("in" + std::to_string(k));
      const fs::path out = tmp / ("out" + std::to_string(k++));
      fs::copy(labelme, in, fs::copy_options::recursive);
      const fs::path victim = in / "tabletop_10.jpg";  // the last one read
      std::thread deleter([&] {
        std::this_thread::sleep_for(std::chrono::duration<double>(reference.seconds * fraction));
        fs::remove(victim);
      });
      const FaultResult run = RunGraspkitWithFault(args(in, out, lenient), {});
      deleter.join();
      SCOPED_TRACE(std::string(lenient ? "--lenient, " : "") + "deleted after " + std::to_string(fraction));
      const std::string message = victim.string() + ": file not found";
      if (run.err.find(message) == std::string::npos) {
        EXPECT_EQ(run.exit_code, 0) << run.err;  // read before it went
        continue;
      }
      ++named;
      if (lenient) {
        EXPECT_EQ(run.exit_code, 0) << run.err;
        EXPECT_NE(run.err.find("warning: skipped: " + message), std::string::npos) << run.err;
        EXPECT_TRUE(fs::exists(out));
      } else {
        EXPECT_EQ(run.exit_code, 1) << run.err;
        EXPECT_NE(run.err.find("graspkit: error: " + message), std::string::npos) << run.err;
        EXPECT_FALSE(fs::exists(out));
        EXPECT_EQ(Leftovers(out), std::vector<std::string>{});
      }
    }
  }
  EXPECT_GE(named, 2) << "the deletions all came too late to be seen";
}

// Two runs started together on one destination.
TEST(TwoProcessesOneDestination, OneWinsCleanlyAndTheOutputIsWhole) {
  const WritingCommand& convert = WritingCommands()[0];
  TempDir tmp;
  const fs::path reference = tmp / "reference";
  ASSERT_EQ(RunGraspkitWithFault(convert.args(reference.string()), {}).exit_code, 0);
  const Tree whole = TreeOf(reference);
  for (const bool overwrite : {false, true}) {
    const fs::path out = tmp / (overwrite ? "replaced" : "fresh");
    if (overwrite) MakeOldOutput(out, false);
    std::vector<std::string> args = convert.args(out.string());
    if (overwrite) args.push_back("--overwrite");
    FaultResult results[2];
    std::thread first([&] { results[0] = RunGraspkitWithFault(args, {}); });
    std::thread second([&] { results[1] = RunGraspkitWithFault(args, {}); });
    first.join();
    second.join();
    const int succeeded = (results[0].exit_code == 0) + (results[1].exit_code == 0);
    SCOPED_TRACE(overwrite ? "with --overwrite" : "new destination");
    if (overwrite) {
      EXPECT_EQ(succeeded, 2) << results[0].err << results[1].err;
    } else {
      EXPECT_EQ(succeeded, 1) << results[0].err << results[1].err;
      const std::string& loser = results[0].exit_code == 0 ? results[1].err : results[0].err;
      EXPECT_TRUE(loser.find("output exists") != std::string::npos ||
                  loser.find("output appeared while writing") != std::string::npos)
          << loser;
    }
    EXPECT_TRUE(TreeOf(out) == whole);
    EXPECT_EQ(Leftovers(out), std::vector<std::string>{});
  }
}

}  // namespace
}  // namespace graspkit::testing
