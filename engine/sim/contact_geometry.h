#pragma once
/// Contact geometry in the floor plane: a disc (the base) against an oriented rectangle (a wall
/// or box footprint), exact. Plain doubles: no Eigen, no Simbody (C++17-clean).

namespace sar::sim {

/// An oriented rectangle, precomputed for fast contact queries.
struct Rect2 {
  double cx = 0.0, cy = 0.0;  ///< centre, world frame (m)
  double cos_yaw = 1.0;       ///< cos of the rectangle's yaw
  double sin_yaw = 0.0;       ///< sin of the rectangle's yaw
  double hx = 0.5, hy = 0.5;  ///< half extents along its own x and y (m)
  double reach = 0.0;         ///< distance from the centre to a corner (m), for early rejection

  /// A rectangle from its centre, full size and yaw.
  static Rect2 make(double cx, double cy, double sx, double sy, double yaw);
};

/// Where and how deep a disc overlaps a rectangle.
struct Penetration {
  bool hit = false;
  double depth = 0.0;         ///< overlap along the normal (m), > 0 when hit
  double nx = 0.0, ny = 0.0;  ///< unit normal from the rectangle towards the disc centre
  double px = 0.0, py = 0.0;  ///< contact point on the rectangle's boundary (world frame)
};

/// The overlap of the disc (centre x, y, radius r) with the rectangle, exact in 2D: outside the
/// rectangle the normal points from its closest boundary point to the centre (faces and
/// rounded corners alike); a centre inside is pushed out through the nearest face.
Penetration disc_rect_penetration(const Rect2& rect, double x, double y, double r);

}  // namespace sar::sim
