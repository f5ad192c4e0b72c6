#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>

namespace vaup::study {

// Reports a run's progress on stderr: on a terminal a live line rewritten in place and cut to
// the terminal's width, otherwise (CI, logs) one line every few seconds. Each line gives the
// share of trials done (rounded down), units and trials, the rate, the time elapsed and an
// eta; the last says "done", or how many trials were not run when the run was stopped.
// Counters are atomics the workers bump.
class Progress {
 public:
  Progress(int units_total, long trials_total, bool quiet);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  std::atomic<long>& trials() { return trials_; }
  void unit_done() { units_.fetch_add(1, std::memory_order_relaxed); }
  // Prints the final line and stops the reporter (the destructor does, if not called).
  void finish();

 private:
  void print(bool final);
  void loop();

  const int units_total_;
  const long trials_total_;
  const bool quiet_;
  const bool tty_;
  const std::chrono::steady_clock::time_point start_;
  std::atomic<long> trials_{0};
  std::atomic<int> units_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread reporter_;
};

}  // namespace vaup::study
