// sar calibrate physics: Simbody's integrators (sim.integrator) at each
// sim.accuracy and sim.max_step against a reference of the config's integrator at 1e-6, over random
// 100-action sequences that run into walls: the pose after the last action, the bump events of
// every action, and the physics time. It says which settings keep the pose within 1 cm and 1 degree
// with the same bumps, and the fastest of them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/json_output.h"
#include "engine/config/config_loader.h"
#include "engine/core/atomic_file.h"
#include "engine/core/counter_rng.h"
#include "engine/core/error.h"
#include "engine/experiment/run_statistics.h"
#include "engine/sim/robot.h"
#include "engine/world/world_loader.h"

namespace sar::cli {
namespace {

struct PhysicsOptions {
  std::string config = app::default_scene_options().config_path;
  std::vector<std::string> worlds;
  int sequences = 8;
  int actions = 100;
  std::uint64_t seed = 1;
  std::string accuracies = "1e-5,1e-4,3e-4,1e-3,3e-3,1e-2,3e-2";
  std::string max_steps = "0.02";
  std::string integrators = "rk3";
  double reference = 1e-6;
  double max_position_error = 0.01;  // m
  double max_yaw_error_deg = 1.0;
  std::string out;
};

/// One setting's run of every sequence.
struct Trace {
  std::vector<std::vector<Pose2>> poses;  ///< per sequence, after each action
  std::vector<std::vector<int>> bumps;    ///< per sequence, the arcs pressed per action (bits)
  double seconds = 0.0;                   ///< in Robot::execute, all sequences
  long actions = 0;
  int diverged = 0;  ///< sequences cut short by PhysicsDiverged
};

/// The action sequences: the seven motions, forward three times as likely as each turn (the
/// Boltzmann weight of the paper's agent), so that the base travels and meets walls.
std::vector<std::vector<sim::Action>> make_sequences(int count, int length, std::uint64_t seed) {
  const sim::Action turns[] = {sim::Action::R60, sim::Action::R30, sim::Action::R15,
                               sim::Action::L15, sim::Action::L30, sim::Action::L60};
  std::vector<std::vector<sim::Action>> out(static_cast<std::size_t>(count));
  std::uint64_t n = 0;
  for (auto& seq : out)
    for (int i = 0; i < length; ++i) {
      const double u = counter_uniform(seed, n++);
      const int k = static_cast<int>(u * 9.0);  // 0-2 forward, 3-8 the turns
      seq.push_back(k < 3 ? sim::Action::Forward : turns[std::min(k - 3, 5)]);
    }
  return out;
}

Trace run_setting(const world::World& world, const Config& config,
                  const std::vector<std::vector<sim::Action>>& sequences) {
  Trace t;
  sim::Robot robot(world, config);
  for (const std::vector<sim::Action>& seq : sequences) {
    robot.reset(world.start);
    t.poses.emplace_back();
    t.bumps.emplace_back();
    for (const sim::Action a : seq) {
      const auto start = std::chrono::steady_clock::now();
      sim::ActionResult r;
      try {
        r = robot.execute(a);
      } catch (const sim::PhysicsDiverged&) {
        ++t.diverged;
        break;
      }
      t.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ++t.actions;
      t.poses.back().push_back(robot.pose());
      t.bumps.back().push_back((r.bumped.left ? 1 : 0) | (r.bumped.front ? 2 : 0) |
                               (r.bumped.right ? 4 : 0));
    }
  }
  return t;
}

/// How a setting's trace compares with the reference's.
struct Comparison {
  std::vector<double> position_error;  ///< m, after the last action, per sequence
  std::vector<double> yaw_error;       ///< rad
  int bump_mismatches = 0;             ///< actions whose pressed arcs differ
  int reference_bumps = 0;             ///< actions of the reference that pressed an arc
};

Comparison compare(const Trace& t, const Trace& ref) {
  Comparison c;
  for (std::size_t s = 0; s < ref.poses.size(); ++s) {
    const std::vector<Pose2>& a = t.poses[s];
    const std::vector<Pose2>& b = ref.poses[s];
    for (std::size_t i = 0; i < b.size(); ++i) {
      c.reference_bumps += ref.bumps[s][i] != 0;
      if (i >= a.size() || t.bumps[s][i] != ref.bumps[s][i]) ++c.bump_mismatches;
    }
    if (a.empty() || b.empty() || a.size() != b.size()) {
      c.position_error.push_back(std::numeric_limits<double>::infinity());
      c.yaw_error.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    c.position_error.push_back(std::hypot(a.back().x - b.back().x, a.back().y - b.back().y));
    c.yaw_error.push_back(std::abs(wrap_angle(a.back().yaw - b.back().yaw)));
  }
  return c;
}

void run_calibrate_physics(const PhysicsOptions& o) {
  const Config base = load_config(o.config);
  std::vector<std::string> worlds = o.worlds;
  if (worlds.empty())
    worlds = {app::asset_dir() + "/worlds/paper_room.yaml",
              app::asset_dir() + "/worlds/two_rooms.yaml"};
  std::vector<world::World> loaded;
  for (const std::string& w : worlds) loaded.push_back(world::load_world(w, base.robot.radius));
  const std::vector<double> accuracies =
      parse_number_list(o.accuracies, "--accuracies", Range::closed(1e-9, 1.0));
  const std::vector<double> max_steps =
      parse_number_list(o.max_steps, "--max-steps", Range::closed(1e-4, 0.1));
  if (accuracies.empty()) throw InputError("--accuracies: empty list");
  if (max_steps.empty()) throw InputError("--max-steps: empty list");
  ensure_writable_dir(o.out, "--out");

  const std::vector<std::vector<sim::Action>> sequences =
      make_sequences(o.sequences, o.actions, o.seed);
  const std::vector<std::string> integrators = split_list(o.integrators);
  for (const std::string& name : integrators)
    if (!is_sim_integrator(name)) throw InputError("--integrators: " + not_a_sim_integrator(name));
  if (integrators.empty()) throw InputError("--integrators: empty list");
  auto traces_of = [&](const std::string& integrator, double accuracy, double max_step) {
    Config c = base;
    c.sim.integrator = integrator;
    c.sim.accuracy = accuracy;
    c.sim.max_step = max_step;
    std::vector<Trace> per_world;
    for (const world::World& w : loaded) per_world.push_back(run_setting(w, c, sequences));
    return per_world;
  };
  std::fprintf(stderr,
               "calibrate physics: reference (%s, accuracy %g, max_step %g s), %zu worlds x %d "
               "sequences x %d actions\n",
               base.sim.integrator.c_str(), o.reference, base.sim.max_step, loaded.size(),
               o.sequences, o.actions);
  const std::vector<Trace> reference =
      traces_of(base.sim.integrator, o.reference, base.sim.max_step);

  struct Row {
    std::string integrator;
    double accuracy, max_step, ms, pos_med, pos_max, yaw_med, yaw_max;
    int mismatches, ref_bumps, diverged;
    int within, sequences;  ///< sequences ending within the limits, of all
    bool qualifies;
  };
  std::vector<Row> rows;
  double default_ms = 0.0;
  for (const std::string& integrator : integrators)
    for (const double max_step : max_steps)
      for (const double accuracy : accuracies) {
        std::fprintf(stderr, "calibrate physics: %s, accuracy %g, max_step %g s\n",
                     integrator.c_str(), accuracy, max_step);
        const std::vector<Trace> traces = traces_of(integrator, accuracy, max_step);
        Row r{integrator, accuracy, max_step, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, false};
        double seconds = 0.0;
        long actions = 0;
        std::vector<double> pos, yaw;
        for (std::size_t w = 0; w < traces.size(); ++w) {
          seconds += traces[w].seconds;
          actions += traces[w].actions;
          r.diverged += traces[w].diverged;
          const Comparison c = compare(traces[w], reference[w]);
          r.mismatches += c.bump_mismatches;
          r.ref_bumps += c.reference_bumps;
          pos.insert(pos.end(), c.position_error.begin(), c.position_error.end());
          yaw.insert(yaw.end(), c.yaw_error.begin(), c.yaw_error.end());
        }
        for (std::size_t i = 0; i < pos.size(); ++i)
          r.within += pos[i] < o.max_position_error &&
                      yaw[i] * 180.0 / std::numbers::pi < o.max_yaw_error_deg;
        r.sequences = static_cast<int>(pos.size());
        r.ms = actions > 0 ? 1e3 * seconds / static_cast<double>(actions) : 0.0;
        if (integrator == base.sim.integrator && accuracy == base.sim.accuracy &&
            max_step == base.sim.max_step)
          default_ms = r.ms;
        r.pos_med = experiment::quantile(pos, 0.5);
        r.pos_max = *std::max_element(pos.begin(), pos.end());
        r.yaw_med = experiment::quantile(yaw, 0.5) * 180.0 / std::numbers::pi;
        r.yaw_max = *std::max_element(yaw.begin(), yaw.end()) * 180.0 / std::numbers::pi;
        r.qualifies = r.pos_max < o.max_position_error && r.yaw_max < o.max_yaw_error_deg &&
                      r.mismatches == 0 && r.diverged == 0;
        rows.push_back(r);
      }
  std::ostringstream csv;
  csv << "integrator,accuracy,max_step,ms_per_action,speed_vs_default,position_error_median_m,"
         "position_error_max_m,yaw_error_median_deg,yaw_error_max_deg,bump_mismatches,"
         "reference_bumps,diverged,sequences_within,sequences,qualifies\n";
  std::printf(
      "%d worlds x %d sequences x %d actions against %s at accuracy %g; the default is "
      "%s, accuracy %g, max_step %g s\n",
      static_cast<int>(loaded.size()), o.sequences, o.actions, base.sim.integrator.c_str(),
      o.reference, base.sim.integrator.c_str(), base.sim.accuracy, base.sim.max_step);
  std::printf("%-10s %-9s %-8s %10s %7s %22s %22s %9s %7s %9s\n", "integrator", "accuracy",
              "max_step", "ms/action", "speed", "pos err med/max (cm)", "yaw err med/max (deg)",
              "bumps", "within", "qualifies");
  for (const Row& r : rows) {
    const std::string speed = default_ms > 0.0 && r.ms > 0.0 ? fixed(default_ms / r.ms, 2) : "";
    csv << r.integrator << "," << r.accuracy << "," << r.max_step << "," << fixed(r.ms, 4) << ","
        << speed << "," << fixed(r.pos_med, 6) << "," << fixed(r.pos_max, 6) << ","
        << fixed(r.yaw_med, 4) << "," << fixed(r.yaw_max, 4) << "," << r.mismatches << ","
        << r.ref_bumps << "," << r.diverged << "," << r.within << "," << r.sequences << ","
        << (r.qualifies ? 1 : 0) << "\n";
    std::printf(
        "%-10s %-9g %-8g %10.3f %6sx %10.2f / %-9.2f %10.3f / %-9.3f %4d/%-4d %3d/%-3d %9s\n",
        r.integrator.c_str(), r.accuracy, r.max_step, r.ms, speed.c_str(), 100 * r.pos_med,
        100 * r.pos_max, r.yaw_med, r.yaw_max, r.mismatches, r.ref_bumps, r.within, r.sequences,
        r.qualifies ? "yes" : "no");
  }
  write_file_atomic(o.out + "/physics_accuracy.csv", csv.str());
  const Row* fastest = nullptr;
  for (const Row& r : rows)
    if (r.qualifies && (!fastest || r.ms < fastest->ms)) fastest = &r;
  if (fastest)
    std::printf(
        "fastest setting within %.0f cm and %.0f deg after %d actions with the same bumps: "
        "%s, accuracy %g, max_step %g s, %.3f ms/action (%.2fx the default's)\n",
        100 * o.max_position_error, o.max_yaw_error_deg, o.actions, fastest->integrator.c_str(),
        fastest->accuracy, fastest->max_step, fastest->ms,
        default_ms > 0 ? default_ms / fastest->ms : 0.0);
  else
    std::printf(
        "no setting stays within %.0f cm and %.0f deg after %d actions with the same "
        "bumps\n",
        100 * o.max_position_error, o.max_yaw_error_deg, o.actions);
  std::cerr << "wrote " << o.out << "/physics_accuracy.csv\n";
}

}  // namespace

void add_calibrate_physics_command(CLI::App& calibrate) {
  auto o = std::make_shared<PhysicsOptions>();
  CLI::App* cmd = calibrate.add_subcommand(
      "physics",
      "Measure the integrator's accuracy settings against a 1e-6 reference: pose error after "
      "random action sequences with wall contacts, bump events, physics time");
  cmd->add_option("--config", o->config, "Config YAML file (robot, contact and sim settings)")
      ->capture_default_str();
  cmd->add_option("--world", o->worlds,
                  "A world to drive in (repeat; default paper_room, two_rooms)");
  cmd->add_option("--sequences", o->sequences, "Action sequences per world")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--actions", o->actions, "Actions per sequence")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the action sequences")->capture_default_str();
  cmd->add_option("--accuracies", o->accuracies, "sim.accuracy values, comma-separated")
      ->capture_default_str();
  cmd->add_option("--max-steps", o->max_steps, "sim.max_step values in s, comma-separated")
      ->capture_default_str();
  cmd->add_option("--integrators", o->integrators,
                  "sim.integrator names, comma-separated (rk3, rkm, rkf, rk2, euler2)")
      ->capture_default_str();
  cmd->add_option("--reference", o->reference, "The reference's sim.accuracy")
      ->check(CLI::Range(1e-12, 1e-3))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory (physics_accuracy.csv)")->required();
  cmd->callback([o] { run_calibrate_physics(*o); });
}

}  // namespace sar::cli
