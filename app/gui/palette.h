#pragma once
/// Palette: the colours every panel shares, so a thing looks the same wherever it is drawn.

#include <imgui.h>

namespace sar::gui::palette {

inline constexpr ImU32 rgba(int r, int g, int b, int a = 255) {
  return static_cast<ImU32>(r) | (static_cast<ImU32>(g) << 8) | (static_cast<ImU32>(b) << 16) |
         (static_cast<ImU32>(a) << 24);
}

inline constexpr ImU32 kValidPair = rgba(80, 220, 100);    ///< a tag of a valid pair (a victim)
inline constexpr ImU32 kInvalidPair = rgba(255, 150, 40);  ///< a tag of an invalid pair
inline constexpr ImU32 kUnpaired = rgba(170, 170, 170);
inline constexpr ImU32 kRobot = rgba(40, 200, 255);
inline constexpr ImU32 kTrail = rgba(230, 90, 230);
inline constexpr ImU32 kScanHit = rgba(255, 80, 80);
inline constexpr ImU32 kScanRay = rgba(255, 120, 120, 70);
inline constexpr ImU32 kSector = rgba(90, 200, 255);
inline constexpr ImU32 kUnknown = rgba(62, 64, 72);
inline constexpr ImU32 kFree = rgba(212, 216, 210);
inline constexpr ImU32 kLethal = rgba(235, 55, 45);
inline constexpr ImU32 kFrontier = rgba(60, 230, 120);   ///< frontier cells, and the planned path
inline constexpr ImU32 kExploring = rgba(255, 200, 40);  ///< exploring ring (inner 8)
inline constexpr ImU32 kSensing = rgba(80, 170, 255);    ///< sensing ring (outer 16)
inline constexpr ImU32 kChosen = rgba(255, 200, 40);
inline constexpr ImU32 kGoalLow = rgba(40, 70, 230);       ///< a searcher goal of the lowest value
inline constexpr ImU32 kGoalHigh = rgba(250, 230, 30);     ///< a searcher goal of the highest value
inline constexpr ImU32 kGoalChosen = rgba(255, 255, 255);  ///< the outline of the chosen goal
inline constexpr ImU32 kBar = rgba(100, 150, 220);
inline constexpr ImU32 kGrid = rgba(255, 255, 255, 40);
inline constexpr ImU32 kText = rgba(230, 230, 230);
inline constexpr ImU32 kDim = rgba(150, 150, 150);

// Plot series.
inline constexpr ImU32 kTotal = rgba(240, 240, 240);
inline constexpr ImU32 kCollision = rgba(255, 90, 80);
inline constexpr ImU32 kExploration = rgba(90, 200, 255);
inline constexpr ImU32 kVictim = rgba(80, 220, 100);
inline constexpr ImU32 kCoverage = rgba(255, 200, 40);
inline constexpr ImU32 kTau = rgba(200, 130, 255);

/// The colour at t (0-1, clamped) of the ramp from kGoalLow to kGoalHigh.
inline ImU32 goal_value(double t) {
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  auto mix = [t](int shift) {
    const double a = static_cast<double>((kGoalLow >> shift) & 0xff);
    const double b = static_cast<double>((kGoalHigh >> shift) & 0xff);
    return static_cast<int>(a + (b - a) * t + 0.5);
  };
  return rgba(mix(0), mix(8), mix(16));
}

/// The colour of a tag by its pair's validity (-1: unpaired).
inline ImU32 tag_color(int pair, bool valid) {
  return pair < 0 ? kUnpaired : (valid ? kValidPair : kInvalidPair);
}

}  // namespace sar::gui::palette
