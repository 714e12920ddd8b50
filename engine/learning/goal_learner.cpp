#include "engine/learning/goal_learner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/binary_io.h"
#include "engine/core/error.h"
#include "engine/learning/checkpoint.h"

namespace sar::learning {
namespace {

std::vector<int> layers_of(const SearcherConfig& config, int inputs) {
  std::vector<int> layers{inputs};
  layers.insert(layers.end(), config.hidden.begin(), config.hidden.end());
  layers.push_back(1);
  return layers;
}

}  // namespace

GoalLearner::GoalLearner(const SearcherConfig& config, int inputs, std::uint64_t seed)
    : config_(config),
      network_(layers_of(config, inputs), seed),
      rng_(seed ^ 0x9E3779B97F4A7C15ULL),
      target_(1) {}

double GoalLearner::q(const Eigen::VectorXd& x) { return network_.forward(x)[0]; }

double GoalLearner::target(const OptionTransition& t) {
  if (t.terminal || t.next.cols() == 0) return t.reward;
  double best = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd x(t.next.rows());
  for (Eigen::Index c = 0; c < t.next.cols(); ++c) {
    x = t.next.col(c);
    best = std::max(best, q(x));
  }
  return t.reward + std::pow(config_.gamma, t.steps) * best;
}

double GoalLearner::update(const OptionTransition& t) {
  const double before = q(t.chosen);
  target_[0] = target(t);
  network_.train(t.chosen, target_, config_.alpha, config_.momentum);
  if (config_.replay_capacity > 0) {
    if (replay_.size() < static_cast<std::size_t>(config_.replay_capacity)) {
      replay_.push_back(t);
    } else {
      replay_[cursor_] = t;
      cursor_ = (cursor_ + 1) % replay_.size();
    }
  }
  for (int i = 0; i < config_.replay && !replay_.empty(); ++i) {
    std::uniform_int_distribution<std::size_t> pick(0, replay_.size() - 1);
    const OptionTransition& r = replay_[pick(rng_)];
    target_[0] = target(r);
    network_.train(r.chosen, target_, config_.alpha, config_.momentum);
  }
  return before;
}

double GoalLearner::victim_probability(int feature_class) const {
  double z = classifier_[0];
  if (feature_class >= 0 && feature_class < kClasses)
    z += classifier_[static_cast<std::size_t>(feature_class) + 1];
  return 1.0 / (1.0 + std::exp(-z));
}

void GoalLearner::learn_victim(int feature_class, bool victim_near) {
  const double error = (victim_near ? 1.0 : 0.0) - victim_probability(feature_class);
  classifier_[0] += config_.classifier_rate * error;
  if (feature_class >= 0 && feature_class < kClasses)
    classifier_[static_cast<std::size_t>(feature_class) + 1] += config_.classifier_rate * error;
}

std::string GoalLearner::save() const {
  BinaryWriter w;
  w.doubles(std::vector<double>(classifier_.begin(), classifier_.end()));
  w.u(replay_.size(), 8);
  for (const OptionTransition& t : replay_) write_option(w, t);
  w.u(cursor_, 8);
  w.str(rng_state(rng_));
  return std::move(w.bytes());
}

void GoalLearner::restore(const std::string& bytes, const std::string& where) {
  BinaryReader r(bytes, 0, bytes.size(), where, "searcher state");
  const std::vector<double> c = r.doubles("classifier");
  if (c.size() != classifier_.size())
    r.fail("the classifier has " + std::to_string(c.size()) + " weights, not " +
           std::to_string(classifier_.size()));
  const std::uint64_t n = r.u(8, "replay size");
  if (n > static_cast<std::uint64_t>(config_.replay_capacity))
    r.fail(std::to_string(n) + " stored options, more than replay_capacity " +
           std::to_string(config_.replay_capacity));
  std::vector<OptionTransition> replay;
  const int inputs = network_.inputs();
  for (std::uint64_t i = 0; i < n; ++i) replay.push_back(read_option(r, inputs));
  const std::uint64_t cursor = r.u(8, "replay cursor");
  if (n > 0 ? cursor >= n : cursor != 0) r.fail("replay cursor out of range");
  const std::string rng = r.str("replay rng");
  if (r.left() != 0) r.fail(std::to_string(r.left()) + " bytes left over");
  std::mt19937_64 gen;
  restore_rng(rng, gen, where);
  std::copy(c.begin(), c.end(), classifier_.begin());
  replay_ = std::move(replay);
  cursor_ = static_cast<std::size_t>(cursor);
  rng_ = gen;
}

void write_option(BinaryWriter& out, const OptionTransition& t) {
  out.doubles(std::vector<double>(t.chosen.data(), t.chosen.data() + t.chosen.size()));
  out.f64(t.reward);
  out.i32(t.steps);
  out.u(static_cast<std::uint64_t>(t.next.cols()), 8);
  out.doubles(std::vector<double>(t.next.data(), t.next.data() + t.next.size()));
  out.u(t.terminal ? 1 : 0, 1);
}

OptionTransition read_option(BinaryReader& r, int inputs) {
  OptionTransition t;
  const std::vector<double> chosen = r.doubles("option inputs");
  if (chosen.size() != static_cast<std::size_t>(inputs))
    r.fail("an option of " + std::to_string(chosen.size()) + " inputs, not " +
           std::to_string(inputs));
  t.chosen = Eigen::Map<const Eigen::VectorXd>(chosen.data(), inputs);
  t.reward = r.f64("option reward");
  t.steps = r.i32("option steps");
  const std::uint64_t cols = r.u(8, "next candidates");
  const std::vector<double> next = r.doubles("next candidate inputs");
  if (next.size() != cols * static_cast<std::uint64_t>(inputs))
    r.fail("next candidates of the wrong size");
  t.next = Eigen::Map<const Eigen::MatrixXd>(next.data(), inputs, static_cast<Eigen::Index>(cols));
  const std::uint64_t terminal = r.u(1, "terminal");
  if (terminal > 1) r.fail("an option's terminal flag is " + std::to_string(terminal));
  t.terminal = terminal == 1;
  if (!std::isfinite(t.reward) || t.steps < 0 || !t.chosen.allFinite() || !t.next.allFinite())
    r.fail("an option with a non-finite reward, inputs, or negative steps");
  return t;
}

}  // namespace sar::learning
