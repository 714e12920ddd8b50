#include "engine/sim/action.h"

#include <array>
#include <cassert>

#include "engine/core/pose2.h"

namespace sar::sim {
namespace {

struct Entry {
  Action action;
  const char* name;
  double angle;  ///< radians, left positive; 0 for Forward
};

constexpr std::array<Entry, 9> kActions = {{
    {Action::Forward, "F", 0.0},
    {Action::R60, "R60", -kPi / 3},
    {Action::R30, "R30", -kPi / 6},
    {Action::R15, "R15", -kPi / 12},
    {Action::L15, "L15", kPi / 12},
    {Action::L30, "L30", kPi / 6},
    {Action::L60, "L60", kPi / 3},
    {Action::L90, "L90", kPi / 2},
    {Action::R90, "R90", -kPi / 2},
}};

const Entry& entry(Action a) {
  const auto& e = kActions[static_cast<std::size_t>(a)];
  assert(e.action == a);
  return e;
}

}  // namespace

const char* action_name(Action a) { return entry(a).name; }

std::optional<Action> parse_action(const std::string& name) {
  for (const Entry& e : kActions)
    if (name == e.name) return e.action;
  return std::nullopt;
}

ActionTarget action_target(Action a, double forward_distance) {
  if (a == Action::Forward) return {forward_distance, 0.0};
  return {0.0, entry(a).angle};
}

Action network_action(int index) {
  assert(index >= 0 && index < 7);
  return kActions[static_cast<std::size_t>(index)].action;
}

}  // namespace sar::sim
