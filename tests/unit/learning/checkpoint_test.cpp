// Checkpoint files: exact round trips, and a clear error for every kind of bad file.
#include "engine/learning/checkpoint.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/resource_limits.h"
#include "engine/experiment/episode_snapshot.h"
#include "engine/learning/crc32.h"
#include "tests/support/error_message.h"
#include "tests/support/fuzz_inputs.h"

namespace sar::learning {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kPolicyAt = 68;  // magic, version, size, hash, step, episode, 2 taus, steps

/// A checkpoint of a small trained network, with awkward doubles among its parameters.
Checkpoint sample(const std::vector<int>& layers = {3, 4, 2}) {
  Mlp net(layers, 21);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(layers.front(), 0.1, 0.9);
  const Eigen::VectorXd t = Eigen::VectorXd::Constant(layers.back(), 0.5);
  for (int i = 0; i < 3; ++i) net.train(x, t, 0.3, 0.1);
  Checkpoint c;
  pack_mlp(net, c);
  c.parameters[0] = -0.0;
  c.parameters[1] = std::numeric_limits<double>::denorm_min();
  c.parameters[2] = std::nextafter(1.0, 2.0);
  c.config_hash = 0xFEDCBA9876543210ULL;
  c.step = 123456789012ULL;
  c.episode = 17;
  c.tabular.assign(TabularQ::kStates * TabularQ::kActions, 0.25);
  c.tabular[5] = -1e-300;
  std::mt19937_64 rng(99);
  rng.discard(1000);
  c.rng_state = rng_state(rng);
  c.tau_max = 0.8;
  c.tau_min = 0.01;
  c.schedule_steps = 5000;
  c.policy = "nn";
  ReplayBuffer replay(layers.front(), 2, 5);
  for (int i = 0; i < 3; ++i)
    replay.add(x * i, 0, -0.5 * i, x * (i + 1), i == 1 ? std::optional<double>(1.0) : std::nullopt);
  c.replay = replay.save();                                 // full, so the cursor (1) matters
  c.episode_state = std::string("episode\0bytes\xff", 14);  // opaque to the checkpoint
  return c;
}

/// Recomputes the trailing CRC-32 so that a deliberately edited file passes the checksum.
void reseal(std::string& bytes) {
  const std::uint32_t crc = crc32(std::string_view(bytes).substr(0, bytes.size() - 4));
  for (int i = 0; i < 4; ++i)
    bytes[bytes.size() - 4 + i] = static_cast<char>((crc >> (8 * i)) & 0xFF);
}

void put_u64(std::string& bytes, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

std::string load_error(const std::string& bytes) {
  return test::error_message_of([&] { decode_checkpoint(bytes, "run.ckpt"); }, "a bad checkpoint");
}

class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sar_checkpoint_test_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST(CheckpointCrc32, MatchesTheStandardCheckValue) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926U);
  EXPECT_EQ(crc32(""), 0U);
}

TEST_F(CheckpointFile, RoundTripIsBitwiseExact) {
  const Checkpoint c = sample();
  save_checkpoint(path("a.ckpt"), c);
  const Checkpoint r = load_checkpoint(path("a.ckpt"));
  EXPECT_EQ(r.config_hash, c.config_hash);
  EXPECT_EQ(r.step, c.step);
  EXPECT_EQ(r.episode, c.episode);
  EXPECT_EQ(r.layers, c.layers);
  ASSERT_EQ(r.parameters.size(), c.parameters.size());
  for (std::size_t i = 0; i < c.parameters.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(r.parameters[i]),
              std::bit_cast<std::uint64_t>(c.parameters[i]));
  ASSERT_EQ(r.momentum.size(), c.momentum.size());
  for (std::size_t i = 0; i < c.momentum.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(r.momentum[i]),
              std::bit_cast<std::uint64_t>(c.momentum[i]));
  ASSERT_EQ(r.tabular.size(), c.tabular.size());
  for (std::size_t i = 0; i < c.tabular.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(r.tabular[i]),
              std::bit_cast<std::uint64_t>(c.tabular[i]));
  EXPECT_EQ(r.rng_state, c.rng_state);
  EXPECT_EQ(r.tau_max, c.tau_max);
  EXPECT_EQ(r.tau_min, c.tau_min);
  EXPECT_EQ(r.schedule_steps, c.schedule_steps);
  EXPECT_EQ(r.policy, c.policy);
  EXPECT_EQ(r.replay.states, c.replay.states);
  EXPECT_EQ(r.replay.next_states, c.replay.next_states);
  EXPECT_EQ(r.replay.actions, c.replay.actions);
  EXPECT_EQ(r.replay.rewards, c.replay.rewards);
  ASSERT_EQ(r.replay.victims.size(), 2u);
  EXPECT_TRUE(std::isnan(r.replay.victims[1]) || std::isnan(r.replay.victims[0]));
  EXPECT_EQ(r.replay.cursor, 1u);
  EXPECT_EQ(r.replay.rng_state, c.replay.rng_state);
  EXPECT_EQ(r.episode_state, c.episode_state);
  EXPECT_EQ(encode_checkpoint(r), encode_checkpoint(c));
}

TEST_F(CheckpointFile, SavingLeavesNoTemporaryFileAndReplacesAnOldOne) {
  Checkpoint c = sample();
  save_checkpoint(path("a.ckpt"), c);
  c.step = 5;
  save_checkpoint(path("a.ckpt"), c);
  EXPECT_EQ(load_checkpoint(path("a.ckpt")).step, 5U);
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1);
}

TEST_F(CheckpointFile, AResumedNetworkComputesIdenticalOutputsAndTrainsIdentically) {
  Mlp net({44, 26, 8}, 4);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(44, 0.0, 1.0);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(8, -1.0, 1.0);
  for (int i = 0; i < 5; ++i) net.train(x, t, 0.3, 0.1);
  Checkpoint c;
  pack_mlp(net, c);
  save_checkpoint(path("net.ckpt"), c);
  Mlp resumed = unpack_mlp(load_checkpoint(path("net.ckpt")));
  EXPECT_EQ(resumed.forward(x), net.forward(x));
  net.train(x, t, 0.3, 0.1);
  resumed.train(x, t, 0.3, 0.1);
  EXPECT_EQ(resumed.parameters(), net.parameters());
}

TEST(Checkpoint, TabularAndRngStatesRoundTrip) {
  TabularQ learner;
  learner.update(3, TabularQ::kForward, 1.0, 4);
  Checkpoint c;
  c.tau_max = 0.8;
  c.tau_min = 0.01;
  c.schedule_steps = 100;
  pack_tabular(learner, c);
  TabularQ restored;
  unpack_tabular(decode_checkpoint(encode_checkpoint(c), "t.ckpt"), restored);
  EXPECT_EQ(restored.table(), learner.table());

  std::mt19937_64 rng(5);
  rng.discard(77);
  std::mt19937_64 other;
  restore_rng(rng_state(rng), other);
  EXPECT_EQ(other(), rng());
  EXPECT_THROW(restore_rng("not a state", other), Error);
  EXPECT_EQ(
      test::error_message_of([&] { restore_rng("1 2 3", other, "runs/a.ckpt"); }, "a bad state"),
      "runs/a.ckpt: the rng state is not a std::mt19937_64 state");
  EXPECT_THROW(restore_rng(rng_state(rng) + " 7", other), Error) << "trailing numbers";
  EXPECT_THROW(unpack_tabular(Checkpoint{}, restored), Error);
}

TEST_F(CheckpointFile, AMissingFileIsNamed) {
  const std::string message =
      test::error_message_of([&] { load_checkpoint(path("none.ckpt")); }, "missing");
  EXPECT_NE(message.find(path("none.ckpt")), std::string::npos) << message;
  EXPECT_NE(message.find(": no such file"), std::string::npos) << message;
}

TEST(Checkpoint, AFileWithoutTheMagicIsNotACheckpoint) {
  std::string bytes = encode_checkpoint(sample());
  bytes[3] = 'X';
  EXPECT_EQ(load_error(bytes), "run.ckpt: not a sar checkpoint (no SARCKPT header)");
  EXPECT_EQ(load_error("hello"), "run.ckpt: not a sar checkpoint (no SARCKPT header)");
  EXPECT_EQ(load_error(""), "run.ckpt: empty file, not a sar checkpoint");
}

TEST_F(CheckpointFile, AHugeFileIsRefusedByItsHeaderWithoutReadingOn) {
  // 4 GiB of zeros, sparse: the header says it is no checkpoint after 20 bytes.
  const std::string huge = path("disk.img");
  std::ofstream(huge, std::ios::binary).close();
  fs::resize_file(huge, std::uintmax_t{4} << 30);
  EXPECT_EQ(test::error_message_of([&] { load_checkpoint(huge); }, huge),
            huge + ": not a sar checkpoint (no SARCKPT header)");
  EXPECT_EQ(test::error_message_of([] { load_checkpoint("/dev/zero"); }, "/dev/zero"),
            "/dev/zero: is not a regular file (a character device): give a checkpoint file");
}

TEST(Checkpoint, AnotherFormatVersionIsRefusedByNumber) {
  std::string bytes = encode_checkpoint(sample());
  bytes[8] = 7;
  EXPECT_EQ(load_error(bytes),
            "run.ckpt: checkpoint format version 7, this sar reads versions 2 to 5");
  bytes[8] = 1;
  EXPECT_EQ(load_error(bytes),
            "run.ckpt: checkpoint format version 1, this sar reads versions 2 to 5");
}

TEST(Checkpoint, AVersion2FileStillLoadsAsACheckpointWithoutItsEpisode) {
  // Version 2 is version 5 without the trailing episode and learner strings.
  Checkpoint c = sample();
  c.episode_state.clear();
  c.learner_state.clear();
  std::string bytes = encode_checkpoint(c);
  bytes.erase(bytes.size() - 4 - 16, 16);  // the empty strings' counts
  bytes[8] = 2;
  put_u64(bytes, 12, bytes.size());
  reseal(bytes);
  const Checkpoint r = decode_checkpoint(bytes, "old.ckpt");
  EXPECT_TRUE(r.episode_state.empty());
  EXPECT_EQ(r.parameters, c.parameters);
  EXPECT_EQ(r.replay.rng_state, c.replay.rng_state);
  EXPECT_EQ(encode_checkpoint(r), encode_checkpoint(c));  // saved again, it is a version-5 file
}

/// sample() with an episode whose step count, searched area and policy memory (its last 24
/// bytes: u64, str, str) are 0 and empty.
Checkpoint sample_at_step_zero() {
  Checkpoint c = sample();
  c.episode_state += std::string(24, '\0');
  return c;
}

/// The bytes of checkpoint c (sample_at_step_zero) in format version 3 or 4: its episode without
/// those trailing fields and, in version 3, without the learner state (empty in c).
std::string older_version(const Checkpoint& c, int version) {
  Checkpoint old = c;
  old.episode_state.resize(old.episode_state.size() - 24);
  std::string bytes = encode_checkpoint_unchecked(old);
  if (version == 3) bytes.erase(bytes.size() - 4 - 8, 8);  // the empty learner string's count
  bytes[8] = static_cast<char>(version);
  put_u64(bytes, 12, bytes.size());
  reseal(bytes);
  return bytes;
}

TEST(Checkpoint, AVersion3FileStillLoadsAsACheckpointWithoutALearnerState) {
  Checkpoint c = sample_at_step_zero();
  c.learner_state.clear();
  const Checkpoint r = decode_checkpoint(older_version(c, 3), "old.ckpt");
  EXPECT_TRUE(r.learner_state.empty());
  EXPECT_EQ(r.episode_state, c.episode_state);
  EXPECT_EQ(encode_checkpoint(r), encode_checkpoint(c));
}

TEST(Checkpoint, AVersion4EpisodeLoadsAtStepZeroWithoutASearchedAreaOrPolicyMemory) {
  Checkpoint c = sample_at_step_zero();
  c.learner_state = "learner";
  const Checkpoint r = decode_checkpoint(older_version(c, 4), "old.ckpt");
  EXPECT_EQ(r.episode_state, c.episode_state);
  EXPECT_EQ(r.learner_state, "learner");
  EXPECT_EQ(encode_checkpoint(r), encode_checkpoint(c));  // saved again, it is a version-5 file
}

TEST(Checkpoint, TheLearnerStateRoundTrips) {
  Checkpoint c = sample();
  c.learner_state = std::string("searcher\0state", 14);
  EXPECT_EQ(decode_checkpoint(encode_checkpoint(c), "run.ckpt").learner_state, c.learner_state);
}

TEST(Checkpoint, EveryTruncationIsReportedAsTruncated) {
  const std::string bytes = encode_checkpoint(sample());
  for (std::size_t n = 1; n < bytes.size(); ++n) {
    const std::string message = load_error(bytes.substr(0, n));
    ASSERT_NE(message.find("checkpoint truncated"), std::string::npos) << n << ": " << message;
  }
}

TEST(Checkpoint, AnyFlippedByteIsAnErrorAndAContentFlipIsAChecksumMismatch) {
  const std::string bytes = encode_checkpoint(sample());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x10);
    ASSERT_FALSE(load_error(bad).empty()) << "byte " << i;
  }
  std::string bad = bytes;
  bad[bytes.size() / 2] = static_cast<char>(bad[bytes.size() / 2] ^ 0x01);
  EXPECT_EQ(load_error(bad), "run.ckpt: corrupt checkpoint (checksum mismatch)");
}

TEST(Checkpoint, AnArrayLongerThanTheFileIsRejected) {
  std::string bytes = encode_checkpoint(sample());
  const std::size_t layers_at = kPolicyAt + 8 + 2;  // after the policy "nn"
  const std::size_t parameters_at = layers_at + 8 + 3 * 4;
  put_u64(bytes, parameters_at, std::uint64_t{1} << 60);
  reseal(bytes);
  const std::string message = load_error(bytes);
  EXPECT_EQ(message.rfind(
                "run.ckpt: corrupt checkpoint: 'parameters' claims 1152921504606846976 entries, "
                "more than the ",
                0),
            0U)
      << message;
}

TEST(Checkpoint, LayerSizesThatDoNotMatchTheParameterCountAreRejected) {
  std::string bytes = encode_checkpoint(sample());
  const std::size_t hidden_at = kPolicyAt + 8 + 2 + 8 + 4;
  ASSERT_EQ(bytes[hidden_at], 4);
  bytes[hidden_at] = 5;
  reseal(bytes);
  EXPECT_EQ(load_error(bytes),
            "run.ckpt: corrupt checkpoint: layer sizes 3-5-2 need 32 parameters, found 26");
}

TEST(Checkpoint, AnInconsistentCheckpointIsNotSaved) {
  Checkpoint c = sample();
  c.momentum.pop_back();
  EXPECT_THROW(encode_checkpoint(c), LogicError);
}

TEST(Checkpoint, ReplayArraysThatDoNotFitTheNetworkAreRejected) {
  Checkpoint c = sample();
  c.replay.states.pop_back();
  EXPECT_THROW(encode_checkpoint(c), LogicError);
  c = sample();
  c.replay.cursor = 2;
  EXPECT_THROW(encode_checkpoint(c), LogicError);
}

TEST(Checkpoint, IncompatibleLayerSizesNameBothShapes) {
  Checkpoint c;
  c.layers = {44, 30, 8};
  const std::string message = test::error_message_of(
      [&] {
        check_compatible(c, {44, 26, 8}, "runs/a.ckpt");
      },
      "mismatched layers");
  EXPECT_EQ(message, "runs/a.ckpt: layer sizes 44-30-8 do not match the config's 44-26-8");
  EXPECT_NO_THROW(check_compatible(c, {44, 30, 8}, "runs/a.ckpt"));
  Mlp other({44, 26, 8}, 0);
  EXPECT_THROW(unpack_mlp(sample({44, 30, 8}), other), Error);
}

TEST(Checkpoint, ReplayActionsOutsideTheNetworksMotionsAreRefused) {
  for (const int action : {1000000, -7, 1}) {  // 3-4-2: one motion output and the victim output
    Checkpoint c = sample();
    c.replay.actions[1] = action;
    EXPECT_EQ(load_error(encode_checkpoint_unchecked(c)),
              "run.ckpt: corrupt checkpoint: replay action " + std::to_string(action) +
                  " (transition 1) is not one of the network's 1 motions");
  }
}

TEST(Checkpoint, NonFiniteOrAbsurdNumbersAreRefusedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::function<void(Checkpoint&)> edit;
    std::string message;
  };
  const std::vector<Case> cases = {
      {[&](Checkpoint& c) { c.parameters[3] = nan; }, "parameters[3] is nan"},
      {[&](Checkpoint& c) { c.parameters[0] = 1e300; }, "parameters[0] is 1e+300"},
      {[&](Checkpoint& c) { c.momentum[2] = -inf; }, "momentum[2] is -inf"},
      {[&](Checkpoint& c) { c.tabular[7] = nan; }, "table[7] is nan"},
      {[&](Checkpoint& c) { c.replay.states[4] = nan; }, "replay states[4] is nan"},
      {[&](Checkpoint& c) { c.replay.next_states[0] = inf; }, "replay next states[0] is inf"},
      {[&](Checkpoint& c) { c.replay.rewards[1] = nan; }, "replay rewards[1] is nan"},
  };
  for (const Case& k : cases) {
    Checkpoint c = sample();
    k.edit(c);
    EXPECT_EQ(
        load_error(encode_checkpoint_unchecked(c)),
        "run.ckpt: corrupt checkpoint: " + k.message + ", not a finite number within +-1e+12");
    EXPECT_THROW(encode_checkpoint(c), RuntimeFailure) << "a diverged learner is not saved";
  }
}

TEST(Checkpoint, ScheduleAndVictimTargetsOutOfRangeAreRefused) {
  Checkpoint c = sample();
  c.tau_min = -1.0;
  EXPECT_NE(load_error(encode_checkpoint_unchecked(c)).find("is not two finite temperatures >= 0"),
            std::string::npos);
  c = sample();
  c.tau_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(load_error(encode_checkpoint_unchecked(c)).find("is not two finite temperatures >= 0"),
            std::string::npos);
  c = sample();
  c.schedule_steps = -5;
  EXPECT_EQ(load_error(encode_checkpoint_unchecked(c)),
            "run.ckpt: corrupt checkpoint: the tau schedule's steps -5 are not in [0, "
            "4611686018427387904]");
  c = sample();
  c.replay.victims[0] = 7.0;
  EXPECT_EQ(load_error(encode_checkpoint_unchecked(c)),
            "run.ckpt: corrupt checkpoint: replay victim target 7.000000 (transition 0) is "
            "neither in [0, 1] nor none");
  c = sample();
  c.replay.victims[0] = std::numeric_limits<double>::quiet_NaN();  // no victim target
  EXPECT_NO_THROW(decode_checkpoint(encode_checkpoint_unchecked(c), "run.ckpt"));
}

TEST(Checkpoint, ALayerListBeyondTheNetworkLimitIsRefusedWithoutAllocating) {
  Checkpoint c = sample();
  c.layers = {52, 4096, 4096, 4096, 8};  // over kMaxNetworkParameters; no parameters follow
  EXPECT_NE(load_error(encode_checkpoint_unchecked(c))
                .find("are not a network sar builds (at most 33554432"),
            std::string::npos);
}

/// A small episode snapshot (a 2 x 2 map, a 2-beam scan, one tag) for the fuzzer to mutate.
experiment::EpisodeSnapshot tiny_episode() {
  experiment::EpisodeSnapshot e;
  e.episode = 2;
  e.sensors = "geometric";
  e.robot.q = {0.785, -4.0, -4.0};
  e.robot.u = {0.1, 0.2, -0.3};
  e.robot.time = 12.5;
  e.robot.command.hold(0.3, 0.0);
  e.robot.step_size = 0.02;
  e.cells = std::string("\xff\xff\x00\xfe", 4);
  e.grid.state.exploring[0] = 0.5;
  e.grid.exploring_decrease = 0.25;
  e.discovered = {1};
  e.observation.pose = Pose2{-4.0, -4.0, 0.785};
  e.observation.bumps.front = true;
  e.observation.scan.range_min = 0.45;
  e.observation.scan.range_max = 5.0;
  e.observation.scan.ranges = {1.5F, -std::numeric_limits<float>::infinity()};
  e.observation.scan.bearings = {0.1, -0.1};
  e.observation.sectors = {0.45};
  e.observation.tags.resize(1);
  e.observation.tags[0].id = 3;
  e.observation.tags[0].pair = 1;
  e.observation.pairs = {1};
  e.observation.frames = 2;
  return e;
}

/// The checkpoint fuzzer's seeds (tests/fuzz/corpus/checkpoint/): tiny files a network learner
/// and a tabular learner would write, with empty rng states to keep them small.
std::vector<std::pair<std::string, Checkpoint>> fuzz_seeds() {
  Checkpoint nn;
  nn.policy = "nn";
  nn.config_hash = 0x0123456789ABCDEFULL;
  nn.step = 3;
  nn.episode = 1;
  nn.tau_max = 0.8;
  nn.tau_min = 0.01;
  nn.schedule_steps = 100;
  nn.layers = {2, 2, 2};
  for (int i = 0; i < 12; ++i) nn.parameters.push_back(0.125 * (i - 6));
  nn.momentum.assign(12, 0.0);
  nn.replay.states = {0.1, 0.2};
  nn.replay.next_states = {0.3, 0.4};
  nn.replay.actions = {0};
  nn.replay.rewards = {-0.5};
  nn.replay.victims = {std::numeric_limits<double>::quiet_NaN()};
  nn.episode_state = experiment::encode_episode(tiny_episode());
  Checkpoint tabular;
  tabular.policy = "tabular";
  tabular.step = 7;
  tabular.tau_max = 0.8;
  tabular.tau_min = 0.01;
  tabular.schedule_steps = 100;
  tabular.tabular.assign(TabularQ::kStates * TabularQ::kActions, 0.0);
  tabular.tabular[4] = 1.5;
  return {{"tiny_nn.ckpt", nn}, {"tiny_tabular.ckpt", tabular}};
}

TEST(Checkpoint, TheFuzzSeedsAreWhatThisBuildWrites) {
  const char* update = std::getenv("SAR_UPDATE_FUZZ_SEEDS");
  const fs::path dir = fs::path(SAR_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "checkpoint";
  for (const auto& [name, c] : fuzz_seeds()) {
    const std::string bytes = encode_checkpoint(c);
    if (update != nullptr && std::string(update) == "1")
      std::ofstream(dir / name, std::ios::binary) << bytes;
  }
  const auto files = test::fuzz_inputs("corpus/checkpoint");
  ASSERT_EQ(files.size(), fuzz_seeds().size());
  for (const auto& [name, c] : fuzz_seeds()) {
    const auto file =
        std::find_if(files.begin(), files.end(), [&](const auto& f) { return f.first == name; });
    ASSERT_NE(file, files.end()) << name;
    EXPECT_EQ(file->second, encode_checkpoint(c))
        << dir / name << " is not what this build writes; rerun with SAR_UPDATE_FUZZ_SEEDS=1";
    EXPECT_NO_THROW(decode_checkpoint(file->second, name));
  }
}

TEST(Checkpoint, InputsKeptFromFuzzingDecodeOrFailWithAnError) {
  // tests/fuzz/regressions/checkpoint: inputs that once crashed or hung checkpoint_fuzz.
  for (const auto& [name, bytes] : test::fuzz_inputs("regressions/checkpoint")) {
    try {
      const Checkpoint c = decode_checkpoint(bytes, name);
      // Of this build's version: encodes back to itself; older: its rewrite in this version does.
      const std::string again = encode_checkpoint(c);
      if (static_cast<std::uint8_t>(bytes[8]) == kCheckpointVersion)
        EXPECT_EQ(again, bytes) << name;
      else
        EXPECT_EQ(encode_checkpoint(decode_checkpoint(again, name)), again) << name;
      // Its episode, as the fuzzer checks it: decodes and encodes back, or is a sar::Error.
      try {
        EXPECT_EQ(experiment::encode_episode(experiment::decode_episode(c.episode_state, name)),
                  c.episode_state)
            << name << ": the episode does not encode back to its bytes";
      } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(name + ":", 0), 0U) << name << ": " << e.what();
      }
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(name + ":", 0), 0U) << name << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": not a sar::Error: " << e.what();
    }
  }
}

}  // namespace
}  // namespace sar::learning
