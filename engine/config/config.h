#pragma once
/// Config: every tunable of a run (robot, Kinect, scan, detector, learning), paper defaults built
/// in.

#include <string>
#include <vector>

namespace sar {

/// TurtleBot 2 (Kobuki) base.
struct RobotConfig {
  double radius = 0.176;       ///< m, base cylinder
  double base_height = 0.11;   ///< m
  double mass = 6.0;           ///< kg, with Kinect and plates
  double forward_speed = 0.3;  ///< m/s while executing an action
  double turn_rate = 1.0;      ///< rad/s while executing an action
};

/// Kinect v1 RGB-D camera: intrinsics, mount on the base, valid depth range, noise.
struct KinectConfig {
  int width = 640;                   ///< px
  int height = 480;                  ///< px
  double horizontal_fov_deg = 57.0;  ///< fx = (width / 2) / tan(hfov / 2)
  double mount_x = -0.087;  ///< m, optical centre ahead of the base centre (negative = behind)
  double mount_y = 0.0;     ///< m, to the left
  double mount_z = 0.297;   ///< m, above the floor
  double depth_min = 0.45;  ///< m, nearer is invalid
  double depth_max = 5.0;   ///< m, farther is invalid
  bool noise = false;       ///< axial noise sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2
};

/// The Kinect's RGB image as a camera makes it (engine/sensors/camera_effects.h; the YAML section
/// kinect.rgb). `level` picks a preset of the effects below (clean, low, medium, high); a field
/// set to a value of 0 or more overrides the level's, -1 keeps it. clean reproduces the flat,
/// noise-free frames of before (and their goldens) exactly.
struct KinectRgbConfig {
  std::string level = "clean";
  double shading = -1;          ///< 0 or 1: lamp and room-light shading with distance fall-off
  double read_noise = -1;       ///< DN (of 255), Gaussian standard deviation per pixel
  double shot_noise = -1;       ///< DN per photo-electron: variance = shot_noise x signal
  double exposure_time = -1;    ///< s the shutter is open: motion blur from the robot's motion
  double exposure_jitter = -1;  ///< standard deviation of the frame's log exposure gain
};

/// Faults of tag detection on top of what the camera sees, in both backends
/// (engine/sensors/detection_faults.h), and the remedy that waits for a pair to persist.
struct DetectionConfig {
  double miss_rate = 0.0;  ///< each detected tag is dropped with this probability
  /// Per frame, the probability of one false detection at a random image position.
  double false_positive_rate = 0.0;
  std::string false_positive_ids =
      "world";                          ///< "world": a tag of the world; "any": any tag36h11 id
  double misclassification_rate = 0.0;  ///< each detected tag is reported as another world id
  double dropout_rate = 0.0;            ///< per frame outside a dropout, the chance one starts
  int dropout_frames = 3;               ///< frames a dropout lasts (nothing is detected)
  /// A pair counts as in view only after this many consecutive frames showed it (1: at once).
  int confirm_frames = 1;
  /// The measured detection rates the geometric backend draws on when kinect.rgb.level is not
  /// clean (sar calibrate detector); "" = assets/calibration/detector_rates.csv.
  std::string rate_table;
};

/// depthimage_to_laserscan settings and the sector summary fed to the learner.
struct ScanConfig {
  int scan_height = 10;     ///< rows centred on cy
  double range_min = 0.45;  ///< m
  double range_max = 5.0;   ///< m
  int sectors = 11;
};

/// AprilTag detector settings.
struct DetectorConfig {
  std::string family = "tag36h11";
  double decimate = 2.0;  ///< quad_decimate
  double sigma = 0.0;     ///< quad_sigma (blur)
  int threads = 1;
  bool refine_edges = true;
  /// Search only the regions of the frame where a world tag can be (tag_regions.h) instead of
  /// the whole frame; false: the whole frame, always.
  bool regions = true;
};

/// Q-learning with a neural network (paper §II–III) and the tabular learner.
struct LearningConfig {
  std::vector<int> hidden = {26};  ///< hidden layer sizes (44 inputs, 8 outputs fixed)
  double alpha_nn = 0.3;           ///< back-propagation learning rate
  double beta_nn = 0.1;            ///< momentum
  double alpha_rl = 0.1;           ///< Q-update learning rate
  double gamma = 0.15;             ///< discount
  double tau_max = 0.8;            ///< Boltzmann temperature at the start of training
  double tau_min = 0.01;           ///< ... at the end, and during evaluation
  double forward_weight = 3.0;     ///< Boltzmann weight of the forward action
  int replay = 8;                  ///< replayed transitions per step (0: the paper's online update)
  int replay_capacity = 5000;      ///< transitions the replay buffer keeps (oldest overwritten)
  double tabular_proximity = 2.5;  ///< m, sector mean closer than this sets a proximity flag
  /// How the state's last inputs encode the tags in view (experiment/state_encoder.h): "onehot"
  /// (10 pair slots, 52 inputs), "index" (the paper's two inputs, 44), "none" (the onehot
  /// layout with every slot held at 0: the blind ablation).
  std::string tag_inputs = "onehot";
  /// Three more inputs: which way the nearest frontier lies through the known free space, and
  /// how far (experiment/frontier_cue.h; departure 10). Off: the paper's state.
  bool frontier_cue = false;
};

/// The length of the Q-network's state under this config (docs/architecture.md §6): 42 inputs,
/// then the tag inputs — 10 pair slots for tag_inputs "onehot" and "none" (52), the paper's two
/// for "index" (44) — and 3 more with frontier_cue.
inline int state_inputs(const LearningConfig& config) {
  return (config.tag_inputs == "index" ? 44 : 52) + (config.frontier_cue ? 3 : 0);
}
/// Outputs of the Q-network: the 7 motions' Q-values and the victim output.
inline constexpr int kNetworkOutputs = 8;
/// The Q-network's layer sizes: the state, learning.hidden, the outputs.
inline std::vector<int> q_network_layers(const LearningConfig& config) {
  std::vector<int> layers{state_inputs(config)};
  layers.insert(layers.end(), config.hidden.begin(), config.hidden.end());
  layers.push_back(kNetworkOutputs);
  return layers;
}

/// Episode protocol (docs/architecture.md §9).
struct EpisodeConfig {
  double coverage_complete = 0.98;  ///< coverage at which exploration counts as complete
  int eval_max_steps = 1000;
  /// A training episode ends when exploration completes and, when this is above 0, after this
  /// many steps: a world where exploration is slow then still trains in new episodes (and, in a
  /// world mix, moves on to the next world). 0: the paper's training episodes.
  int train_max_steps = 0;
  bool learn_during_eval = true;  ///< the paper's agent keeps learning online
  /// Whether the number of victims is known (experiment/episode_goal.h): "known", an episode
  /// ends once its goal is met (every victim found; in the paper's pair worlds, exploration
  /// complete and every valid pair found); "unknown", it ends only when the policy stops (or at
  /// the step limit): the searcher then has a stop choice, the baselines stop when nothing is
  /// left to search.
  std::string victims = "known";
};

/// Cost-map and exploration grid geometry.
struct MappingConfig {
  double resolution = 0.05;     ///< m per costmap cell
  int grid_cells = 5;           ///< exploration grid is grid_cells x grid_cells
  double grid_cell_size = 2.0;  ///< m
};

/// The three reward terms (docs/architecture.md §7). The paper gives their shape, not their
/// sizes; these sizes are ours and keep a step's total reward within about [-1.5, 1.5].
struct RewardConfig {
  double bump = -1.0;  ///< collision: a bumper pressed during the step
  double proximity_distance =
      1.0;  ///< m: forward with the nearest sector mean below this is penalised
  double proximity_penalty =
      -0.5;              ///< ... by this at distance 0, rising linearly to 0 at proximity_distance
  double forward = 0.2;  ///< forward otherwise (keeps the policy from spinning, paper §III.III)
  double exploration = 1.0;  ///< per grid cell's worth of (exploring decrease + sensing increase)
  double victim = 1.0;       ///< a valid pair discovered for the first time in the episode
  /// With learning.frontier_cue: up to this much more exploration reward for a step that
  /// shortened the path to the nearest frontier, in proportion to how much of
  /// sim.forward_distance it gained (experiment/reward_model.h). 0: the paper's rewards.
  double frontier_progress = 0.0;
};

/// Simbody integration, the action controller and contact (docs/architecture.md §5, §14).
struct SimConfig {
  double accuracy = 1e-3;            ///< error-controlled integrator accuracy (RK3)
  double max_step = 0.02;            ///< s, largest step: no tunnelling (docs/architecture.md §14)
  double control_period = 0.02;      ///< s of sim time between action-controller updates
  double sensor_period = 0.6;        ///< s of sim time between Kinect frames during an action
  double forward_distance = 0.5;     ///< m, the forward action (paper §III.III)
  double timeout_factor = 3.0;       ///< an action times out after factor x nominal time + 1 s
  double bump_force = 2.0;           ///< N, contact force on a bumper arc that presses it
  double contact_stiffness = 2.0e5;  ///< N/m^1.5, Hunt-Crossley stiffness of base vs obstacles
  double contact_dissipation = 1.0;  ///< s/m, Hunt-Crossley dissipation
  double contact_friction = 0.3;     ///< Coulomb coefficient, base vs obstacles
  double traction = 0.6;             ///< wheel-floor friction: drive force <= traction m g
  /// Simbody's error-controlled integrator: rk3 (RungeKutta3), rkm (RungeKuttaMerson), rkf
  /// (RungeKuttaFeldberg), rk2 (RungeKutta2), euler2 (SemiExplicitEuler2); kSimIntegrators.
  std::string integrator = "rk3";
};

/// The names sim.integrator accepts, in the order `sar calibrate physics` measures them.
inline constexpr const char* kSimIntegrators[] = {"rk3", "rkm", "rkf", "rk2", "euler2"};

/// Whether sim.integrator accepts `name`.
inline bool is_sim_integrator(const std::string& name) {
  for (const char* n : kSimIntegrators)
    if (name == n) return true;
  return false;
}

/// "'<name>' is not one of rk3, rkm, ...": the message every check of an integrator name gives.
inline std::string not_a_sim_integrator(const std::string& name) {
  std::string names;
  for (const char* n : kSimIntegrators) names += (names.empty() ? "" : ", ") + std::string(n);
  return "'" + name + "' is not one of " + names;
}

/// The frontier exploration baseline (Yamauchi 1997, docs/architecture.md §9;
/// engine/agents/frontier_policy.h).
/// Target rule: among the 8-connected frontier clusters of at least min_cluster_size cells that
/// are reachable and not blacklisted, the one whose goal has the least
/// A* path cost − size_weight × cluster length (size_weight 0: the nearest by path, as
/// frontier_exploration; a large weight approaches explore_lite's "largest first").
struct FrontierConfig {
  int min_cluster_size = 4;  ///< cells: smaller frontier clusters are ignored
  double size_weight = 0.0;  ///< m of path cost traded per m of frontier (cells x resolution)
  double inflation_margin =
      0.08;  ///< m added to robot.radius: nearer cells to an obstacle are not traversable
  double clearance_distance =
      0.3;  ///< m beyond the inflated radius over which a path pays for closeness
  double clearance_cost =
      2.0;  ///< extra cost per m of path at the inflated radius, falling linearly to 0
  double lookahead = 1.0;  ///< m along the path: the waypoint the robot turns toward
  double heading_tolerance =
      0.2;  ///< rad: a larger heading error to the waypoint turns, a smaller goes forward
  double target_radius =
      0.15;  ///< m: the target lives while a frontier cell lies this near its goal
  int no_progress_steps =
      8;               ///< steps without the path to the target getting shorter: blacklist it
  int bump_limit = 2;  ///< bumps while pursuing one target: blacklist it
  double blacklist_radius =
      0.3;  ///< m: frontiers whose goal lies this near a blacklisted goal are skipped
  /// m: the frontier-search policy's searched area is what the scans saw within this range (a
  /// victim tag's decode range); its frontiers are those of that area. Plain frontier ignores it.
  double search_range = 1.5;
};

/// The learned searcher (agents/searcher_policy.h): a Q-network that scores candidate goals, and
/// the victim classifier it reads. A documented departure from the paper (docs/architecture.md
/// §11).
struct SearcherConfig {
  std::vector<int> hidden = {16};  ///< hidden layer sizes (inputs and the one output fixed)
  double alpha = 0.05;             ///< back-propagation learning rate
  double momentum = 0.5;           ///< its momentum
  double gamma = 0.995;            ///< discount per step (an option of k steps: gamma^k)
  double victim_reward = 1.0;      ///< reward of a victim found
  double step_cost = 0.005;        ///< reward lost per step
  double tau_scale = 0.25;         ///< Boltzmann temperature over the candidates: tau x this
  int replay = 16;                 ///< stored options replayed per option learned
  int replay_capacity = 4000;      ///< options the replay buffer keeps
  int max_candidates = 16;         ///< nearest frontier clusters scored (feature views besides)
  /// An option this long ends and the searcher chooses again (a safety net: options end when
  /// their goal is reached or searched, and a goal the path does not get nearer to is given up).
  int option_steps = 400;
  double classifier_rate = 0.2;  ///< learning rate of the victim classifier
  /// The ablation: every feature and classifier input held at 0 (searcher-blind).
  bool blind = false;
};

/// Everything one run is configured by; defaults are the paper's (assets/config/paper.yaml).
struct Config {
  std::string source;  ///< path it was loaded from ("" for built-in defaults)
  RobotConfig robot;
  KinectConfig kinect;
  KinectRgbConfig kinect_rgb;
  ScanConfig scan;
  DetectorConfig detector;
  DetectionConfig detection;
  LearningConfig learning;
  EpisodeConfig episode;
  MappingConfig mapping;
  SimConfig sim;
  RewardConfig rewards;
  FrontierConfig frontier;
  SearcherConfig searcher;
};

}  // namespace sar
