// sar experiment paper: the paper's evaluation (§IV) with the frontier comparison it lacked,
// over many seeds, in parallel worker processes (docs/architecture.md §10).
//
// The parent plans one run per (arm, seed), starts up to --jobs copies of itself as
// `sar experiment worker ...` (a hidden subcommand), shows one progress display from the lines the
// workers print, and then writes runs.csv, summary.csv, the figures and a costmap per arm.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/json_output.h"
#include "app/cli/worker_pool.h"
#include "app/report/costmap_image.h"
#include "app/report/line_plot.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/experiment/paper_protocol.h"
#include "engine/experiment/run_statistics.h"
#include "image/png_io.h"

namespace sar::cli {
namespace {

namespace fs = std::filesystem;

struct PaperOptions {
  SceneOptions scene;
  std::string sensors = "rendered";
  int seeds = 10;
  int first_seed = 1;
  int jobs = 0;
  long max_steps = 0;
  std::string out;
};

struct RunOptions {
  SceneOptions scene;
  SimOptions sim;
  std::string arm;
  long max_steps = 0;
  std::string out;
  std::string costmap;
  // Across worlds (sar experiment generalise): train in these, evaluate in those.
  std::vector<std::string> train_worlds;
  std::vector<std::string> eval_worlds;
  long train_steps = -1;    // -1: the arm's own
  std::string eval_config;  // "": --config
  std::string costmaps;     // directory: one PNG per eval world
};

// ---------------------------------------------------------------------------------------------
// The worker: one run, its result as JSON, progress lines on stdout.

void print_progress(long done, long total) {
  std::printf("progress %ld %ld\n", done, total);
  std::fflush(stdout);
}

/// The run across worlds: --train-world (repeated) and --eval-world (repeated); the result is
/// {"results": [one per eval world]}.
void run_across(const RunOptions& o, const experiment::Arm& arm) {
  std::vector<Scene> train, eval;
  for (const std::string& w : o.train_worlds) train.push_back(load_scene({w, o.scene.config_path}));
  // --eval-config: the evaluation's sensing may differ from training's (sar experiment noise
  // trains under a clean camera and evaluates under a noisy one); the agent is the same.
  const std::string eval_config = o.eval_config.empty() ? o.scene.config_path : o.eval_config;
  for (const std::string& w : o.eval_worlds) eval.push_back(load_scene({w, eval_config}));
  if (!o.costmaps.empty()) ensure_writable_dir(o.costmaps, "--costmaps");
  std::vector<std::unique_ptr<SensorStack>> stacks;
  auto slots = [&](const std::vector<Scene>& scenes) {
    std::vector<experiment::WorldSensors> v;
    for (const Scene& s : scenes) {
      stacks.push_back(std::make_unique<SensorStack>(s, o.sim));
      v.push_back({&s.world, &stacks.back()->sensors()});
    }
    return v;
  };
  const std::vector<experiment::WorldSensors> t = slots(train), e = slots(eval);
  const Config& config = eval.front().config;
  const long max_steps = o.max_steps > 0 ? o.max_steps : config.episode.eval_max_steps;
  const std::vector<experiment::RunResult> results =
      experiment::run_arm_across(t, e, config, arm, o.sim.seed, max_steps, print_progress);
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < results.size(); ++i) {
    list.push_back(run_result_json(results[i], stacks.front()->sensors().name(), max_steps));
    if (!o.costmaps.empty())
      image::write_png(o.costmaps + "/" + std::to_string(i) + ".png",
                       report::costmap_image(results[i].costmap, results[i].trail, 2));
  }
  write_file_atomic(o.out, nlohmann::json{{"results", list}}.dump() + "\n");
}

void run_one(const RunOptions& o) {
  ensure_writable_file(o.out, "--out");
  experiment::Arm arm = experiment::arm_named(o.arm);
  if (o.train_steps >= 0) {
    if (arm.policy != "rl" && o.train_steps > 0)
      throw InputError("--train-steps: arm '" + arm.name + "' does not train");
    arm.train_steps = o.train_steps;
  }
  if (!o.eval_worlds.empty()) {
    if (arm.train_steps > 0 && o.train_worlds.empty())
      throw InputError("--eval-world: arm '" + arm.name + "' trains: give --train-world");
    return run_across(o, arm);
  }
  if (!o.train_worlds.empty()) throw InputError("--train-world needs --eval-world");
  if (!o.eval_config.empty()) throw InputError("--eval-config needs --eval-world");
  const Scene scene = load_scene(o.scene);
  if (!o.costmap.empty()) ensure_writable_file(o.costmap, "--costmap");
  SensorStack stack(scene, o.sim);
  const long max_steps = o.max_steps > 0 ? o.max_steps : scene.config.episode.eval_max_steps;
  const experiment::RunResult r = experiment::run_arm(scene.world, scene.config, stack.sensors(),
                                                      arm, o.sim.seed, max_steps, print_progress);
  if (!o.costmap.empty()) image::write_png(o.costmap, report::costmap_image(r.costmap, r.trail, 2));
  write_file_atomic(o.out, run_result_json(r, stack.sensors().name(), max_steps).dump() + "\n");
}

// ---------------------------------------------------------------------------------------------
// The parent: planning, worker processes, one progress display.

struct Job {
  experiment::Arm arm;
  int seed = 0;
  std::string result;   // the worker's JSON
  std::string costmap;  // its costmap PNG
  WorkerJob worker;
};

// ---------------------------------------------------------------------------------------------
// Results.

struct Loaded {
  const Job* job;
  nlohmann::json j;
};

std::string cell(const std::optional<double>& v) {
  if (!v) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", *v);
  return buf;
}

std::string shown(const std::optional<double>& v) { return v ? cell(v) : "never"; }

void write_text(const std::string& path, const std::string& text) { write_file_atomic(path, text); }

std::vector<long> measure(const std::vector<Loaded>& runs, const char* key) {
  std::vector<long> v;
  for (const Loaded& r : runs) v.push_back(r.j.at(key).get<long>());
  return v;
}

void write_results(const std::vector<Job>& jobs, const std::vector<experiment::Arm>& arms,
                   const PaperOptions& o, const Scene& scene, long max_steps) {
  std::map<std::string, std::vector<Loaded>> by_arm;
  std::ostringstream runs_csv;
  runs_csv << "arm,seed,train_steps,sensors,learning_during_eval,steps,steps_to_explore,"
              "steps_to_all_pairs,coverage,pairs_found,valid_pairs,victims_confirmed,sightings,"
              "precision,recall,first_seen,confirmed_at,bumped_steps,physics_resets\n";
  for (const Job& job : jobs) {
    nlohmann::json j = read_run_result(job.result);
    auto steps = [&](const char* key) { return steps_cell(j, key); };
    auto number = [](const nlohmann::json& v) {
      if (v.is_null()) return std::string();
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.4f", v.get<double>());
      return std::string(buf);
    };
    // Per valid pair "pair:step", ';'-separated, '-' for never (an agent without a classifier
    // leaves confirmed_at empty).
    const nlohmann::json& classifier = j.at("classifier");
    std::string first_seen, confirmed_at;
    for (const nlohmann::json& p : j.at("pairs")) {
      if (!p.at("valid").get<bool>()) continue;
      auto at = [&](const char* key) {
        const nlohmann::json& v = p.at(key);
        return std::to_string(p.at("pair").get<int>()) + ":" +
               (v.is_null() ? std::string("-") : std::to_string(v.get<long>()));
      };
      first_seen += (first_seen.empty() ? "" : ";") + at("first_seen");
      if (!classifier.is_null())
        confirmed_at += (confirmed_at.empty() ? "" : ";") + at("confirmed_at");
    }
    char cov[32];
    std::snprintf(cov, sizeof cov, "%.4f", j.at("coverage").get<double>());
    runs_csv << job.arm.name << "," << job.seed << "," << job.arm.train_steps << ","
             << j.at("sensors").get<std::string>() << ","
             << (j.at("learning_during_eval").get<bool>() ? 1 : 0) << ","
             << j.at("steps").get<long>() << "," << steps("steps_to_explore") << ","
             << steps("steps_to_all_pairs") << "," << cov << "," << j.at("pairs_found").get<int>()
             << "," << j.at("valid_pairs").get<int>() << ","
             << (classifier.is_null() ? std::string()
                                      : std::to_string(j.at("victims_confirmed").get<int>()))
             << ","
             << (classifier.is_null() ? std::string()
                                      : std::to_string(classifier.at("sightings").get<int>()))
             << "," << (classifier.is_null() ? std::string() : number(classifier.at("precision")))
             << "," << (classifier.is_null() ? std::string() : number(classifier.at("recall")))
             << "," << first_seen << "," << confirmed_at << "," << j.at("bumped_steps").get<int>()
             << "," << j.at("physics_resets").get<int>() << "\n";
    if (const int resets = j.at("physics_resets").get<int>(); resets > 0)
      std::fprintf(stderr,
                   "warning: %s seed %d: the physics diverged %d time%s (each an episode reset; "
                   "runs.csv column physics_resets)\n",
                   job.arm.name.c_str(), job.seed, resets, resets == 1 ? "" : "s");
    by_arm[job.arm.name].push_back({&job, std::move(j)});
  }
  write_text(o.out + "/runs.csv", runs_csv.str());

  std::ostringstream summary;
  summary << "arm,runs,explore_success_rate,explore_q1,explore_median,explore_q3,"
             "all_pairs_success_rate,all_pairs_q1,all_pairs_median,all_pairs_q3,"
             "all_pairs_by_half_explore,coverage_median,pairs_found_median,"
             "victims_confirmed_median,sightings,precision,recall,physics_resets\n";
  std::ostringstream table;
  char line[512];
  std::snprintf(line, sizeof line, "%-15s %4s  %-28s  %-28s  %8s  %5s  %-17s\n", "arm", "runs",
                "explored: rate  q1/median/q3", "all pairs: rate  q1/med/q3", "coverage", "pairs",
                "precision/recall");
  table << line;
  std::vector<report::Series> exploration, victims;
  const auto n = static_cast<std::size_t>(max_steps);
  for (std::size_t a = 0; a < arms.size(); ++a) {
    const experiment::Arm& arm = arms[a];
    const std::vector<Loaded>& runs = by_arm[arm.name];
    if (runs.empty()) continue;
    const experiment::Quartiles ex = experiment::steps_quartiles(measure(runs, "steps_to_explore"));
    const experiment::Quartiles vi =
        experiment::steps_quartiles(measure(runs, "steps_to_all_pairs"));
    std::vector<std::vector<double>> cov_curves, vic_curves;
    std::vector<double> final_cov, final_pairs, confirmed;
    experiment::ClassifierCounts pooled;
    int by_half = 0, resets = 0;
    bool classifier = false;
    for (const Loaded& r : runs) {
      cov_curves.push_back(r.j.at("coverage_curve").get<std::vector<double>>());
      std::vector<double> v;
      for (int x : r.j.at("pairs_curve").get<std::vector<int>>()) v.push_back(x);
      vic_curves.push_back(std::move(v));
      final_cov.push_back(r.j.at("coverage").get<double>());
      final_pairs.push_back(r.j.at("pairs_found").get<int>());
      const long explored = r.j.at("steps_to_explore").get<long>();
      const long paired = r.j.at("steps_to_all_pairs").get<long>();
      if (explored > 0 && paired > 0 && 2 * paired <= explored) ++by_half;
      resets += r.j.at("physics_resets").get<int>();
      if (const nlohmann::json& c = r.j.at("classifier"); !c.is_null()) {
        classifier = true;
        confirmed.push_back(r.j.at("victims_confirmed").get<int>());
        pooled += classifier_counts_of(c);
      }
    }
    const double cov_median = experiment::quantile(final_cov, 0.5);
    const double pairs_median = experiment::quantile(final_pairs, 0.5);
    const std::optional<double> confirmed_median =
        confirmed.empty() ? std::nullopt
                          : std::optional<double>(experiment::quantile(confirmed, 0.5));
    const double half_rate = static_cast<double>(by_half) / static_cast<double>(runs.size());
    summary << arm.name << "," << runs.size() << "," << ex.success_rate() << "," << cell(ex.q1)
            << "," << cell(ex.median) << "," << cell(ex.q3) << "," << vi.success_rate() << ","
            << cell(vi.q1) << "," << cell(vi.median) << "," << cell(vi.q3) << "," << half_rate
            << "," << cov_median << "," << pairs_median << "," << cell(confirmed_median) << ","
            << (classifier ? std::to_string(pooled.sightings()) : std::string()) << ","
            << cell(pooled.precision()) << "," << cell(pooled.recall()) << "," << resets << "\n";
    const std::string ex_text =
        std::to_string(static_cast<int>(std::lround(100 * ex.success_rate()))) + "%  " +
        shown(ex.q1) + "/" + shown(ex.median) + "/" + shown(ex.q3);
    const std::string vi_text =
        std::to_string(static_cast<int>(std::lround(100 * vi.success_rate()))) + "%  " +
        shown(vi.q1) + "/" + shown(vi.median) + "/" + shown(vi.q3);
    auto ratio = [](const std::optional<double>& v) {
      if (!v) return std::string("n/a");
      char buf[16];
      std::snprintf(buf, sizeof buf, "%.2f", *v);
      return std::string(buf);
    };
    const std::string pr =
        classifier ? ratio(pooled.precision()) + "/" + ratio(pooled.recall()) : "-";
    std::snprintf(line, sizeof line, "%-15s %4zu  %-28s  %-28s  %8.3f  %5g  %-17s\n",
                  arm.name.c_str(), runs.size(), ex_text.c_str(), vi_text.c_str(), cov_median,
                  pairs_median, pr.c_str());
    table << line;

    std::vector<double> x(n);
    for (std::size_t t = 0; t < n; ++t) x[t] = static_cast<double>(t + 1);
    const experiment::QuartileCurves c = experiment::quartile_curves(cov_curves, max_steps);
    const experiment::QuartileCurves v = experiment::quartile_curves(vic_curves, max_steps);
    // Colours by position (tab10), the same arm the same colour in both figures.
    exploration.push_back({arm.name, x, c.median, c.q1, c.q3, std::nullopt});
    victims.push_back({arm.name, x, v.median, v.q1, v.q3, std::nullopt});

    // The costmap of the run with the median final coverage (lowest seed on a tie).
    std::vector<const Loaded*> order;
    for (const Loaded& r : runs) order.push_back(&r);
    std::stable_sort(order.begin(), order.end(), [](const Loaded* l, const Loaded* r) {
      return l->j.at("coverage").get<double>() < r->j.at("coverage").get<double>();
    });
    const Loaded* typical = order[(order.size() - 1) / 2];
    image::write_png(o.out + "/costmap_" + arm.name + ".png",
                     image::read_png_rgba(typical->job->costmap));
  }
  write_text(o.out + "/summary.csv", summary.str());

  const std::string sensors = o.sensors + " sensors, " + std::to_string(o.seeds) + " seeds";
  report::PlotSpec spec;
  spec.title = "Exploration (" + sensors + "): median and quartiles";
  spec.x_label = "time-steps";
  spec.y_label = "coverage of the free space";
  spec.y_min = 0.0;
  spec.y_max = 1.0;
  report::write_line_plot_png(o.out + "/exploration.png", spec, exploration);
  spec.title = "Victims found (" + sensors + "): median and quartiles";
  spec.y_label = "valid pairs found (both tags in one frame)";
  spec.y_max = scene.world.valid_pair_count() + 0.25;  // a median at the maximum stays visible
  report::write_line_plot_png(o.out + "/victims.png", spec, victims);

  std::cout
      << "sar experiment paper: " << o.seeds << " seeds (" << o.first_seed << ".."
      << o.first_seed + o.seeds - 1 << "), " << o.sensors << " sensors, evaluation up to "
      << max_steps << " steps, learning during evaluation "
      << (scene.config.episode.learn_during_eval ? "on" : "off")
      << " (the frontier agent never learns)\n"
      << "steps to complete exploration (coverage >= " << scene.config.episode.coverage_complete
      << ") and to find all " << scene.world.valid_pair_count()
      << " valid pairs (both tags in one frame; precision/recall of the victim output over the "
         "judged sightings):\n"
      << table.str() << "wrote " << o.out
      << "/{runs.csv, summary.csv, exploration.png, victims.png, costmap_*.png}\n";
}

void run_paper(const PaperOptions& o) {
  const Scene scene = load_scene(o.scene);  // bad files fail here, before any worker starts
  if (o.sensors == "rendered") SensorStack probe(scene, {o.sensors, 1});  // and a missing GL, too
  app::detection_rates_for(scene.config);  // and a missing detection rate table
  for (const char* sub : {"", "/runs", "/costmaps", "/logs"})
    ensure_writable_dir(o.out + sub, "--out");
  const long max_steps = o.max_steps > 0 ? o.max_steps : scene.config.episode.eval_max_steps;
  const int parallel =
      o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::vector<experiment::Arm> arms = experiment::paper_arms();
  std::vector<Job> jobs;
  // Longest runs first, so that the last ones to finish are short.
  std::vector<experiment::Arm> by_length = arms;
  std::stable_sort(by_length.begin(), by_length.end(),
                   [](const experiment::Arm& a, const experiment::Arm& b) {
                     return a.train_steps > b.train_steps;
                   });
  for (const experiment::Arm& arm : by_length)
    for (int s = o.first_seed; s < o.first_seed + o.seeds; ++s) {
      Job j;
      j.arm = arm;
      j.seed = s;
      const std::string stem = arm.name + "_seed" + std::to_string(s);
      j.result = o.out + "/runs/" + stem + ".json";
      j.costmap = o.out + "/costmaps/" + stem + ".png";
      j.worker.label = arm.name + " seed " + std::to_string(s);
      j.worker.log = o.out + "/logs/" + stem + ".log";
      j.worker.total = arm.train_steps + max_steps;
      j.worker.args = {"experiment",  "worker",
                       "--arm",       arm.name,
                       "--seed",      std::to_string(s),
                       "--sensors",   o.sensors,
                       "--world",     o.scene.world_path,
                       "--config",    o.scene.config_path,
                       "--max-steps", std::to_string(max_steps),
                       "--out",       j.result,
                       "--costmap",   j.costmap};
      jobs.push_back(std::move(j));
    }
  std::vector<WorkerJob> workers;
  for (const Job& j : jobs) workers.push_back(j.worker);
  run_workers(workers, parallel, "experiment paper");
  write_results(jobs, arms, o, scene, max_steps);
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("experiment", "Run an experiment over many seeds");
  cmd->require_subcommand(1);

  auto p = std::make_shared<PaperOptions>();
  CLI::App* paper = cmd->add_subcommand(
      "paper",
      "The paper's evaluation: RL after 250/500/1000 training steps, random walk, frontier");
  add_scene_options(*paper, p->scene);
  paper->add_option("--sensors", p->sensors, "Sensor backend")
      ->check(CLI::IsMember({"rendered", "geometric"}))
      ->capture_default_str();
  paper->add_option("--seeds", p->seeds, "Seeds per arm")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  paper->add_option("--first-seed", p->first_seed, "First seed")
      ->check(CLI::Range(0, 1000000000))
      ->capture_default_str();
  paper->add_option("--jobs", p->jobs, "Worker processes (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  paper
      ->add_option("--max-steps", p->max_steps,
                   "Evaluation step limit (default: episode.eval_max_steps)")
      ->check(CLI::Range(1L, 1000000L));
  paper->add_option("--out", p->out, "Output directory")->required();
  paper->callback([p] { run_paper(*p); });

  add_generalise_command(*cmd);
  add_noise_command(*cmd);
  add_spec_commands(*cmd);

  auto r = std::make_shared<RunOptions>();
  CLI::App* run =
      cmd->add_subcommand("worker", "One run of an experiment (used by its worker processes)");
  run->group("");  // internal: not listed in --help
  add_scene_options(*run, r->scene);
  add_sim_options(*run, r->sim);
  run->add_option("--arm", r->arm, "Arm")->required();
  run->add_option("--max-steps", r->max_steps, "Evaluation step limit")
      ->check(CLI::Range(1L, 1000000L));
  run->add_option("--out", r->out, "Result JSON")->required();
  run->add_option("--costmap", r->costmap, "Final costmap PNG");
  run->add_option("--train-world", r->train_worlds, "A world to train in (repeat: a mix)");
  run->add_option("--eval-world", r->eval_worlds, "A world to evaluate in (repeat)");
  run->add_option("--train-steps", r->train_steps, "Training steps (default: the arm's)")
      ->check(CLI::Range(0L, 100000000L));
  run->add_option("--costmaps", r->costmaps, "Directory for one final costmap PNG per eval world");
  run->add_option("--eval-config", r->eval_config,
                  "Config of the evaluation worlds (default: --config); with --eval-world");
  run->callback([r] { run_one(*r); });
}

}  // namespace sar::cli
