#pragma once
/// An observation whose scan reads given ranges in its right, front and left thirds: what the
/// tabular learner's state and reward look at.

#include "engine/sensors/observation.h"

namespace sar::test {

/// A 30-beam scan reading `right`, `front` and `left` metres in its three thirds.
inline sensors::Observation scan_thirds(double right, double front, double left) {
  sensors::Observation o;
  o.scan.range_min = 0.45;
  o.scan.range_max = 5.0;
  for (int i = 0; i < 30; ++i) {
    o.scan.ranges.push_back(static_cast<float>(i < 10 ? right : i < 20 ? front : left));
    o.scan.bearings.push_back(-0.5 + i / 30.0);
  }
  return o;
}

}  // namespace sar::test
