#pragma once
/// Checkpoint: everything a training run needs to resume, in one versioned, checksummed binary
/// file.

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "engine/learning/mlp.h"
#include "engine/learning/replay_buffer.h"
#include "engine/learning/tabular_q.h"

namespace sar::learning {

/// The state of a training run. File format version 5, all fields little-endian:
///   "SARCKPT\n", u32 version, u64 file size (all bytes, checksum included), u64 config_hash,
///   u64 step, u64 episode, f64 tau_max, f64 tau_min, i64 schedule_steps, str policy,
///   [i32] layers, [f64] parameters, [f64] momentum, [f64] tabular, str rng_state,
///   [f64] replay states, [f64] replay next states, [i32] replay actions, [f64] replay rewards,
///   [f64] replay victim targets, u64 replay cursor, str replay rng_state, str episode state,
///   str learner state, u32 CRC-32 of every byte before it;
/// where str and [T] are a u64 count followed by that many bytes / values
/// (engine/core/binary_io.h). Version 2 files (no episode) are still read, as checkpoints without
/// an episode, version 3 files (no learner state) as checkpoints of the learners that have none,
/// and the episodes of versions 3 and 4 (which end before the episode's step count, searched area
/// and policy memory) as episodes at step 0 with neither.
struct Checkpoint {
  std::uint64_t config_hash = 0;    ///< hash of the run's config, to refuse a mismatched resume
  std::uint64_t step = 0;           ///< training steps done
  std::uint64_t episode = 0;        ///< episodes started
  std::vector<int> layers;          ///< network layer sizes, empty for a tabular learner
  std::vector<double> parameters;   ///< Mlp::parameters()
  std::vector<double> momentum;     ///< Mlp::momentum(), same length as parameters
  std::vector<double> tabular;      ///< TabularQ::table(), empty for a network learner
  std::string rng_state;            ///< the action-selection generator (rng_state())
  double tau_max = 0.0;             ///< temperature schedule
  double tau_min = 0.0;             ///< ...
  std::int64_t schedule_steps = 0;  ///< ... steps it decays over
  std::string policy;               ///< learner name ("nn", "tabular", ...)
  ReplayState replay;               ///< the network learner's replay buffer (empty without one)
  std::string episode_state;        ///< the episode in progress (encode_episode), or ""
  /// What a learner keeps beyond its network (the searcher: its replayed options, its victim
  /// classifier and the replay generator; learning/goal_learner.h), or "".
  std::string learner_state;
};

/// The format version this build writes and reads.
// 2: the replay buffer; 3: the episode; 4: the learner state; 5: the episode's step count,
// searched area and policy memory.
inline constexpr std::uint32_t kCheckpointVersion = 5;
/// The oldest format version this build still reads.
inline constexpr std::uint32_t kOldestCheckpointVersion = 2;
/// Every number a checkpoint holds (weights, momentum, the table, replay states and rewards) lies
/// within this: a network whose weights pass it has diverged, and training stops before saving
/// one (docs/guarantees.md).
inline constexpr double kMaxCheckpointMagnitude = 1e12;
/// Steps, episodes and the schedule's length a checkpoint may count (what a long holds safely).
inline constexpr std::int64_t kMaxCheckpointSteps = std::int64_t{1} << 62;
/// The most load_checkpoint reads: a real checkpoint is 1-4 MB, so this bound only stops an
/// endless or absurd file from taking all memory.
inline constexpr std::size_t kMaxCheckpointBytes = std::size_t{1} << 30;

/// The file's bytes (what save_checkpoint writes); throws sar::Error if the checkpoint is
/// inconsistent (layer sizes vs parameter count, momentum length).
std::string encode_checkpoint(const Checkpoint& checkpoint);
/// The same bytes without the checks: a file that passes the framing and the checksum whatever
/// it holds (a replay action of 1000000, a NaN weight), for tests and fuzzing only.
std::string encode_checkpoint_unchecked(const Checkpoint& checkpoint);
/// Parses bytes read from path (named in messages); throws sar::Error as load_checkpoint does.
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& path);

/// Writes the checkpoint to path atomically (a temporary file renamed into place).
void save_checkpoint(const std::string& path, const Checkpoint& checkpoint);
/// Reads a checkpoint; throws sar::Error naming path for a missing file, a file that is not a
/// checkpoint or is longer than kMaxCheckpointBytes, another format version, truncation, a
/// checksum mismatch or inconsistent contents.
Checkpoint load_checkpoint(const std::string& path);

/// Throws sar::Error "<path>: layer sizes A do not match the config's B" unless they match.
void check_compatible(const Checkpoint& checkpoint, const std::vector<int>& expected_layers,
                      const std::string& path);

/// Stores the network's layer sizes, parameters and momentum in the checkpoint.
void pack_mlp(const Mlp& network, Checkpoint& checkpoint);
/// A network with the checkpoint's layer sizes, parameters and momentum.
Mlp unpack_mlp(const Checkpoint& checkpoint);
/// Restores parameters and momentum into network; throws sar::Error if the layer sizes differ.
void unpack_mlp(const Checkpoint& checkpoint, Mlp& network);

/// Stores the table in the checkpoint.
void pack_tabular(const TabularQ& learner, Checkpoint& checkpoint);
/// Restores the table; throws sar::Error if the checkpoint holds no 64 x 3 table.
void unpack_tabular(const Checkpoint& checkpoint, TabularQ& learner);

/// The generator's full state as text (the standard stream format).
std::string rng_state(const std::mt19937_64& rng);
/// Restores a generator from rng_state(); throws sar::InputError "<where>: the rng state is not
/// ..." if the text is not such a state.
void restore_rng(const std::string& state, std::mt19937_64& rng,
                 const std::string& where = "checkpoint");

}  // namespace sar::learning
