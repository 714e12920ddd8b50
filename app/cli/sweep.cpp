// The scheduler of sar experiment run (sweep.h).
#include "app/cli/sweep.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/cli/mpi_link.h"
#include "app/cli/progress.h"
#include "app/cli/worker_pool.h"
#include "engine/core/error.h"

namespace sar::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Message tags between rank 0 and the others.
constexpr int kAssign = 1;    // 0 -> k: a task (id, cost, label, args, one per line)
constexpr int kProgress = 2;  // k -> 0: "ID DONE" (also a heartbeat, at least every second)
constexpr int kResult = 3;    // k -> 0: the outcome as JSON
constexpr int kStop = 4;      // 0 -> k: no more tasks

constexpr std::size_t kLogLimit = 1 << 20;

/// A task running as a child process on this rank.
struct Child {
  SweepTask task;
  pid_t pid = -1;
  int out = -1;  // its stdout
  std::string log_path;
  std::string buffer;
  long done = 0;
  bool has_result = false;
  std::string result;
  Clock::time_point started;
};

std::string temp_log_path() {
  const char* dir = std::getenv("TMPDIR");
  std::string path = std::string(dir && *dir ? dir : "/tmp") + "/sar-run-XXXXXX";
  const int fd = mkstemp(path.data());
  if (fd < 0)
    throw RuntimeFailure("cannot create a log file in " + path + ": " + std::strerror(errno));
  close(fd);
  return path;
}

std::unique_ptr<Child> start_child(const SweepTask& task) {
  auto c = std::make_unique<Child>();
  c->task = task;
  c->log_path = temp_log_path();
  c->started = Clock::now();
  try {
    const SpawnedSar child = spawn_self(task.args, c->log_path);
    c->pid = child.pid;
    c->out = child.out;
  } catch (const RuntimeFailure&) {
    std::remove(c->log_path.c_str());
    throw;
  }
  return c;
}

/// Reads what the child printed; false at end of file.
bool pump(Child& c) {
  char buf[65536];
  const ssize_t n = read(c.out, buf, sizeof buf);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
  if (n <= 0) return false;
  c.buffer.append(buf, static_cast<std::size_t>(n));
  std::size_t nl;
  while ((nl = c.buffer.find('\n')) != std::string::npos) {
    const std::string line = c.buffer.substr(0, nl);
    c.buffer.erase(0, nl + 1);
    long done = 0, total = 0;
    if (line.rfind("result ", 0) == 0) {
      c.has_result = true;
      c.result = line.substr(7);
    } else if (std::sscanf(line.c_str(), "progress %ld %ld", &done, &total) == 2) {
      c.done = std::min(done, c.task.cost);
    }
  }
  return true;
}

std::string read_tail(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  if (text.size() > kLogLimit) text = "[...]\n" + text.substr(text.size() - kLogLimit);
  return text;
}

/// The last line of a child's stderr, without the "error: " every sar error starts with.
std::string last_line(const std::string& text) {
  std::string last = last_nonempty_line(text);
  if (last.rfind("error: ", 0) == 0) last.erase(0, 7);
  return last;
}

/// Waits for the child that closed its stdout and makes its outcome.
SweepOutcome finish(Child& c) {
  close(c.out);
  c.out = -1;
  int status = 0;
  while (waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
  }
  SweepOutcome o;
  o.child_s = seconds_since(c.started);
  o.log = read_tail(c.log_path);
  std::remove(c.log_path.c_str());
  const bool exited = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  o.ok = exited && c.has_result;
  if (o.ok) {
    o.result = std::move(c.result);
  } else {
    std::string why = last_line(o.log);
    if (WIFSIGNALED(status))
      why = "killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
            strsignal(WTERMSIG(status)) + ")" + (why.empty() ? "" : "; last message: " + why);
    else if (exited)
      why = "exited without a result" + (why.empty() ? "" : ": " + why);
    else if (why.empty())
      why = "exited with status " + std::to_string(WEXITSTATUS(status));
    o.error = why;
  }
  return o;
}

void kill_child(Child& c) {
  if (c.pid > 0) ::kill(c.pid, SIGTERM);
  if (c.out >= 0) finish(c);
}

std::string assignment_text(const SweepTask& t) {
  std::string s = t.id + "\n" + std::to_string(t.cost) + "\n" + t.label;
  for (const std::string& a : t.args) {
    if (a.find('\n') != std::string::npos)
      throw InputError("an argument of run " + t.label + " holds a line break: " + a);
    s += "\n" + a;
  }
  return s;
}

SweepTask task_of(const std::string& text) {
  std::istringstream in(text);
  SweepTask t;
  std::string cost, arg;
  std::getline(in, t.id);
  std::getline(in, cost);
  std::getline(in, t.label);
  t.cost = std::stol(cost);
  while (std::getline(in, arg)) t.args.push_back(arg);
  return t;
}

/// Ranks rank 0 took for dead: they are sent nothing more, not even stop.
std::vector<int>& dead_ranks() {
  static std::vector<int> dead;
  return dead;
}

/// Another rank as rank 0 sees it.
struct Remote {
  bool alive = true;
  bool busy = false;
  SweepTask task;
  long done = 0;
  Clock::time_point dispatched, heard;
};

}  // namespace

void run_sweep(std::vector<SweepTask> tasks, int ranks, const SweepOptions& options,
               const std::function<void(const SweepTask&, const SweepOutcome&)>& done) {
  if (options.local_slots < 1) throw LogicError("run_sweep: no local slot");
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const SweepTask& a, const SweepTask& b) { return a.cost > b.cost; });
  std::deque<SweepTask> queue(tasks.begin(), tasks.end());
  long planned = 0;
  for (const SweepTask& t : tasks) planned += t.cost;
  Progress progress(options.title, planned);
  std::vector<std::unique_ptr<Child>> local;
  std::vector<Remote> remote(static_cast<std::size_t>(std::max(0, ranks - 1)));
  std::size_t finished = 0;
  long finished_cost = 0;

  // Whatever ends this function, the local runs end with it.
  struct Cleanup {
    std::vector<std::unique_ptr<Child>>& local;
    ~Cleanup() {
      for (auto& c : local) kill_child(*c);
    }
  } cleanup{local};

  auto requeue = [&](const SweepTask& t) {
    auto at = std::find_if(queue.begin(), queue.end(),
                           [&](const SweepTask& q) { return q.cost < t.cost; });
    queue.insert(at, t);
  };
  // A task can end twice: run again elsewhere after its rank was taken for dead, and then
  // finished by that rank after all. The first outcome counts.
  std::set<std::string> completed;
  auto complete = [&](const SweepTask& t, SweepOutcome o) {
    if (!completed.insert(t.id).second) return;
    std::erase_if(queue, [&](const SweepTask& q) { return q.id == t.id; });
    ++finished;
    finished_cost += t.cost;
    if (!o.ok) progress.warn("run " + t.label + " failed: " + o.error);
    done(t, o);
  };

  while (finished < tasks.size()) {
    while (static_cast<int>(local.size()) < options.local_slots && !queue.empty()) {
      local.push_back(start_child(queue.front()));
      queue.pop_front();
    }
    for (std::size_t k = 0; k < remote.size() && !queue.empty(); ++k) {
      Remote& r = remote[k];
      if (!r.alive || r.busy) continue;
      r.task = queue.front();
      queue.pop_front();
      r.busy = true;
      r.done = 0;
      r.dispatched = r.heard = Clock::now();
      mpi::send(static_cast<int>(k + 1), kAssign, assignment_text(r.task));
    }

    std::vector<pollfd> fds;
    for (const auto& c : local) fds.push_back({c->out, POLLIN, 0});
    // MPI has no descriptor to poll: with other ranks, look for their messages every 2 ms (an
    // MPI_Iprobe costs microseconds; at 20 ms a run waited 46 ms for its hand-out, at 2 ms 6).
    const int wait_ms = ranks > 1 ? 2 : 500;
    if (fds.empty())
      std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
    else if (poll(fds.data(), fds.size(), wait_ms) < 0 && errno != EINTR)
      throw RuntimeFailure(std::string("poll: ") + std::strerror(errno));
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Child& c = *local[i];
      if (pump(c)) continue;
      SweepOutcome o = finish(c);
      o.rank = 0;
      o.wall_s = seconds_since(c.started);  // handed out when it was started
      complete(c.task, std::move(o));
      local[i].reset();
    }
    std::erase_if(local, [](const std::unique_ptr<Child>& c) { return !c; });

    if (ranks > 1) {
      int source = 0, tag = 0;
      std::string data;
      while (mpi::try_receive(-1, source, tag, data)) {
        if (source < 1 || source > static_cast<int>(remote.size())) continue;
        Remote& r = remote[static_cast<std::size_t>(source - 1)];
        if (!r.alive) {
          // Taken for dead, but only slow (a loaded node): it is back, busy with its old task
          // until that task's result comes, and it will be told to stop at the end.
          std::erase(dead_ranks(), source);
          r.alive = true;
          r.busy = true;
          progress.warn("rank " + std::to_string(source) + " is heard from again");
        }
        if (!r.busy) continue;  // a stray message
        r.heard = Clock::now();
        if (tag == kProgress) {
          const std::size_t space = data.find(' ');
          if (space != std::string::npos && data.substr(0, space) == r.task.id)
            r.done = std::min(std::stol(data.substr(space + 1)), r.task.cost);
        } else if (tag == kResult) {
          const nlohmann::json j = nlohmann::json::parse(data);
          SweepOutcome o;
          o.ok = j.at("ok").get<bool>();
          o.result = j.at("result").get<std::string>();
          o.error = j.at("error").get<std::string>();
          o.log = j.at("log").get<std::string>();
          o.child_s = j.at("child_s").get<double>();
          o.wall_s = seconds_since(r.dispatched);
          o.rank = source;
          r.busy = false;
          complete(r.task, std::move(o));
        }
      }
      for (std::size_t k = 0; k < remote.size(); ++k) {
        Remote& r = remote[k];
        if (!r.alive || !r.busy || seconds_since(r.heard) < options.rank_timeout_s) continue;
        r.alive = false;
        r.busy = false;
        dead_ranks().push_back(static_cast<int>(k + 1));
        progress.warn("rank " + std::to_string(k + 1) + " fell silent for " +
                      std::to_string(static_cast<int>(options.rank_timeout_s)) + " s running " +
                      r.task.label + ": taken for dead, its run goes elsewhere");
        requeue(r.task);
      }
    }

    long now_done = finished_cost;
    for (const auto& c : local) now_done += c->done;
    for (const Remote& r : remote)
      if (r.busy) now_done += r.done;
    progress.update(now_done,
                    "runs " + std::to_string(finished) + "/" + std::to_string(tasks.size()));
  }
  progress.finish("runs " + std::to_string(finished) + "/" + std::to_string(tasks.size()));
}

void stop_sweep_ranks(int ranks) noexcept {
  // With a rank dead, nobody waits for everybody in MPI_Finalize (it would wait forever).
  const bool dead = !dead_ranks().empty();
  if (dead) mpi::skip_finalize();
  for (int k = 1; k < ranks; ++k) {
    try {
      // A rank taken for dead may only have been slow: it is told too, but for 2 s at most (a
      // dead one never takes the message), so that it does not wait for work after rank 0 has
      // gone. Meanwhile anything it sends is taken and dropped, so that it can hear the stop.
      const auto start = Clock::now();
      const bool taken_for_dead =
          std::find(dead_ranks().begin(), dead_ranks().end(), k) != dead_ranks().end();
      mpi::send_until(k, kStop, dead ? "skip-finalize" : "", [&] {
        int source = 0, tag = 0;
        std::string data;
        while (mpi::try_receive(k, source, tag, data)) {
        }
        // A rank that died idle was never taken for dead: 30 s for it.
        return seconds_since(start) > (taken_for_dead ? 2.0 : 30.0);
      });
    } catch (const std::exception&) {
      // A rank that cannot hear any more has nothing to stop.
    }
  }
}

void serve_sweep() {
  std::unique_ptr<Child> child;
  Clock::time_point beat;
  bool stopped = false;
  // Sends to rank 0, unless it says stop meanwhile (it may be waiting for nothing more: a rank it
  // took for dead is told to stop, and its late messages are never taken).
  auto send = [&](int tag, const std::string& data) {
    return mpi::send_until(0, tag, data, [&] {
      int source = 0, got = 0;
      std::string message;
      if (!mpi::try_receive(0, source, got, message, kStop)) return false;
      if (message == "skip-finalize") mpi::skip_finalize();
      stopped = true;
      return true;
    });
  };
  while (!stopped) {
    int source = 0, tag = 0;
    std::string data;
    if (mpi::try_receive(0, source, tag, data)) {
      if (tag == kStop) {
        if (data == "skip-finalize") mpi::skip_finalize();
        break;
      }
      if (tag == kAssign && !child) {
        child = start_child(task_of(data));
        beat = Clock::now();
        send(kProgress, child->task.id + " 0");
      }
      continue;
    }
    if (!child) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    pollfd fd{child->out, POLLIN, 0};
    if (poll(&fd, 1, 200) < 0 && errno != EINTR)
      throw RuntimeFailure(std::string("poll: ") + std::strerror(errno));
    bool open = true;
    if (fd.revents & (POLLIN | POLLHUP | POLLERR)) open = pump(*child);
    if (open) {
      if (seconds_since(beat) >= 1.0) {
        beat = Clock::now();
        send(kProgress, child->task.id + " " + std::to_string(child->done));
      }
      continue;
    }
    const SweepOutcome o = finish(*child);
    const nlohmann::json j = {{"id", child->task.id}, {"ok", o.ok},   {"result", o.result},
                              {"error", o.error},     {"log", o.log}, {"child_s", o.child_s}};
    child.reset();
    send(kResult, j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }
  if (child) kill_child(*child);
}

}  // namespace sar::cli
