#pragma once
/// TeleopPolicy: the person at the keyboard as a Policy — each step executes the action they asked
/// for.

#include "engine/agents/policy.h"

namespace sar::gui {

/// Chooses whatever set_next() was given; learns nothing; counts a victim on its detection.
class TeleopPolicy : public agents::Policy {
 public:
  const char* name() const override { return "teleop"; }
  /// The action of the next step.
  void set_next(sim::Action action) { next_ = action; }
  agents::Choice choose(const agents::PolicyInput& /*input*/, std::mt19937_64& /*rng*/) override {
    agents::Choice c;  // no values: the person chooses
    c.action = next_;
    const int index = static_cast<int>(next_);
    c.output = index < sim::kMotions ? index : -1;  // the network's outputs are the first actions
    return c;
  }

 private:
  sim::Action next_ = sim::Action::Forward;
};

}  // namespace sar::gui
