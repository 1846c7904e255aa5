#include "snake_dc/experiment/study_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace snake_dc::experiment {

std::string format_duration(double s) {
  char text[32];
  if (s >= 60)
    std::snprintf(text, sizeof(text), "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(text, sizeof(text), "%.0fs", s);
  return text;
}

StudyProgress::StudyProgress(std::size_t trials, double total_sim)
    : trials_(trials), total_(total_sim), tty_(isatty(2) != 0) {}

void StudyProgress::print(bool final) {
  const double ran = static_cast<double>(sim_.load()) / 1000.0, sim = sim_before_ + ran;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const double fraction = total_ > 0 ? std::min(1.0, sim / total_) : 1.0;
  const double left = total_ - sim;
  const int decile = static_cast<int>(fraction * 10);
  if (!tty_ && !final && decile <= last_decile_) return;
  last_decile_ = decile;
  std::string bar(30, '.');
  for (int i = 0; i < static_cast<int>(fraction * 30); ++i) bar[static_cast<std::size_t>(i)] = '#';
  const double eta = ran > 0 ? wall * left / ran : 0;
  std::fprintf(stderr, "%s[%s] %3.0f%%  %zu/%zu trials  sim %.0f s  RTF %.1f  elapsed %s  ETA %s%s", tty_ ? "\r" : "",
               bar.c_str(), 100 * fraction, done_.load(), trials_, sim, wall > 0 ? ran / wall : 0.0,
               format_duration(wall).c_str(), format_duration(eta).c_str(), tty_ && !final ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace snake_dc::experiment
