#pragma once
/// Key: the keyboard shortcuts of the GUI, independent of the window system that reports them.

namespace sar::gui {

/// Keys the GUI acts on.
enum class Key { Space, N, R, P, F12, Escape, Up, Down, Left, Right, W, A, S, D, Q, E };

}  // namespace sar::gui
