// sar sense: one Kinect frame's worth of sensing at a pose — bumps, laser scan, sectors, tags.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/json_output.h"
#include "engine/sim/robot.h"

namespace sar::cli {
namespace {

struct SenseOptions {
  SceneOptions scene;
  SimOptions sim;
  std::string pose;
  bool json = false;
};

void run_sense(const SenseOptions& o) {
  const Scene scene = load_scene(o.scene);
  const Pose2 pose = o.pose.empty() ? scene.world.start : parse_pose(o.pose, "--pose");
  check_pose_free(scene, pose, "--pose");
  SensorStack stack(scene, o.sim);
  sim::Robot robot(scene.world, scene.config);
  robot.reset(pose);
  sensors::SensorFrame frame;
  stack.sensors().capture(robot.pose(), frame);
  const sim::Bumps bumps = robot.bumps();
  std::vector<double> sectors;
  sensors::sector_means(frame.scan, scene.config.scan.sectors, sectors);

  if (o.json) {
    const nlohmann::json out = {
        {"pose", to_json(frame.pose)},      {"bumps", to_json(bumps)},
        {"scan", to_json(frame.scan)},      {"sectors", sectors},
        {"tags", tags_json(frame.tags)},    {"pairs", pairs_json(frame.pairs, scene.world)},
        {"sensors", stack.sensors().name()}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("pose (%.3f, %.3f, %.3f)  sensors %s\n", frame.pose.x, frame.pose.y, frame.pose.yaw,
              stack.sensors().name());
  std::printf("bumps left %d front %d right %d\n", bumps.left, bumps.front, bumps.right);
  std::printf("sectors (right to left, m):");
  for (double s : sectors) std::printf(" %.2f", s);
  std::printf("\n");
  for (const auto& t : frame.tags)
    std::printf("tag %d  pair %d %s  %.2f m  bearing %.1f deg\n", t.id, t.pair,
                world::role_name(t.role), t.distance, t.bearing * 180.0 / kPi);
  for (int p : frame.pairs)
    std::printf(
        "pair %d in view (%s)\n", p,
        scene.world.pairs[static_cast<std::size_t>(p)].valid ? "valid: a victim" : "not valid");
}

}  // namespace

void add_sense_command(CLI::App& app) {
  auto o = std::make_shared<SenseOptions>();
  CLI::App* cmd =
      app.add_subcommand("sense", "Sense at a pose: bumps, laser scan, sectors, tags, pairs");
  add_scene_options(*cmd, o->scene);
  add_sim_options(*cmd, o->sim);
  cmd->add_option("--pose", o->pose, "Robot pose X,Y,YAW (m, m, rad); default: the world's start");
  cmd->add_flag("--json", o->json, "Print one JSON object on stdout");
  cmd->callback([o] { run_sense(*o); });
}

}  // namespace sar::cli
