/// libFuzzer target: decode_checkpoint on arbitrary bytes (scripts/check_sanitizers.sh).
///
/// Each input is decoded as it is (the header, size and checksum checks), and again with its
/// size field and its last 4 bytes (the CRC-32) patched to match, so that mutations reach the
/// field parser and the consistency checks instead of dying at the checksum. decode_checkpoint
/// must return a Checkpoint or throw sar::Error; an accepted checkpoint must encode back to the
/// same bytes (a version-2 file: encode to a version-3 file that decodes to the same), its network
/// and rng state must restore the way a resume restores them, and its episode must decode or throw
/// sar::Error, and encode back to the same bytes.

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

void decode_and_use(const std::string& bytes) {
  learning::Checkpoint c;
  try {
    c = learning::decode_checkpoint(bytes, "fuzz.ckpt");
  } catch (const sar::Error&) {
    return;  // bad input, reported the way the loader promises
  }
  const std::string again = learning::encode_checkpoint(c);
  if (bytes[8] == 2)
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
