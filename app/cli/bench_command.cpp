// sar bench: steps/s of fixed-seed training per sensor backend, with a per-stage breakdown and,
// for the rendered backend, the floor that rendering + readback + tag detection alone allow.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/cli/bench_run.h"
#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "engine/mapping/grid_geometry.h"

#ifndef SAR_BUILD_TYPE
#define SAR_BUILD_TYPE "unknown"
#endif

namespace sar::cli {
namespace {

struct BenchOptions {
  SceneOptions scene;
  std::uint64_t seed = 1;
  long steps = 200;
  bool json = false;
  std::string sensors;  ///< "" = both backends
};

/// The breakdown's rows: JSON key, table heading, and the stages each one sums.
struct Column {
  const char* key;
  const char* heading;
  Stage first;
  Stage second;  ///< Stage::Count: none
};
constexpr Column kColumns[] = {
    {"physics", "physics", Stage::Physics, Stage::Count},
    {"render_readback", "render", Stage::Render, Stage::Count},
    {"tag_detection", "tags", Stage::Detect, Stage::Count},
    {"scan_costmap", "scan+map", Stage::Scan, Stage::Costmap},
    {"learning", "learn", Stage::Learn, Stage::Count},
    {"other", "other", Stage::Other, Stage::Count},
};

double column_ms(const BackendBench& b, const Column& c) {
  return b.ms_per_step(c.first) + (c.second == Stage::Count ? 0.0 : b.ms_per_step(c.second));
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
  }
  return "unknown";
}

std::string compiler() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

nlohmann::json machine_json(const std::string& gl_renderer) {
  nlohmann::json m = {{"cpu", cpu_model()},
                      {"cores", std::thread::hardware_concurrency()},
                      {"gl_renderer", gl_renderer},
                      {"build_type", SAR_BUILD_TYPE},
                      {"compiler", compiler()}};
  double load[3] = {0.0, 0.0, 0.0};
  if (::getloadavg(load, 3) == 3) m["load_average"] = {load[0], load[1], load[2]};
  const char* lp = std::getenv("LP_NUM_THREADS");
  m["lp_num_threads"] = lp != nullptr ? nlohmann::json(lp) : nlohmann::json(nullptr);
  return m;
}

nlohmann::json backend_json(const BackendBench& b) {
  nlohmann::json breakdown;
  double total = 0.0;
  for (const Column& c : kColumns) {
    breakdown[c.key] = column_ms(b, c);
    total += column_ms(b, c);
  }
  breakdown["total"] = total;

  nlohmann::json j = {
      {"steps", b.steps},
      {"steps_per_s", b.steps_per_s()},
      {"frames_per_step", b.frames_per_step()},
      {"sim_s_per_step", b.steps > 0 ? b.sim_s / static_cast<double>(b.steps) : 0.0},
      {"sim_speed", b.sim_speed()},
      {"cpu_ms_per_step", b.cpu_ms_per_step()},
      {"breakdown_ms", breakdown}};
  if (b.floor_s > 0.0) {
    j["floor_steps_per_s"] = b.floor_steps_per_s();
    j["of_floor"] = b.steps_per_s() / b.floor_steps_per_s();
    j["floor_cpu_ms_per_step"] = 1e3 * b.floor_cpu_s / static_cast<double>(b.steps);
    j["overlapped_floor_steps_per_s"] = b.overlapped_floor_steps_per_s();
  }
  return j;
}

/// The world measured: its name, extent and the cost-map's size (what a step's cost may grow with).
nlohmann::json world_json(const Scene& scene) {
  const Eigen::Vector2d size = scene.world.bounds.sizes();
  const mapping::GridGeometry g =
      mapping::GridGeometry::spanning(scene.world.bounds, scene.config.mapping.resolution);
  return {{"name", scene.world.name},
          {"size_m", {size.x(), size.y()}},
          {"map_cells", {g.width, g.height}},
          {"resolution_m", g.resolution}};
}

void print_table(const BenchOptions& o, const BackendBench& rendered, const BackendBench& geometric,
                 const nlohmann::json& machine, const nlohmann::json& world) {
  std::printf("sar bench: %ld training steps per backend, seed %llu\n", o.steps,
              static_cast<unsigned long long>(o.seed));
  std::printf("world: %s, %.1f x %.1f m, cost-map %d x %d cells at %.3g m\n\n",
              world["name"].get<std::string>().c_str(), world["size_m"][0].get<double>(),
              world["size_m"][1].get<double>(), world["map_cells"][0].get<int>(),
              world["map_cells"][1].get<int>(), world["resolution_m"].get<double>());
  std::printf("%-10s %8s %8s %7s %9s %9s", "backend", "steps/s", "floor/s", "frames", "sim s",
              "x real");
  for (const Column& c : kColumns) std::printf(" %8s", c.heading);
  std::printf(" %8s %8s\n", "total", "cpu");
  std::printf("%-10s %8s %8s %7s %9s %9s", "", "", "", "/step", "/step", "");
  for (std::size_t i = 0; i <= std::size(kColumns) + 1; ++i) std::printf(" %8s", "ms/step");
  std::printf("\n");
  for (const BackendBench* b : {&rendered, &geometric}) {
    if (b->steps == 0) continue;
    char floor[16] = "-";
    if (b->floor_s > 0.0) std::snprintf(floor, sizeof floor, "%.1f", b->floor_steps_per_s());
    std::printf("%-10s %8.1f %8s %7.2f %9.2f %9.1f", b->backend.c_str(), b->steps_per_s(), floor,
                b->frames_per_step(), b->steps > 0 ? b->sim_s / static_cast<double>(b->steps) : 0.0,
                b->sim_speed());
    double total = 0.0;
    for (const Column& c : kColumns) {
      std::printf(" %8.3f", column_ms(*b, c));
      total += column_ms(*b, c);
    }
    std::printf(" %8.3f %8.3f\n", total, b->cpu_ms_per_step());
  }
  std::printf(
      "\n(ms/step: wall time per stage, adding up to the step; render is the drawing, waiting and\n"
      " read-back llvmpipe's threads did not overlap with other work. cpu: process CPU time over "
      "all\n"
      " threads, llvmpipe's included, less disturbed by load than wall time)\n");
  if (rendered.floor_s > 0.0) {
    std::printf(
        "rendered runs at %.0f %% of its floor: render + readback + detection of the same %ld "
        "frames "
        "alone, %.3f ms/step (cpu %.3f)\n",
        100.0 * rendered.steps_per_s() / rendered.floor_steps_per_s(), rendered.frames,
        1e3 * rendered.floor_s / static_cast<double>(rendered.steps),
        1e3 * rendered.floor_cpu_s / static_cast<double>(rendered.steps));
    std::printf(
        "  and at %.0f %% of that loop with llvmpipe drawing the next frame during each detection "
        "(%.1f steps/s)\n",
        100.0 * rendered.steps_per_s() / rendered.overlapped_floor_steps_per_s(),
        rendered.overlapped_floor_steps_per_s());
  }
  std::printf("\nmachine: %s, %u cores, %s\n", machine["cpu"].get<std::string>().c_str(),
              machine["cores"].get<unsigned>(), machine["gl_renderer"].get<std::string>().c_str());
  std::printf("build: %s, %s", machine["build_type"].get<std::string>().c_str(),
              machine["compiler"].get<std::string>().c_str());
  if (machine.contains("load_average"))
    std::printf("; load average %.2f %.2f %.2f", machine["load_average"][0].get<double>(),
                machine["load_average"][1].get<double>(), machine["load_average"][2].get<double>());
  std::printf("\n");
}

void run_bench(const BenchOptions& o) {
  const Scene scene = load_scene(o.scene);
  BackendBench rendered, geometric;
  for (const char* backend : {"rendered", "geometric"}) {
    if (!o.sensors.empty() && o.sensors != backend) continue;
    std::fprintf(stderr, "bench: %s, %ld steps...\n", backend, o.steps);
    (std::string(backend) == "rendered" ? rendered : geometric) =
        bench_backend(scene, backend, o.steps, o.seed);
  }
  const nlohmann::json machine =
      machine_json(rendered.gl_renderer.empty() ? "none" : rendered.gl_renderer);
  if (o.json) {
    nlohmann::json out;
    if (rendered.steps > 0) out["rendered"] = backend_json(rendered);
    if (geometric.steps > 0) out["geometric"] = backend_json(geometric);
    out["world"] = world_json(scene);
    out["machine"] = machine;
    std::cout << out.dump(2) << "\n";
    return;
  }
  print_table(o, rendered, geometric, machine, world_json(scene));
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Measure training steps/s per sensor backend, with a per-stage breakdown");
  add_scene_options(*cmd, o->scene);
  cmd->add_option("--seed", o->seed, "Random seed of the training run")->capture_default_str();
  cmd->add_option("--steps", o->steps, "Timed training steps per backend")
      ->check(CLI::Range(1L, 1000000L))
      ->capture_default_str();
  cmd->add_option("--sensors", o->sensors, "Measure only this backend (default: both)")
      ->check(CLI::IsMember({"rendered", "geometric"}));
  cmd->add_flag("--json", o->json, "Print one JSON object on stdout");
  cmd->callback([o] { run_bench(*o); });
}

}  // namespace sar::cli
