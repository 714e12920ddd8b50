#include "engine/experiment/episode_runner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/error.h"
#include "engine/core/stage_clock.h"

namespace sar::experiment {

std::string physics_reset_message(const StepRecord& r, int resets_so_far) {
  return "step " + std::to_string(r.step) + ": " + r.physics_warning + "; episode " +
         std::to_string(r.episode) + " starts over at the start pose (" +
         std::to_string(resets_so_far) + " physics reset" + (resets_so_far == 1 ? "" : "s") +
         " so far)";
}

EpisodeRunner::EpisodeRunner(const world::World& world, const Config& config,
                             sensors::Sensors& sensors, agents::Policy& policy, std::uint64_t seed)
    : world_(world),
      config_(config),
      camera_(sensors::CameraModel::from_config(config.kinect)),
      robot_(world, config),
      sensing_(robot_, sensors, config),
      policy_(policy),
      costmap_(world, config.mapping),
      ground_truth_(world, costmap_),
      tracker_(config.mapping),
      encoder_(world, config),
      rewards_(config.rewards, config.sim.forward_distance),
      rng_(seed),
      victims_(world) {
  if (encoder_.wants_cue()) cue_.emplace(costmap_.geometry(), encoder_.cue_params());
  if (policy_.search_range() > 0.0) searched_.emplace(world, config.mapping);
}

void EpisodeRunner::encode(const sensors::Observation& obs, const mapping::ExplorationStep& grid,
                           Eigen::VectorXd& state) {
  if (cue_) cue_reading_ = cue_->read(costmap_, obs.pose);
  encoder_.encode(obs, grid, state, cue_reading_);
}

EpisodeRunner::~EpisodeRunner() = default;

void EpisodeRunner::map_frame(const sensors::SensorFrame& frame) {
  const StageScope stage(Stage::Costmap);
  const Eigen::Isometry3d cam = camera_.world_from_optical(frame.pose);
  costmap_.update(cam.translation().head<2>(), frame.pose.yaw, frame.scan);
  if (searched_) {
    // The same beams, seen only as far as the search range: a return beyond it clears to it; and
    // a return from a face seen at a grazing angle is not a search of it (a tag there is not
    // decoded), so that beam is left out.
    search_scan_ = frame.scan;
    search_scan_.range_max = std::min(frame.scan.range_max, policy_.search_range());
    drop_grazing_returns(search_scan_);
    searched_->update(cam.translation().head<2>(), frame.pose.yaw, search_scan_);
  }
}

void drop_grazing_returns(sensors::LaserScan& scan) {
  // The face a return came from, by the returns on either side of it (when they are near enough
  // to lie on the same face): the beam grazes it when it runs within kGrazing of the face's
  // direction, that is, meets it more than 90° - kGrazing from its normal.
  constexpr double kSameFace = 0.15;         // m between neighbouring returns
  const double grazing = std::cos(kPi / 6);  // beams within 30 deg of the face
  const std::size_t n = scan.ranges.size();
  std::vector<Eigen::Vector2d> at(n);
  std::vector<bool> hit(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = static_cast<double>(scan.ranges[i]);
    hit[i] = std::isfinite(r) && r >= 0.0 && r <= scan.range_max;
    at[i] = hit[i] ? Eigen::Vector2d(r * std::cos(scan.bearings[i]), r * std::sin(scan.bearings[i]))
                   : Eigen::Vector2d::Zero();
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (!hit[i] || !hit[i - 1] || !hit[i + 1]) continue;
    const Eigen::Vector2d face = at[i + 1] - at[i - 1];
    if ((at[i + 1] - at[i]).norm() > kSameFace || (at[i] - at[i - 1]).norm() > kSameFace ||
        face.norm() < 1e-9)
      continue;
    const Eigen::Vector2d beam = at[i].normalized();
    if (std::abs(beam.dot(face.normalized())) > grazing)
      scan.ranges[i] = std::numeric_limits<float>::quiet_NaN();
  }
}

void EpisodeRunner::finish_map() {
  const StageScope stage(Stage::Costmap);
  costmap_.clear_footprint(robot_.pose().position(), config_.robot.radius);
  if (searched_) searched_->clear_footprint(robot_.pose().position(), config_.robot.radius);
  coverage_ = ground_truth_.coverage(costmap_);
  if (observer_)
    for (const sensors::SensorFrame& frame : sensing_.frames()) observer_(frame);
}

void EpisodeRunner::reset_episode() {
  ++episode_;
  episode_steps_ = 0;
  costmap_.reset();
  if (searched_) searched_->reset();
  tracker_.reset();
  victims_.reset();
  robot_.reset(world_.start);
  policy_.reset_episode();
  sensing_.observe(obs_, [this](const sensors::SensorFrame& f) { map_frame(f); });
  finish_map();
  grid_ = tracker_.update(costmap_, world_.bounds, obs_.pose.position());
  encode(obs_, grid_, state_);
  tally_pairs(0, obs_, state_);
}

agents::Choice EpisodeRunner::assess(double tau) {
  return policy_.assess({state_, obs_, tau, &costmap_, searched()});
}

EpisodeSnapshot EpisodeRunner::snapshot() const {
  EpisodeSnapshot e;
  e.episode = static_cast<std::uint32_t>(episode_);
  e.sensors = sensing_.sensors().name();
  e.robot = robot_.state();
  e.noise = sensing_.sensors().random_state();
  e.cells = costmap_.cells();
  e.grid = grid_;
  e.discovered = victims_.found();
  e.observation = obs_;
  e.steps = static_cast<std::uint64_t>(episode_steps_);
  if (searched_) e.searched = std::string(searched_->cells());
  e.policy = policy_.episode_memory();
  return e;
}

void EpisodeRunner::restore(const EpisodeSnapshot& e, const std::string& where) {
  auto fail = [&](const std::string& why) {
    throw input_error(where, 0, "the saved episode does not fit this world and config: " + why);
  };
  // Everything that must fit this world and config, checked before anything changes.
  if (e.episode < 1 || e.episode > 1000000000U)
    fail("episode " + std::to_string(e.episode) + " out of range");
  const auto pairs = static_cast<int>(world_.pairs.size());
  for (auto it = e.discovered.begin(); it != e.discovered.end(); ++it)
    if (*it < 0 || *it >= pairs || !world_.pairs[static_cast<std::size_t>(*it)].valid ||
        std::find(e.discovered.begin(), it, *it) != it)
      fail("discovered pair " + std::to_string(*it) +
           " is not a valid pair of this world, or repeated");
  const sensors::Observation& obs = e.observation;
  for (int p : obs.pairs)
    if (p < 0 || p >= pairs)
      fail("observed pair " + std::to_string(p) + " is not a pair of this world");
  for (const sensors::TagDetection& t : obs.tags)
    if (t.pair < -1 || t.pair >= pairs)
      fail("tag " + std::to_string(t.id) + " names pair " + std::to_string(t.pair));
  if (static_cast<int>(obs.sectors.size()) != config_.scan.sectors)
    fail(std::to_string(obs.sectors.size()) + " scan sectors, the config has " +
         std::to_string(config_.scan.sectors));
  if (!costmap_.world_to_cell({e.robot.q[1], e.robot.q[2]})) fail("the robot is off the map");
  if (!searched_ && !e.searched.empty())
    fail("it holds a searched area, which this policy does not keep");

  // The parts that check themselves throw before changing what they own; the maps, the noise
  // and the policy's memory go first and are put back if a later part refuses.
  const std::string old_cells(costmap_.cells());
  const std::string old_searched = searched_ ? std::string(searched_->cells()) : std::string();
  const std::string old_noise = sensing_.sensors().random_state();
  const std::string old_memory = policy_.episode_memory();
  int stage = 0;
  try {
    costmap_.assign(e.cells);
    ++stage;
    // A snapshot without its searched area (an older checkpoint's) starts the area empty.
    if (searched_ && !e.searched.empty()) searched_->assign(e.searched);
    if (searched_ && e.searched.empty()) searched_->reset();
    ++stage;
    sensing_.sensors().restore_random_state(e.noise);
    ++stage;
    policy_.restore_episode_memory(e.policy, costmap_, where);
    ++stage;
    robot_.restore(e.robot);
  } catch (const InputError& error) {
    costmap_.assign(old_cells);
    if (stage >= 1 && searched_) searched_->assign(old_searched);
    if (stage >= 2) sensing_.sensors().restore_random_state(old_noise);
    if (stage >= 4) policy_.restore_episode_memory(old_memory, costmap_, where);
    if (stage == 3) throw;  // the policy names the file and what in its memory does not fit
    fail(error.what());
  }
  episode_ = static_cast<int>(e.episode);
  episode_steps_ = static_cast<long>(e.steps);
  victims_.restore(e.discovered);
  obs_ = obs;
  grid_ = e.grid;
  tracker_.resume(costmap_, grid_.state);
  coverage_ = ground_truth_.coverage(costmap_);
  encode(obs_, grid_, state_);
}

EpisodeRunner::Sighting EpisodeRunner::tally_pairs(long step, const sensors::Observation& obs,
                                                   const Eigen::VectorXd& state) {
  // One rule for every agent: a valid pair in view is found (VictimTally); the classifier's
  // output is only measured, and only asked when there is something to classify.
  Sighting s;
  s.judged = sensors::nearest_pair(obs);
  if (s.judged >= 0) {
    const StageScope stage(Stage::Learn);
    s.output = policy_.victim_output(state);
  }
  s.new_pairs = victims_.observe(step, obs.pairs, obs.genuine_pairs, s.judged, s.output);
  victims_.observe_tags(step, obs.tags);
  return s;
}

StepRecord EpisodeRunner::step(long step, double tau) {
  // 1. The policy chooses on the current state.
  agents::Choice choice;
  {
    const StageScope stage(Stage::Learn);
    choice = policy_.choose({state_, obs_, tau, &costmap_, searched()}, rng_);
  }
  // 2. Simbody executes the action; the Kinect takes a frame every sensor period and at its end;
  // 3. each frame updates the cost-map as soon as it is collected (while the renderer draws the
  // next one), and after the action the footprint is cleared and the coverage measured.
  const double started = robot_.time();
  try {
    sensing_.step(choice.action, next_obs_,
                  [this](const sensors::SensorFrame& f) { map_frame(f); });
  } catch (const sim::PhysicsDiverged& e) {
    // Nothing of this step is learned from; the episode starts over from the world's start.
    ++physics_resets_;
    reset_episode();
    StepRecord r = record(step, tau, std::move(choice), Reward{}, 0.0);
    r.physics_reset = true;
    r.physics_warning = e.what();
    return r;
  }
  const double sim_seconds = robot_.time() - started;
  finish_map();
  // 4. The exploration grid around the new pose, and the next state.
  const mapping::ExplorationStep next_grid =
      tracker_.update(costmap_, world_.bounds, next_obs_.pose.position());
  const CueReading cue_before = cue_reading_;
  encode(next_obs_, next_grid, next_state_);
  // 5. The pairs in view are tallied; 6. the reward (the victim term on the ground truth: a
  // valid pair's first sighting, whatever the classifier says); 7. the policy learns.
  const Sighting sighting = tally_pairs(step, next_obs_, next_state_);
  const Reward reward = rewards_.evaluate(choice.action, obs_, next_obs_, next_grid,
                                          sighting.new_pairs, cue_before, cue_reading_);
  {
    const StageScope stage(Stage::Learn);
    const agents::LearningSignal signal = policy_.learning_signal();
    const double learned = signal == agents::LearningSignal::Shaped
                               ? reward.total()
                               : rewards_.collision_only(choice.action, obs_, next_obs_,
                                                         config_.learning.tabular_proximity);
    policy_.learn({state_, obs_, choice, learned, next_state_, next_obs_, sighting.new_pairs});
  }

  std::swap(obs_, next_obs_);
  std::swap(state_, next_state_);
  grid_ = next_grid;
  ++episode_steps_;

  StepRecord r = record(step, tau, std::move(choice), reward, sim_seconds);
  r.judged_pair = sighting.judged;
  r.sighting_output = sighting.output;
  return r;
}

StepRecord EpisodeRunner::record(long step, double tau, agents::Choice choice, const Reward& reward,
                                 double sim_seconds) const {
  StepRecord r;
  r.step = step;
  r.episode = episode_;
  r.choice = std::move(choice);
  r.tau = tau;
  r.reward = reward;
  r.coverage = coverage_;
  r.pairs_found = pairs_found();
  r.pairs_in_view = obs_.pairs;
  r.genuine_pairs = obs_.genuine_pairs;
  r.pose = obs_.pose;
  r.bumps = obs_.bumps;
  r.frames = obs_.frames;
  r.sim_seconds = sim_seconds;
  r.exploration_complete = exploration_complete();
  return r;
}

}  // namespace sar::experiment
