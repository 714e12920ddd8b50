#pragma once
/// SearcherPolicy: the learned searcher and its oracle counterpart. Both decide *where to go
/// next* among candidate goals and leave the motion to the path planner (GoalDriver): an option
/// in the semi-MDP sense, which lasts until its goal is reached, stops being worth going to, a
/// victim is found, or searcher.option_steps steps pass.
///
/// Candidates, at every decision, on the searched area (PolicyInput::searched: what the scans
/// saw within frontier.search_range; in the paper's pair worlds, whose tags are seen from afar,
/// the map itself):
/// - the frontier clusters of the searched area (as frontier-search sees them), the
///   searcher.max_candidates cheapest by path cost, each with its goal cell (or, for a cluster
///   whose goal cannot be reached, the reachable cell nearest it within 1 m);
/// - in a search world, the frontier clusters of the map itself (exploration, as frontier sees
///   them: going there shows the features of what lies beyond from up to 5 m), the cheapest
///   max_candidates with a reachable goal;
/// - one view point per unresolved feature: the reachable cell nearest the place nearest the
///   feature still to be searched within the world's victim radius of it (a cell the map has
///   Free and the searched area Unknown, or a frontier cell of either). A feature (a tag of
///   kFeatureClasses, placed where its detection put it) is resolved once a victim tag was seen
///   within the radius of it, or fewer than 2 cells are left to search there;
/// - with episode.victims "unknown", the stop choice (the learned searcher only).
/// Each candidate's inputs (kInputs): path cost / 10 m; frontier size / 5 m (at most 2); 1 for a
/// feature view point; per feature class, the unresolved features within the radius of the goal
/// (at most 2, halved); the victim classifier's highest P(victim) among them; the turn to face the
/// goal / π; 1 for the stop choice; the episode's steps / 1000; victims found / 5; 1 for an
/// exploration frontier. searcher.blind
/// holds the class counts and the classifier at 0 (searcher-blind).
///
/// "searcher" draws a candidate by Boltzmann selection over the network's Q-values at τ ×
/// searcher.tau_scale and learns (GoalLearner) from each option's reward: victim_reward per
/// victim found less step_cost per step, discounted by gamma per step. Its victim classifier is
/// taught in training (set_training) by the ground truth at each feature's first genuine
/// sighting; in evaluation only by what the search found once a feature is resolved (a victim
/// seen within the radius: yes; the surroundings searched without one: no). "frontier-features" is
/// told which classes predict victims (an oracle prior): it goes to the nearest view point of an
/// unresolved predictive feature while there is one, else to the nearest exploration frontier
/// while there is one (to see the features), else to the nearest frontier of the searched area,
/// and learns nothing.
///
/// On arriving at a goal whose frontier is still there, the searcher first turns to face it
/// (once per option) when it lies more than 30° off its heading. A goal is given up on (blacklisted
/// until the searched area grows by 0.25 m²) when no path reaches it, frontier.no_progress_steps
/// steps do not shorten the path, or frontier.bump_limit bumps happen on the way. With no candidate
/// left the searcher looks around (a full turn in place) once and then is done.

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/agents/goal_driver.h"
#include "engine/agents/policy.h"
#include "engine/config/config.h"
#include "engine/learning/goal_learner.h"
#include "engine/mapping/frontier.h"
#include "engine/world/world.h"

namespace sar::agents {

class SearcherPolicy : public Policy {
 public:
  enum class Mode { Learned, Oracle };
  /// Inputs per candidate.
  static constexpr int kInputs = 13;

  /// learner: the network and classifier ("searcher"; nullptr for the oracle, which has none).
  SearcherPolicy(learning::GoalLearner* learner, const world::World& world, const Config& config,
                 Mode mode, bool learn);

  const char* name() const override {
    return mode_ == Mode::Oracle ? "frontier-features" : "searcher";
  }
  double search_range() const override;
  /// Needs input.costmap (and input.searched in a search world); throws sar::Error without.
  Choice choose(const PolicyInput& input, std::mt19937_64& rng) override;
  void learn(const Transition& t) override;
  bool learns() const override { return learn_; }
  void reset_episode() override;
  bool done() const override { return done_; }
  std::optional<Judgements> feature_judgements() const override;
  void set_training(bool training) override { training_ = training; }
  /// Everything it knows of the episode: the features and victims it saw, the candidates, the
  /// goal and the option in progress, the blacklist, the counters, the option waiting to be
  /// learned, and the driver's remembered obstacles.
  std::string episode_memory() const override;
  void restore_episode_memory(const std::string& bytes, const mapping::Costmap& map,
                              const std::string& where) override;

  /// A goal the searcher weighed at its last decision.
  struct Candidate {
    enum class Kind { Frontier, FeatureView, Stop, Explore };
    Kind kind = Kind::Frontier;
    Eigen::Vector2i goal{-1, -1};  ///< where to drive
    Eigen::Vector2i aim{-1, -1};   ///< the frontier cell it serves
    int feature = -1;              ///< a FeatureView's feature tag id
    double cost = 0.0;             ///< path cost to goal, m
    Eigen::VectorXd inputs;        ///< kInputs
    double value = 0.0;            ///< Q (learned), or minus the oracle's rank cost
  };
  /// A feature tag as the searcher remembers it.
  struct Feature {
    int id = -1;
    int feature_class = -1;
    Eigen::Vector2d position{0, 0};  ///< where its detection put it
    double probability = 0.0;        ///< the classifier's P(victim within the radius)
    bool resolved = false;
  };

  /// The candidates of the last decision and the index of the one chosen (-1: none).
  const std::vector<Candidate>& candidates() const { return candidates_; }
  int chosen() const { return chosen_; }
  /// The goal being driven to (when an option is on).
  const std::optional<Candidate>& goal() const { return goal_; }
  const std::map<int, Feature>& features() const { return features_; }
  /// Victims found this episode (by the episode's tally).
  int victims_found() const { return found_; }
  /// Why options ended this episode, counted by OptionEnd.
  enum class OptionEnd { Reached, Searched, Victim, Long, GivenUp };
  const std::array<int, 5>& option_ends() const { return option_ends_; }
  /// The path followed this step.
  const std::vector<Eigen::Vector2i>& path() const { return path_; }

 private:
  void remember(const sensors::Observation& obs);
  void resolve_features();
  /// What is left to search within the radius of f (map_, seen_ of this step), nearest first:
  /// cells the map has Free and the searched area Unknown, and the frontier cells there. With
  /// `enough`, it stops (unsorted) once it has found that many.
  std::vector<std::pair<double, Eigen::Vector2i>> unsearched_near(
      const Feature& f, std::size_t enough = std::numeric_limits<std::size_t>::max()) const;
  /// True when the aim cell is still to be searched (as unsearched_near counts it).
  bool still_to_search(const Eigen::Vector2i& aim) const;
  /// Why the option in progress ends on this step, if it does.
  std::optional<OptionEnd> option_over();
  void end_option(OptionEnd why);
  void build_candidates(const mapping::Costmap& map, const Eigen::Vector2i& robot,
                        const Pose2& pose);
  std::optional<Candidate> view_of(const mapping::Costmap& map, const Feature& f) const;
  std::optional<std::pair<Eigen::Vector2i, Eigen::Vector2i>> goal_near(const mapping::Costmap& map,
                                                                       const Eigen::Vector2i& cell,
                                                                       double radius) const;
  void fill_inputs(Candidate& c, const Pose2& pose, const mapping::Costmap& map) const;
  /// The clusters of finder as candidates of kind (the cheapest max_candidates).
  std::vector<Candidate> clusters_of(const mapping::FrontierFinder& finder, Candidate::Kind kind,
                                     const mapping::Costmap& map) const;
  int decide(std::mt19937_64& rng, double tau);
  bool blacklisted(const Eigen::Vector2i& goal) const;

  learning::GoalLearner* learner_;
  const world::World& world_;
  Config config_;
  Mode mode_;
  bool learn_;
  bool training_ = false;  ///< the classifier is taught by the ground truth (set_training)
  bool search_world_;
  double radius_;  ///< m: the world's victim radius (2 m in a pair world)
  GoalDriver driver_;
  mapping::FrontierFinder finder_;          ///< frontiers of the searched area
  mapping::FrontierFinder explore_finder_;  ///< frontiers of the map (search worlds only)

  const mapping::Costmap* map_ = nullptr;   ///< this step's map
  const mapping::Costmap* seen_ = nullptr;  ///< this step's searched area (the map in pair worlds)
  std::map<int, Feature> features_;
  std::vector<Eigen::Vector2d> victims_seen_;
  std::vector<int> victim_ids_;
  std::vector<Candidate> candidates_;
  int chosen_ = -1;
  std::optional<Candidate> goal_;
  std::vector<Eigen::Vector2i> path_;
  std::vector<Eigen::Vector2i> blacklist_;
  int known_at_clear_ = -1;
  int look_turns_left_ = 0;
  bool looked_ = false;
  bool done_ = false;
  long steps_ = 0;
  int found_ = 0;
  // The option in progress.
  int option_found_ = 0;
  int option_steps_ = 0;
  double option_reward_ = 0.0;
  double option_discount_ = 1.0;
  double last_cost_ = 0.0;
  int stalled_ = 0;
  int bumps_ = 0;
  bool faced_aim_ = false;                ///< the turn to face the aim on arrival was taken
  std::optional<sim::Action> face_turn_;  ///< this step's turn to face the aim
  /// An option that ended, waiting for the next decision's candidates to be learned from.
  std::optional<learning::OptionTransition> pending_;
  Judgements judgements_;
  std::array<int, 5> option_ends_{};
};

}  // namespace sar::agents
