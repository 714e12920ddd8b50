// sar experiment paper: the paper's evaluation (§IV) with the frontier comparison it lacked,
// over many seeds, in parallel worker processes (docs/architecture.md §10).
//
// The parent plans one run per (arm, seed), starts up to --jobs copies of itself as
// `sar experiment run ...` (a hidden subcommand), shows one progress display from the lines the
// workers print, and then writes runs.csv, summary.csv, the figures and a costmap per arm.
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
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
#include "app/cli/progress.h"
#include "app/report/costmap_image.h"
#include "app/report/line_plot.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/experiment/paper_protocol.h"
#include "engine/experiment/run_statistics.h"
#include "image/png_io.h"

extern char** environ;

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
};

// ---------------------------------------------------------------------------------------------
// The worker: one run, its result as JSON, progress lines on stdout.

void run_one(const RunOptions& o) {
  const Scene scene = load_scene(o.scene);
  ensure_writable_file(o.out, "--out");
  if (!o.costmap.empty()) ensure_writable_file(o.costmap, "--costmap");
  const experiment::Arm arm = experiment::arm_named(o.arm);
  SensorStack stack(scene, o.sim);
  const long max_steps = o.max_steps > 0 ? o.max_steps : scene.config.episode.eval_max_steps;
  const experiment::RunResult r =
      experiment::run_arm(scene.world, scene.config, stack.sensors(), arm, o.sim.seed, max_steps,
                          [](long done, long total) {
                            std::printf("progress %ld %ld\n", done, total);
                            std::fflush(stdout);
                          });
  nlohmann::json trail = nlohmann::json::array();
  for (const Pose2& p : r.trail) trail.push_back({p.x, p.y, p.yaw});
  nlohmann::json j = {{"arm", r.arm},
                      {"seed", r.seed},
                      {"sensors", stack.sensors().name()},
                      {"train_steps", r.train_steps},
                      {"steps", r.steps},
                      {"max_steps", max_steps},
                      {"steps_to_explore", r.steps_to_explore},
                      {"steps_to_all_pairs", r.steps_to_all_pairs},
                      {"coverage", r.coverage},
                      {"valid_pairs", r.valid_pairs},
                      {"bumped_steps", r.bumped_steps},
                      {"physics_resets", r.physics_resets},
                      {"learning_during_eval", r.learning_during_eval},
                      {"coverage_curve", r.coverage_curve},
                      {"pairs_curve", r.pairs_curve},
                      {"trail", trail}};
  add_victims_json(j, r.victims, r.classifier);
  if (!o.costmap.empty()) image::write_png(o.costmap, report::costmap_image(r.costmap, r.trail, 2));
  write_file_atomic(o.out, j.dump() + "\n");
}

// ---------------------------------------------------------------------------------------------
// The parent: planning, worker processes, one progress display.

struct Job {
  experiment::Arm arm;
  int seed = 0;
  std::string result;   // the worker's JSON
  std::string costmap;  // its costmap PNG
  std::string log;      // its stderr
  long done = 0, total = 0;
  pid_t pid = -1;
  int pipe = -1;
  std::string buffer;
  bool finished = false;
};

std::string self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw RuntimeFailure("cannot find the sar executable (/proc/self/exe): " + ec.message());
  return p.string();
}

std::string last_line_of(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

void start(Job& job, const PaperOptions& o, const std::string& exe, long max_steps) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw RuntimeFailure(std::string("pipe: ") + std::strerror(errno));
  std::vector<std::string> args = {exe,
                                   "experiment",
                                   "run",
                                   "--arm",
                                   job.arm.name,
                                   "--seed",
                                   std::to_string(job.seed),
                                   "--sensors",
                                   o.sensors,
                                   "--world",
                                   o.scene.world_path,
                                   "--config",
                                   o.scene.config_path,
                                   "--max-steps",
                                   std::to_string(max_steps),
                                   "--out",
                                   job.result,
                                   "--costmap",
                                   job.costmap};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, job.log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int rc = posix_spawn(&job.pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    throw RuntimeFailure("cannot start a worker: " + std::string(std::strerror(rc)));
  }
  job.pipe = fds[0];
}

/// Reads what a worker printed; returns false at end of file.
bool drain(Job& job) {
  char buf[4096];
  const ssize_t n = read(job.pipe, buf, sizeof buf);
  if (n <= 0) return false;
  job.buffer.append(buf, static_cast<std::size_t>(n));
  std::size_t nl;
  while ((nl = job.buffer.find('\n')) != std::string::npos) {
    long done = 0, total = 0;
    if (std::sscanf(job.buffer.c_str(), "progress %ld %ld", &done, &total) == 2) {
      job.done = done;
      job.total = total;
    }
    job.buffer.erase(0, nl + 1);
  }
  return true;
}

void run_jobs(std::vector<Job>& jobs, const PaperOptions& o, int parallel, long max_steps) {
  const std::string exe = self_executable();
  long planned = 0;
  for (Job& j : jobs) {
    j.total = j.arm.train_steps + max_steps;
    planned += j.total;
  }
  Progress progress("experiment paper", planned);
  std::size_t next = 0;
  int running = 0, finished = 0;
  std::string failure;
  while (finished < static_cast<int>(jobs.size())) {
    while (failure.empty() && running < parallel && next < jobs.size()) {
      start(jobs[next++], o, exe, max_steps);
      ++running;
    }
    if (running == 0) break;
    std::vector<pollfd> fds;
    std::vector<Job*> owners;
    for (Job& j : jobs)
      if (j.pipe >= 0) {
        fds.push_back({j.pipe, POLLIN, 0});
        owners.push_back(&j);
      }
    if (poll(fds.data(), fds.size(), 500) < 0 && errno != EINTR)
      throw RuntimeFailure(std::string("poll: ") + std::strerror(errno));
    for (std::size_t i = 0; i < fds.size(); ++i) {
      Job& j = *owners[i];
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      if (drain(j)) continue;
      close(j.pipe);
      j.pipe = -1;
      int status = 0;
      waitpid(j.pid, &status, 0);
      --running;
      ++finished;
      j.finished = true;
      j.done = j.total;
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        const std::string why = last_line_of(j.log);
        if (failure.empty())
          failure = "run " + j.arm.name + " seed " + std::to_string(j.seed) + " failed" +
                    (why.empty() ? "" : ": " + why) + " (log: " + j.log + ")";
      }
    }
    long done = 0;
    for (const Job& j : jobs) done += j.done;
    progress.update(done, "runs " + std::to_string(finished) + "/" + std::to_string(jobs.size()));
  }
  progress.finish("runs " + std::to_string(finished) + "/" + std::to_string(jobs.size()));
  if (!failure.empty()) throw RuntimeFailure(failure);
}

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
    std::ifstream in(job.result);
    nlohmann::json j;
    try {
      in >> j;
    } catch (const nlohmann::json::exception& e) {
      throw RuntimeFailure(job.result + ": unreadable run result: " + e.what());
    }
    auto steps = [&](const char* key) {
      const long v = j.at(key).get<long>();
      return v >= 0 ? std::to_string(v) : std::string();
    };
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
        pooled.true_positives += c.at("true_positives").get<int>();
        pooled.false_positives += c.at("false_positives").get<int>();
        pooled.false_negatives += c.at("false_negatives").get<int>();
        pooled.true_negatives += c.at("true_negatives").get<int>();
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
      j.log = o.out + "/logs/" + stem + ".log";
      jobs.push_back(std::move(j));
    }
  run_jobs(jobs, o, parallel, max_steps);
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

  auto r = std::make_shared<RunOptions>();
  CLI::App* run =
      cmd->add_subcommand("run", "One run of an experiment (used by its worker processes)");
  run->group("");  // internal: not listed in --help
  add_scene_options(*run, r->scene);
  add_sim_options(*run, r->sim);
  run->add_option("--arm", r->arm, "Arm")->required();
  run->add_option("--max-steps", r->max_steps, "Evaluation step limit")
      ->check(CLI::Range(1L, 1000000L));
  run->add_option("--out", r->out, "Result JSON")->required();
  run->add_option("--costmap", r->costmap, "Final costmap PNG");
  run->callback([r] { run_one(*r); });
}

}  // namespace sar::cli
