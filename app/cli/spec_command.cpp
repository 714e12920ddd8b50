// sar experiment run SPEC --out DIR: an experiment as a file (docs/architecture.md §10,
// docs/experiments.md).
//
// The parent plans the spec's runs, keeps those whose result DIR/runs/<id>.json already holds
// (the id is the hash of the run's key: an edit of the spec changes exactly the ids of the runs
// it affects), and hands the others out through the sweep scheduler (sweep.h): child processes
// of sar itself (`sar experiment run-one SPEC --index I --id ID`, hidden), here and — under
// mpirun — on every other rank. Each outcome is stored atomically as it arrives; then runs.csv,
// summary.csv, summary_by_world.csv, timing.csv and the figures are written from every stored
// result in plan order, so that an interrupted, resumed or distributed sweep writes what an
// unbroken single-process one does (timing.csv aside).

#include <algorithm>
#include <chrono>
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
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/common.h"
#include "app/cli/json_output.h"
#include "app/cli/mpi_link.h"
#include "app/cli/sweep.h"
#include "app/report/line_plot.h"
#include "engine/config/config_hash.h"
#include "engine/core/atomic_file.h"
#include "engine/core/csv.h"
#include "engine/core/error.h"
#include "engine/core/unfinished_outputs.h"
#include "engine/experiment/agent_checkpoint.h"
#include "engine/experiment/experiment_spec.h"
#include "engine/experiment/paper_protocol.h"
#include "engine/experiment/run_statistics.h"
#include "engine/learning/checkpoint.h"
#include "engine/world/world_generator.h"
#include "engine/world/world_loader.h"

namespace sar::cli {
namespace {

namespace fs = std::filesystem;
using experiment::ExperimentSpec;
using experiment::PlannedRun;

struct RunSpecOptions {
  std::string spec;
  std::string out;
  int jobs = 0;
  double rank_timeout = 120;
};

struct RunOneOptions {
  std::string spec;
  std::size_t index = 0;
  std::string id;
  std::string agents;  ///< where trained agents are kept ("" : none)
};

/// An exclusive lock on a file (flock), held until released or destroyed.
class FileLock {
 public:
  explicit FileLock(const std::string& path) : path_(path) {}
  ~FileLock() { release(); }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  void acquire() {
    fd_ = ::open(path_.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0)
      throw RuntimeFailure("cannot lock " + path_ + ": " + std::strerror(errno));
  }
  void release() {
    if (fd_ < 0) return;
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
    fd_ = -1;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

/// The store of trained agents in dir: DIR/<training id>.ckpt (the learners) and .json (the
/// training's physics resets), written once by the first run that trains the agent while the
/// others that need it wait on DIR/<training id>.lock.
experiment::AgentStore agent_store(const std::string& dir, const PlannedRun& run,
                                   std::shared_ptr<FileLock> lock) {
  const std::string stem = dir + "/" + run.training_id();
  const Config config = run.train_config();
  const std::string learner = experiment::learner_of(run.arm->policy);
  auto state = [learner](experiment::Learners& l) {
    return experiment::AgentState{learner, l.network.get(), l.table.get(), nullptr,
                                  l.searcher.get()};
  };
  experiment::AgentStore store;
  store.load = [=](experiment::Learners& learners, int& resets) {
    lock->acquire();
    std::error_code ec;
    if (!fs::exists(stem + ".ckpt", ec) || !fs::exists(stem + ".json", ec)) return false;
    const learning::Checkpoint c = learning::load_checkpoint(stem + ".ckpt");
    experiment::AgentState st = state(learners);
    experiment::restore_checkpoint(c, stem + ".ckpt", config, st, true);
    resets = nlohmann::json::parse(read_text_file(stem + ".json", "stored agent"))
                 .at("training_physics_resets")
                 .get<int>();
    lock->release();
    return true;
  };
  store.save = [=](experiment::Learners& learners, int resets) {
    write_file_atomic(
        stem + ".json",
        nlohmann::json{{"training_physics_resets", resets}, {"key", run.training_key()}}.dump(1) +
            "\n");
    learning::save_checkpoint(stem + ".ckpt",
                              experiment::agent_checkpoint(config, state(learners)));
    lock->release();
  };
  return store;
}

experiment::SpecDefaults spec_defaults() {
  return {app::asset_dir() + "/config/paper.yaml", app::asset_dir() + "/worlds/sets"};
}

// ---------------------------------------------------------------------------------------------
// One run (the child process).

world::World load_world_ref(const experiment::WorldRef& w, const Config& config) {
  if (w.generated()) return world::generate_world(world::load_generator_params(w.set), w.seed);
  return world::load_world(w.file, config.robot.radius);
}

void run_one(const RunOneOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const ExperimentSpec spec = experiment::load_experiment_spec(o.spec, spec_defaults());
  const PlannedRun run = experiment::plan_run(spec, o.index);
  if (run.id() != o.id)
    throw InputError(o.spec + ": run " + std::to_string(o.index) + " is now " + run.id() +
                     ", not " + o.id + " (the spec changed while the sweep ran)");
  const SimOptions sim{spec.sensors, run.seed};
  const experiment::Arm arm{run.arm->name, run.arm->policy, run.arm->train_steps, false};
  // Training and evaluation share one world and its sensors (as sar experiment paper's runs
  // do) unless the arm trains elsewhere or the condition changes the config; then the evaluation
  // has sensors of its own, fresh.
  const bool shared = run.arm->train_worlds.empty() &&
                      canonical_text(run.train_config()) == canonical_text(run.eval_config());
  std::vector<std::unique_ptr<Scene>> scenes;
  std::vector<std::unique_ptr<SensorStack>> stacks;
  auto slot = [&](const experiment::WorldRef& w, const Config& config) {
    scenes.push_back(std::make_unique<Scene>(Scene{config, load_world_ref(w, config)}));
    stacks.push_back(std::make_unique<SensorStack>(*scenes.back(), sim));
    return experiment::WorldSensors{&scenes.back()->world, &stacks.back()->sensors()};
  };
  std::vector<experiment::WorldSensors> train, eval;
  eval.push_back(slot(*run.world, run.eval_config()));
  if (run.arm->train_steps > 0) {
    if (shared)
      train.push_back(eval.front());
    else if (run.arm->train_worlds.empty())
      train.push_back(slot(*run.world, run.train_config()));
    else
      for (const experiment::WorldRef& w : run.arm->train_worlds)
        train.push_back(slot(w, run.train_config()));
  }
  // An agent trained in worlds of its own is trained once and kept for the other runs.
  std::optional<experiment::AgentStore> store;
  std::error_code ec;
  if (!o.agents.empty() && !run.training_id().empty() && fs::is_directory(o.agents, ec))
    store = agent_store(o.agents, run,
                        std::make_shared<FileLock>(o.agents + "/" + run.training_id() + ".lock"));
  const std::vector<experiment::RunResult> results = experiment::run_arm_across(
      train, eval, run.train_config(), run.eval_config(), arm, run.seed, run.max_steps(),
      [](long done, long total) {
        std::printf("progress %ld %ld\n", done, total);
        std::fflush(stdout);
      },
      store ? &*store : nullptr);
  nlohmann::json j =
      run_result_json(results.front(), stacks.front()->sensors().name(), run.max_steps());
  j["run_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("result %s\n",
              j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  std::fflush(stdout);
}

// ---------------------------------------------------------------------------------------------
// Stored results.

/// DIR/runs/<id>.json: {id, key, label, status: ok|failed, error, result, timing}.
struct Stored {
  bool ok = false;
  std::string error;
  nlohmann::json result;  // ok only
  nlohmann::json timing;
};

std::optional<Stored> read_stored(const std::string& path, const PlannedRun& run) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // a file no sar wrote whole: the run is done again
  }
  if (!j.is_object() || j.value("key", std::string()) != run.key()) return std::nullopt;
  Stored s;
  s.ok = j.value("status", std::string()) == "ok";
  s.error = j.value("error", std::string());
  if (s.ok) s.result = j.at("result");
  s.timing = j.value("timing", nlohmann::json::object());
  return s;
}

// ---------------------------------------------------------------------------------------------
// Outputs.

struct Row {
  const PlannedRun* run;
  const Stored* stored;
};

/// Where a sweep's tables and figures go: DIR/NAME when every run succeeded, else
/// DIR/NAME.partial (noted once, as DIR/*.partial), so that the tables of a complete sweep are
/// never replaced by those of one with failed runs.
struct ResultFiles {
  std::string dir;
  bool complete = true;
  std::string operator()(const std::string& name) const {
    const std::string path = dir + "/" + name;
    if (complete) return path;
    note_unfinished(dir, dir + "/*.partial");
    return partial_path(path);
  }
};

std::string number_cell(const nlohmann::json& v) {
  return v.is_null() ? std::string() : fixed(v.get<double>(), 4);
}

/// The searcher's feature classifier in a stored result (none for the other policies, and in
/// results stored before it was recorded).
std::optional<experiment::ClassifierCounts> feature_counts(const nlohmann::json& j) {
  const auto it = j.find("feature_classifier");
  if (it == j.end() || it->is_null()) return std::nullopt;
  return classifier_counts_of(*it);
}

void write_runs_csv(const ResultFiles& out, const std::vector<Row>& rows,
                    const ExperimentSpec& spec) {
  std::ostringstream s;
  s << "id,arm,policy,world,condition,seed,train_steps,sensors,status,steps,max_steps,"
       "steps_to_explore,steps_to_all_pairs,coverage,pairs_found,valid_pairs,victims_confirmed,"
       "victim_reports,false_reports,precision,recall,bumped_steps,physics_resets,"
       "steps_to_all_victims,victims_found,victims,steps_after_last_victim,"
       "victims_missed_by_stopping,feature_precision,feature_recall,error\n";
  for (const Row& r : rows) {
    const PlannedRun& p = *r.run;
    s << p.id() << "," << csv_field(p.arm->name) << "," << p.arm->policy << ","
      << csv_field(p.world->name()) << "," << csv_field(p.condition->name) << "," << p.seed << ","
      << p.arm->train_steps << "," << spec.sensors << "," << (r.stored->ok ? "ok" : "failed")
      << ",";
    if (r.stored->ok) {
      const nlohmann::json& j = r.stored->result;
      const nlohmann::json& c = j.at("classifier");
      s << j.at("steps").get<long>() << "," << p.max_steps() << ","
        << steps_cell(j, "steps_to_explore") << "," << steps_cell(j, "steps_to_all_pairs") << ","
        << fixed(j.at("coverage").get<double>(), 4) << "," << j.at("pairs_found").get<int>() << ","
        << j.at("valid_pairs").get<int>() << ","
        << (c.is_null() ? std::string() : std::to_string(j.at("victims_confirmed").get<int>()))
        << "," << j.at("victim_reports").get<int>() << "," << j.at("false_reports").get<int>()
        << "," << (c.is_null() ? std::string() : number_cell(c.at("precision"))) << ","
        << (c.is_null() ? std::string() : number_cell(c.at("recall"))) << ","
        << j.at("bumped_steps").get<int>() << "," << j.at("physics_resets").get<int>() << ","
        << steps_cell(j, "steps_to_all_pairs") << "," << j.at("pairs_found").get<int>() << ","
        << j.at("valid_pairs").get<int>() << "," << j.value("steps_after_last_victim", 0L) << ","
        << j.value("victims_missed_by_stopping", 0) << ",";
      const std::optional<experiment::ClassifierCounts> f = feature_counts(j);
      s << (f ? fixed_or_blank(f->precision(), 4) : "") << ","
        << (f ? fixed_or_blank(f->recall(), 4) : "") << ",\n";
    } else {
      s << ",,,,,,,,,,,,,,,,,,,,," << csv_field(r.stored->error) << "\n";
    }
  }
  write_file_atomic(out("runs.csv"), s.str());
}

/// What the summaries measure over a group of runs.
struct Group {
  std::string arm, condition, world;
  std::vector<const Row*> rows;
};

/// The measures of a group: what summary.csv and the printed table say of it.
struct GroupStats {
  int ok = 0, failed = 0, resets = 0;
  experiment::Quartiles explore, pairs;  ///< steps to explore, to find all pairs
  double coverage_median = 0, found_median = 0, false_reports_mean = 0;  ///< ok > 0 only
  bool classifier = false;
  experiment::ClassifierCounts pooled;
  experiment::ClassifierCounts features;  ///< pooled over the runs with the feature classifier
  bool feature_classifier = false;
  int victims_found = 0, victims = 0, missed_by_stopping = 0;
  double after_last_median = 0;  ///< steps after the last victim, ok > 0 only
};

GroupStats stats_of(const Group& g) {
  GroupStats st;
  std::vector<long> explore, pairs;
  std::vector<double> coverage, found, after_last;
  double false_reports = 0;
  for (const Row* r : g.rows) {
    if (!r->stored->ok) {
      ++st.failed;
      continue;
    }
    ++st.ok;
    const nlohmann::json& j = r->stored->result;
    explore.push_back(j.at("steps_to_explore").get<long>());
    pairs.push_back(j.at("steps_to_all_pairs").get<long>());
    coverage.push_back(j.at("coverage").get<double>());
    found.push_back(j.at("pairs_found").get<double>() /
                    std::max(1, j.at("valid_pairs").get<int>()));
    false_reports += j.at("false_reports").get<int>();
    st.resets += j.at("physics_resets").get<int>();
    st.victims_found += j.at("pairs_found").get<int>();
    st.victims += j.at("valid_pairs").get<int>();
    st.missed_by_stopping += j.value("victims_missed_by_stopping", 0);
    after_last.push_back(static_cast<double>(j.value("steps_after_last_victim", 0L)));
    if (const std::optional<experiment::ClassifierCounts> f = feature_counts(j)) {
      st.feature_classifier = true;
      st.features += *f;
    }
    if (const nlohmann::json& c = j.at("classifier"); !c.is_null()) {
      st.classifier = true;
      st.pooled += classifier_counts_of(c);
    }
  }
  st.explore = experiment::steps_quartiles(explore);
  st.pairs = experiment::steps_quartiles(pairs);
  if (st.ok > 0) {
    st.coverage_median = experiment::quantile(coverage, 0.5);
    st.found_median = experiment::quantile(found, 0.5);
    st.false_reports_mean = false_reports / st.ok;
    st.after_last_median = experiment::quantile(after_last, 0.5);
  }
  return st;
}

std::string summary_line(const Group& g, bool by_world) {
  const GroupStats st = stats_of(g);
  const bool ok = st.ok > 0;
  std::ostringstream s;
  s << csv_field(g.arm) << "," << csv_field(g.condition) << ","
    << (by_world ? csv_field(g.world) + "," : "") << st.ok << "," << st.failed << ","
    << (ok ? fixed(st.explore.success_rate(), 4) : "") << ","
    << fixed_or_blank(st.explore.median, 1) << "," << (ok ? fixed(st.pairs.success_rate(), 4) : "")
    << "," << fixed_or_blank(st.pairs.median, 1) << "," << (ok ? fixed(st.coverage_median, 4) : "")
    << "," << (ok ? fixed(st.found_median, 4) : "") << ","
    << (ok ? fixed(st.false_reports_mean, 4) : "") << ","
    << (st.classifier ? fixed_or_blank(st.pooled.precision(), 4) : "") << ","
    << (st.classifier ? fixed_or_blank(st.pooled.recall(), 4) : "") << "," << st.resets << ","
    << st.victims_found << "," << st.victims << "," << (ok ? fixed(st.after_last_median, 1) : "")
    << "," << st.missed_by_stopping << ","
    << (st.feature_classifier ? fixed_or_blank(st.features.precision(), 4) : "") << ","
    << (st.feature_classifier ? fixed_or_blank(st.features.recall(), 4) : "") << "\n";
  return s.str();
}

std::vector<Group> groups(const std::vector<Row>& rows, const ExperimentSpec& spec, bool by_world) {
  std::vector<Group> out;
  for (const experiment::SpecArm& a : spec.arms)
    for (const experiment::SpecCondition& c : spec.conditions)
      for (std::size_t w = 0; w < (by_world ? spec.worlds.size() : 1); ++w) {
        Group g{a.name, c.name, by_world ? spec.worlds[w].name() : "", {}};
        for (const Row& r : rows)
          if (r.run->arm == &a && r.run->condition == &c &&
              (!by_world || r.run->world == &spec.worlds[w]))
            g.rows.push_back(&r);
        if (!g.rows.empty()) out.push_back(std::move(g));
      }
  return out;
}

void write_summaries(const ResultFiles& out, const std::vector<Row>& rows,
                     const ExperimentSpec& spec) {
  const std::string columns =
      "runs,failed,explore_success_rate,explore_median,all_pairs_success_rate,all_pairs_median,"
      "coverage_median,pairs_found_fraction_median,false_reports_mean,precision,recall,"
      "physics_resets,victims_found,victims,steps_after_last_victim_median,"
      "victims_missed_by_stopping,feature_precision,feature_recall\n";
  std::string summary = "arm,condition," + columns, by_world = "arm,condition,world," + columns;
  for (const Group& g : groups(rows, spec, false)) summary += summary_line(g, false);
  for (const Group& g : groups(rows, spec, true)) by_world += summary_line(g, true);
  write_file_atomic(out("summary.csv"), summary);
  write_file_atomic(out("summary_by_world.csv"), by_world);
}

void write_timing_csv(const ResultFiles& out, const std::vector<Row>& rows) {
  std::ostringstream s;
  s << "id,arm,world,condition,seed,status,rank,wall_s,child_s,run_s\n";
  for (const Row& r : rows) {
    const nlohmann::json& t = r.stored->timing;
    auto cell = [&](const char* key) {
      return t.contains(key) ? fixed(t.at(key).get<double>(), 3) : std::string();
    };
    s << r.run->id() << "," << csv_field(r.run->arm->name) << "," << csv_field(r.run->world->name())
      << "," << csv_field(r.run->condition->name) << "," << r.run->seed << ","
      << (r.stored->ok ? "ok" : "failed") << ","
      << (t.contains("rank") ? std::to_string(t.at("rank").get<int>()) : std::string()) << ","
      << cell("wall_s") << "," << cell("child_s") << "," << cell("run_s") << "\n";
  }
  write_file_atomic(out("timing.csv"), s.str());
}

void write_figures(const ResultFiles& out, const std::vector<Row>& rows,
                   const ExperimentSpec& spec) {
  for (const experiment::SpecCondition& c : spec.conditions) {
    std::vector<report::Series> exploration, victims;
    long length = 1;
    for (const Row& r : rows)
      if (r.run->condition == &c) length = std::max(length, r.run->max_steps());
    std::vector<double> x(static_cast<std::size_t>(length));
    for (std::size_t t = 0; t < x.size(); ++t) x[t] = static_cast<double>(t + 1);
    for (const experiment::SpecArm& a : spec.arms) {
      std::vector<std::vector<double>> cov, found;
      for (const Row& r : rows) {
        if (r.run->condition != &c || r.run->arm != &a || !r.stored->ok) continue;
        const nlohmann::json& j = r.stored->result;
        cov.push_back(j.at("coverage_curve").get<std::vector<double>>());
        const double valid = std::max(1, j.at("valid_pairs").get<int>());
        std::vector<double> f;
        for (const int n : j.at("pairs_curve").get<std::vector<int>>()) f.push_back(n / valid);
        found.push_back(std::move(f));
      }
      if (cov.empty()) continue;
      const experiment::QuartileCurves e = experiment::quartile_curves(cov, length);
      const experiment::QuartileCurves v = experiment::quartile_curves(found, length);
      exploration.push_back({a.name, x, e.median, e.q1, e.q3, std::nullopt});
      victims.push_back({a.name, x, v.median, v.q1, v.q3, std::nullopt});
    }
    if (exploration.empty()) continue;
    const std::string what = spec.name + ", " + c.name + " (" + spec.sensors + " sensors, " +
                             std::to_string(spec.worlds.size()) + " worlds x " +
                             std::to_string(spec.seeds.size()) + " seeds)";
    report::PlotSpec plot;
    plot.x_label = "time-steps";
    plot.y_min = 0.0;
    plot.y_max = 1.0;
    for (const std::string& figure : spec.figures) {
      const bool ex = figure == "exploration";
      plot.title = (ex ? "Exploration: " : "Victims found: ") + what;
      plot.y_label = ex ? "coverage of the free space" : "fraction of the valid pairs found";
      report::write_line_plot_png(out(figure + "_" + c.name + ".png"), plot,
                                  ex ? exploration : victims);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The sweep (rank 0).

void run_spec(const RunSpecOptions& o, int ranks) {
  const ExperimentSpec spec = experiment::load_experiment_spec(o.spec, spec_defaults());
  const std::vector<PlannedRun> plan = experiment::plan_runs(spec);
  // A missing GL or rate table fails here, once, not in every run.
  {
    const Config& config = plan.front().eval_config();
    if (spec.sensors == "rendered") {
      const Scene probe{config, load_world_ref(*plan.front().world, config)};
      SensorStack stack(probe, {spec.sensors, 1});
    }
    const experiment::PlannedGroup* last = nullptr;
    for (const PlannedRun& r : plan)
      if (r.group.get() != last) {
        last = r.group.get();
        app::detection_rates_for(r.eval_config());
      }
  }
  for (const char* sub : {"", "/runs", "/logs", "/agents"})
    ensure_writable_dir(o.out + sub, "--out");
  const std::string spec_text = read_text_file(o.spec, "experiment spec");

  // By id: runs of one key (two arms or conditions that differ in name only) are one run.
  std::unordered_map<std::string, std::optional<Stored>> stored;
  std::vector<SweepTask> tasks;
  std::unordered_map<std::string, std::size_t> by_id;
  std::size_t reused = 0, shared = 0;
  const std::string spec_path = fs::absolute(o.spec).string();
  // The results already there, listed once (a large plan would otherwise try to open a file
  // for each of its runs).
  std::unordered_set<std::string> present;
  {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(o.out + "/runs", ec))
      if (e.path().extension() == ".json") present.insert(e.path().stem().string());
  }
  by_id.reserve(plan.size());
  stored.reserve(plan.size());
  for (const PlannedRun& r : plan) {
    const std::string id = r.id();
    if (!by_id.emplace(id, r.index).second) {
      ++shared;
      continue;
    }
    std::optional<Stored>& s = stored[id];
    if (present.count(id)) s = read_stored(o.out + "/runs/" + id + ".json", r);
    if (s && s->ok) {
      ++reused;
      continue;
    }
    s.reset();  // a failed run is tried again
    tasks.push_back({r.id(),
                     r.label(),
                     r.cost(),
                     {"experiment", "run-one", spec_path, "--index", std::to_string(r.index),
                      "--id", r.id(), "--agents", fs::absolute(o.out + "/agents").string()}});
  }
  const int slots = o.jobs > 0 ? o.jobs
                    : mpi::launched()
                        ? 1
                        : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::string same =
      shared > 0 ? std::to_string(shared) + " the same as another (one key); " : "";
  std::fprintf(stderr,
               "sar experiment run %s: %zu runs (%zu arms x %zu worlds x %zu conditions x %zu "
               "seeds); %s%zu already in %s/runs, %zu to run on %d rank%s (%d at once on rank "
               "0)\n",
               spec.name.c_str(), plan.size(), spec.arms.size(), spec.worlds.size(),
               spec.conditions.size(), spec.seeds.size(), same.c_str(), reused, o.out.c_str(),
               tasks.size(), ranks, ranks == 1 ? "" : "s", slots);

  SweepOptions options;
  options.local_slots = slots;
  options.rank_timeout_s = o.rank_timeout;
  options.title = "experiment " + spec.name;
  run_sweep(tasks, ranks, options, [&](const SweepTask& t, const SweepOutcome& outcome) {
    const PlannedRun& r = plan[by_id.at(t.id)];
    Stored s;
    s.ok = outcome.ok;
    s.error = outcome.error;
    s.timing = {{"rank", outcome.rank}, {"wall_s", outcome.wall_s}, {"child_s", outcome.child_s}};
    nlohmann::json file = {{"id", t.id},
                           {"key", r.key()},
                           {"label", t.label},
                           {"status", s.ok ? "ok" : "failed"},
                           {"error", s.error}};
    if (s.ok) {
      try {
        s.result = nlohmann::json::parse(outcome.result);
        s.timing["run_s"] = s.result.value("run_s", 0.0);
        s.result.erase("run_s");
      } catch (const nlohmann::json::exception& e) {
        s.ok = false;
        s.error = std::string("unreadable result: ") + e.what();
        file["status"] = "failed";
        file["error"] = s.error;
      }
    }
    file["result"] = s.ok ? s.result : nlohmann::json(nullptr);
    file["timing"] = s.timing;
    write_file_atomic(o.out + "/logs/" + t.id + ".log", outcome.log);
    write_file_atomic(o.out + "/runs/" + t.id + ".json",
                      file.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    stored[r.id()] = std::move(s);
  });

  std::vector<Row> rows;
  std::size_t failed = 0;
  for (const PlannedRun& r : plan) {
    const std::optional<Stored>& s = stored[r.id()];
    if (!s) continue;
    rows.push_back({&r, &*s});
    if (!s->ok) ++failed;
  }
  // The spec goes with the tables it made.
  const ResultFiles out{o.out, failed == 0};
  write_file_atomic(out("spec.yaml"), spec_text);
  write_runs_csv(out, rows, spec);
  write_summaries(out, rows, spec);
  write_timing_csv(out, rows);
  write_figures(out, rows, spec);

  // The table: one line per arm and condition.
  std::printf("sar experiment run %s: %zu runs, %s sensors\n", spec.name.c_str(), plan.size(),
              spec.sensors.c_str());
  std::printf("%-16s %-14s %5s  %-18s  %-18s  %8s  %6s\n", "arm", "condition", "runs",
              "explored: rate med", "all pairs: rate med", "coverage", "false");
  for (const Group& g : groups(rows, spec, false)) {
    const GroupStats st = stats_of(g);
    auto text = [&](const experiment::Quartiles& q) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%3.0f%% %s", 100 * q.success_rate(),
                    q.median ? fixed(*q.median, 0).c_str() : "never");
      return std::string(buf);
    };
    std::printf("%-16s %-14s %5d  %-18s  %-18s  %8s  %6s\n", g.arm.c_str(), g.condition.c_str(),
                st.ok, text(st.explore).c_str(), text(st.pairs).c_str(),
                st.ok ? fixed(st.coverage_median, 3).c_str() : "",
                st.ok ? fixed(st.false_reports_mean, 2).c_str() : "");
  }
  std::fflush(stdout);
  if (failed > 0)
    throw RuntimeFailure(std::to_string(failed) + " of " + std::to_string(plan.size()) +
                         " runs failed (runs.csv.partial: status and error; logs in " + o.out +
                         "/logs); run the same command again to retry them");
  std::printf(
      "wrote %s/{spec.yaml, runs.csv, summary.csv, summary_by_world.csv, timing.csv, "
      "figures}\n",
      one_line(o.out).c_str());
  std::fflush(stdout);
}

void run_spec_command(const RunSpecOptions& o) {
  const mpi::Session session;
  if (session.rank() != 0) return serve_sweep();
  // However rank 0 ends (a bad spec, a failed run), the other ranks are told to stop first.
  struct Stop {
    int ranks;
    ~Stop() { stop_sweep_ranks(ranks); }
  } stop{session.size()};
  run_spec(o, session.size());
}

}  // namespace

void add_spec_commands(CLI::App& experiment) {
  auto o = std::make_shared<RunSpecOptions>();
  CLI::App* run = experiment.add_subcommand(
      "run", "Run an experiment spec (YAML): resumable; distributed under mpirun");
  run->add_option("spec", o->spec, "The spec file (assets/experiments/*.yaml)")->required();
  run->add_option("--out", o->out, "Output directory (results already there are kept)")->required();
  run->add_option("--jobs", o->jobs,
                  "Runs at once on this machine (default: the number of cores; under mpirun, "
                  "1 per rank)")
      ->check(CLI::Range(1, 1024));
  run->add_option("--rank-timeout", o->rank_timeout,
                  "Under mpirun: a rank silent this many seconds while running is taken for dead "
                  "and its run goes to another")
      ->check(CLI::Range(1.0, 86400.0))
      ->capture_default_str();
  run->callback([o] { run_spec_command(*o); });

  auto one = std::make_shared<RunOneOptions>();
  CLI::App* run_one_cmd =
      experiment.add_subcommand("run-one", "One run of a spec (used by sar experiment run)");
  run_one_cmd->group("");  // internal: not listed in --help
  run_one_cmd->add_option("spec", one->spec, "The spec file")->required();
  run_one_cmd->add_option("--index", one->index, "The run's place in the plan")->required();
  run_one_cmd->add_option("--id", one->id, "The run's id (its key's hash)")->required();
  run_one_cmd->add_option("--agents", one->agents, "Where trained agents are kept");
  run_one_cmd->callback([one] { run_one(*one); });
}

}  // namespace sar::cli
