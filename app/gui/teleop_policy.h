#pragma once
/// TeleopPolicy: the person at the keyboard as a Policy — each step executes the action they asked for.

#include <limits>

#include "engine/agents/policy.h"

namespace sar::gui {

/// Chooses whatever set_next() was given; learns nothing; counts a victim on its detection.
class TeleopPolicy : public agents::Policy {
 public:
  const char* name() const override { return "teleop"; }
  /// The action of the next step.
  void set_next(sim::Action action) { next_ = action; }
  agents::Choice choose(const agents::PolicyInput& /*input*/, std::mt19937_64& /*rng*/) override {
    agents::Choice c;
    c.action = next_;
    const int index = static_cast<int>(next_);
    c.output = index < 7 ? index : -1;  // the network's motion outputs are the first 7 actions
    c.q = std::numeric_limits<double>::quiet_NaN();
    c.victim_output = std::numeric_limits<double>::quiet_NaN();
    return c;
  }

 private:
  sim::Action next_ = sim::Action::Forward;
};

}  // namespace sar::gui
