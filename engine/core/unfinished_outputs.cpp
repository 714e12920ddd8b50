#include "engine/core/unfinished_outputs.h"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>

#include <unistd.h>

namespace sar {
namespace {

std::mutex g_mutex;
std::vector<std::string> g_kept;

// The slots: written only by the thread that claims one, read by the signal handler. A slot is
// read only while kLive, and its strings are written before it becomes kLive.
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 1024;
enum : int { kFree = 0, kBusy = 1, kLive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char temp[kPathBytes];
  char keep_at[kPathBytes];
};
Slot g_slots[kSlots];

static_assert(std::atomic<int>::is_always_lock_free, "slots are read in a signal handler");

void write_all(const char* text) {
  std::size_t left = std::strlen(text);
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, text, left);
    if (n <= 0) return;
    text += n;
    left -= static_cast<std::size_t>(n);
  }
}

/// Control characters of a path as '?', so that the line stays one line.
void write_path(const char* path) {
  char buf[kPathBytes];
  std::size_t i = 0;
  for (; path[i] != '\0' && i + 1 < sizeof buf; ++i) {
    const auto c = static_cast<unsigned char>(path[i]);
    buf[i] = (c < 0x20 || c == 0x7f) ? '?' : path[i];
  }
  buf[i] = '\0';
  write_all(buf);
}

}  // namespace

std::string partial_path(const std::string& target) { return target + ".partial"; }

void note_unfinished(const std::string& target, const std::string& kept_at) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (kept_at.empty() || target.empty()) return;
  if (std::find(g_kept.begin(), g_kept.end(), kept_at) == g_kept.end()) g_kept.push_back(kept_at);
}

std::vector<std::string> unfinished_outputs() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  return g_kept;
}

std::string unfinished_outputs_note() {
  const std::vector<std::string> kept = unfinished_outputs();
  if (kept.empty()) return "";
  std::string out = "; nothing was replaced: what the run wrote is in ";
  for (std::size_t i = 0; i < kept.size(); ++i) out += (i ? ", " : "") + kept[i];
  return out;
}

void clear_unfinished_outputs() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_kept.clear();
}

TempFileSlot::TempFileSlot(const std::string& temp, const std::string& keep_at) {
  if (temp.size() >= kPathBytes || keep_at.size() >= kPathBytes) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kBusy)) continue;
    std::memcpy(g_slots[i].temp, temp.c_str(), temp.size() + 1);
    std::memcpy(g_slots[i].keep_at, keep_at.c_str(), keep_at.size() + 1);
    g_slots[i].state.store(kLive);
    slot_ = i;
    return;
  }
}

TempFileSlot::~TempFileSlot() { release(); }

void TempFileSlot::release() {
  if (slot_ < 0) return;
  g_slots[slot_].state.store(kFree);
  slot_ = -1;
}

void settle_temp_files_after_signal(int sig) {
  bool any = false;
  write_all(sig == SIGINT    ? "interrupted (SIGINT)"
            : sig == SIGTERM ? "interrupted (SIGTERM)"
            : sig == SIGHUP  ? "interrupted (SIGHUP)"
                             : "interrupted by a signal");
  for (Slot& s : g_slots) {
    if (s.state.load() != kLive) continue;
    bool kept = false;
    if (s.keep_at[0] == '\0')
      ::unlink(s.temp);
    else
      kept = std::strcmp(s.temp, s.keep_at) == 0 || ::rename(s.temp, s.keep_at) == 0;
    if (!kept) continue;
    write_all(any ? ", " : "; nothing was replaced: what the run wrote is in ");
    write_path(s.keep_at);
    any = true;
  }
  write_all("\n");
}

}  // namespace sar
