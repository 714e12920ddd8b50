#include "app/cli/progress.h"

#include <cstdio>

#include <unistd.h>

#include "engine/core/error.h"

namespace sar::cli {
namespace {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

}  // namespace

Progress::Progress(std::string label, long total)
    : label_(std::move(label)),
      total_(total),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

double Progress::rate() const {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return s > 0.0 ? static_cast<double>(done_ - (first_ < 0 ? 0 : first_)) / s : 0.0;
}

void Progress::update(long done, const std::string& extra) {
  if (first_ < 0) first_ = done - 1 < 0 ? 0 : done - 1;
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (now - last_print_ < std::chrono::milliseconds(100) && done < total_) return;
  } else {
    const int decile = total_ > 0 ? static_cast<int>(10 * done / total_) : 10;
    if (decile == last_decile_) return;
    last_decile_ = decile;
  }
  last_print_ = now;
  print(done, extra, false);
}

void Progress::warn(const std::string& message) {
  std::fprintf(stderr, "%swarning: %s\n", tty_ ? "\r\033[K" : "", one_line(message).c_str());
  std::fflush(stderr);
  last_print_ = {};  // redraw the bar at the next update
}

void Progress::finish(const std::string& extra) {
  // Plain output may have printed its 100 % line already; unless that line said what this one
  // says (the last of a sweep's runs can reach 100 % of the steps before it has ended), the
  // final line is printed. A terminal bar always needs its newline.
  if (tty_ || last_decile_ != 10 || done_ != last_done_ || extra != last_extra_)
    print(done_, extra, true);
}

void Progress::print(long done, const std::string& extra, bool final) {
  last_done_ = done;
  last_extra_ = extra;
  const double r = rate();
  const double eta = r > 0.0 ? static_cast<double>(total_ - done) / r : 0.0;
  const double frac = total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  if (tty_) {
    constexpr int kWidth = 28;
    std::string bar(kWidth, ' ');
    for (int i = 0; i < static_cast<int>(frac * kWidth); ++i)
      bar[static_cast<std::size_t>(i)] = '#';
    std::fprintf(stderr, "\r%s [%s] %3.0f%% %ld/%ld  %.1f steps/s  ETA %s  %s\033[K%s",
                 label_.c_str(), bar.c_str(), 100.0 * frac, done, total_, r,
                 clock_text(eta).c_str(), extra.c_str(), final ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s: %ld/%ld steps (%.0f%%), %.1f steps/s, ETA %s  %s\n", label_.c_str(),
                 done, total_, 100.0 * frac, r, clock_text(eta).c_str(), extra.c_str());
  }
  std::fflush(stderr);
}

}  // namespace sar::cli
