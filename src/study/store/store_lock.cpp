#include "study/store/store_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace vaup::study {

namespace fs = std::filesystem;

namespace {

std::string this_host() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0 || !*host) return "host";
  return host;
}

// Who holds the lock, as far as the file tells: "pid 123 on host h" when an exclusive holder
// wrote itself there and is alive (on this host), else "a shard of an array or a run on another
// host".
std::string holder(int fd) {
  char buf[300] = {};
  const auto n = ::pread(fd, buf, sizeof buf - 1, 0);
  long pid = 0;
  std::string host;
  if (n > 0) {
    std::istringstream in(std::string(buf, static_cast<std::size_t>(n)));
    in >> pid >> host;
  }
  if (pid > 0 && !host.empty()) {
    if (host != this_host()) return fmt::format("pid {} on {}", pid, host);
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM)
      return fmt::format("pid {} on {}", pid, host);
  }
  return "a shard of an array (vaup run --shard) or a process on another host";
}

}  // namespace

StoreLock::StoreLock(const fs::path& root, Mode mode, bool wait, bool quiet) : mode_(mode) {
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("cannot create the store {}: {}", root.string(), ec.message()));
  const auto path = file_of(root);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  int open_error = errno;
  // A read-only store (a run with nothing to compute there): flock needs no write access.
  if (fd_ < 0 && (open_error == EACCES || open_error == EROFS)) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    // No lock file to open: the reason it could not be created stands.
    if (fd_ < 0 && errno != ENOENT) open_error = errno;
  }
  if (fd_ < 0)
    throw std::runtime_error(fmt::format("cannot open the store's lock {}: {}", path.string(),
                                         std::strerror(open_error)));
  const int op = mode == Mode::Exclusive ? LOCK_EX : LOCK_SH;
  while (::flock(fd_, op | LOCK_NB) != 0) {
    const int error = errno;
    if (error == EINTR) continue;
    if (error != EWOULDBLOCK) {
      ::close(fd_);
      throw std::runtime_error(
          fmt::format("cannot lock the store {}: {}", path.string(), std::strerror(error)));
    }
    const std::string who = holder(fd_);
    if (!wait) {
      ::close(fd_);
      throw StoreBusy(
          fmt::format("the store {} is in use by another vaup ({}); wait for it to finish or pass "
                      "--wait-lock",
                      root.string(), who));
    }
    if (!quiet)
      fmt::print(stderr, "vaup: waiting for the store {} ({} holds it)\n", root.string(), who);
    while (::flock(fd_, op) != 0)
      if (errno != EINTR) {
        const int e = errno;
        ::close(fd_);
        throw std::runtime_error(
            fmt::format("cannot lock the store {}: {}", path.string(), std::strerror(e)));
      }
    break;
  }
  if (mode == Mode::Exclusive) {
    const auto me = fmt::format("{} {}\n", ::getpid(), this_host());
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
      // Naming the holder is a courtesy; the lock holds without it.
    }
  }
}

StoreLock::~StoreLock() {
  if (fd_ < 0) return;
  if (mode_ == Mode::Exclusive && ::ftruncate(fd_, 0) != 0) {
    // As above: the name is only a courtesy.
  }
  ::close(fd_);  // releases the lock
}

}  // namespace vaup::study
