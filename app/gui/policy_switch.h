#pragma once
/// PolicySwitch: one Policy the EpisodeRunner holds that forwards to the mode's current policy,
/// so switching modes keeps the episode (map, pose) instead of rebuilding the runner.

#include <cassert>

#include "engine/agents/policy.h"

namespace sar::gui {

/// Forwards every call to the policy set last; it must outlive its use.
class PolicySwitch : public agents::Policy {
 public:
  /// Routes calls to p from the next step on.
  void set(agents::Policy& p) { current_ = &p; }
  /// The search range every policy reports (0: the current policy's own). The runner reads it
  /// when it is built and on every frame, so one range serves every mode: the searcher's, whose
  /// searched area must be there whenever the searcher is switched to.
  void set_search_range(double range) { search_range_ = range; }
  /// The policy in use.
  agents::Policy& current() const {
    assert(current_ != nullptr);
    return *current_;
  }

  const char* name() const override { return current().name(); }
  agents::Choice choose(const agents::PolicyInput& input, std::mt19937_64& rng) override {
    return current().choose(input, rng);
  }
  agents::Choice assess(const agents::PolicyInput& input) override {
    return current().assess(input);
  }
  void learn(const agents::Transition& t) override { current().learn(t); }
  bool learns() const override { return current().learns(); }
  agents::LearningSignal learning_signal() const override { return current().learning_signal(); }
  bool classifies_victims() const override { return current().classifies_victims(); }
  std::optional<double> victim_output(const Eigen::VectorXd& state) override {
    return current().victim_output(state);
  }
  void reset_episode() override { current().reset_episode(); }
  bool done() const override { return current().done(); }
  std::optional<agents::Judgements> feature_judgements() const override {
    return current().feature_judgements();
  }
  double search_range() const override {
    return search_range_ > 0.0 ? search_range_ : current().search_range();
  }

 private:
  agents::Policy* current_ = nullptr;
  double search_range_ = 0.0;
};

}  // namespace sar::gui
