#include "app/cli/interrupt.h"

#include <atomic>
#include <csignal>

#include "engine/core/unfinished_outputs.h"

namespace sar::cli {
namespace {

volatile std::sig_atomic_t g_signal = 0;
std::atomic<int> g_guards{0};

extern "C" void on_signal(int sig) {
  if (g_guards.load() > 0 && g_signal == 0 && sig != SIGHUP) {
    g_signal = sig;
    return;
  }
  settle_temp_files_after_signal(sig);
  // End the process by the signal itself, so that a parent sees how it ended.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, sig);
  sigprocmask(SIG_UNBLOCK, &set, nullptr);
  raise(sig);
}

}  // namespace

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a write or read in progress carries on
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    sigaction(sig, nullptr, &old);
    // nohup's SIGHUP stays ignored. SIGINT is caught even where a shell started sar in the
    // background with it ignored, so that `kill -INT` stops a run cleanly there too.
    if (sig == SIGHUP && old.sa_handler == SIG_IGN) continue;
    sigaction(sig, &sa, nullptr);
  }
}

InterruptGuard::InterruptGuard() {
  g_signal = 0;
  ++g_guards;
}

InterruptGuard::~InterruptGuard() { --g_guards; }

int InterruptGuard::requested() { return static_cast<int>(g_signal); }

const char* InterruptGuard::name() { return requested() == SIGINT ? "SIGINT" : "SIGTERM"; }

}  // namespace sar::cli
