// sar experiment generalise: does a learned agent explore worlds it was not trained in?
// (docs/results.md "Beyond the paper's room").
//
// For each world set (a set file: generator parameters, training seeds, held-out test seeds) the
// parent generates the set's worlds, then runs one worker per (set, arm, seed): rl-paper trains in
// the paper's room, rl-mix in the set's training worlds (episodes cycling through them); every arm
// is then evaluated in each held-out world of the set and in the two shipped worlds (paper_room,
// two_rooms). It writes runs.csv, summary.csv and one figure per set.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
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
#include "engine/core/atomic_file.h"
#include "engine/core/csv.h"
#include "engine/core/error.h"
#include "engine/experiment/paper_protocol.h"
#include "engine/experiment/run_statistics.h"
#include "engine/world/world_generator.h"
#include "engine/world/world_loader.h"

namespace sar::cli {
namespace {

namespace fs = std::filesystem;

struct GeneraliseOptions {
  std::vector<std::string> sets;
  std::string config_path;
  int seeds = 5;
  int first_seed = 1;
  long train_steps = 3000;
  int jobs = 0;
  long max_steps = 0;  // 0: the set's
  long budget = 0;     // 0: the set's
  int worlds = 0;      // held-out worlds per set, 0: all
  std::string out;
};

/// One world set as the experiment uses it.
struct SetPlan {
  world::WorldSet set;
  std::vector<std::string> train;  // world files
  std::vector<std::string> eval;   // held-out worlds, then the shipped ones
  std::vector<std::string> kinds;  // per eval world: "held-out" or "shipped"
  long max_steps = 0;
  long budget = 0;
};

struct Job {
  const SetPlan* plan = nullptr;
  experiment::Arm arm;
  int seed = 0;
  std::string result;
  WorkerJob worker;
};

/// The median of values, NaN for none (GCC 12 misreads an optional here: -Wmaybe-uninitialized).
double median_or_nan(const std::vector<double>& values) {
  return values.empty() ? std::nan("") : experiment::quantile(values, 0.5);
}

/// Coverage after `budget` steps (a run that ended earlier holds its last value).
double coverage_at(const std::vector<double>& curve, long budget) {
  if (curve.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(std::min<long>(budget, static_cast<long>(curve.size())));
  return curve[i - 1];
}

/// One evaluation, as read back from a worker.
struct Row {
  const Job* job;
  std::string world, kind;
  nlohmann::json j;
  double at_budget = 0.0;
};

/// The evaluation step limit of a set: the paper's 1000 steps for its 10 x 10 m room, growing
/// with the side of the world (medium 20 x 20 m: 2000, large 40 x 40 m: 4000).
long default_max_steps(const world::GeneratorParams& p) {
  return std::max(1000L, std::lround(1000.0 * std::sqrt(p.width * p.height / 100.0)));
}

SetPlan plan_set(const std::string& path, const GeneraliseOptions& o, const Config& config) {
  SetPlan p;
  p.set = world::load_world_set(app::world_set_path(path));
  if (p.set.train_seeds.empty() || p.set.test_seeds.empty())
    throw InputError("--set " + path +
                     ": the set needs train_seeds and test_seeds (rl-mix trains " +
                     "in the one, every arm is evaluated in the other)");
  const std::string dir = o.out + "/worlds";
  auto generate = [&](std::uint64_t seed) {
    const std::string file = dir + "/" + p.set.name + "_" + std::to_string(seed) + ".yaml";
    write_file_atomic(file, world::generate_world_yaml(p.set.params, seed));
    world::load_world(file, config.robot.radius);  // the loader accepts it, with this robot
    return file;
  };
  for (const std::uint64_t s : p.set.train_seeds) p.train.push_back(generate(s));
  if (o.worlds > 0 && static_cast<std::size_t>(o.worlds) < p.set.test_seeds.size())
    p.set.test_seeds.resize(static_cast<std::size_t>(o.worlds));
  for (const std::uint64_t s : p.set.test_seeds) {
    p.eval.push_back(generate(s));
    p.kinds.push_back("held-out");
  }
  for (const char* shipped : {"paper_room", "two_rooms"}) {
    p.eval.push_back(app::asset_dir() + "/worlds/" + shipped + ".yaml");
    p.kinds.push_back("shipped");
  }
  p.max_steps = o.max_steps > 0 ? o.max_steps : default_max_steps(p.set.params);
  p.budget = std::min(p.max_steps, o.budget > 0 ? o.budget : std::max(1L, p.max_steps / 4));
  return p;
}

void write_results(const std::vector<Job>& jobs, const std::vector<SetPlan>& plans,
                   const std::vector<experiment::Arm>& arms, const GeneraliseOptions& o) {
  std::vector<Row> rows;
  for (const Job& job : jobs) {
    const nlohmann::json j = read_run_result(job.result);
    const nlohmann::json& results = j.at("results");
    for (std::size_t i = 0; i < results.size(); ++i) {
      Row r{&job, results[i].at("world").get<std::string>(), job.plan->kinds.at(i), results[i]};
      r.at_budget =
          coverage_at(r.j.at("coverage_curve").get<std::vector<double>>(), job.plan->budget);
      rows.push_back(std::move(r));
    }
  }
  // Frontier's result on the same set, world and seed: what the others are measured against.
  std::map<std::tuple<const SetPlan*, std::string, int>, const Row*> frontier;
  for (const Row& r : rows)
    if (r.job->arm.name == "frontier") frontier[{r.job->plan, r.world, r.job->seed}] = &r;

  std::ostringstream runs;
  runs << "set,arm,seed,world,kind,train_steps,steps,steps_to_explore,frontier_steps_to_explore,"
          "steps_to_all_pairs,coverage,budget,coverage_at_budget,frontier_coverage_at_budget,"
          "coverage_fraction_of_frontier,pairs_found,valid_pairs,bumped_steps,physics_resets\n";
  for (const Row& r : rows) {
    const auto f = frontier.find({r.job->plan, r.world, r.job->seed});
    const Row* fr = f == frontier.end() ? nullptr : f->second;
    runs << csv_field(r.job->plan->set.name) << "," << r.job->arm.name << "," << r.job->seed << ","
         << csv_field(r.world) << "," << r.kind << "," << r.job->arm.train_steps << ","
         << r.j.at("steps").get<long>() << "," << steps_cell(r.j, "steps_to_explore") << ","
         << (fr ? steps_cell(fr->j, "steps_to_explore") : std::string()) << ","
         << steps_cell(r.j, "steps_to_all_pairs") << ","
         << fixed(r.j.at("coverage").get<double>(), 4) << "," << r.job->plan->budget << ","
         << fixed(r.at_budget, 4) << "," << (fr ? fixed(fr->at_budget, 4) : std::string()) << ","
         << (fr && fr->at_budget > 0 ? fixed(r.at_budget / fr->at_budget, 4) : std::string()) << ","
         << r.j.at("pairs_found").get<int>() << "," << r.j.at("valid_pairs").get<int>() << ","
         << r.j.at("bumped_steps").get<int>() << "," << r.j.at("physics_resets").get<int>() << "\n";
  }
  write_file_atomic(o.out + "/runs.csv", runs.str());

  std::ostringstream summary, table;
  summary << "set,kind,arm,runs,explore_rate,explore_median,explore_within_2x_frontier_rate,"
             "steps_ratio_to_frontier_median,all_pairs_rate,all_pairs_median,"
             "coverage_fraction_of_frontier_median,coverage_median\n";
  char line[512];
  for (const SetPlan& plan : plans) {
    table << "\n"
          << plan.set.name << " (" << plan.set.test_seeds.size() << " held-out worlds, "
          << plan.train.size() << " training worlds, evaluation up to " << plan.max_steps
          << " steps, coverage fraction at step " << plan.budget << "):\n";
    std::snprintf(line, sizeof line, "  %-9s %-10s %4s  %-20s  %-14s  %-18s  %s\n", "worlds", "arm",
                  "runs", "explored: rate  med", "<=2x frontier", "all pairs: rate med",
                  "cov/frontier");
    table << line;
    std::vector<report::Series> curves;
    for (const char* kind : {"held-out", "shipped"}) {
      for (const experiment::Arm& arm : arms) {
        std::vector<long> explore, pairs;
        std::vector<double> ratios, fractions, covs;
        std::vector<std::vector<double>> cov_curves;
        int within = 0, n = 0;
        for (const Row& r : rows) {
          if (r.job->plan != &plan || r.kind != kind || r.job->arm.name != arm.name) continue;
          ++n;
          const long e = r.j.at("steps_to_explore").get<long>();
          explore.push_back(e);
          pairs.push_back(r.j.at("steps_to_all_pairs").get<long>());
          covs.push_back(r.j.at("coverage").get<double>());
          if (std::string(kind) == "held-out")
            cov_curves.push_back(r.j.at("coverage_curve").get<std::vector<double>>());
          const auto f = frontier.find({&plan, r.world, r.job->seed});
          if (f == frontier.end()) continue;
          const long fe = f->second->j.at("steps_to_explore").get<long>();
          if (e > 0 && fe > 0) {
            ratios.push_back(static_cast<double>(e) / static_cast<double>(fe));
            if (e <= 2 * fe) ++within;
          }
          if (f->second->at_budget > 0) fractions.push_back(r.at_budget / f->second->at_budget);
        }
        if (n == 0) continue;
        const experiment::Quartiles ex = experiment::steps_quartiles(explore);
        const experiment::Quartiles vi = experiment::steps_quartiles(pairs);
        const double within_rate = static_cast<double>(within) / n;
        const double ratio = median_or_nan(ratios), fraction = median_or_nan(fractions);
        summary << csv_field(plan.set.name) << "," << kind << "," << arm.name << "," << n << ","
                << fixed(ex.success_rate()) << "," << fixed_or_blank(ex.median, 1) << ","
                << fixed(within_rate) << "," << fixed_or_blank(ratio) << ","
                << fixed(vi.success_rate()) << "," << fixed_or_blank(vi.median, 1) << ","
                << fixed_or_blank(fraction) << "," << fixed(experiment::quantile(covs, 0.5))
                << "\n";
        auto pct = [](double v) { return std::to_string(static_cast<int>(std::lround(100 * v))); };
        const std::string ex_text =
            pct(ex.success_rate()) + "%  " + (ex.median ? fixed(*ex.median, 0) : "never");
        const std::string vi_text =
            pct(vi.success_rate()) + "%  " + (vi.median ? fixed(*vi.median, 0) : "never");
        std::snprintf(line, sizeof line, "  %-9s %-10s %4d  %-20s  %-14s  %-18s  %s\n", kind,
                      arm.name.c_str(), n, ex_text.c_str(), (pct(within_rate) + "%").c_str(),
                      vi_text.c_str(), std::isnan(fraction) ? "-" : fixed(fraction, 2).c_str());
        table << line;
        if (!cov_curves.empty()) {
          const experiment::QuartileCurves c =
              experiment::quartile_curves(cov_curves, plan.max_steps);
          std::vector<double> x(static_cast<std::size_t>(plan.max_steps));
          for (std::size_t t = 0; t < x.size(); ++t) x[t] = static_cast<double>(t + 1);
          curves.push_back({arm.name, x, c.median, c.q1, c.q3, std::nullopt});
        }
      }
    }
    report::PlotSpec spec;
    spec.title = "Exploration of held-out " + plan.set.name + " worlds (" +
                 std::to_string(plan.set.test_seeds.size()) + " worlds x " +
                 std::to_string(o.seeds) + " seeds): median and quartiles";
    spec.x_label = "time-steps";
    spec.y_label = "coverage of the free space";
    spec.y_min = 0.0;
    spec.y_max = 1.0;
    report::write_line_plot_png(o.out + "/exploration_" + plan.set.name + ".png", spec, curves);
  }
  write_file_atomic(o.out + "/summary.csv", summary.str());
  std::cout << "sar experiment generalise: " << o.seeds << " seeds (" << o.first_seed << ".."
            << o.first_seed + o.seeds - 1 << "), geometric sensors, rl arms trained "
            << o.train_steps << " steps (rl-paper in paper_room, rl-mix in the set's training "
            << "worlds)\n"
            << "explored = coverage >= the config's coverage_complete; <=2x frontier = explored "
               "within twice frontier's steps on the same world and seed:\n"
            << table.str() << "wrote " << o.out
            << "/{runs.csv, summary.csv, exploration_*.png, worlds/}\n";
}

void run_generalise(const GeneraliseOptions& o) {
  const std::string config_path =
      o.config_path.empty() ? app::default_scene_options().config_path : o.config_path;
  const Scene base = load_scene({app::default_scene_options().world_path, config_path});
  for (const char* sub : {"", "/worlds", "/runs", "/logs"})
    ensure_writable_dir(o.out + sub, "--out");
  std::vector<SetPlan> plans;
  plans.reserve(o.sets.size());
  for (const std::string& s : o.sets) plans.push_back(plan_set(s, o, base.config));
  for (std::size_t i = 0; i < plans.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (plans[i].set.name == plans[k].set.name)
        throw InputError("--set: two sets are called '" + plans[i].set.name + "'");
  const std::vector<experiment::Arm> arms = experiment::generalisation_arms(o.train_steps);
  const std::string paper_room = app::default_scene_options().world_path;
  std::vector<Job> jobs;
  for (const SetPlan& plan : plans)
    for (const experiment::Arm& arm : arms)
      for (int s = o.first_seed; s < o.first_seed + o.seeds; ++s) {
        Job j;
        j.plan = &plan;
        j.arm = arm;
        j.seed = s;
        const std::string stem = plan.set.name + "_" + arm.name + "_seed" + std::to_string(s);
        j.result = o.out + "/runs/" + stem + ".json";
        j.worker.label = plan.set.name + " " + arm.name + " seed " + std::to_string(s);
        j.worker.log = o.out + "/logs/" + stem + ".log";
        j.worker.total = arm.train_steps + plan.max_steps * static_cast<long>(plan.eval.size());
        std::vector<std::string>& a = j.worker.args;
        a = {"experiment",    "worker",
             "--arm",         arm.name,
             "--seed",        std::to_string(s),
             "--sensors",     "geometric",
             "--config",      config_path,
             "--max-steps",   std::to_string(plan.max_steps),
             "--train-steps", std::to_string(arm.train_steps),
             "--out",         j.result};
        if (arm.name == "rl-paper") a.insert(a.end(), {"--train-world", paper_room});
        if (arm.name == "rl-mix")
          for (const std::string& w : plan.train) a.insert(a.end(), {"--train-world", w});
        for (const std::string& w : plan.eval) a.insert(a.end(), {"--eval-world", w});
        jobs.push_back(std::move(j));
      }
  // Longest first, so that the last ones to finish are short.
  std::stable_sort(jobs.begin(), jobs.end(),
                   [](const Job& a, const Job& b) { return a.worker.total > b.worker.total; });
  std::vector<WorkerJob> workers;
  for (const Job& j : jobs) workers.push_back(j.worker);
  const int parallel =
      o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  run_workers(workers, parallel, "experiment generalise");
  write_results(jobs, plans, arms, o);
}

}  // namespace

void add_generalise_command(CLI::App& experiment) {
  auto o = std::make_shared<GeneraliseOptions>();
  CLI::App* cmd = experiment.add_subcommand(
      "generalise",
      "Train in the paper's room or a mix of generated worlds, evaluate in held-out worlds");
  cmd->add_option("--set", o->sets,
                  "World set: small, medium, large (assets/worlds/sets/) or a set file; repeat "
                  "for several")
      ->required();
  cmd->add_option("--config", o->config_path, "Config file (default: the paper's)");
  cmd->add_option("--seeds", o->seeds, "Agent seeds per arm")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--first-seed", o->first_seed, "First seed")
      ->check(CLI::Range(0, 1000000000))
      ->capture_default_str();
  cmd->add_option("--train-steps", o->train_steps, "Training steps of the rl arms")
      ->check(CLI::Range(1L, 100000000L))
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Worker processes (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--max-steps", o->max_steps, "Evaluation step limit (default: the set's)")
      ->check(CLI::Range(1L, 1000000L));
  cmd->add_option("--budget", o->budget,
                  "Step at which coverage is compared with frontier's (default: the set's)")
      ->check(CLI::Range(1L, 1000000L));
  cmd->add_option("--worlds", o->worlds,
                  "Held-out worlds per set: the first N of its test seeds (default: all)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->callback([o] { run_generalise(*o); });
}

}  // namespace sar::cli
