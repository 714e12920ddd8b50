#pragma once
/// Action: the discrete motions of the paper (forward 0.5 m, six turns) and the tabular set.
/// (C++17-clean: included by the Simbody translation units.)

#include <optional>
#include <string>

namespace sar::sim {

/// The motions. The Q-network's outputs 0-6 are Forward, R60, R30, R15, L15, L30, L60
/// (turns -pi/3 ... +pi/3, docs/architecture.md §6); the tabular learner uses L90, Forward, R90.
enum class Action { Forward, R60, R30, R15, L15, L30, L60, L90, R90 };

/// The motions the Q-network chooses among (its outputs 0 .. kMotions - 1), Forward .. L60.
inline constexpr int kMotions = 7;

/// What an action asks of the base: drive `distance` metres straight, or turn by `angle` radians
/// (left positive) on the spot.
struct ActionTarget {
  double distance = 0.0;
  double angle = 0.0;
};

/// "F", "L15", "L30", "L60", "R15", "R30", "R60", "L90", "R90".
const char* action_name(Action a);
/// The action with that name, or nullopt.
std::optional<Action> parse_action(const std::string& name);
/// The target of an action; forward_distance is the forward action's length.
ActionTarget action_target(Action a, double forward_distance);
/// Action for Q-network motion output index 0 .. kMotions - 1.
Action network_action(int index);

}  // namespace sar::sim
