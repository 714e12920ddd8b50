// sar calibrate detector: the rendered AprilTag detector's detection rate against distance and
// viewing angle, per camera level and motion (engine/sensors/detection_rates.h), as a CSV the
// geometric backend draws on, and a figure per level.
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/report/line_plot.h"
#include "engine/config/config_loader.h"
#include "engine/core/atomic_file.h"
#include "engine/core/counter_rng.h"
#include "engine/core/error.h"
#include "engine/core/yaml_reader.h"
#include "engine/sensors/camera_effects.h"
#include "engine/sensors/detection_rates.h"
#include "engine/sensors/rendered_sensors.h"
#include "engine/world/world_loader.h"

namespace sar::cli {
namespace {

struct CalibrateOptions {
  std::string config = app::default_scene_options().config_path;
  std::string levels = "clean,low,medium,high";
  std::string distances = "0.75,1,1.5,2,2.5,3,3.5,4,4.5,4.9";
  std::string angles = "0,15,30,45,60,75";
  int trials = 12;
  double tag_size = 0.5;
  std::uint64_t seed = 1;
  std::string out;
};

/// A list of distinct numbers in [lo, hi], at least one.
std::vector<double> parse_list(const std::string& text, const std::string& flag, double lo,
                               double hi) {
  const std::vector<double> out = parse_number_list(text, flag, Range::closed(lo, hi));
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (out[k] == out[i])
        throw InputError(flag + ": " + split_list(text)[i] + " is listed twice");
  if (out.empty()) throw InputError(flag + ": empty list");
  return out;
}

/// A 16 x 16 m room with one tag in the middle of each wall's inner face (ids 0-3), so that a
/// trial sees a tag from any of four directions of the room light.
std::string calibration_world(double tag_size) {
  return "name: detector_calibration\n"
         "walls:\n"
         "  - {name: north, center: [0.0, 8.1], size: [16.4, 0.2], height: 1.0}\n"
         "  - {name: south, center: [0.0, -8.1], size: [16.4, 0.2], height: 1.0}\n"
         "  - {name: east, center: [8.1, 0.0], size: [0.2, 16.4], height: 1.0}\n"
         "  - {name: west, center: [-8.1, 0.0], size: [0.2, 16.4], height: 1.0}\n"
         "tag_size: " +
         format_number(tag_size) +
         "\ntag_z: 0.35\n"
         "tags:\n"
         "  - {id: 0, on: north, face: -y, offset: 0.0}\n"
         "  - {id: 1, on: east, face: -x, offset: 0.0}\n"
         "  - {id: 2, on: south, face: +y, offset: 0.0}\n"
         "  - {id: 3, on: west, face: +x, offset: 0.0}\n"
         "start: {x: 0.0, y: 0.0, yaw: 0.0}\n";
}

void run_calibrate(const CalibrateOptions& o) {
  Config config = load_config(o.config);
  std::vector<std::string> levels = split_list(o.levels);
  if (levels.empty()) throw InputError("--levels: empty list");
  for (const std::string& l : levels) {
    KinectRgbConfig k;
    k.level = l;
    try {
      sensors::resolve_rgb_effects(k);
    } catch (const InputError&) {
      throw InputError("--levels: '" + l + "' is not one of clean, low, medium, high");
    }
  }
  const std::vector<double> distances = parse_list(o.distances, "--distances", 0.3, 6.0);
  const std::vector<double> angles = parse_list(o.angles, "--angles", 0.0, 85.0);
  ensure_writable_dir(o.out, "--out");

  Scene scene;
  scene.config = config;
  scene.world = world::parse_world(calibration_world(o.tag_size), "detector calibration",
                                   config.robot.radius);
  RenderSession session(scene);
  const sensors::CameraModel& camera = session.camera();
  const sensors::Motion motions[3] = {
      {0.0, 0.0}, {config.robot.forward_speed, 0.0}, {0.0, config.robot.turn_rate}};

  std::vector<sensors::RateCell> cells;
  std::uint64_t trial_key = 0;
  for (const std::string& level : levels) {
    Config c = config;
    c.kinect_rgb = KinectRgbConfig{};
    c.kinect_rgb.level = level;
    c.detection = DetectionConfig{};  // the camera alone
    const sensors::RgbEffects effects = sensors::resolve_rgb_effects(c.kinect_rgb);
    session.kinect_source().set_shaded(effects.shading);
    sensors::RenderedSensors sensing(session.kinect_source(), scene.world, camera, c, o.seed);
    sensors::SensorFrame frame;
    for (int m = 0; m < 3; ++m)
      for (const double d : distances)
        for (const double a : angles) {
          sensors::RateCell cell;
          cell.level = level;
          cell.motion = static_cast<sensors::MotionKind>(m);
          cell.distance = d;
          cell.angle_deg = a;
          for (int t = 0; t < o.trials; ++t, ++trial_key) {
            // A wall, a side of its normal, a look off the tag's direction of up to 12 deg.
            const auto wall = static_cast<std::size_t>(
                std::min(3.0, std::floor(4 * counter_uniform(o.seed, 4 * trial_key))));
            const double side = counter_uniform(o.seed, 4 * trial_key + 1) < 0.5 ? -1.0 : 1.0;
            const double look = (counter_uniform(o.seed, 4 * trial_key + 2) - 0.5) * 24.0;
            const world::Tag& tag = scene.world.tags[wall];
            const double ar = a * std::numbers::pi / 180 * side;
            const Eigen::Vector2d dir =
                std::cos(ar) * tag.normal + std::sin(ar) * tag.right;  // tag -> camera
            const Eigen::Vector2d eye = tag.center.head<2>() + d * dir;
            const double yaw = std::atan2(-dir.y(), -dir.x()) + look * std::numbers::pi / 180;
            const Eigen::Vector2d mount(camera.mount.x(), camera.mount.y());
            const Eigen::Rotation2Dd r(yaw);
            const Eigen::Vector2d base = eye - r * mount;
            sensing.set_motion(motions[m]);
            sensing.capture(Pose2{base.x(), base.y(), yaw}, frame);
            ++cell.trials;
            for (const sensors::TagDetection& det : frame.tags)
              if (det.id == tag.id) {
                ++cell.detected;
                break;
              }
          }
          cells.push_back(cell);
        }
    std::cerr << "calibrated " << level << "\n";
  }
  const sensors::DetectionRates rates(cells, o.tag_size, o.out + "/detector_rates.csv");
  write_file_atomic(o.out + "/detector_rates.csv", rates.to_csv());

  for (const std::string& level : levels) {
    std::vector<report::Series> series;
    for (int m = 0; m < 3; ++m)
      for (const double a : angles) {
        if (m > 0 && a != angles.front() && a != angles.back()) continue;
        report::Series s;
        s.label = std::string(sensors::motion_kind_name(static_cast<sensors::MotionKind>(m))) +
                  ", " + format_number(a) + " deg";
        for (const double d : distances) {
          s.x.push_back(d);
          s.median.push_back(rates.rate(level, static_cast<sensors::MotionKind>(m), d,
                                        a * std::numbers::pi / 180, o.tag_size));
        }
        series.push_back(s);
      }
    report::PlotSpec spec;
    spec.title = "Rendered AprilTag detection rate, camera level " + level + " (" +
                 std::to_string(o.trials) + " renders per point, " + format_number(o.tag_size) +
                 " m tags)";
    spec.x_label = "distance to the tag (m)";
    spec.y_label = "detection rate";
    spec.y_min = 0.0;
    spec.y_max = 1.05;
    spec.legend = report::LegendPlace::outside_right;
    report::write_line_plot_png(o.out + "/detector_rates_" + level + ".png", spec, series);
  }
  std::cerr << "wrote " << o.out << "/detector_rates.csv and detector_rates_<level>.png ("
            << cells.size() << " cells, " << trial_key << " renders)\n";
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("calibrate", "Measure the sensors the geometric backend models");
  cmd->require_subcommand(1);
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* det = cmd->add_subcommand(
      "detector",
      "Measure the rendered AprilTag detection rate against distance, viewing angle, camera "
      "level (kinect.rgb) and the base's motion; write the CSV the geometric backend reads");
  det->add_option("--config", o->config, "Config YAML file (the Kinect, robot and detector)")
      ->capture_default_str();
  det->add_option("--levels", o->levels, "Camera levels, comma-separated")->capture_default_str();
  det->add_option("--distances", o->distances, "Distances in m, comma-separated")
      ->capture_default_str();
  det->add_option("--angles", o->angles, "Viewing angles off the tag's normal in deg")
      ->capture_default_str();
  det->add_option("--trials", o->trials, "Renders per cell")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  det->add_option("--tag-size", o->tag_size, "Printed tag size in m")
      ->check(CLI::Range(0.05, 2.0))
      ->capture_default_str();
  det->add_option("--seed", o->seed, "Seed of the poses and the camera effects")
      ->capture_default_str();
  det->add_option("--out", o->out,
                  "Output directory (detector_rates.csv; copy it to "
                  "assets/calibration/ or name it in detection.rate_table)")
      ->required();
  det->callback([o] { run_calibrate(*o); });
  add_calibrate_physics_command(*cmd);
}

}  // namespace sar::cli
