// Worker processes of an experiment (worker_pool.h).
#include "app/cli/worker_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/cli/progress.h"
#include "engine/core/error.h"

extern char** environ;

namespace sar::cli {
namespace {

namespace fs = std::filesystem;

std::string last_line_of(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return last_nonempty_line(text.str());
}

void start(WorkerJob& job) {
  const SpawnedSar child = spawn_self(job.args, job.log);
  job.pid = child.pid;
  job.pipe = child.out;
}

/// Reads what a worker printed; returns false at end of file.
bool drain(WorkerJob& job) {
  char buf[4096];
  const ssize_t n = read(job.pipe, buf, sizeof buf);
  if (n <= 0) return false;
  job.buffer.append(buf, static_cast<std::size_t>(n));
  std::size_t nl;
  while ((nl = job.buffer.find('\n')) != std::string::npos) {
    long done = 0, total = 0;
    if (std::sscanf(job.buffer.c_str(), "progress %ld %ld", &done, &total) == 2) job.done = done;
    job.buffer.erase(0, nl + 1);
  }
  return true;
}

}  // namespace

std::string last_nonempty_line(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

SpawnedSar spawn_self(const std::vector<std::string>& args, const std::string& log) {
  static const std::string exe = self_executable();
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw RuntimeFailure(std::string("pipe: ") + std::strerror(errno));
  std::vector<std::string> argv_text = {exe};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  SpawnedSar child;
  const int rc = posix_spawn(&child.pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    throw RuntimeFailure("cannot start a worker: " + std::string(std::strerror(rc)));
  }
  child.out = fds[0];
  return child;
}

std::string self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw RuntimeFailure("cannot find the sar executable (/proc/self/exe): " + ec.message());
  return p.string();
}

void run_workers(std::vector<WorkerJob>& jobs, int parallel, const std::string& title) {
  long planned = 0;
  for (const WorkerJob& j : jobs) planned += j.total;
  Progress progress(title, planned);
  std::size_t next = 0;
  int running = 0, finished = 0;
  std::string failure;
  while (finished < static_cast<int>(jobs.size())) {
    while (failure.empty() && running < parallel && next < jobs.size()) {
      start(jobs[next++]);
      ++running;
    }
    if (running == 0) break;
    std::vector<pollfd> fds;
    std::vector<WorkerJob*> owners;
    for (WorkerJob& j : jobs)
      if (j.pipe >= 0) {
        fds.push_back({j.pipe, POLLIN, 0});
        owners.push_back(&j);
      }
    if (poll(fds.data(), fds.size(), 500) < 0 && errno != EINTR)
      throw RuntimeFailure(std::string("poll: ") + std::strerror(errno));
    for (std::size_t i = 0; i < fds.size(); ++i) {
      WorkerJob& j = *owners[i];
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
          failure = "run " + j.label + " failed" + (why.empty() ? "" : ": " + why) +
                    " (log: " + j.log + ")";
      }
    }
    long done = 0;
    for (const WorkerJob& j : jobs) done += j.done;
    progress.update(done, "runs " + std::to_string(finished) + "/" + std::to_string(jobs.size()));
  }
  progress.finish("runs " + std::to_string(finished) + "/" + std::to_string(jobs.size()));
  if (!failure.empty()) throw RuntimeFailure(failure);
}

}  // namespace sar::cli
