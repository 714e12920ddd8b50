#include "engine/config/config_fields.h"

#include <iterator>

#include "engine/core/aggregate_fields.h"

namespace sar {
namespace {

constexpr Range kOpenUnit{0.0, 1.0, true, false};      // (0, 1]
constexpr Range kUnitBelowOne{0.0, 1.0, false, true};  // [0, 1)
constexpr Range kImageSide{16.0, 8192.0, false, false};

using R = RobotConfig;
constexpr ConfigField<R> kRobot[] = {
    {"radius", &R::radius, Range::positive()},
    {"base_height", &R::base_height, Range::positive()},
    {"mass", &R::mass, Range::positive()},
    {"forward_speed", &R::forward_speed, Range::positive()},
    {"turn_rate", &R::turn_rate, Range::positive()},
};

using K = KinectConfig;
constexpr ConfigField<K> kKinect[] = {
    {"width", &K::width, kImageSide},
    {"height", &K::height, kImageSide},
    {"horizontal_fov_deg", &K::horizontal_fov_deg, Range{0.0, 180.0, true, true}},
    {"mount_x", &K::mount_x},
    {"mount_y", &K::mount_y},
    {"mount_z", &K::mount_z, Range::positive()},
    {"depth_min", &K::depth_min, Range::positive()},
    {"depth_max", &K::depth_max, Range::positive()},
    {"noise", &K::noise},
};

using KR = KinectRgbConfig;
/// -1 (the level's value) or a value of 0 or more.
constexpr Range kOverride = Range::at_least(-1.0);
constexpr ConfigField<KR> kKinectRgb[] = {
    {"level", &KR::level, Range::any(),
     [](const YamlValue& value, const KR& k) {
       if (k.level != "clean" && k.level != "low" && k.level != "medium" && k.level != "high")
         value.fail("'" + k.level + "' is not one of clean, low, medium, high");
     },
     AddedLater{"detection faults"}},
    {"shading", &KR::shading, Range::closed(-1.0, 1.0), AddedLater{"detection faults"}},
    {"read_noise", &KR::read_noise, kOverride, AddedLater{"detection faults"}},
    {"shot_noise", &KR::shot_noise, kOverride, AddedLater{"detection faults"}},
    {"exposure_time", &KR::exposure_time, Range::closed(-1.0, 1.0), AddedLater{"detection faults"}},
    {"exposure_jitter", &KR::exposure_jitter, Range::closed(-1.0, 3.0),
     AddedLater{"detection faults"}},
};

using Sc = ScanConfig;
constexpr ConfigField<Sc> kScan[] = {
    {"scan_height", &Sc::scan_height, Range::at_least(1.0)},
    {"range_min", &Sc::range_min, Range::positive()},
    {"range_max", &Sc::range_max, Range::positive()},
    {"sectors", &Sc::sectors, Range::at_least(1.0)},
};

using D = DetectorConfig;
constexpr ConfigField<D> kDetector[] = {
    {"family", &D::family, Range::any(),
     // The world's tags are drawn from the tag36h11 bitmaps; no other family could find them.
     [](const YamlValue& value, const D& d) {
       if (d.family != "tag36h11")
         value.fail("'" + d.family + "' is not supported (the tags are tag36h11)");
     }},
    {"decimate", &D::decimate, Range::at_least(1.0)},
    {"sigma", &D::sigma, Range::at_least(0.0)},
    {"threads", &D::threads, Range::closed(1.0, 1024.0),
     Unhashed{"the detector finds the same tags with any number of threads, so a checkpoint "
              "resumes under another thread count unchanged"}},
    {"refine_edges", &D::refine_edges},
    {"regions", &D::regions, Range::any(), AddedLater{"speed, round two"}},
};

using DF = DetectionConfig;
constexpr Range kProbability = Range::closed(0.0, 1.0);
constexpr ConfigField<DF> kDetection[] = {
    {"miss_rate", &DF::miss_rate, kProbability, AddedLater{"detection faults"}},
    {"false_positive_rate", &DF::false_positive_rate, kProbability, AddedLater{"detection faults"}},
    {"false_positive_ids", &DF::false_positive_ids, Range::any(),
     [](const YamlValue& value, const DF& d) {
       if (d.false_positive_ids != "world" && d.false_positive_ids != "any")
         value.fail("'" + d.false_positive_ids + "' is not one of world, any");
     },
     AddedLater{"detection faults"}},
    {"misclassification_rate", &DF::misclassification_rate, kProbability,
     AddedLater{"detection faults"}},
    {"dropout_rate", &DF::dropout_rate, kProbability, AddedLater{"detection faults"}},
    {"dropout_frames", &DF::dropout_frames, Range::closed(1.0, 1000.0),
     AddedLater{"detection faults"}},
    {"confirm_frames", &DF::confirm_frames, Range::closed(1.0, 100.0),
     AddedLater{"detection faults"}},
    {"rate_table", &DF::rate_table, Range::any(), AddedLater{"detection faults"}},
};

using L = LearningConfig;
constexpr ConfigField<L> kLearning[] = {
    // A list: the range applies to each layer size.
    {"hidden", &L::hidden, Range::closed(1.0, 4096.0),
     [](const YamlValue& value, const L& l) {
       if (l.hidden.empty()) value.fail("must list at least one hidden layer size");
     }},
    {"alpha_nn", &L::alpha_nn, Range::positive()},
    {"beta_nn", &L::beta_nn, kUnitBelowOne},
    {"alpha_rl", &L::alpha_rl, kOpenUnit},
    {"gamma", &L::gamma, kUnitBelowOne},
    {"tau_max", &L::tau_max, Range::positive()},
    {"tau_min", &L::tau_min, Range::positive()},
    {"forward_weight", &L::forward_weight, Range::positive()},
    {"replay", &L::replay, Range::closed(0.0, 1000.0)},
    {"replay_capacity", &L::replay_capacity, Range::closed(1.0, 100000.0)},
    {"tabular_proximity", &L::tabular_proximity, Range::positive()},
    {"tag_inputs", &L::tag_inputs, Range::any(),
     [](const YamlValue& value, const L& l) {
       if (l.tag_inputs != "onehot" && l.tag_inputs != "index" && l.tag_inputs != "none")
         value.fail("'" + l.tag_inputs + "' is not one of onehot, index, none");
     }},
    {"frontier_cue", &L::frontier_cue, Range::any(), AddedLater{"generalisation"}},
};

using E = EpisodeConfig;
constexpr ConfigField<E> kEpisode[] = {
    {"coverage_complete", &E::coverage_complete, kOpenUnit},
    {"eval_max_steps", &E::eval_max_steps, Range::at_least(1.0)},
    {"train_max_steps", &E::train_max_steps, Range::at_least(0.0), AddedLater{"generalisation"}},
    {"learn_during_eval", &E::learn_during_eval},
    {"victims", &E::victims, Range::any(),
     [](const YamlValue& value, const E& e) {
       if (e.victims != "known" && e.victims != "unknown")
         value.fail("'" + e.victims + "' is not one of known, unknown");
     },
     AddedLater{"the learned searcher"}},
};

using M = MappingConfig;
constexpr ConfigField<M> kMapping[] = {
    {"resolution", &M::resolution, Range::positive()},
    {"grid_cells", &M::grid_cells, Range::at_least(1.0),
     [](const YamlValue& value, const M& m) {
       if (m.grid_cells != 5)
         value.fail("must be 5 (the state vector holds 8 exploring and 16 sensing cells), got " +
                    std::to_string(m.grid_cells));
     }},
    {"grid_cell_size", &M::grid_cell_size, Range::positive()},
};

// Bounds keep Simbody out of trouble, each measured here: below them an action never ends
// (the integrator or a sensor period creeping by 1e-9 s) or a wall too soft to trip the bumper
// lets the base drive through it; above them RK3 cannot advance (StepFailed) or a turn against
// a wall takes minutes of wall time. All are far outside anything physical for a TurtleBot.
using S = SimConfig;
constexpr ConfigField<S> kSim[] = {
    {"accuracy", &S::accuracy, Range::closed(1e-8, 0.1)},
    {"max_step", &S::max_step, Range::closed(1e-4, 0.05)},
    {"control_period", &S::control_period, Range::closed(1e-3, 0.5)},
    {"sensor_period", &S::sensor_period, Range::closed(1e-3, 60.0)},
    {"forward_distance", &S::forward_distance, Range{0.0, 10.0, true, false}},
    {"timeout_factor", &S::timeout_factor, Range::closed(1.0, 100.0)},
    {"bump_force", &S::bump_force, Range{0.0, 1000.0, true, false}},
    {"contact_stiffness", &S::contact_stiffness, Range::closed(1e3, 1e10)},
    {"contact_dissipation", &S::contact_dissipation, Range::closed(0.0, 100.0)},
    {"contact_friction", &S::contact_friction, Range::closed(0.0, 10.0)},
    {"traction", &S::traction, Range{0.0, 10.0, true, false}},
    {"integrator", &S::integrator, Range::any(),
     [](const YamlValue& value, const S& s) {
       if (!is_sim_integrator(s.integrator)) value.fail(not_a_sim_integrator(s.integrator));
     },
     AddedLater{"speed, round two"}},
};

using W = RewardConfig;
constexpr ConfigField<W> kRewards[] = {
    {"bump", &W::bump},
    {"proximity_distance", &W::proximity_distance, Range::at_least(0.0)},
    {"proximity_penalty", &W::proximity_penalty},
    {"forward", &W::forward},
    {"exploration", &W::exploration},
    {"victim", &W::victim},
    {"frontier_progress", &W::frontier_progress, Range::at_least(0.0),
     AddedLater{"generalisation"}},
};

using F = FrontierConfig;
constexpr ConfigField<F> kFrontier[] = {
    {"min_cluster_size", &F::min_cluster_size, Range::at_least(1.0)},
    {"size_weight", &F::size_weight, Range::at_least(0.0)},
    {"inflation_margin", &F::inflation_margin, Range::at_least(0.0)},
    {"clearance_distance", &F::clearance_distance, Range::at_least(0.0)},
    {"clearance_cost", &F::clearance_cost, Range::at_least(0.0)},
    {"lookahead", &F::lookahead, Range::positive()},
    {"heading_tolerance", &F::heading_tolerance, Range{0.0, 1.5, true, false}},
    {"target_radius", &F::target_radius, Range::positive()},
    {"no_progress_steps", &F::no_progress_steps, Range::at_least(1.0)},
    {"bump_limit", &F::bump_limit, Range::at_least(1.0)},
    {"blacklist_radius", &F::blacklist_radius, Range::at_least(0.0)},
    {"search_range", &F::search_range, Range{0.0, 5.0, true, false}, AddedLater{"search worlds"}},
};

using Se = SearcherConfig;
constexpr AddedLater kSearcher{"the learned searcher"};
constexpr ConfigField<Se> kSearcherFields[] = {
    {"hidden", &Se::hidden, Range::closed(1.0, 4096.0), kSearcher},
    {"alpha", &Se::alpha, Range{0.0, 10.0, true, false}, kSearcher},
    {"momentum", &Se::momentum, kUnitBelowOne, kSearcher},
    {"gamma", &Se::gamma, kOpenUnit, kSearcher},
    {"victim_reward", &Se::victim_reward, Range::at_least(0.0), kSearcher},
    {"step_cost", &Se::step_cost, Range::at_least(0.0), kSearcher},
    {"tau_scale", &Se::tau_scale, Range{0.0, 100.0, true, false}, kSearcher},
    {"replay", &Se::replay, Range::closed(0.0, 1000.0), kSearcher},
    {"replay_capacity", &Se::replay_capacity, Range::closed(0.0, 1e6), kSearcher},
    {"max_candidates", &Se::max_candidates, Range::closed(1.0, 1000.0), kSearcher},
    {"option_steps", &Se::option_steps, Range::at_least(1.0), kSearcher},
    {"classifier_rate", &Se::classifier_rate, Range{0.0, 10.0, true, false}, kSearcher},
    {"blind", &Se::blind, Range::any(), kSearcher},
};

// A member added to a section struct must be added to its table too (config_fields_test also
// checks that no entry names a member twice, which would let one go missing unnoticed).
static_assert(aggregate_field_count<R>() == std::size(kRobot));
static_assert(aggregate_field_count<K>() == std::size(kKinect));
static_assert(aggregate_field_count<KR>() == std::size(kKinectRgb));
static_assert(aggregate_field_count<Sc>() == std::size(kScan));
static_assert(aggregate_field_count<DF>() == std::size(kDetection));
static_assert(aggregate_field_count<D>() == std::size(kDetector));
static_assert(aggregate_field_count<L>() == std::size(kLearning));
static_assert(aggregate_field_count<E>() == std::size(kEpisode));
static_assert(aggregate_field_count<M>() == std::size(kMapping));
static_assert(aggregate_field_count<S>() == std::size(kSim));
static_assert(aggregate_field_count<W>() == std::size(kRewards));
static_assert(aggregate_field_count<F>() == std::size(kFrontier));
static_assert(aggregate_field_count<Se>() == std::size(kSearcherFields));
// Config holds `source` and one member per section.
static_assert(aggregate_field_count<Config>() == 1 + std::tuple_size_v<ConfigSections>);

}  // namespace

const ConfigSections& config_sections() {
  static const ConfigSections sections{
      ConfigSection<R>{"robot", &Config::robot, kRobot},
      ConfigSection<K>{"kinect", &Config::kinect, kKinect},
      ConfigSection<KR>{"kinect.rgb", &Config::kinect_rgb, kKinectRgb},
      ConfigSection<Sc>{"scan", &Config::scan, kScan},
      ConfigSection<D>{"detector", &Config::detector, kDetector},
      ConfigSection<DF>{"detection", &Config::detection, kDetection},
      ConfigSection<L>{"learning", &Config::learning, kLearning},
      ConfigSection<E>{"episode", &Config::episode, kEpisode},
      ConfigSection<M>{"mapping", &Config::mapping, kMapping},
      ConfigSection<S>{"sim", &Config::sim, kSim},
      ConfigSection<W>{"rewards", &Config::rewards, kRewards},
      ConfigSection<F>{"frontier", &Config::frontier, kFrontier},
      ConfigSection<Se>{"searcher", &Config::searcher, kSearcherFields},
  };
  return sections;
}

}  // namespace sar
