#pragma once
// A progress bar on stderr for analyses that run longer than about a second, with the time left
// at the rate so far: drawn only when stderr is a terminal, and only once the first second has
// passed, so quick runs and pipes see nothing.

#include <chrono>
#include <functional>
#include <string>

namespace armcap::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// `fraction` of the work done, 0 to 1.
  void update(double fraction);
  std::function<void(double)> callback() {
    return [this](double f) { update(f); };
  }

 private:
  std::string label_;
  bool terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace armcap::cli
