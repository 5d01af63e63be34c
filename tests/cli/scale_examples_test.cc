// SPDX-License-Identifier: MIT
// The cluster examples of docs/scale.md run here as the cluster would run them: the Slurm
// array script once per task with the variables Slurm sets, the Kubernetes Indexed Job's
// command once per completion index, then their merge; the merged output must be the one
// the same script makes as a single task.
#include <cstdlib>
#include <future>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
using testing::TreeOf;

const fs::path kExamples = testing::SourceDir() / "docs/scale";
const fs::path kSamples = testing::SourceDir() / "samples";

std::string Quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// Runs `script` under bash -c with `env` set and graspkit first on PATH; the exit code.
int RunWith(const std::map<std::string, std::string>& env, const std::string& script, const fs::path& log) {
  std::string command = "env PATH=" + Quote(fs::path(GRASPKIT_BINARY).parent_path().string() + ":" + std::getenv("PATH"));
  for (const auto& [name, value] : env) command += " " + name + "=" + Quote(value);
  command += " bash -c " + Quote(script) + " >" + Quote(log.string()) + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs the script once per task in parallel (env_of(k) sets the task's variables).
void RunTasks(int n, const std::function<std::map<std::string, std::string>(int)>& env_of, const std::string& script,
              const fs::path& logs) {
  std::vector<std::future<int>> tasks;
  for (int k = 0; k < n; ++k)
    tasks.push_back(std::async(std::launch::async, [&, k] {
      return RunWith(env_of(k), script, logs / ("task-" + std::to_string(k) + ".log"));
    }));
  for (int k = 0; k < n; ++k) EXPECT_EQ(tasks[k].get(), 0) << testing::ReadText(logs / ("task-" + std::to_string(k) + ".log"));
}

void ExpectSameTree(const fs::path& expected, const fs::path& got) {
  const auto a = TreeOf(expected), b = TreeOf(got);
  ASSERT_FALSE(a.empty()) << expected;
  EXPECT_TRUE(a == b) << expected << " and " << got << " differ (" << a.size() << " and " << b.size() << " files)";
}

TEST(ScaleExamples, SlurmAugmentArrayThenMergeIsOneTask) {
  TempDir tmp;
  const std::string array = "bash " + Quote((kExamples / "augment-array.sbatch").string());
  const std::string merge = "bash " + Quote((kExamples / "merge.sbatch").string());
  std::map<std::string, std::string> base = {{"SRC", (kSamples / "tabletop/labelme").string()},
                                             {"CONFIG", (kSamples / "sorting_paper.yaml").string()},
                                             {"SLURM_CPUS_PER_TASK", "1"}};
  // An array --array=1-4 (Slurm's ids start where the range does).
  RunTasks(
      4,
      [&](int k) {
        auto env = base;
        env["OUT"] = (tmp / "run").string();
        env["SLURM_ARRAY_TASK_ID"] = std::to_string(k + 1);
        env["SLURM_ARRAY_TASK_MIN"] = "1";
        env["SLURM_ARRAY_TASK_COUNT"] = "4";
        return env;
      },
      array, tmp.path());
  ASSERT_EQ(RunWith({{"OUT", (tmp / "run").string()}}, merge, tmp / "merge.log"), 0) << testing::ReadText(tmp / "merge.log");
  RunTasks(
      1,
      [&](int) {
        auto env = base;
        env["OUT"] = (tmp / "single").string();
        env["SLURM_ARRAY_TASK_ID"] = "0";
        env["SLURM_ARRAY_TASK_COUNT"] = "1";
        return env;
      },
      array, tmp.path());
  ExpectSameTree(tmp / "single/part-0", tmp / "run/merged");
}

// The shell command and environment of the first container of a Job manifest.
struct Container {
  std::map<std::string, std::string> env;
  std::string script;
};
Container ContainerOf(const fs::path& manifest) {
  const YAML::Node job = YAML::LoadFile(manifest.string());
  const YAML::Node container = job["spec"]["template"]["spec"]["containers"][0];
  Container out;
  for (const YAML::Node& variable : container["env"])
    out.env[variable["name"].as<std::string>()] = variable["value"].as<std::string>();
  EXPECT_EQ(container["command"][0].as<std::string>(), "sh");
  out.script = container["args"][0].as<std::string>();
  return out;
}

TEST(ScaleExamples, KubernetesIndexedJobThenMergeJobIsOneRun) {
  TempDir tmp;
  const YAML::Node job = YAML::LoadFile((kExamples / "augment-job.yaml").string());
  const int completions = job["spec"]["completions"].as<int>();
  ASSERT_EQ(job["spec"]["completionMode"].as<std::string>(), "Indexed");
  const Container augment = ContainerOf(kExamples / "augment-job.yaml");
  const Container merge = ContainerOf(kExamples / "merge-job.yaml");
  ASSERT_EQ(augment.env.at("SHARDS"), std::to_string(completions));
  auto local = [&](std::map<std::string, std::string> env, const fs::path& out) {
    env["SRC"] = (kSamples / "tabletop/labelme").string();
    env["CONFIG"] = (kSamples / "sorting_paper.yaml").string();
    env["OUT"] = out.string();
    return env;
  };
  RunTasks(
      completions,
      [&](int k) {
        auto env = local(augment.env, tmp / "run");
        env["JOB_COMPLETION_INDEX"] = std::to_string(k);
        return env;
      },
      augment.script, tmp.path());
  ASSERT_EQ(RunWith(local(merge.env, tmp / "run"), merge.script, tmp / "merge.log"), 0)
      << testing::ReadText(tmp / "merge.log");
  RunTasks(
      1,
      [&](int) {
        auto env = local(augment.env, tmp / "single");
        env["SHARDS"] = "1";
        env["JOB_COMPLETION_INDEX"] = "0";
        return env;
      },
      augment.script, tmp.path());
  ExpectSameTree(tmp / "single/part-0", tmp / "run/merged");
}

// The tabletop sample's truth and the sample network's detections of it, for the eval examples.
std::map<std::string, std::string> EvalInputs(const TempDir& tmp) {
  const auto r = testing::RunGraspkit({"infer", "--model", (kSamples / "models/tabletop-yolov8.onnx").string(),
                                       "--images", (kSamples / "tabletop/labelme").string(), "--out",
                                       (tmp / "det").string(), "--to", "labelme", "--conf", "0.01", "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return {{"GT", (kSamples / "tabletop/labelme").string()}, {"DET", (tmp / "det").string()}};
}

TEST(ScaleExamples, SlurmEvalArrayThenMergeIsOneTask) {
  TempDir tmp;
  const std::map<std::string, std::string> inputs = EvalInputs(tmp);
  const std::string array = "bash " + Quote((kExamples / "eval-array.sbatch").string());
  const std::string merge = "bash " + Quote((kExamples / "eval-merge.sbatch").string());
  for (const int n : {4, 1}) {
    const fs::path out = tmp / ("eval" + std::to_string(n));
    RunTasks(
        n,
        [&](int k) {
          auto env = inputs;
          env["OUT"] = out.string();
          env["SLURM_ARRAY_TASK_ID"] = std::to_string(k);
          env["SLURM_ARRAY_TASK_COUNT"] = std::to_string(n);
          env["SLURM_CPUS_PER_TASK"] = "1";
          return env;
        },
        array, tmp.path());
    ASSERT_EQ(RunWith({{"OUT", out.string()}}, merge, tmp / "merge.log"), 0) << testing::ReadText(tmp / "merge.log");
  }
  const std::string four = testing::ReadText(tmp / "eval4/report.json");
  EXPECT_NE(four.find("\"stats\""), std::string::npos) << four;
  EXPECT_EQ(four, testing::ReadText(tmp / "eval1/report.json"));
}

TEST(ScaleExamples, KubernetesEvalJobThenMergeJobIsOneRun) {
  TempDir tmp;
  const std::map<std::string, std::string> inputs = EvalInputs(tmp);
  const YAML::Node job = YAML::LoadFile((kExamples / "eval-job.yaml").string());
  const int completions = job["spec"]["completions"].as<int>();
  const Container eval = ContainerOf(kExamples / "eval-job.yaml");
  const Container merge = ContainerOf(kExamples / "eval-merge-job.yaml");
  ASSERT_EQ(eval.env.at("SHARDS"), std::to_string(completions));
  for (const int n : {completions, 1}) {
    const fs::path out = tmp / ("eval" + std::to_string(n));
    RunTasks(
        n,
        [&](int k) {
          auto env = eval.env;
          for (const auto& [name, value] : inputs) env[name] = value;
          env["OUT"] = out.string();
          env["SHARDS"] = std::to_string(n);
          env["JOB_COMPLETION_INDEX"] = std::to_string(k);
          return env;
        },
        eval.script, tmp.path());
    auto env = merge.env;
    env["OUT"] = out.string();
    ASSERT_EQ(RunWith(env, merge.script, tmp / "merge.log"), 0) << testing::ReadText(tmp / "merge.log");
  }
  EXPECT_EQ(testing::ReadText(tmp / ("eval" + std::to_string(completions)) / "report.json"),
            testing::ReadText(tmp / "eval1/report.json"));
}

}  // namespace
}  // namespace graspkit
