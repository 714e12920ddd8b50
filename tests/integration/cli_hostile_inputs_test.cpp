// Hostile inputs through the real `sar`: each is one "error: ..." line naming the file (or the
// flags), exit status 2, and never an abort, a hang or an allocation that cannot succeed.
// Checkpoints with a valid checksum but contents no learner can use, FIFOs and symbolic-link
// loops as inputs, outputs that name one file, control characters in echoed text, worlds, maps
// and networks too large to hold, specs naming malformed worlds or too many runs.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/learning/checkpoint.h"

namespace sar::test {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string err;  ///< stderr
};

/// Runs `sar ARGS` through the shell, with a 60 s limit (a hang shows as status 124).
Result sar(const std::string& args) {
  const std::string err_file = testing::TempDir() + "/sar_hostile_" + std::to_string(::getpid());
  const std::string cmd = "timeout 60 " + std::string(SAR_BINARY) + " " + args +
                          " > /dev/null 2> " + err_file + " < /dev/null";
  const int st = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(err_file);
  std::ostringstream text;
  text << in.rdbuf();
  r.err = text.str();
  fs::remove(err_file);
  return r;
}

/// Expects exit status 2 and exactly one stderr line, "error: " then something containing
/// `part`.
void expect_refused(const Result& r, const std::string& part, const std::string& what) {
  EXPECT_EQ(r.status, 2) << what << ": " << r.err;
  ASSERT_FALSE(r.err.empty()) << what;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << what << ": not one line: " << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0U) << what << ": " << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << what << ": " << r.err;
}

class CliHostileInputs : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           ("sar_hostile_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  static std::string read(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  fs::path dir_;
};

// A small network and replay buffer, so that the checkpoint a real training run writes is tiny.
constexpr const char* kSmallLearner = "learning:\n  hidden: [4]\n  replay_capacity: 8\n";

TEST_F(CliHostileInputs, ACheckpointWithAValidChecksumButUnusableContentsIsRefusedByEveryLoader) {
  const std::string config = write("small.yaml", kSmallLearner);
  ASSERT_EQ(sar("train --steps 4 --seed 3 --sensors geometric --config " + config + " --save " +
                path("good.ckpt"))
                .status,
            0);
  const learning::Checkpoint good = learning::load_checkpoint(path("good.ckpt"));
  ASSERT_EQ(good.replay.actions.size(), 4U);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    std::string name;
    std::function<void(learning::Checkpoint&)> edit;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"action_big", [](auto& c) { c.replay.actions[0] = 1000000; },
       "replay action 1000000 (transition 0) is not one of the network's 7 motions"},
      {"action_negative", [](auto& c) { c.replay.actions[2] = -7; },
       "replay action -7 (transition 2) is not one of the network's 7 motions"},
      {"weight_nan", [&](auto& c) { c.parameters[5] = nan; }, "parameters[5] is nan"},
      {"weight_huge", [](auto& c) { c.parameters[0] = 1e300; }, "parameters[0] is 1e+300"},
      {"state_nan", [&](auto& c) { c.replay.states[1] = nan; }, "replay states[1] is nan"},
      {"reward_nan", [&](auto& c) { c.replay.rewards[3] = nan; }, "replay rewards[3] is nan"},
      {"cursor", [](auto& c) { c.replay.cursor = 99; }, "replay cursor 99 past its 4"},
      {"rng", [](auto& c) { c.rng_state = "not a generator"; },
       "rng state is not a std::mt19937_64 state"},
  };
  for (const Case& k : cases) {
    learning::Checkpoint c = good;
    k.edit(c);
    const std::string file = write(k.name + ".ckpt", learning::encode_checkpoint_unchecked(c));
    expect_refused(sar("eval --policy rl --max-steps 3 --sensors geometric --config " + config +
                       " --load " + file),
                   file + ": ", "eval " + k.name);
    expect_refused(sar("eval --policy rl --max-steps 3 --sensors geometric --config " + config +
                       " --load " + file),
                   k.message, "eval " + k.name);
    expect_refused(sar("train --steps 10 --seed 3 --sensors geometric --config " + config +
                       " --resume " + file + " --save " + path("out.ckpt")),
                   k.message, "train --resume " + k.name);
    expect_refused(sar("gui --headless --steps 2 --sensors geometric --config " + config +
                       " --load " + file + " --screenshot " + path("gui.png")),
                   k.message, "gui --load " + k.name);
  }
  EXPECT_FALSE(fs::exists(path("out.ckpt")));
}

TEST_F(CliHostileInputs, AFifoOrADeviceIsRefusedAtOnceInsteadOfHanging) {
  const std::string fifo = path("pipe.yaml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(sar("render --world " + fifo + " --out " + path("x.png")),
                 fifo + ": is not a regular file (a FIFO): give a world file", "--world FIFO");
  expect_refused(sar("render --config " + fifo + " --out " + path("x.png")),
                 fifo + ": is not a regular file (a FIFO): give a config file", "--config FIFO");
  expect_refused(sar("eval --sensors geometric --load " + fifo),
                 fifo + ": is not a regular file (a FIFO): give a checkpoint file", "--load FIFO");
  expect_refused(sar("train --steps 5 --sensors geometric --resume " + fifo),
                 "is not a regular file (a FIFO)", "--resume FIFO");
  expect_refused(sar("experiment run " + fifo + " --out " + path("x")),
                 "is not a regular file (a FIFO)", "spec FIFO");
  expect_refused(sar("render --world /dev/zero --out " + path("x.png")),
                 "/dev/zero: is not a regular file (a character device)", "/dev/zero");
}

TEST_F(CliHostileInputs, ASymbolicLinkLoopIsCalledOneAndAMissingFileIsMissing) {
  fs::create_symlink(path("b"), path("a"));
  fs::create_symlink(path("a"), path("b"));
  expect_refused(sar("render --config " + path("a") + " --out " + path("x.png")),
                 path("a") + ": a loop of symbolic links, not a file", "config loop");
  expect_refused(sar("eval --sensors geometric --load " + path("a")),
                 path("a") + ": a loop of symbolic links, not a file", "checkpoint loop");
  expect_refused(sar("eval --sensors geometric --load " + path("none.ckpt")),
                 path("none.ckpt") + ": no such file", "missing checkpoint");
}

TEST_F(CliHostileInputs, DeepNestingNamesTheDepthAndTheLine) {
  const std::string deep = write("deep.yaml", "kinect:\n  width: " + std::string(100000, '[') +
                                                  std::string(100000, ']') + "\n");
  expect_refused(sar("render --config " + deep + " --out " + path("x.png")),
                 deep + ":2: YAML error: lists or maps nested 500 deep here", "deep YAML");
}

TEST_F(CliHostileInputs, TwoOutputsOfOneCommandOrAnOutputOverItsInputAreRefused) {
  const std::string same = path("same.out");
  expect_refused(sar("train --steps 5 --sensors geometric --save " + same + " --log " + same),
                 "--save and --log name the same file (" + same + ")", "--save = --log");
  fs::create_symlink(same, path("link.out"));
  expect_refused(
      sar("train --steps 5 --sensors geometric --save " + same + " --log " + path("link.out")),
      "--save and --log name the same file", "--log a link to --save");
  expect_refused(
      sar("train --steps 5 --sensors geometric --save " + same + " --log " + same + ".partial"),
      "one is where the other's unfinished output goes", "--log = --save.partial");
  const std::string config = write("small.yaml", kSmallLearner);
  ASSERT_EQ(
      sar("train --steps 2 --sensors geometric --config " + config + " --save " + path("a.ckpt"))
          .status,
      0);
  const std::string before = read(path("a.ckpt"));
  expect_refused(sar("eval --sensors geometric --config " + config + " --load " + path("a.ckpt") +
                     " --out " + path("a.ckpt")),
                 "--out: " + path("a.ckpt") + " is the --load input", "--out over --load");
  expect_refused(sar("render --out " + config + " --config " + config), "is the --config input",
                 "render over its config");
  EXPECT_EQ(read(path("a.ckpt")), before);
  EXPECT_FALSE(fs::exists(same));
  // A run continued in place is allowed: --save over the checkpoint it resumes.
  EXPECT_EQ(sar("train --steps 4 --sensors geometric --config " + config + " --resume " +
                path("a.ckpt") + " --save " + path("a.ckpt"))
                .status,
            0);
}

TEST_F(CliHostileInputs, ControlCharactersInEchoedTextStayOnOneLine) {
  // printf makes the control characters (the shell that runs sar is sh, without $'...').
  expect_refused(sar("world generate --seed 1 --name \"$(printf 'evil\\nwalls: []\\n#')\" --out " +
                     path("w.yaml")),
                 "name 'evil\\nwalls: []\\n#' may hold only", "--name with newlines");
  expect_refused(sar("render --world \"$(printf '" + path("no") + "\\nsuch\\033[31m')\" --out " +
                     path("x.png")),
                 "no\\nsuch\\x1b[31m: no such file", "a path with a newline and an escape");
  EXPECT_FALSE(fs::exists(path("w.yaml")));
}

TEST_F(CliHostileInputs, SizesThatCannotFitAreRefusedUpFrontWithTheNumber) {
  // A 1000 x 1000 m room.
  const std::string world =
      write("huge.yaml",
            "name: huge\n"
            "walls:\n"
            "  - {name: n, center: [0, 500.1], size: [1000.4, 0.2], height: 1}\n"
            "  - {name: s, center: [0, -500.1], size: [1000.4, 0.2], height: 1}\n"
            "  - {name: e, center: [500.1, 0], size: [0.2, 1000.4], height: 1}\n"
            "  - {name: w, center: [-500.1, 0], size: [0.2, 1000.4], height: 1}\n"
            "start: {x: 0, y: 0, yaw: 0}\n");
  expect_refused(sar("eval --policy frontier --sensors geometric --max-steps 5 --world " + world),
                 "the cost-map would be 20,008 x 20,008 = 400,320,064 cells; sar maps at most "
                 "33,554,432",
                 "1000 m world");
  const std::string fine = write("fine.yaml", "mapping:\n  resolution: 0.0001\n");
  expect_refused(sar("eval --policy frontier --sensors geometric --max-steps 5 --config " + fine),
                 "104,000 x 104,000 = 10,816,000,000 cells", "resolution 0.0001");
  std::string hidden = "learning:\n  hidden: [4096";
  for (int i = 1; i < 40; ++i) hidden += ", 4096";
  const std::string deep = write("deep_net.yaml", hidden + "]\n");
  expect_refused(sar("eval --sensors geometric --max-steps 5 --config " + deep),
                 deep +
                     ":2: learning.hidden [4096, 4096, 4096, 4096, ... (40 layers)] makes a "
                     "network of 654,721,032 parameters; the most sar trains is 33,554,432",
                 "40 layers of 4096");
}

TEST_F(CliHostileInputs, ConfigErrorsOfTheExplorationGridNameTheFileAndLine) {
  const std::string config = write("grid.yaml", "mapping:\n  grid_cells: 7\n");
  expect_refused(sar("eval --policy random --sensors geometric --max-steps 2 --config " + config),
                 config + ":2: mapping.grid_cells: must be 5", "grid_cells 7");
}

TEST_F(CliHostileInputs, ASpecNamingAMalformedWorldIsRefusedBeforeAnyRun) {
  const std::string broken = write("broken.yaml", "name: broken\nwalls: [}\n");
  const std::string spec = write("spec.yaml",
                                 "name: bad\nsensors: geometric\nseeds: [1]\n"
                                 "arms:\n  - {name: frontier, policy: frontier}\n"
                                 "worlds:\n  - " SAR_SOURCE_DIR
                                 "/assets/worlds/paper_room.yaml\n"
                                 "  - broken.yaml\n");
  expect_refused(sar("experiment run " + spec + " --out " + path("out")),
                 spec + ":8: worlds[1]: " + broken + ":2: YAML error", "malformed world");
  EXPECT_FALSE(fs::exists(path("out"))) << "nothing ran";
}

TEST_F(CliHostileInputs, ASpecOfMoreRunsThanThePlanLimitIsRefusedAtOnce) {
  std::string arms;
  for (int i = 0; i < 11; ++i) arms += "  - {name: f" + std::to_string(i) + ", policy: frontier}\n";
  const std::string spec = write(
      "spec.yaml", "name: many\nsensors: geometric\nseeds: {first: 1, count: 100000}\narms:\n" +
                       arms + "worlds:\n  - " SAR_SOURCE_DIR "/assets/worlds/paper_room.yaml\n");
  expect_refused(sar("experiment run " + spec + " --out " + path("out")),
                 "11 arms x 1 worlds x 1 conditions x 100000 seeds is 1,100,000 runs; one spec "
                 "plans at most 1,000,000",
                 "too many runs");
}

TEST_F(CliHostileInputs, TheSweepsLastProgressLineCountsEveryRun) {
  const std::string spec = write("spec.yaml",
                                 "name: three\nsensors: geometric\nseeds: [1, 2, 3]\nmax_steps: 5\n"
                                 "arms:\n  - {name: frontier, policy: frontier}\n"
                                 "worlds:\n  - " SAR_SOURCE_DIR "/assets/worlds/paper_room.yaml\n");
  const Result r = sar("experiment run " + spec + " --out " + path("out") + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  std::string last;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);)
    if (line.find("experiment three:") == 0) last = line;
  EXPECT_NE(last.find("runs 3/3"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sar::test
