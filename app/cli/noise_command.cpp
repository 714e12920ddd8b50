// sar experiment noise: how victim discovery degrades when detection is imperfect
// (docs/results.md, "Robustness"). The paper: "it was not possible to evaluate the robustness of
// the victim discovery learning to uncertainties in feature detection or to feature
// misclassification".
//
// The parent writes one evaluation config per condition — the camera levels (kinect.rgb.level,
// through the geometric backend's measured detection rates) and each detection fault swept on
// its own over a clean camera — and runs one worker per (condition, arm, world, seed): rl-1000
// trains 1000 steps (under the clean camera, or with --remedy train-noisy under the condition),
// then every arm is evaluated under the condition. It writes runs.csv, summary.csv and the
// robustness curves, every arm measured by VictimTally's one rule.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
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
#include "app/report/line_plot.h"
#include "engine/config/config_loader.h"
#include "engine/core/atomic_file.h"
#include "engine/core/csv.h"
#include "engine/core/error.h"
#include "engine/core/yaml_reader.h"
#include "engine/experiment/paper_protocol.h"
#include "engine/experiment/run_statistics.h"
#include "engine/sensors/camera_effects.h"

namespace sar::cli {
namespace {

struct NoiseOptions {
  std::string config_path;
  std::vector<std::string> worlds;
  int seeds = 10;
  int first_seed = 1;
  long max_steps = 0;
  std::string levels = "clean,low,medium,high";
  std::string misclassification = "0.1,0.2,0.3";
  std::string misses = "0.25,0.5";
  std::string false_positives = "0.05,0.1";
  std::string remedy = "none";
  int jobs = 0;
  std::string out;
};

/// One evaluation condition: a point on one axis of the sweep.
struct Condition {
  std::string axis;  ///< "level", "misclassification", "misses", "false_positives"
  double value = 0;  ///< the fault's rate; the level's index for "level"
  std::string name;  ///< file stem: "clean", "level_high", "misses_0.25", ...
  std::string config;
};

struct Job {
  const Condition* condition = nullptr;
  std::string arm, world;
  int seed = 0;
  std::string result;
  WorkerJob worker;
};

std::vector<double> parse_rates(const std::string& text, const std::string& flag) {
  return parse_number_list(text, flag, Range{0.0, 1.0, true, false}, "rate");
}

/// The conditions of the sweep, their configs written under out/configs.
std::vector<Condition> plan_conditions(const NoiseOptions& o, const Config& base) {
  std::vector<Condition> out;
  const auto add = [&](const std::string& axis, double value, const std::string& name, Config c) {
    if (o.remedy == "confirm") c.detection.confirm_frames = 2;
    c.source.clear();
    Condition k{axis, value, name, o.out + "/configs/" + name + ".yaml"};
    write_file_atomic(k.config,
                      "# sar experiment noise: condition " + name + "\n" + config_yaml(c));
    out.push_back(k);
  };
  Config clean = base;
  clean.kinect_rgb = KinectRgbConfig{};
  clean.detection = DetectionConfig{};
  clean.detection.rate_table = base.detection.rate_table;
  add("level", 0, "clean", clean);
  for (const std::string& level : split_list(o.levels)) {
    const auto it =
        std::find(std::begin(sensors::kRgbLevels), std::end(sensors::kRgbLevels), level);
    if (it == std::end(sensors::kRgbLevels))
      throw InputError("--levels: '" + level + "' is not one of clean, low, medium, high");
    if (level == "clean") continue;
    Config c = clean;
    c.kinect_rgb.level = level;
    add("level", static_cast<double>(it - std::begin(sensors::kRgbLevels)), "level_" + level, c);
  }
  for (double r : parse_rates(o.misclassification, "--misclassification")) {
    Config c = clean;
    c.detection.misclassification_rate = r;
    add("misclassification", r, "misclassification_" + format_number(r), c);
  }
  for (double r : parse_rates(o.misses, "--misses")) {
    Config c = clean;
    c.detection.miss_rate = r;
    add("misses", r, "misses_" + format_number(r), c);
  }
  for (double r : parse_rates(o.false_positives, "--false-positives")) {
    Config c = clean;
    c.detection.false_positive_rate = r;
    add("false_positives", r, "false_positives_" + format_number(r), c);
  }
  for (const Condition& c : out) app::detection_rates_for(load_config(c.config));  // a table?
  return out;
}

/// Pooled counts of one (condition, arm).
struct Pool {
  int runs = 0, all_found = 0, pairs = 0, valid = 0;
  long reports = 0, false_reports = 0;
  std::vector<long> steps_to_all;
  experiment::ClassifierCounts classifier;
  bool has_classifier = false;
};

void write_results(const std::vector<Job>& jobs, const std::vector<Condition>& conditions,
                   const std::vector<std::string>& arms, const NoiseOptions& o, long max_steps) {
  std::ostringstream runs;
  runs << "axis,value,condition,arm,seed,world,steps,steps_to_explore,steps_to_all_pairs,"
          "pairs_found,valid_pairs,victim_reports,false_reports,sightings,precision,recall\n";
  std::map<std::pair<const Condition*, std::string>, Pool> pools;
  for (const Job& job : jobs) {
    const nlohmann::json j = read_run_result(job.result).at("results").at(0);
    Pool& p = pools[{job.condition, job.arm}];
    ++p.runs;
    const long all = j.at("steps_to_all_pairs").get<long>();
    p.steps_to_all.push_back(all);
    p.all_found += all >= 0;
    p.pairs += j.at("pairs_found").get<int>();
    p.valid += j.at("valid_pairs").get<int>();
    p.reports += j.at("victim_reports").get<long>();
    p.false_reports += j.at("false_reports").get<long>();
    const nlohmann::json& c = j.at("classifier");
    std::string precision, recall, sightings;
    if (!c.is_null()) {
      p.has_classifier = true;
      const experiment::ClassifierCounts k = classifier_counts_of(c);
      p.classifier += k;
      sightings = std::to_string(k.sightings());
      precision = fixed_or_blank(k.precision());
      recall = fixed_or_blank(k.recall());
    }
    runs << job.condition->axis << "," << format_number(job.condition->value) << ","
         << job.condition->name << "," << job.arm << "," << job.seed << ","
         << csv_field(j.at("world").get<std::string>()) << "," << j.at("steps").get<long>() << ","
         << steps_cell(j, "steps_to_explore") << "," << steps_cell(j, "steps_to_all_pairs") << ","
         << j.at("pairs_found").get<int>() << "," << j.at("valid_pairs").get<int>() << ","
         << j.at("victim_reports").get<long>() << "," << j.at("false_reports").get<long>() << ","
         << sightings << "," << precision << "," << recall << "\n";
  }
  write_file_atomic(o.out + "/runs.csv", runs.str());

  std::ostringstream summary, table;
  summary << "axis,value,condition,arm,runs,all_pairs_rate,all_pairs_median,pairs_found_fraction,"
             "victim_reports_per_run,false_reports_per_run,false_report_share,precision,recall\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-24s %-9s %5s %10s %8s %8s %8s %6s %6s\n", "condition",
                "arm", "runs", "all pairs", "median", "found", "false", "prec", "recall");
  table << line;
  // The curves: one figure per axis and measure, one line per arm.
  struct Curve {
    std::vector<double> x, found, false_reports, precision, recall;
  };
  std::map<std::pair<std::string, std::string>, Curve> curves;  // (axis, arm)
  for (const Condition& k : conditions)
    for (const std::string& arm : arms) {
      const auto it = pools.find({&k, arm});
      if (it == pools.end()) continue;
      const Pool& p = it->second;
      const experiment::Quartiles q = experiment::steps_quartiles(p.steps_to_all);
      const double found = p.valid > 0 ? static_cast<double>(p.pairs) / p.valid : 0.0;
      const double false_per_run = static_cast<double>(p.false_reports) / p.runs;
      // NaN for none (GCC 12 misreads optionals here: -Wmaybe-uninitialized).
      const double nan = std::nan("");
      const double share =
          p.reports > 0 ? static_cast<double>(p.false_reports) / static_cast<double>(p.reports)
                        : nan;
      const double precision = p.has_classifier ? p.classifier.precision().value_or(nan) : nan;
      const double recall = p.has_classifier ? p.classifier.recall().value_or(nan) : nan;
      summary << k.axis << "," << format_number(k.value) << "," << k.name << "," << arm << ","
              << p.runs << "," << fixed(q.success_rate()) << "," << fixed_or_blank(q.median, 1)
              << "," << fixed(found) << "," << fixed(static_cast<double>(p.reports) / p.runs, 2)
              << "," << fixed(false_per_run, 2) << "," << fixed_or_blank(share) << ","
              << fixed_or_blank(precision) << "," << fixed_or_blank(recall) << "\n";
      std::snprintf(line, sizeof line, "  %-24s %-9s %5d %9.0f%% %8s %7.0f%% %8.2f %6s %6s\n",
                    k.name.c_str(), arm.c_str(), p.runs, 100 * q.success_rate(),
                    q.median ? fixed(*q.median, 0).c_str() : "never", 100 * found, false_per_run,
                    std::isnan(precision) ? "-" : fixed(precision, 2).c_str(),
                    std::isnan(recall) ? "-" : fixed(recall, 2).c_str());
      table << line;
      // The clean condition is every axis's zero.
      std::vector<std::string> axes = {k.axis};
      if (k.name == "clean") axes = {"level", "misclassification", "misses", "false_positives"};
      for (const std::string& axis : axes) {
        Curve& c = curves[{axis, arm}];
        c.x.push_back(k.value);
        c.found.push_back(found);
        c.false_reports.push_back(false_per_run);
        c.precision.push_back(precision);
        c.recall.push_back(recall);
      }
    }
  write_file_atomic(o.out + "/summary.csv", summary.str());

  const std::map<std::string, std::string> axis_label = {
      {"level", "camera level (0 clean, 1 low, 2 medium, 3 high)"},
      {"misclassification", "misclassification rate (per detected tag)"},
      {"misses", "miss rate (per detected tag, on top of the camera's)"},
      {"false_positives", "false positives (per frame)"}};
  for (const auto& [axis, label] : axis_label) {
    std::vector<report::Series> found, false_reports, classifier;
    for (const std::string& arm : arms) {
      const auto it = curves.find({axis, arm});
      if (it == curves.end() || it->second.x.size() < 2) continue;
      const Curve& c = it->second;
      found.push_back({arm, c.x, c.found, {}, {}, std::nullopt});
      false_reports.push_back({arm, c.x, c.false_reports, {}, {}, std::nullopt});
      if (arm.rfind("rl", 0) == 0) {
        classifier.push_back({arm + " precision", c.x, c.precision, {}, {}, std::nullopt});
        classifier.push_back({arm + " recall", c.x, c.recall, {}, {}, std::nullopt});
      }
    }
    if (found.empty()) continue;
    report::PlotSpec spec;
    spec.x_label = label;
    spec.y_min = 0.0;
    spec.title = "Valid pairs found within " + std::to_string(max_steps) + " steps (" +
                 std::to_string(o.seeds) + " seeds x " + std::to_string(o.worlds.size()) +
                 " worlds)";
    spec.y_label = "fraction of valid pairs found";
    spec.y_max = 1.0;
    report::write_line_plot_png(o.out + "/robustness_" + axis + "_pairs.png", spec, found);
    spec.title = "False victim reports per run (an invalid or made-up pair called a victim)";
    spec.y_label = "false reports per run";
    spec.y_max.reset();
    report::write_line_plot_png(o.out + "/robustness_" + axis + "_false_reports.png", spec,
                                false_reports);
    if (!classifier.empty()) {
      spec.title = "The learned victim classifier against the truth (pooled sightings)";
      spec.y_label = "precision / recall";
      spec.y_max = 1.0;
      report::write_line_plot_png(o.out + "/robustness_" + axis + "_classifier.png", spec,
                                  classifier);
    }
  }
  std::cout << "sar experiment noise: " << o.seeds << " seeds (" << o.first_seed << ".."
            << o.first_seed + o.seeds - 1 << ") x " << o.worlds.size()
            << " worlds, geometric sensors with the measured detection rates, remedy " << o.remedy
            << ", evaluation up to " << max_steps << " steps\n"
            << "all pairs = every valid pair found (genuinely seen); found = share of valid "
               "pairs found; false = false victim reports per run:\n"
            << table.str() << "wrote " << o.out
            << "/{runs.csv, summary.csv, robustness_*.png, configs/}\n";
}

void run_noise(const NoiseOptions& o) {
  const std::string config_path =
      o.config_path.empty() ? app::default_scene_options().config_path : o.config_path;
  std::vector<std::string> worlds = o.worlds;
  if (worlds.empty()) worlds = {app::default_scene_options().world_path};
  NoiseOptions opts = o;
  opts.worlds = worlds;
  if (o.remedy != "none" && o.remedy != "confirm" && o.remedy != "train-noisy")
    throw InputError("--remedy: '" + o.remedy + "' is not one of none, confirm, train-noisy");
  const Scene base = load_scene({worlds.front(), config_path});
  for (const std::string& w : worlds) load_scene({w, config_path});  // bad worlds fail here
  for (const char* sub : {"", "/configs", "/runs", "/logs"})
    ensure_writable_dir(o.out + sub, "--out");
  const std::vector<Condition> conditions = plan_conditions(opts, base.config);
  // Training's config: the clean camera (and the confirmation, which is the agent's).
  Config train = base.config;
  train.kinect_rgb = KinectRgbConfig{};
  train.detection = DetectionConfig{};
  if (o.remedy == "confirm") train.detection.confirm_frames = 2;
  const std::string train_config = o.out + "/configs/train.yaml";
  write_file_atomic(train_config, "# sar experiment noise: training\n" + config_yaml(train));

  const long max_steps = o.max_steps > 0 ? o.max_steps : base.config.episode.eval_max_steps;
  const std::vector<std::string> arms = {"rl-1000", "random", "frontier"};
  std::vector<Job> jobs;
  for (const Condition& k : conditions)
    for (const std::string& arm_name : arms)
      for (const std::string& world : worlds)
        for (int s = o.first_seed; s < o.first_seed + o.seeds; ++s) {
          const experiment::Arm arm = experiment::arm_named(arm_name);
          Job j;
          j.condition = &k;
          j.arm = arm_name;
          j.world = world;
          j.seed = s;
          const std::string world_stem = std::filesystem::path(world).stem().string();
          const std::string stem =
              k.name + "_" + arm_name + "_" + world_stem + "_seed" + std::to_string(s);
          j.result = o.out + "/runs/" + stem + ".json";
          j.worker.label =
              k.name + " " + arm_name + " " + world_stem + " seed " + std::to_string(s);
          j.worker.log = o.out + "/logs/" + stem + ".log";
          j.worker.total = arm.train_steps + max_steps;
          j.worker.args = {"experiment",    "worker",
                           "--arm",         arm_name,
                           "--seed",        std::to_string(s),
                           "--sensors",     "geometric",
                           "--config",      o.remedy == "train-noisy" ? k.config : train_config,
                           "--eval-config", k.config,
                           "--max-steps",   std::to_string(max_steps),
                           "--eval-world",  world,
                           "--out",         j.result};
          if (arm.train_steps > 0)
            j.worker.args.insert(j.worker.args.end(), {"--train-world", world});
          jobs.push_back(std::move(j));
        }
  std::stable_sort(jobs.begin(), jobs.end(),
                   [](const Job& a, const Job& b) { return a.worker.total > b.worker.total; });
  std::vector<WorkerJob> workers;
  for (const Job& j : jobs) workers.push_back(j.worker);
  const int parallel =
      o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  run_workers(workers, parallel, "experiment noise");
  write_results(jobs, conditions, arms, opts, max_steps);
}

}  // namespace

void add_noise_command(CLI::App& experiment) {
  auto o = std::make_shared<NoiseOptions>();
  CLI::App* cmd = experiment.add_subcommand(
      "noise",
      "Sweep camera levels and detection faults over rl-1000, random and frontier: how victim "
      "discovery degrades when detection is imperfect");
  cmd->add_option("--config", o->config_path, "Config file (default: the paper's)");
  cmd->add_option("--world", o->worlds, "World to evaluate in (repeat; default: the paper's room)");
  cmd->add_option("--seeds", o->seeds, "Seeds per arm, world and condition")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--first-seed", o->first_seed, "First seed")
      ->check(CLI::Range(0, 1000000000))
      ->capture_default_str();
  cmd->add_option("--max-steps", o->max_steps, "Evaluation step limit (default: the config's)")
      ->check(CLI::Range(1L, 1000000L));
  cmd->add_option("--levels", o->levels, "Camera levels (kinect.rgb.level), comma-separated")
      ->capture_default_str();
  cmd->add_option("--misclassification", o->misclassification,
                  "Misclassification rates, comma-separated (\"\": none)")
      ->capture_default_str();
  cmd->add_option("--misses", o->misses, "Miss rates, comma-separated (\"\": none)")
      ->capture_default_str();
  cmd->add_option("--false-positives", o->false_positives,
                  "False positive rates per frame, comma-separated (\"\": none)")
      ->capture_default_str();
  cmd->add_option("--remedy", o->remedy,
                  "none; confirm (a pair counts after 2 consecutive frames); train-noisy (rl "
                  "trains under each condition, not the clean camera)")
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Worker processes (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->callback([o] { run_noise(*o); });
}

}  // namespace sar::cli
