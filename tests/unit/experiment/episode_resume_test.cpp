// A training run stopped between two steps and continued from its checkpoint (the learner, the
// action generator and the episode snapshot, through the checkpoint's bytes, the way `sar train
// --resume` does it) takes exactly the steps the unbroken run takes, bit for bit.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/agents/rl_policy.h"
#include "engine/agents/searcher_policy.h"
#include "engine/agents/tabular_policy.h"
#include "engine/config/config.h"
#include "engine/core/error.h"
#include "engine/experiment/agent_checkpoint.h"
#include "engine/experiment/episode_runner.h"
#include "engine/experiment/training_run.h"
#include "engine/learning/boltzmann.h"
#include "engine/sensors/geometric_sensors.h"
#include "engine/world/world_generator.h"
#include "engine/world/world_loader.h"

namespace sar::experiment {
namespace {

const world::World& world_named(const std::string& name) {
  static const world::World paper =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  static const world::World two =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/two_rooms.yaml");
  // A generated search world (a tuning seed: never reported).
  static const world::World search =
      world::generate_world(world::load_generator_params(std::string(SAR_SOURCE_DIR) +
                                                         "/assets/worlds/sets/search_small.yaml"),
                            3001);
  return name == "two_rooms" ? two : name == "search" ? search : paper;
}

/// Kinect noise on, so that the sensors' random stream is part of what must carry over.
Config noisy_config() {
  Config c;
  c.kinect.noise = true;
  return c;
}

/// Every field of a step record, as hex floats: equal strings mean bit-identical steps.
std::string describe(const StepRecord& r) {
  char s[512];
  std::snprintf(s, sizeof s, "%ld %d %d %a %a %a %a %a %a %a %d %a %a %a %d%d%d %d %d", r.step,
                r.episode, static_cast<int>(r.choice.action), r.tau, r.reward.collision,
                r.reward.exploration, r.reward.victim, r.choice.q, r.choice.victim_output,
                r.coverage, r.pairs_found, r.pose.x, r.pose.y, r.pose.yaw, r.bumps.left,
                r.bumps.front, r.bumps.right, r.frames, r.exploration_complete ? 1 : 0);
  return s;
}

/// One training run of the Q-network agent, the tabular learner or the searcher in geometric
/// mode.
class TrainingRun {
 public:
  TrainingRun(const std::string& policy, std::uint64_t seed, const std::string& world = "paper",
              const Config& config = noisy_config())
      : world_(world_named(world)),
        config_(config),
        network_(config_.learning, seed),
        table_(config_.learning),
        searcher_(config_.searcher, agents::SearcherPolicy::kInputs, seed),
        sensors_(world_, sensors::CameraModel::from_config(config_.kinect), config_, seed),
        policy_name_(policy) {
    if (policy == "tabular")
      policy_ = std::make_unique<agents::TabularPolicy>(table_, config_, true);
    else if (policy == "searcher")
      policy_ = std::make_unique<agents::SearcherPolicy>(
          &searcher_, world_, config_, agents::SearcherPolicy::Mode::Learned, true);
    else
      policy_ = std::make_unique<agents::RlPolicy>(network_, world_, config_.learning, std::nullopt,
                                                   true);
    policy_->set_training(true);
    runner_ = std::make_unique<EpisodeRunner>(world_, config_, sensors_, *policy_, seed);
  }

  /// Steps first..last of a `total`-step schedule, resetting the episode when exploration is
  /// complete.
  std::vector<std::string> steps(long first, long last, long total,
                                 std::vector<long>* completions = nullptr) {
    const learning::TauSchedule tau(config_.learning.tau_max, config_.learning.tau_min, total);
    std::vector<std::string> out;
    for (long step = first; step <= last; ++step) {
      const StepRecord r = training_step(*runner_, step, tau.at(step - 1));
      out.push_back(describe(r));
      if (r.exploration_complete && completions != nullptr) completions->push_back(step);
    }
    return out;
  }

  /// The checkpoint's bytes after `step` steps, episode included, as `sar train` writes them.
  std::string checkpoint(long step, long total) {
    const learning::TauSchedule tau(config_.learning.tau_max, config_.learning.tau_min, total);
    return learning::encode_checkpoint(
        make_checkpoint(config_, agent(), tau, step, runner_->episode(), *runner_));
  }

  /// Continues from checkpoint() bytes, as `sar train --resume` does.
  void resume(const std::string& bytes) {
    const learning::Checkpoint c = learning::decode_checkpoint(bytes, "run.ckpt");
    AgentState st = agent();
    restore_checkpoint(c, "run.ckpt", config_, st, true);
    runner_->restore(decode_episode(c.episode_state, "run.ckpt"), "run.ckpt");
  }

  EpisodeRunner& runner() { return *runner_; }

 private:
  AgentState agent() {
    AgentState st;
    st.policy = policy_name_;
    st.network = &network_;
    st.table = &table_;
    st.searcher = &searcher_;
    st.rng = &runner_->rng();
    return st;
  }

  const world::World& world_;
  Config config_;
  learning::QLearner network_;
  learning::TabularQ table_;
  learning::GoalLearner searcher_;
  sensors::GeometricSensors sensors_;
  std::string policy_name_;
  std::unique_ptr<agents::Policy> policy_;
  std::unique_ptr<EpisodeRunner> runner_;
};

/// The unbroken run's steps k+1..total against a run stopped after step k and resumed in a
/// freshly built process-alike (new robot, sensors, learner, runner).
void expect_resume_matches(const std::string& policy, std::uint64_t seed, long k, long total,
                           const Config& config = noisy_config(),
                           const std::string& world = "paper") {
  TrainingRun unbroken(policy, seed, world, config);
  unbroken.runner().reset_episode();
  unbroken.steps(1, k, total);
  const std::string ckpt = unbroken.checkpoint(k, total);
  const std::vector<std::string> expected = unbroken.steps(k + 1, total, total);

  TrainingRun resumed(policy, seed + 1000, world, config);  // another seed and history
  resumed.runner().reset_episode();
  resumed.steps(1, 3, total);  // and another history
  resumed.resume(ckpt);
  const std::vector<std::string> got = resumed.steps(k + 1, total, total);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    ASSERT_EQ(got[i], expected[i]) << policy << " seed " << seed << ": resumed after step " << k
                                   << ", first difference at step " << k + 1 + static_cast<long>(i);
  // And they end in the same state: learner, generator, episode and the policy's memory of it.
  EXPECT_TRUE(resumed.checkpoint(total, total) == unbroken.checkpoint(total, total))
      << policy << " seed " << seed << ": the runs end in different checkpoints";
}

TEST(EpisodeResume, AResumedNetworkRunTakesTheUnbrokenRunsStepsBitForBit) {
  expect_resume_matches("rl", 4, 37, 120);
}

TEST(EpisodeResume, AResumedRunWithDetectionFaultsTakesTheUnbrokenRunsStepsBitForBit) {
  // The faults' frame counter, dropout and confirmation streaks carry over with the noise.
  Config c = noisy_config();
  c.detection.miss_rate = 0.2;
  c.detection.misclassification_rate = 0.1;
  c.detection.false_positive_rate = 0.1;
  c.detection.dropout_rate = 0.05;
  c.detection.confirm_frames = 2;
  expect_resume_matches("rl", 6, 41, 120, c);
}

TEST(EpisodeResume, AResumedTabularRunTakesTheUnbrokenRunsStepsBitForBit) {
  expect_resume_matches("tabular", 5, 61, 120);
}

/// The searcher's training: episodes capped, so that the resumed run crosses into a new one.
Config searcher_config() {
  Config c = noisy_config();
  c.episode.train_max_steps = 90;
  return c;
}

TEST(EpisodeResume, AResumedSearcherRunInASearchWorldTakesTheUnbrokenRunsStepsBitForBit) {
  // Mid-option, with features seen, a goal and a searched area, and a learner that replays.
  expect_resume_matches("searcher", 7, 53, 150, searcher_config(), "search");
}

TEST(EpisodeResume, AResumedSearcherRunInThePaperRoomTakesTheUnbrokenRunsStepsBitForBit) {
  expect_resume_matches("searcher", 8, 29, 110, searcher_config(), "paper");
}

TEST(EpisodeResume, AResumeRightAfterAnEpisodeEndedContinuesTheNewEpisode) {
  // Find a step where exploration completed (and the map and pose were reset), then stop there.
  TrainingRun probe("rl", 2);
  probe.runner().reset_episode();
  std::vector<long> completions;
  probe.steps(1, 800, 800, &completions);
  ASSERT_FALSE(completions.empty())
      << "no episode completed exploration in 800 steps: the test shows nothing";
  const long k = completions.front();
  expect_resume_matches("rl", 2, k, std::min(800L, k + 60));
}

TEST(EpisodeResume, AnEpisodeOfAnotherWorldIsRefusedAndChangesNothing) {
  TrainingRun paper("rl", 1);
  paper.runner().reset_episode();
  paper.steps(1, 5, 50);
  const std::string ckpt = paper.checkpoint(5, 50);

  TrainingRun other("rl", 1, "two_rooms");
  other.runner().reset_episode();
  const EpisodeSnapshot before = other.runner().snapshot();
  const learning::Checkpoint c = learning::decode_checkpoint(ckpt, "run.ckpt");
  try {
    other.runner().restore(decode_episode(c.episode_state, "run.ckpt"), "run.ckpt");
    ADD_FAILURE() << "an episode of another world was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "run.ckpt: the saved episode does not fit this world and config: ", 0),
              0U)
        << e.what();
  }
  EXPECT_TRUE(encode_episode(other.runner().snapshot()) == encode_episode(before))
      << "the refused restore changed the runner";
}

TEST(EpisodeResume, ASnapshotOfOneRunnerRestoresExactlyIntoAnother) {
  TrainingRun a("rl", 3);
  a.runner().reset_episode();
  a.steps(1, 20, 50);
  const EpisodeSnapshot s = a.runner().snapshot();
  TrainingRun b("rl", 9);
  b.runner().reset_episode();
  b.runner().restore(s, "x");
  EXPECT_TRUE(encode_episode(b.runner().snapshot()) == encode_episode(s)) << "the snapshots differ";
  EXPECT_EQ(b.runner().coverage(), a.runner().coverage());
  EXPECT_EQ(b.runner().state(), a.runner().state());
  EXPECT_EQ(b.runner().episode(), a.runner().episode());
}

TEST(EpisodeResume, ASearchersSnapshotRestoresExactlyIntoAnotherRunner) {
  TrainingRun a("searcher", 3, "search", searcher_config());
  a.runner().reset_episode();
  a.steps(1, 40, 100);
  const EpisodeSnapshot s = a.runner().snapshot();
  ASSERT_FALSE(s.searched.empty());
  ASSERT_FALSE(s.policy.empty());
  TrainingRun b("searcher", 9, "search", searcher_config());
  b.runner().reset_episode();
  b.runner().restore(s, "x");
  const EpisodeSnapshot r = b.runner().snapshot();
  EXPECT_TRUE(r.policy == s.policy) << "the policy memories differ";
  EXPECT_TRUE(r.searched == s.searched) << "the searched areas differ";
  EXPECT_TRUE(r.cells == s.cells) << "the maps differ";
  EXPECT_TRUE(encode_episode(r) == encode_episode(s)) << "the snapshots differ";
  EXPECT_EQ(b.runner().episode_steps(), 40);
}

TEST(EpisodeResume, ASearcherMemoryThatDoesNotFitIsRefusedAndChangesNothing) {
  TrainingRun a("searcher", 3, "search", searcher_config());
  a.runner().reset_episode();
  a.steps(1, 30, 100);
  TrainingRun b("searcher", 5, "search", searcher_config());
  b.runner().reset_episode();
  b.steps(1, 10, 100);
  const std::string before = encode_episode(b.runner().snapshot());
  EpisodeSnapshot s = a.runner().snapshot();
  std::string memory = s.policy;
  for (const std::string& bad : {memory.substr(0, memory.size() - 1), memory + "x"}) {
    s.policy = bad;
    try {
      b.runner().restore(s, "run.ckpt");
      ADD_FAILURE() << "a searcher memory of " << bad.size() << " bytes was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("run.ckpt: corrupt searcher memory: ", 0), 0U)
          << e.what();
    }
    EXPECT_TRUE(encode_episode(b.runner().snapshot()) == before)
        << "the refused restore changed the runner";
  }
  // A memory for a policy that keeps none.
  TrainingRun rl("rl", 3, "search", searcher_config());
  rl.runner().reset_episode();
  s.policy = memory;
  s.searched.clear();
  EXPECT_THROW(rl.runner().restore(s, "run.ckpt"), InputError);
}

}  // namespace
}  // namespace sar::experiment
