#include "engine/learning/checkpoint.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "engine/core/atomic_file.h"
#include "engine/core/binary_io.h"
#include "engine/core/bounded_read.h"
#include "engine/core/error.h"
#include "engine/core/resource_limits.h"
#include "engine/learning/crc32.h"

namespace sar::learning {

namespace {

constexpr std::string_view kMagic = "SARCKPT\n";
constexpr std::size_t kVersionEnd = 12;  // magic, u32 version
constexpr std::size_t kSizeEnd = 20;     // ..., u64 file size
constexpr std::size_t kCrcBytes = 4;

std::uint64_t read_le(const std::string& bytes, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i)
    v |= std::uint64_t{static_cast<unsigned char>(bytes[at + i])} << (8 * i);
  return v;
}

/// Why some number of `values` is not one a checkpoint can hold (not finite, or beyond
/// ±kMaxCheckpointMagnitude), or "" when all are; NaN is allowed where nan_ok.
std::string bad_number(const std::vector<double>& values, const char* what, bool nan_ok = false) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (nan_ok && std::isnan(v)) continue;
    if (!std::isfinite(v) || std::abs(v) > kMaxCheckpointMagnitude) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s[%zu] is %g, not a finite number within +-%g", what, i, v,
                    kMaxCheckpointMagnitude);
      return buf;
    }
  }
  return "";
}

/// Whether text is a generator state rng_state() writes.
bool is_rng_state(const std::string& text) {
  std::mt19937_64 rng;
  try {
    restore_rng(text, rng);
    return true;
  } catch (const Error&) {
    return false;
  }
}

/// Why a checkpoint's contents cannot belong together or cannot be used, or "" when they can:
/// every field is input, so shapes, ranges and numbers are all checked here, before any of it
/// reaches a learner.
std::string inconsistency(const Checkpoint& c) {
  const ReplayState& r = c.replay;
  const std::size_t n = r.actions.size();
  // The schedule is the saved run's, for the note a resume under another one prints.
  if (!(c.tau_max >= 0.0 && c.tau_max <= kMaxCheckpointMagnitude) ||
      !(c.tau_min >= 0.0 && c.tau_min <= kMaxCheckpointMagnitude))
    return "tau schedule " + std::to_string(c.tau_max) + " -> " + std::to_string(c.tau_min) +
           " is not two finite temperatures >= 0";
  if (c.schedule_steps < 0 || c.schedule_steps > kMaxCheckpointSteps)
    return "the tau schedule's steps " + std::to_string(c.schedule_steps) + " are not in [0, " +
           std::to_string(kMaxCheckpointSteps) + "]";
  if (c.step > static_cast<std::uint64_t>(kMaxCheckpointSteps) ||
      c.episode > static_cast<std::uint64_t>(kMaxCheckpointSteps))
    return "step " + std::to_string(c.step) + " or episode " + std::to_string(c.episode) +
           " beyond " + std::to_string(kMaxCheckpointSteps);
  if (!c.rng_state.empty() && !is_rng_state(c.rng_state))
    return "the action generator's rng state is not a std::mt19937_64 state";
  if (!c.replay.rng_state.empty() && !is_rng_state(c.replay.rng_state))
    return "the replay buffer's rng state is not a std::mt19937_64 state";
  if (c.layers.empty()) {
    if (!c.parameters.empty() || !c.momentum.empty())
      return "network parameters but no layer sizes";
    if (n > 0 || !r.states.empty()) return "replay transitions but no network";
    return "";
  }
  const std::int64_t expected = Mlp::parameter_count_for(c.layers);
  if (expected < 0 || expected > kMaxNetworkParameters)
    return "layer sizes " + describe_layers(c.layers) + " are not a network sar builds (at most " +
           std::to_string(kMaxNetworkParameters) + " parameters)";
  // The searcher's network scores one candidate: its single output is its Q-value.
  if (c.layers.back() < (c.policy == "searcher" ? 1 : 2))
    return "layer sizes " + describe_layers(c.layers) +
           " leave no motion output beside the victim output";
  if (static_cast<std::uint64_t>(expected) != c.parameters.size())
    return "layer sizes " + describe_layers(c.layers) + " need " + std::to_string(expected) +
           " parameters, found " + std::to_string(c.parameters.size());
  if (c.momentum.size() != c.parameters.size())
    return std::to_string(c.parameters.size()) + " parameters but " +
           std::to_string(c.momentum.size()) + " momentum entries";
  const auto width = static_cast<std::size_t>(c.layers.front());
  if (r.states.size() != n * width || r.next_states.size() != n * width || r.rewards.size() != n ||
      r.victims.size() != n)
    return "the replay arrays do not hold " + std::to_string(n) + " transitions of " +
           std::to_string(width) + " inputs";
  if (n > 0 ? r.cursor >= n : r.cursor != 0)
    return "replay cursor " + std::to_string(r.cursor) + " past its " + std::to_string(n) +
           " transitions";
  const int motions = c.layers.back() - 1;  // the last output is the victim output
  for (std::size_t i = 0; i < n; ++i)
    if (r.actions[i] < 0 || r.actions[i] >= motions)
      return "replay action " + std::to_string(r.actions[i]) + " (transition " + std::to_string(i) +
             ") is not one of the network's " + std::to_string(motions) + " motions";
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isnan(r.victims[i]) && !(r.victims[i] >= 0.0 && r.victims[i] <= 1.0))
      return "replay victim target " + std::to_string(r.victims[i]) + " (transition " +
             std::to_string(i) + ") is neither in [0, 1] nor none";
  return "";
}

/// Why a number the checkpoint holds is not one a learner can use (a diverged run's), or "".
std::string unusable_number(const Checkpoint& c) {
  const ReplayState& r = c.replay;
  for (const std::string& why :
       {bad_number(c.tabular, "table"), bad_number(c.parameters, "parameters"),
        bad_number(c.momentum, "momentum"), bad_number(r.states, "replay states"),
        bad_number(r.next_states, "replay next states"), bad_number(r.rewards, "replay rewards")})
    if (!why.empty()) return why;
  return "";
}

}  // namespace

std::string encode_checkpoint(const Checkpoint& c) {
  if (const std::string why = inconsistency(c); !why.empty())
    throw LogicError("cannot save an inconsistent checkpoint: " + why);
  if (const std::string why = unusable_number(c); !why.empty())
    throw RuntimeFailure("cannot save a checkpoint of a diverged learner: " + why);
  return encode_checkpoint_unchecked(c);
}

std::string encode_checkpoint_unchecked(const Checkpoint& c) {
  BinaryWriter w;
  w.bytes() += kMagic;
  w.u(kCheckpointVersion, 4);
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
  w.str(c.learner_state);
  std::string& bytes = w.bytes();
  const std::uint64_t size = bytes.size() + kCrcBytes;
  for (int i = 0; i < 8; ++i) bytes[kVersionEnd + i] = static_cast<char>((size >> (8 * i)) & 0xFFU);
  w.u(crc32(bytes), 4);
  return bytes;
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& path) {
  const std::size_t n = bytes.size();
  auto error = [&](const std::string& message) { return input_error(path, 0, message); };
  auto truncated = [&](std::uint64_t expected) {
    return error("checkpoint truncated (" + std::to_string(n) + " of " + std::to_string(expected) +
                 " bytes)");
  };
  if (n == 0) throw error("empty file, not a sar checkpoint");
  if (bytes.compare(0, std::min(n, kMagic.size()), kMagic.substr(0, std::min(n, kMagic.size()))))
    throw error("not a sar checkpoint (no SARCKPT header)");
  if (n < kVersionEnd) throw truncated(kVersionEnd);
  const auto version = static_cast<std::uint32_t>(read_le(bytes, kMagic.size(), 4));
  if (version < kOldestCheckpointVersion || version > kCheckpointVersion)
    throw error("checkpoint format version " + std::to_string(version) +
                ", this sar reads versions " + std::to_string(kOldestCheckpointVersion) + " to " +
                std::to_string(kCheckpointVersion));
  if (n < kSizeEnd) throw truncated(kSizeEnd);
  const std::uint64_t declared = read_le(bytes, kVersionEnd, 8);
  if (n < declared) throw truncated(declared);
  if (n > declared || declared < kSizeEnd + kCrcBytes)
    throw error("corrupt checkpoint (" + std::to_string(n) + " bytes, the header says " +
                std::to_string(declared) + ")");
  const std::size_t body = n - kCrcBytes;
  if (crc32(std::string_view(bytes).substr(0, body)) != read_le(bytes, body, 4))
    throw error("corrupt checkpoint (checksum mismatch)");

  BinaryReader r(bytes, kSizeEnd, body, path, "checkpoint");
  Checkpoint c;
  c.config_hash = r.u(8, "config_hash");
  c.step = r.u(8, "step");
  c.episode = r.u(8, "episode");
  c.tau_max = r.f64("tau_max");
  c.tau_min = r.f64("tau_min");
  c.schedule_steps = static_cast<std::int64_t>(r.u(8, "schedule_steps"));
  c.policy = r.str("policy");
  c.layers = r.ints("layers");
  c.parameters = r.doubles("parameters");
  c.momentum = r.doubles("momentum");
  c.tabular = r.doubles("tabular");
  c.rng_state = r.str("rng_state");
  c.replay.states = r.doubles("replay states");
  c.replay.next_states = r.doubles("replay next states");
  c.replay.actions = r.ints("replay actions");
  c.replay.rewards = r.doubles("replay rewards");
  c.replay.victims = r.doubles("replay victim targets");
  c.replay.cursor = r.u(8, "replay cursor");
  c.replay.rng_state = r.str("replay rng_state");
  if (version >= 3) c.episode_state = r.str("episode state");
  // An episode of versions 3 and 4 ends before its step count, searched area and policy memory
  // (u64, str, str): read as 0 steps and neither.
  if (version < 5 && !c.episode_state.empty()) c.episode_state.append(24, '\0');
  if (version >= 4) c.learner_state = r.str("learner state");
  if (r.left() != 0) r.fail(std::to_string(r.left()) + " unexpected bytes after the last field");
  if (const std::string why = inconsistency(c); !why.empty()) r.fail(why);
  if (const std::string why = unusable_number(c); !why.empty()) r.fail(why);
  return c;
}

void save_checkpoint(const std::string& path, const Checkpoint& checkpoint) {
  const std::string bytes = encode_checkpoint(checkpoint);
  AtomicFile file(path);
  if (std::fwrite(bytes.data(), 1, bytes.size(), file.stream()) != bytes.size())
    throw RuntimeFailure("cannot write " + path + ": " + std::strerror(errno));
  file.commit();
}

Checkpoint load_checkpoint(const std::string& path) {
  const InputFile file = open_input_file(path, "checkpoint");
  // The header first: a file that does not start as a checkpoint is read no further.
  std::string bytes;
  bool ok = read_up_to(file.get(), kSizeEnd, bytes);
  if (ok && bytes.starts_with(kMagic)) ok = read_up_to(file.get(), kMaxCheckpointBytes + 1, bytes);
  if (!ok) throw input_error(path, 0, "cannot read checkpoint: read error");
  if (bytes.size() > kMaxCheckpointBytes)
    throw input_error(
        path, 0,
        "more than " + std::to_string(kMaxCheckpointBytes >> 30) + " GiB: not a sar checkpoint");
  return decode_checkpoint(bytes, path);
}

void check_compatible(const Checkpoint& checkpoint, const std::vector<int>& expected_layers,
                      const std::string& path) {
  if (checkpoint.layers != expected_layers)
    throw input_error(path, 0,
                      "layer sizes " +
                          (checkpoint.layers.empty() ? std::string("(none)")
                                                     : describe_layers(checkpoint.layers)) +
                          " do not match the config's " + describe_layers(expected_layers));
}

void pack_mlp(const Mlp& network, Checkpoint& checkpoint) {
  checkpoint.layers = network.layers();
  const Eigen::VectorXd& p = network.parameters();
  const Eigen::VectorXd& m = network.momentum();
  checkpoint.parameters.assign(p.data(), p.data() + p.size());
  checkpoint.momentum.assign(m.data(), m.data() + m.size());
}

Mlp unpack_mlp(const Checkpoint& checkpoint) {
  Mlp network(checkpoint.layers, 0);
  unpack_mlp(checkpoint, network);
  return network;
}

void unpack_mlp(const Checkpoint& checkpoint, Mlp& network) {
  check_compatible(checkpoint, network.layers(), "checkpoint");
  using ConstVector = Eigen::Map<const Eigen::VectorXd>;
  const auto np = static_cast<Eigen::Index>(checkpoint.parameters.size());
  const auto nm = static_cast<Eigen::Index>(checkpoint.momentum.size());
  network.set_parameters(ConstVector(checkpoint.parameters.data(), np));
  network.set_momentum(ConstVector(checkpoint.momentum.data(), nm));
}

void pack_tabular(const TabularQ& learner, Checkpoint& checkpoint) {
  checkpoint.tabular.assign(learner.table().begin(), learner.table().end());
}

void unpack_tabular(const Checkpoint& checkpoint, TabularQ& learner) {
  learner.set_table(checkpoint.tabular);
}

std::string rng_state(const std::mt19937_64& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

void restore_rng(const std::string& state, std::mt19937_64& rng, const std::string& where) {
  std::istringstream in(state);
  std::mt19937_64 restored;
  in >> restored;
  // The standard text is the generator's numbers and nothing after them.
  bool ok = !in.fail();
  if (ok && !in.eof()) {
    in >> std::ws;
    ok = in.eof();
  }
  if (!ok) throw input_error(where, 0, "the rng state is not a std::mt19937_64 state");
  rng = restored;
}

}  // namespace sar::learning
