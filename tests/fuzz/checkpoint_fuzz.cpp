/// libFuzzer target: decode_checkpoint on arbitrary bytes (scripts/check_sanitizers.sh).
///
/// Each input is decoded as it is (the header, size and checksum checks), and again with its
/// size field and its last 4 bytes (the CRC-32) patched to match, so that mutations reach the
/// field parser and the consistency checks instead of dying at the checksum. decode_checkpoint
/// must return a Checkpoint or throw sar::Error; an accepted checkpoint must encode back to the
/// same bytes (a version-2 file: encode to a version-3 file that decodes to the same), its network
/// and rng state must restore the way a resume restores them, and its episode must decode or throw
/// sar::Error, and encode back to the same bytes. An accepted checkpoint must also be usable: its
/// network and replay buffer restored into a Q-learner of its shape, one learning step (which
/// replays its stored transitions) must run, and its table must take a tabular update — with no
/// assertion, crash or sanitizer report.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <string_view>

#include "engine/core/error.h"
#include "engine/experiment/episode_snapshot.h"
#include "engine/learning/checkpoint.h"
#include "engine/learning/crc32.h"
#include "engine/learning/q_learner.h"
#include "engine/learning/tabular_q.h"

namespace {

namespace learning = sar::learning;

constexpr std::size_t kSizeAt = 12;  // "SARCKPT\n", u32 version, then the u64 file size
constexpr std::size_t kHeaderBytes = 20;
constexpr std::size_t kCrcBytes = 4;

void require(bool ok) {
  if (!ok) std::abort();
}

void put_le(std::string& bytes, std::size_t at, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) bytes[at + i] = static_cast<char>((v >> (8 * i)) & 0xFFU);
}

/// What a resume does with the learner of an accepted checkpoint, then one step of learning.
void use_learner(const learning::Checkpoint& c) {
  if (c.layers.size() >= 2) {
    sar::LearningConfig config;
    config.hidden.assign(c.layers.begin() + 1, c.layers.end() - 1);
    // Room for the step's own transition beside the stored ones, and enough replays to draw
    // each stored one with high probability.
    const int stored = static_cast<int>(c.replay.actions.size());
    config.replay = std::min(1000, 4 * stored + 4);
    config.replay_capacity = stored + 1;
    try {
      learning::QLearner learner(config, 7, c.layers.front(), c.layers.back());
      learning::unpack_mlp(c, learner.network());
      learner.replay().restore(c.replay);
      const Eigen::VectorXd s = Eigen::VectorXd::Zero(c.layers.front());
      const learning::QUpdate u = learner.update(s, 0, 0.5, s, std::nullopt);
      static_cast<void>(u);
    } catch (const sar::Error&) {
      // A shape this learner refuses (no hidden layer, another capacity): refused, not used.
    }
  }
  if (!c.tabular.empty()) {
    learning::TabularQ table;
    try {
      learning::unpack_tabular(c, table);
      table.update(3, learning::TabularQ::kForward, 1.0, 4);
    } catch (const sar::Error&) {
      // A table of another size.
    }
  }
}

void decode_and_use(const std::string& bytes) {
  learning::Checkpoint c;
  try {
    c = learning::decode_checkpoint(bytes, "fuzz.ckpt");
  } catch (const sar::Error&) {
    return;  // bad input, reported the way the loader promises
  }
  const std::string again = learning::encode_checkpoint(c);
  // A file of this build's version encodes back to itself; an older one (read as what it holds)
  // is written in this version, which then encodes back to itself.
  if (static_cast<std::uint8_t>(bytes[8]) != learning::kCheckpointVersion)
    require(learning::encode_checkpoint(learning::decode_checkpoint(again, "again")) == again);
  else
    require(again == bytes);
  try {
    if (!c.layers.empty()) static_cast<void>(learning::unpack_mlp(c));
    std::mt19937_64 rng;
    learning::restore_rng(c.rng_state, rng);
  } catch (const sar::Error&) {
    // A well-formed file with contents this build refuses (an rng state that is not one).
  }
  use_learner(c);
  try {
    require(sar::experiment::encode_episode(
                sar::experiment::decode_episode(c.episode_state, "fuzz.ckpt")) == c.episode_state);
  } catch (const sar::Error&) {
    // An episode that is not one (an empty one included).
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  decode_and_use(bytes);
  // The last 4 bytes are the CRC slot, so a valid checkpoint stays valid when patched.
  if (size < kHeaderBytes + kCrcBytes) return 0;
  std::string patched = bytes;
  put_le(patched, kSizeAt, size, 8);
  const std::size_t body = size - kCrcBytes;
  put_le(patched, body, learning::crc32(std::string_view(patched).substr(0, body)), 4);
  if (patched != bytes) decode_and_use(patched);
  return 0;
}
