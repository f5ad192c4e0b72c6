#include "base/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>
#include <string>

namespace vaup::base {

namespace fs = std::filesystem;

namespace {

std::string os_reason(int error) {
  return std::strerror(error);
}

[[noreturn]] void fail(std::string_view what, const fs::path& path, int error) {
  throw std::runtime_error(std::string(what) + " " + path.string() + ": " + os_reason(error));
}

fs::path temp_for(const fs::path& target) {
  static std::atomic<unsigned long> counter{0};
  fs::path temp = target;
  temp += std::string(kTempMarker) + host_name() + "." + std::to_string(::getpid()) + "." +
          std::to_string(counter.fetch_add(1));
  return temp;
}

// Writes the temporary; removes it and throws on any failure.
void write_temp(const fs::path& temp, std::string_view bytes) {
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot write", temp, errno);
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      ::unlink(temp.c_str());
      fail("cannot write", temp, error);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // A full disk may only show when the data is flushed or the file closed.
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const int error = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    fail("cannot write", temp, error);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail("cannot write", temp, error);
  }
}

}  // namespace

const std::string& host_name() {
  static const std::string name = [] {
    char host[256] = {};
    if (::gethostname(host, sizeof host - 1) != 0 || !*host) return std::string("host");
    std::string h(host);
    for (char& c : h)
      if (c == '.' || c == '/') c = '_';  // keeps the suffix parseable
    return h;
  }();
  return name;
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  StagedFile(path, bytes).commit();
}

StagedFile::StagedFile(fs::path target, std::string_view bytes) : target_(std::move(target)) {
  const auto temp = temp_for(target_);
  write_temp(temp, bytes);
  temp_ = temp;
}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : target_(std::move(other.target_)), temp_(std::move(other.temp_)) {
  other.temp_.clear();
}

StagedFile::~StagedFile() {
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void StagedFile::commit() {
  if (temp_.empty()) throw std::logic_error("StagedFile committed twice");
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp_.c_str());
    temp_.clear();
    fail("cannot replace", target_, error);
  }
  temp_.clear();
}

std::optional<TempOwner> temp_owner(const fs::path& temp) {
  const std::string name = temp.filename().string();
  const auto at = name.rfind(kTempMarker);
  if (at == std::string::npos) return std::nullopt;
  const std::string rest = name.substr(at + kTempMarker.size());  // host.pid.counter
  const auto last = rest.rfind('.');
  if (last == std::string::npos || last == 0) return std::nullopt;
  const auto middle = rest.rfind('.', last - 1);
  if (middle == std::string::npos || middle == 0) return std::nullopt;
  TempOwner owner;
  owner.host = rest.substr(0, middle);
  const std::string pid = rest.substr(middle + 1, last - middle - 1);
  const auto [end, ec] = std::from_chars(pid.data(), pid.data() + pid.size(), owner.pid);
  if (ec != std::errc() || end != pid.data() + pid.size() || owner.pid <= 0) return std::nullopt;
  return owner;
}

bool temp_owner_gone(const fs::path& temp) {
  const auto owner = temp_owner(temp);
  if (!owner || owner->host != host_name()) return false;
  return ::kill(static_cast<pid_t>(owner->pid), 0) != 0 && errno == ESRCH;
}

}  // namespace vaup::base
