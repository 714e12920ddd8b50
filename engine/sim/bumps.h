#pragma once
/// Bumps: the Kobuki's three bumper arcs (BumperEvent LEFT, CENTER, RIGHT).

namespace sar::sim {

/// Which bumper arcs are pressed.
struct Bumps {
  bool left = false;
  bool front = false;
  bool right = false;

  /// True when any arc is pressed.
  bool any() const { return left || front || right; }
  /// Merges another reading (an arc pressed in either).
  Bumps& operator|=(const Bumps& o) {
    left = left || o.left;
    front = front || o.front;
    right = right || o.right;
    return *this;
  }
};

}  // namespace sar::sim
