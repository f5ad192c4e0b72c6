#include "study/schedule/progress.hpp"

#include <fmt/core.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace vaup::study {

namespace {
std::string clock_text(double seconds) {
  const auto s = static_cast<long>(seconds + 0.5);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}
}  // namespace

Progress::Progress(int units_total, long trials_total, bool quiet)
    : units_total_(units_total),
      trials_total_(trials_total),
      quiet_(quiet),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {
  if (!quiet_) reporter_ = std::thread([this] { loop(); });
}

Progress::~Progress() {
  finish();
}

void Progress::finish() {
  {
    std::lock_guard lock(mutex_);
    if (done_) return;
    done_ = true;
  }
  wake_.notify_all();
  if (reporter_.joinable()) reporter_.join();
  if (!quiet_) print(true);
}

void Progress::print(bool final) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const long trials = trials_.load();
  const double rate = elapsed > 0 ? trials / elapsed : 0;
  // Whole percents, rounded down: 100% only when every trial is done.
  const long percent = trials_total_ > 0 ? 100 * trials / trials_total_ : 100;
  // What matters first, so that a line cut to a narrow terminal keeps it.
  std::string state;
  if (!final)
    state =
        "eta " + (rate > 0 ? clock_text((trials_total_ - trials) / rate) : std::string("--:--"));
  else if (trials >= trials_total_)
    state = "done";
  else  // interrupted (or failed): no eta, but what was left
    state = fmt::format("stopped, {} trials not run", trials_total_ - trials);
  auto line = fmt::format("{:3}% {}  units {}/{}  trials {}/{}  elapsed {}  {:.0f} trials/s",
                          percent, state, units_.load(), units_total_, trials, trials_total_,
                          clock_text(elapsed), rate);
  if (tty_) {
    // One line, never wrapped: cut to the terminal's width as it is now (it may be resized).
    winsize size{};
    if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 1 &&
        line.size() >= size.ws_col)
      line.resize(size.ws_col - 1u);
    fmt::print(stderr, "\r\033[K{}{}", line, final ? "\n" : "");
  } else {
    fmt::print(stderr, "{}\n", line);
  }
  std::fflush(stderr);
}

void Progress::loop() {
  const auto every = tty_ ? std::chrono::milliseconds(250) : std::chrono::seconds(5);
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, every, [this] { return done_; })) {
    lock.unlock();
    print(false);
    lock.lock();
  }
}

}  // namespace vaup::study
