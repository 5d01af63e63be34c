// SPDX-License-Identifier: MIT
#include "core/shard.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <numeric>
#include <optional>

#include <fmt/format.h>

#include "core/random.h"

namespace graspkit {
namespace {

constexpr int kMaxShards = 100000;

// A whole number in [0, limit] from all of `text`, or nullopt.
std::optional<long long> WholeNumber(std::string_view text, long long limit) {
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value < 0 || value > limit) return std::nullopt;
  return value;
}

// The variable's whole-number value, nullopt when unset; fails when set but not one.
Result<std::optional<long long>> Variable(const EnvironmentFn& environment, const char* name) {
  const char* value = environment(name);
  if (value == nullptr || *value == '\0') return std::optional<long long>{};
  const std::optional<long long> number = WholeNumber(value, 1LL << 40);
  if (!number) return Fail(fmt::format("--shard auto: {}={} is not a whole number", name, Printable(value)));
  return number;
}

// The shard index Slurm gives this array task, nullopt outside a job array.
Result<std::optional<long long>> SlurmIndex(const EnvironmentFn& environment) {
  GRASPKIT_TRY(const std::optional<long long> id, Variable(environment, "SLURM_ARRAY_TASK_ID"));
  if (!id) return id;
  GRASPKIT_TRY(const std::optional<long long> min, Variable(environment, "SLURM_ARRAY_TASK_MIN"));
  GRASPKIT_TRY(const std::optional<long long> step, Variable(environment, "SLURM_ARRAY_TASK_STEP"));
  const long long offset = *id - min.value_or(0);
  const long long stride = step.value_or(1);
  if (offset < 0 || stride == 0 || offset % stride != 0)
    return Fail(fmt::format("--shard auto: SLURM_ARRAY_TASK_ID={} is not on the array's range (min {}, step {}); "
                            "use --array=0-{{N-1}} or a contiguous range",
                            *id, min.value_or(0), stride));
  return std::optional<long long>(offset / stride);
}

}  // namespace

Status Shard::Validate() const {
  if (count < 1 || count > kMaxShards)
    return Fail(fmt::format("shard count must be within [1, {}], got {}", kMaxShards, count));
  if (index < 0 || index >= count)
    return Fail(fmt::format("shard index must be within [0, {}] for {} shards, got {}", count - 1, count, index));
  return {};
}

std::string Shard::ToString() const { return fmt::format("{}/{}", index, count); }

std::vector<size_t> Shard::Select(std::span<const std::string> keys) const {
  std::vector<size_t> positions(keys.size());
  std::iota(positions.begin(), positions.end(), size_t{0});
  if (whole()) return positions;
  std::vector<uint64_t> hashes(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) hashes[i] = StreamSeed(0, keys[i]);
  std::sort(positions.begin(), positions.end(), [&](size_t a, size_t b) {
    if (hashes[a] != hashes[b]) return hashes[a] < hashes[b];
    if (keys[a] != keys[b]) return keys[a] < keys[b];
    return a < b;
  });
  std::vector<size_t> mine;
  mine.reserve(keys.size() / static_cast<size_t>(count) + 1);
  for (size_t rank = static_cast<size_t>(index); rank < positions.size(); rank += static_cast<size_t>(count))
    mine.push_back(positions[rank]);
  std::sort(mine.begin(), mine.end());
  return mine;
}

const char* ProcessEnvironment(const char* name) { return std::getenv(name); }

Result<Shard> ParseShard(const std::string& text, const EnvironmentFn& environment) {
  Shard shard;
  const size_t slash = text.find('/');
  const std::string head = text.substr(0, slash);
  const std::string tail = slash == std::string::npos ? "" : text.substr(slash + 1);
  std::optional<long long> count;
  if (slash != std::string::npos) {
    count = WholeNumber(tail, kMaxShards);
    if (!count) return Fail(fmt::format("--shard {}: the count after '/' must be a whole number in [1, {}]", Printable(text), kMaxShards));
  }
  std::optional<long long> index;
  if (head == "auto") {
    GRASPKIT_TRY(index, Variable(environment, "GRASPKIT_SHARD"));
    GRASPKIT_TRY(std::optional<long long> named_count, Variable(environment, "GRASPKIT_SHARDS"));
    if (!index) {
      GRASPKIT_TRY(index, SlurmIndex(environment));
      if (index && !named_count) {
        GRASPKIT_TRY(named_count, Variable(environment, "SLURM_ARRAY_TASK_COUNT"));
      }
    }
    if (!index) {
      GRASPKIT_TRY(index, Variable(environment, "JOB_COMPLETION_INDEX"));
    }
    if (!index)
      return Fail("--shard auto: none of GRASPKIT_SHARD, SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX is set");
    if (!count) count = named_count;
    if (!count)
      return Fail("--shard auto: the shard count is not known (set GRASPKIT_SHARDS, or give it: --shard auto/N)");
  } else {
    index = WholeNumber(head, kMaxShards);
    if (!index || !count) return Fail(fmt::format("--shard {}: expected K/N (K in 0..N-1), auto or auto/N", Printable(text)));
  }
  if (*count < 1 || *count > kMaxShards || *index >= *count)
    return Fail(fmt::format("--shard {}: shard {} of {} does not exist (K must be within 0..N-1)", Printable(text), *index, *count));
  shard.index = static_cast<int>(*index);
  shard.count = static_cast<int>(*count);
  return shard;
}

std::string RunHash(const nlohmann::ordered_json& config) {
  nlohmann::ordered_json run = config;
  if (run.is_object()) {
    for (const char* key : {"shard", "counts", "threads"}) run.erase(key);
    if (run.contains("write") && run["write"].is_object()) run["write"].erase("overwrite");
  }
  return fmt::format("{:016x}", HashKey(run.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace)));
}

nlohmann::ordered_json ShardRecord(const Shard& shard, const nlohmann::ordered_json& config,
                                   std::span<const std::pair<size_t, std::string>> items) {
  nlohmann::ordered_json record;
  record["index"] = shard.index;
  record["count"] = shard.count;
  record["run"] = RunHash(config);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& [position, key] : items) list.push_back({position, key});
  record["items"] = std::move(list);
  return record;
}

}  // namespace graspkit
