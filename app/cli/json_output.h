#pragma once
/// JSON forms of the engine's data for `--json` output; non-finite numbers become null
/// (docs/architecture.md §12).

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/core/pose2.h"
#include "engine/experiment/paper_protocol.h"
#include "engine/experiment/victim_tally.h"
#include "engine/sensors/sensor_frame.h"
#include "engine/sim/bumps.h"
#include "engine/sim/robot.h"
#include "engine/world/world.h"

namespace sar::cli {

/// {x, y, yaw}
nlohmann::json to_json(const Pose2& p);
/// {left, front, right}
nlohmann::json to_json(const sim::Bumps& b);
/// {angle_min, angle_max, angle_increment, range_min, range_max, ranges[]}
nlohmann::json to_json(const sensors::LaserScan& s);
/// [{id, pair, role, center_px, corners_px, distance, bearing}]
nlohmann::json tags_json(const std::vector<sensors::TagDetection>& tags);
/// [{pair, valid}]
nlohmann::json pairs_json(const std::vector<int>& pairs, const world::World& world);
/// The victims of an evaluation, added to `out`: pairs_found; victims_confirmed and classifier
/// {sightings, true_positives, false_positives, false_negatives, true_negatives, precision,
/// recall} (null for an agent without a classifier; precision and recall null when undefined);
/// pairs [{pair, valid, found, first_seen, sightings, judged, confirmed_at}] (null: never).
void add_victims_json(nlohmann::json& out, const experiment::VictimTally& victims, bool classifier);
/// A classifier's counts read back from a stored result's "classifier" or "feature_classifier"
/// object (as add_victims_json and run_result_json write them).
experiment::ClassifierCounts classifier_counts_of(const nlohmann::json& c);
/// One evaluation of an experiment (sar experiment's workers): arm, world, seed, sensors,
/// train_steps, steps, max_steps, steps_to_explore, steps_to_all_pairs (-1: never), coverage,
/// valid_pairs, bumped_steps, physics_resets, learning_during_eval, coverage_curve, pairs_curve,
/// trail [[x, y, yaw]], and the victims (add_victims_json).
nlohmann::json run_result_json(const experiment::RunResult& r, const std::string& sensors,
                               long max_steps);
/// {action, distance, turned, sim_time, bumped, timed_out}
nlohmann::json to_json(const sim::ActionResult& r);

/// A worker's result file (sar experiment worker --out); throws sar::RuntimeFailure naming the path
/// when it is not JSON.
nlohmann::json read_run_result(const std::string& path);
/// A "steps to a goal" field of a result as a CSV cell: the number, or empty for never (-1).
std::string steps_cell(const nlohmann::json& result, const char* key);
/// A number with `digits` decimals (printf %.*f), for CSV cells and tables.
std::string fixed(double v, int digits = 3);
/// fixed(), or empty for none.
std::string fixed_or_blank(const std::optional<double>& v, int digits = 3);
/// fixed(), or empty for NaN (none).
std::string fixed_or_blank(double v, int digits = 3);

}  // namespace sar::cli
