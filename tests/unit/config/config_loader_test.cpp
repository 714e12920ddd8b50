// The config loader: paper.yaml is the built-in defaults; bad keys and values are located errors.
#include "engine/config/config_loader.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "engine/config/config_hash.h"
#include "engine/core/error.h"
#include "tests/support/error_message.h"
#include "tests/support/fuzz_inputs.h"

namespace sar {
namespace {

const std::string kPaperConfig = std::string(SAR_SOURCE_DIR) + "/assets/config/paper.yaml";

std::string error_of(const std::string& text) {
  return test::error_message_of([&] { parse_config(text, "c.yaml"); }, text);
}

/// Every field of a Config except `source`, compared one by one so a failure names the field.
void expect_same(const Config& a, const Config& b) {
  EXPECT_EQ(a.robot.radius, b.robot.radius);
  EXPECT_EQ(a.robot.base_height, b.robot.base_height);
  EXPECT_EQ(a.robot.mass, b.robot.mass);
  EXPECT_EQ(a.robot.forward_speed, b.robot.forward_speed);
  EXPECT_EQ(a.robot.turn_rate, b.robot.turn_rate);
  EXPECT_EQ(a.kinect.width, b.kinect.width);
  EXPECT_EQ(a.kinect.height, b.kinect.height);
  EXPECT_EQ(a.kinect.horizontal_fov_deg, b.kinect.horizontal_fov_deg);
  EXPECT_EQ(a.kinect.mount_x, b.kinect.mount_x);
  EXPECT_EQ(a.kinect.mount_y, b.kinect.mount_y);
  EXPECT_EQ(a.kinect.mount_z, b.kinect.mount_z);
  EXPECT_EQ(a.kinect.depth_min, b.kinect.depth_min);
  EXPECT_EQ(a.kinect.depth_max, b.kinect.depth_max);
  EXPECT_EQ(a.kinect.noise, b.kinect.noise);
  EXPECT_EQ(a.scan.scan_height, b.scan.scan_height);
  EXPECT_EQ(a.scan.range_min, b.scan.range_min);
  EXPECT_EQ(a.scan.range_max, b.scan.range_max);
  EXPECT_EQ(a.scan.sectors, b.scan.sectors);
  EXPECT_EQ(a.detector.family, b.detector.family);
  EXPECT_EQ(a.detector.decimate, b.detector.decimate);
  EXPECT_EQ(a.detector.sigma, b.detector.sigma);
  EXPECT_EQ(a.detector.threads, b.detector.threads);
  EXPECT_EQ(a.detector.refine_edges, b.detector.refine_edges);
  EXPECT_EQ(a.detector.regions, b.detector.regions);
  EXPECT_EQ(a.learning.hidden, b.learning.hidden);
  EXPECT_EQ(a.learning.alpha_nn, b.learning.alpha_nn);
  EXPECT_EQ(a.learning.beta_nn, b.learning.beta_nn);
  EXPECT_EQ(a.learning.alpha_rl, b.learning.alpha_rl);
  EXPECT_EQ(a.learning.gamma, b.learning.gamma);
  EXPECT_EQ(a.learning.tau_max, b.learning.tau_max);
  EXPECT_EQ(a.learning.tau_min, b.learning.tau_min);
  EXPECT_EQ(a.learning.forward_weight, b.learning.forward_weight);
  EXPECT_EQ(a.learning.tabular_proximity, b.learning.tabular_proximity);
  EXPECT_EQ(a.learning.replay, b.learning.replay);
  EXPECT_EQ(a.learning.replay_capacity, b.learning.replay_capacity);
  EXPECT_EQ(a.learning.tag_inputs, b.learning.tag_inputs);
  EXPECT_EQ(a.learning.frontier_cue, b.learning.frontier_cue);
  EXPECT_EQ(a.episode.coverage_complete, b.episode.coverage_complete);
  EXPECT_EQ(a.episode.eval_max_steps, b.episode.eval_max_steps);
  EXPECT_EQ(a.episode.train_max_steps, b.episode.train_max_steps);
  EXPECT_EQ(a.episode.learn_during_eval, b.episode.learn_during_eval);
  EXPECT_EQ(a.mapping.resolution, b.mapping.resolution);
  EXPECT_EQ(a.mapping.grid_cells, b.mapping.grid_cells);
  EXPECT_EQ(a.mapping.grid_cell_size, b.mapping.grid_cell_size);
  EXPECT_EQ(a.sim.accuracy, b.sim.accuracy);
  EXPECT_EQ(a.sim.max_step, b.sim.max_step);
  EXPECT_EQ(a.sim.control_period, b.sim.control_period);
  EXPECT_EQ(a.sim.sensor_period, b.sim.sensor_period);
  EXPECT_EQ(a.sim.forward_distance, b.sim.forward_distance);
  EXPECT_EQ(a.sim.timeout_factor, b.sim.timeout_factor);
  EXPECT_EQ(a.sim.bump_force, b.sim.bump_force);
  EXPECT_EQ(a.sim.contact_stiffness, b.sim.contact_stiffness);
  EXPECT_EQ(a.sim.contact_dissipation, b.sim.contact_dissipation);
  EXPECT_EQ(a.sim.contact_friction, b.sim.contact_friction);
  EXPECT_EQ(a.sim.traction, b.sim.traction);
  EXPECT_EQ(a.sim.integrator, b.sim.integrator);
  EXPECT_EQ(a.rewards.bump, b.rewards.bump);
  EXPECT_EQ(a.rewards.proximity_distance, b.rewards.proximity_distance);
  EXPECT_EQ(a.rewards.proximity_penalty, b.rewards.proximity_penalty);
  EXPECT_EQ(a.rewards.forward, b.rewards.forward);
  EXPECT_EQ(a.rewards.exploration, b.rewards.exploration);
  EXPECT_EQ(a.rewards.victim, b.rewards.victim);
  EXPECT_EQ(a.rewards.frontier_progress, b.rewards.frontier_progress);
  EXPECT_EQ(a.frontier.min_cluster_size, b.frontier.min_cluster_size);
  EXPECT_EQ(a.frontier.size_weight, b.frontier.size_weight);
  EXPECT_EQ(a.frontier.inflation_margin, b.frontier.inflation_margin);
  EXPECT_EQ(a.frontier.clearance_distance, b.frontier.clearance_distance);
  EXPECT_EQ(a.frontier.clearance_cost, b.frontier.clearance_cost);
  EXPECT_EQ(a.frontier.lookahead, b.frontier.lookahead);
  EXPECT_EQ(a.frontier.heading_tolerance, b.frontier.heading_tolerance);
  EXPECT_EQ(a.frontier.target_radius, b.frontier.target_radius);
  EXPECT_EQ(a.frontier.no_progress_steps, b.frontier.no_progress_steps);
  EXPECT_EQ(a.frontier.bump_limit, b.frontier.bump_limit);
  EXPECT_EQ(a.frontier.blacklist_radius, b.frontier.blacklist_radius);
  EXPECT_EQ(a.frontier.search_range, b.frontier.search_range);
}

TEST(ConfigLoader, PaperYamlIsExactlyTheBuiltInDefaults) {
  const Config c = load_config(kPaperConfig);
  EXPECT_EQ(c.source, kPaperConfig);
  expect_same(c, Config{});
}

TEST(ConfigLoader, PaperYamlSpellsOutEveryField) {
  // The same field list expect_same() compares: paper.yaml leaves none to the defaults.
  const std::map<std::string, std::set<std::string>> fields = {
      {"robot", {"radius", "base_height", "mass", "forward_speed", "turn_rate"}},
      {"kinect",
       {"width", "height", "horizontal_fov_deg", "mount_x", "mount_y", "mount_z", "depth_min",
        "depth_max", "noise", "rgb"}},
      {"kinect.rgb",
       {"level", "shading", "read_noise", "shot_noise", "exposure_time", "exposure_jitter"}},
      {"scan", {"scan_height", "range_min", "range_max", "sectors"}},
      {"detector", {"family", "decimate", "sigma", "threads", "refine_edges", "regions"}},
      {"detection",
       {"miss_rate", "false_positive_rate", "false_positive_ids", "misclassification_rate",
        "dropout_rate", "dropout_frames", "confirm_frames", "rate_table"}},
      {"learning",
       {"hidden", "alpha_nn", "beta_nn", "alpha_rl", "gamma", "tau_max", "tau_min",
        "forward_weight", "replay", "replay_capacity", "tabular_proximity", "tag_inputs",
        "frontier_cue"}},
      {"episode", {"coverage_complete", "eval_max_steps", "train_max_steps", "learn_during_eval"}},
      {"mapping", {"resolution", "grid_cells", "grid_cell_size"}},
      {"sim",
       {"accuracy", "max_step", "control_period", "sensor_period", "forward_distance",
        "timeout_factor", "bump_force", "contact_stiffness", "contact_dissipation",
        "contact_friction", "traction", "integrator"}},
      {"rewards",
       {"bump", "proximity_distance", "proximity_penalty", "forward", "exploration", "victim",
        "frontier_progress"}},
      {"frontier",
       {"min_cluster_size", "size_weight", "inflation_margin", "clearance_distance",
        "clearance_cost", "lookahead", "heading_tolerance", "target_radius", "no_progress_steps",
        "bump_limit", "blacklist_radius", "search_range"}},
  };
  const YAML::Node root = YAML::LoadFile(kPaperConfig);
  std::map<std::string, std::set<std::string>> found;
  for (const auto& section : root)
    for (const auto& key : section.second) {
      found[section.first.Scalar()].insert(key.first.Scalar());
      if (key.second.IsMap())  // a nested section (kinect.rgb)
        for (const auto& sub : key.second)
          found[section.first.Scalar() + "." + key.first.Scalar()].insert(sub.first.Scalar());
    }
  EXPECT_EQ(found, fields);
}

TEST(ConfigLoader, StartsFromTheDefaultsAndOverridesWhatTheFileGives) {
  const Config c = parse_config(
      "learning:\n  gamma: 0.5\n  hidden: [64, 32]\nkinect: {noise: true, width: 320}\n", "c.yaml");
  EXPECT_EQ(c.source, "c.yaml");
  EXPECT_DOUBLE_EQ(c.learning.gamma, 0.5);
  EXPECT_EQ(c.learning.hidden, (std::vector<int>{64, 32}));
  EXPECT_TRUE(c.kinect.noise);
  EXPECT_EQ(c.kinect.width, 320);
  EXPECT_EQ(c.kinect.height, 480);
  EXPECT_DOUBLE_EQ(c.learning.alpha_nn, 0.3);
  EXPECT_EQ(c.detector.family, "tag36h11");
}

TEST(ConfigLoader, RejectsAnEmptyFile) { EXPECT_EQ(error_of(""), "c.yaml: empty file"); }

TEST(ConfigLoader, RejectsAFileOfOnlyComments) {
  EXPECT_EQ(error_of("# nothing\n# set\n"), "c.yaml: empty file (nothing but comments)");
}

TEST(ConfigLoader, RejectsAMissingFileNamingThePath) {
  const auto path =
      (std::filesystem::path(testing::TempDir()) / "sar_config_nowhere.yaml").string();
  try {
    load_config(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": no such file");
  }
}

TEST(ConfigLoader, RefusesAnEndlessDeviceWithoutReadingIt) {
  EXPECT_EQ(test::error_message_of([] { load_config("/dev/zero"); }, "/dev/zero"),
            "/dev/zero: is not a regular file (a character device): give a config file");
}

TEST(ConfigLoader, LoadConfigNamesThePathInLocatedErrors) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "sar_config_loader";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bad.yaml").string();
  std::ofstream(path) << "# tuned\nlearning:\n  gamma: 1.5\n";
  try {
    load_config(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: learning.gamma must be in [0, 1), got 1.5");
  }
}

TEST(ConfigLoader, RejectsAnUnknownSection) {
  EXPECT_EQ(error_of("robot: {radius: 0.2}\nlidar: {range: 5}\n"),
            "c.yaml:2: unknown key 'lidar' (expected one of: robot, kinect, scan, detector, "
            "detection, learning, episode, mapping, sim, rewards, frontier, searcher)");
}

TEST(ConfigLoader, RejectsAnUnknownKey) {
  EXPECT_EQ(error_of("kinect:\n  width: 640\n  fov: 57\n"),
            "c.yaml:3: kinect: unknown key 'fov' (expected one of: width, height, "
            "horizontal_fov_deg, mount_x, "
            "mount_y, mount_z, depth_min, depth_max, noise, rgb)");
}

TEST(ConfigLoader, AConfigWrittenAsYamlReadsBackToTheSameConfig) {
  const Config every =
      load_config(std::string(SAR_SOURCE_DIR) + "/tests/unit/config/every_field.yaml");
  const Config back = parse_config(config_yaml(every), "written.yaml");
  EXPECT_EQ(canonical_text(back), canonical_text(every));
  EXPECT_EQ(back.detector.threads, every.detector.threads) << "unhashed fields too";
  EXPECT_EQ(back.detection.rate_table, every.detection.rate_table);
  EXPECT_EQ(canonical_text(parse_config(config_yaml(Config{}), "d.yaml")),
            canonical_text(Config{}));
}

TEST(ConfigLoader, ReadsTheKinectRgbSectionNestedInKinect) {
  const Config c = parse_config(
      "kinect:\n  width: 320\n  rgb:\n    level: medium\n    read_noise: 2\n", "c.yaml");
  EXPECT_EQ(c.kinect.width, 320);
  EXPECT_EQ(c.kinect_rgb.level, "medium");
  EXPECT_EQ(c.kinect_rgb.read_noise, 2.0);
}

TEST(ConfigLoader, RejectsAnUnknownCameraLevelWithItsLine) {
  EXPECT_EQ(error_of("kinect:\n  rgb:\n    level: blurry\n"),
            "c.yaml:3: kinect.rgb.level: 'blurry' is not one of clean, low, medium, high");
}

TEST(ConfigLoader, RejectsAnUnknownIntegratorWithItsLine) {
  EXPECT_EQ(error_of("sim:\n  accuracy: 0.001\n  integrator: rk4\n"),
            "c.yaml:3: sim.integrator: 'rk4' is not one of rk3, rkm, rkf, rk2, euler2");
}

TEST(ConfigLoader, RejectsAnUnknownKeyOfTheKinectRgbSection) {
  EXPECT_EQ(error_of("kinect:\n  rgb:\n    noise: 3\n"),
            "c.yaml:3: kinect.rgb: unknown key 'noise' (expected one of: level, shading, "
            "read_noise, shot_noise, exposure_time, exposure_jitter)");
}

TEST(ConfigLoader, RejectsAFaultRateAboveOne) {
  EXPECT_EQ(error_of("detection:\n  miss_rate: 1.5\n"),
            "c.yaml:2: detection.miss_rate must be in [0, 1], got 1.5");
}

TEST(ConfigLoader, RejectsADuplicateKey) {
  EXPECT_EQ(error_of("scan:\n  sectors: 11\n  sectors: 12\n"),
            "c.yaml:3: scan: duplicate key 'sectors' (first at line 2)");
}

TEST(ConfigLoader, RejectsAGammaOfOneOrMore) {
  EXPECT_EQ(error_of("learning:\n  gamma: 1.5\n"),
            "c.yaml:2: learning.gamma must be in [0, 1), got 1.5");
}

TEST(ConfigLoader, RejectsANegativeOrFractionalReplayCount) {
  EXPECT_EQ(error_of("learning:\n  replay: -1\n"),
            "c.yaml:2: learning.replay must be in [0, 1000], got -1");
  EXPECT_NE(error_of("learning:\n  replay: 2.5\n").find("learning.replay"), std::string::npos);
  EXPECT_EQ(error_of("learning:\n  replay_capacity: 0\n"),
            "c.yaml:2: learning.replay_capacity must be in [1, 100000], got 0");
}

TEST(ConfigLoader, RejectsTauMinAboveTauMax) {
  EXPECT_EQ(error_of("learning:\n  tau_max: 0.1\n  tau_min: 0.2\n"),
            "c.yaml:3: learning.tau_min (0.2) must be <= learning.tau_max (0.1)");
  EXPECT_EQ(error_of("learning:\n  tau_max: 0.005\n"),
            "c.yaml:2: learning.tau_min (0.01) must be <= learning.tau_max (0.005)");
  EXPECT_EQ(error_of("learning:\n  tau_min: 0\n"), "c.yaml:2: learning.tau_min must be > 0, got 0");
}

TEST(ConfigLoader, RejectsAnotherTagFamily) {
  EXPECT_EQ(error_of("detector:\n  family: tag25h9\n"),
            "c.yaml:2: detector.family: 'tag25h9' is not supported (the tags are tag36h11)");
}

TEST(ConfigLoader, RejectsAFieldOfViewOutsideZeroTo180) {
  EXPECT_EQ(error_of("kinect: {horizontal_fov_deg: 180}\n"),
            "c.yaml:1: kinect.horizontal_fov_deg must be in (0, 180), got 180");
}

TEST(ConfigLoader, RejectsADepthRangeThatIsEmpty) {
  EXPECT_EQ(error_of("kinect:\n  depth_min: 6\n"),
            "c.yaml:2: kinect.depth_min (6) must be < kinect.depth_max (5)");
}

TEST(ConfigLoader, RejectsImageSizesOutside16To8192) {
  EXPECT_EQ(error_of("kinect:\n  width: 8\n"),
            "c.yaml:2: kinect.width must be in [16, 8192], got 8");
  EXPECT_EQ(error_of("kinect:\n  height: 640.5\n"),
            "c.yaml:2: kinect.height: expected an integer, got '640.5'");
}

TEST(ConfigLoader, RejectsAScanTallerThanTheImage) {
  EXPECT_EQ(error_of("kinect:\n  height: 32\nscan:\n  scan_height: 40\n"),
            "c.yaml:4: scan.scan_height (40) must be <= kinect.height (32)");
  EXPECT_EQ(error_of("scan: {scan_height: 0}\n"), "c.yaml:1: scan.scan_height must be >= 1, got 0");
}

TEST(ConfigLoader, RejectsBadHiddenLayers) {
  EXPECT_EQ(error_of("learning:\n  hidden: []\n"),
            "c.yaml:2: learning.hidden: must list at least one hidden layer size");
  EXPECT_EQ(error_of("learning:\n  hidden: [26, 0]\n"),
            "c.yaml:2: learning.hidden[1] must be in [1, 4096], got 0");
  EXPECT_EQ(error_of("learning:\n  hidden: 26\n"),
            "c.yaml:2: learning.hidden: expected a sequence, got '26'");
}

TEST(ConfigLoader, RejectsOtherOutOfRangeValues) {
  EXPECT_EQ(error_of("learning: {alpha_rl: 0}\n"),
            "c.yaml:1: learning.alpha_rl must be in (0, 1], got 0");
  EXPECT_EQ(error_of("episode: {coverage_complete: 1.01}\n"),
            "c.yaml:1: episode.coverage_complete must be in (0, 1], got 1.01");
  EXPECT_EQ(error_of("detector: {decimate: 0.5}\n"),
            "c.yaml:1: detector.decimate must be >= 1, got 0.5");
  EXPECT_EQ(error_of("scan: {sectors: 0}\n"), "c.yaml:1: scan.sectors must be >= 1, got 0");
  EXPECT_EQ(error_of("robot: {radius: -0.1}\n"), "c.yaml:1: robot.radius must be > 0, got -0.1");
  EXPECT_EQ(error_of("mapping: {grid_cells: 7}\n"),
            "c.yaml:1: mapping.grid_cells: must be 5 (the state vector holds 8 exploring and 16 "
            "sensing cells), got 7");
}

TEST(ConfigLoader, RejectsPhysicsValuesThatHangOrBreakSimbody) {
  // Each measured on this Simbody: a sensor or control period of 1e-9 s never ends an action; a
  // dissipation of 1e18 makes RK3 throw StepFailed; a stiffness of 20 lets the base drive into
  // the wall before the bumper trips; a friction of 1e5 makes one turn at a wall take 15 s.
  EXPECT_EQ(error_of("sim: {sensor_period: 1.0e-9}\n"),
            "c.yaml:1: sim.sensor_period must be in [0.001, 60], got 1e-09");
  EXPECT_EQ(error_of("sim: {control_period: 1.0e-9, max_step: 1.0e-9}\n"),
            "c.yaml:1: sim.max_step must be in [1e-04, 0.05], got 1e-09");
  EXPECT_EQ(error_of("sim: {accuracy: 1.0e-14}\n"),
            "c.yaml:1: sim.accuracy must be in [1e-08, 0.1], got 1e-14");
  EXPECT_EQ(error_of("sim: {contact_dissipation: 1.0e18}\n"),
            "c.yaml:1: sim.contact_dissipation must be in [0, 100], got 1e+18");
  EXPECT_EQ(error_of("sim: {contact_stiffness: 20}\n"),
            "c.yaml:1: sim.contact_stiffness must be in [1000, 10000000000], got 20");
  EXPECT_EQ(error_of("sim: {contact_friction: 1.0e5}\n"),
            "c.yaml:1: sim.contact_friction must be in [0, 10], got 100000");
  EXPECT_EQ(error_of("sim: {timeout_factor: 1.0e300}\n"),
            "c.yaml:1: sim.timeout_factor must be in [1, 100], got 1e+300");
}

TEST(ConfigLoader, RejectsBadFrontierValues) {
  EXPECT_EQ(error_of("frontier:\n  min_cluster_size: 0\n"),
            "c.yaml:2: frontier.min_cluster_size must be >= 1, got 0");
  EXPECT_EQ(error_of("frontier: {inflation_margin: -0.01}\n"),
            "c.yaml:1: frontier.inflation_margin must be >= 0, got -0.01");
  EXPECT_EQ(error_of("frontier: {heading_tolerance: 2}\n"),
            "c.yaml:1: frontier.heading_tolerance must be in (0, 1.5], got 2");
  EXPECT_EQ(error_of("frontier: {no_progress_steps: 2.5}\n"),
            "c.yaml:1: frontier.no_progress_steps: expected an integer, got '2.5'");
  EXPECT_EQ(error_of("frontier:\n  lookahead: 1\n  rule: nearest\n"),
            "c.yaml:3: frontier: unknown key 'rule' (expected one of: min_cluster_size, "
            "size_weight, inflation_margin, "
            "clearance_distance, clearance_cost, lookahead, heading_tolerance, target_radius, "
            "no_progress_steps, "
            "bump_limit, blacklist_radius, search_range)");
}

TEST(ConfigLoader, RejectsWrongTypes) {
  EXPECT_EQ(error_of("kinect: {noise: 1}\n"),
            "c.yaml:1: kinect.noise: expected true or false, got '1'");
  EXPECT_EQ(error_of("robot: [1, 2]\n"), "c.yaml:1: robot: expected a mapping, got a sequence");
  EXPECT_EQ(error_of("robot:\n"), "c.yaml:1: robot: expected a mapping, got null");
  EXPECT_EQ(error_of("robot: {mass: .nan}\n"),
            "c.yaml:1: robot.mass must be a finite number, got '.nan'");
}

TEST(ConfigLoader, RejectsYamlSyntaxErrors) {
  EXPECT_EQ(error_of("robot:\n  radius: [0.1\n"),
            "c.yaml:3: YAML error: end of sequence flow not found");
}

TEST(ConfigLoader, InputsKeptFromFuzzingLoadOrFailWithALocatedError) {
  // tests/fuzz/regressions/config: inputs that once crashed or hung config_fuzz.
  for (const auto& [name, text] : test::fuzz_inputs("regressions/config")) {
    try {
      parse_config(text, name);
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(name + ":", 0), 0U) << name << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": not a sar::Error: " << e.what();
    }
  }
}

}  // namespace
}  // namespace sar
