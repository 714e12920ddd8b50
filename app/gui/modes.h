#pragma once
/// The GUI's run modes (train, evaluate, baselines, the learned searcher, teleop) as data: id,
/// label, whether built.

#include <array>
#include <optional>
#include <string>

namespace sar::gui {

/// What drives the robot.
enum class Mode { Train, Evaluate, RandomWalk, Frontier, Tabular, Search, Teleop };

/// One entry of the mode list.
struct ModeInfo {
  Mode mode;
  const char* id;           ///< the --mode value and log name
  const char* label;        ///< what the controls show
  bool available;           ///< false: listed, greyed out
  const char* unavailable;  ///< why not, when !available
};

/// Every mode in display order.
const std::array<ModeInfo, 7>& modes();
/// The entry of a mode.
const ModeInfo& mode_info(Mode mode);
/// The mode with that id, or nullopt.
std::optional<Mode> parse_mode(const std::string& id);
/// "train|evaluate|random|frontier|tabular|search|teleop", for help and messages.
std::string mode_ids();

}  // namespace sar::gui
