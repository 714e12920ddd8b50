// sar drive: execute a sequence of discrete actions with the Simbody robot from a pose.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/json_output.h"
#include "engine/core/error.h"
#include "engine/experiment/step_sensing.h"
#include "engine/sim/robot.h"

namespace sar::cli {
namespace {

struct DriveOptions {
  SceneOptions scene;
  SimOptions sim;
  std::string pose;
  std::string actions;
  bool json = false;
};

std::vector<sim::Action> parse_actions(const std::string& text) {
  std::vector<sim::Action> out;
  std::stringstream ss(text);
  std::string name;
  while (std::getline(ss, name, ',')) {
    const auto a = sim::parse_action(name);
    if (!a)
      throw InputError("--actions: '" + name +
                       "' is not an action (F, L15, L30, L60, R15, R30, R60, L90, R90)");
    out.push_back(*a);
  }
  if (out.empty()) throw InputError("--actions: give at least one action, e.g. F,L30,F");
  return out;
}

void run_drive(const DriveOptions& o) {
  const Scene scene = load_scene(o.scene);
  const Pose2 pose = o.pose.empty() ? scene.world.start : parse_pose(o.pose, "--pose");
  check_pose_free(scene, pose, "--pose");
  const std::vector<sim::Action> actions = parse_actions(o.actions);
  SensorStack stack(scene, o.sim);
  sim::Robot robot(scene.world, scene.config);
  robot.reset(pose);
  // Every action runs as a full step: Kinect frames every sensor period and at its end.
  experiment::StepSensing stepper(robot, stack.sensors(), scene.config);
  sensors::Observation obs;
  nlohmann::json results = nlohmann::json::array();
  int frames = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (sim::Action a : actions) {
    const sim::ActionResult r = stepper.step(a, obs);
    frames += obs.frames;
    nlohmann::json entry = to_json(r);
    entry["frames"] = obs.frames;
    results.push_back(entry);
    if (!o.json)
      std::printf("%-4s distance %.3f m  turned %6.2f deg  %.2f s%s%s  -> (%.3f, %.3f, %.3f)\n",
                  sim::action_name(a), r.distance, r.turned * 180.0 / kPi, r.sim_time,
                  r.bumped.any() ? "  BUMPED" : "", r.timed_out ? "  timed out" : "", r.end_pose.x,
                  r.end_pose.y, r.end_pose.yaw);
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "%zu actions, %d frames (%s), %.2f ms wall per step, %.1f s simulated\n",
               actions.size(), frames, stack.sensors().name(),
               ms / static_cast<double>(actions.size()), robot.time());
  if (o.json) {
    const nlohmann::json out = {{"pose", to_json(robot.pose())},
                                {"bumps", to_json(robot.bumps())},
                                {"actions", results},
                                {"sim_time", robot.time()}};
    std::cout << out.dump(2) << "\n";
  }
}

}  // namespace

void add_drive_command(CLI::App& app) {
  auto o = std::make_shared<DriveOptions>();
  CLI::App* cmd = app.add_subcommand("drive", "Drive the Simbody robot through a list of actions");
  add_scene_options(*cmd, o->scene);
  add_sim_options(*cmd, o->sim);
  cmd->add_option("--pose", o->pose, "Start pose X,Y,YAW (m, m, rad); default: the world's start");
  cmd->add_option("--actions", o->actions,
                  "Comma-separated actions: F, L15, L30, L60, R15, R30, R60, L90, R90")
      ->required();
  cmd->add_flag("--json", o->json, "Print one JSON object on stdout");
  cmd->callback([o] { run_drive(*o); });
}

}  // namespace sar::cli
