#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace armcap::cli {

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)),
      terminal_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fprintf(stderr, "\r\033[K");
}

void ProgressBar::update(double fraction) {
  if (!terminal_) return;
  if (!drawn_ && std::chrono::steady_clock::now() - start_ < std::chrono::seconds(1)) return;
  constexpr int kWidth = 30;
  const double f = std::clamp(fraction, 0.0, 1.0);
  const int filled = static_cast<int>(f * kWidth + 0.5);
  // The time left, from the rate so far.
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char left[32] = "";
  if (f > 0.0 && f < 1.0)
    std::snprintf(left, sizeof left, ", %.0f s left", elapsed * (1.0 - f) / f);
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d %%%s\033[K", label_.c_str(), filled,
               "##############################", kWidth - filled, "",
               static_cast<int>(f * 100.0 + 0.5), left);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace armcap::cli
