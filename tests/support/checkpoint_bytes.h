#pragma once
/// raw_checkpoint_bytes: the file encode_checkpoint would write for a checkpoint, without its
/// checks, with a valid size field and CRC: how a file that passes the framing and the checksum
/// can still hold anything (a replay action of 1000000, a NaN weight).

#include <cstdint>
#include <string>
#include <string_view>

#include "engine/core/binary_io.h"
#include "engine/learning/checkpoint.h"
#include "engine/learning/crc32.h"

namespace sar::test {

inline std::string raw_checkpoint_bytes(const learning::Checkpoint& c) {
  BinaryWriter w;
  w.bytes() += "SARCKPT\n";
  w.u(learning::kCheckpointVersion, 4);
  w.u(0, 8);  // the file size, patched below
  w.u(c.config_hash, 8);
  w.u(c.step, 8);
  w.u(c.episode, 8);
  w.f64(c.tau_max);
  w.f64(c.tau_min);
  w.u(static_cast<std::uint64_t>(c.schedule_steps), 8);
  w.str(c.policy);
  w.ints(c.layers);
  w.doubles(c.parameters);
  w.doubles(c.momentum);
  w.doubles(c.tabular);
  w.str(c.rng_state);
  w.doubles(c.replay.states);
  w.doubles(c.replay.next_states);
  w.ints(c.replay.actions);
  w.doubles(c.replay.rewards);
  w.doubles(c.replay.victims);
  w.u(c.replay.cursor, 8);
  w.str(c.replay.rng_state);
  w.str(c.episode_state);
  std::string bytes = w.bytes();
  const std::uint64_t size = bytes.size() + 4;
  for (int i = 0; i < 8; ++i) bytes[12 + i] = static_cast<char>((size >> (8 * i)) & 0xFFU);
  const std::uint32_t crc = learning::crc32(std::string_view(bytes));
  for (int i = 0; i < 4; ++i) bytes += static_cast<char>((crc >> (8 * i)) & 0xFFU);
  return bytes;
}

}  // namespace sar::test
