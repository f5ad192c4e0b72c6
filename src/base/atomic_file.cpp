#include "base/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

namespace vaup::base {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(std::string_view what, const fs::path& path, int error) {
  throw std::runtime_error(std::string(what) + " " + path.string() + ": " + std::strerror(error));
}

// Writes the temporary; removes it and throws on any failure.
void write_temp(const fs::path& temp, std::string_view bytes) {
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot write", temp, errno);
  const auto give_up = [&](int error) {
    ::close(fd);
    ::unlink(temp.c_str());
    fail("cannot write", temp, error);
  };
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) give_up(n < 0 ? errno : EIO);
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // A full disk may only show when the data is flushed or the file closed.
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) give_up(errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail("cannot write", temp, error);
  }
}

bool all_digits(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

}  // namespace

const std::string& host_name() {
  static const std::string name = [] {
    char host[256] = {};
    if (::gethostname(host, sizeof host - 1) != 0 || !*host) return std::string("host");
    return std::string(host);
  }();
  return name;
}

std::string temp_suffix() {
  static const std::string owner = ".tmp." + host_name() + "." + std::to_string(::getpid());
  static std::atomic<long> written{0};
  return owner + "-" + std::to_string(written.fetch_add(1));
}

void write_file_atomically(const fs::path& path, std::string_view bytes, Dirs dirs) {
  if (dirs == Dirs::Create) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) fail("cannot create", path.parent_path(), ec.value());
  }
  StagedFile(path, bytes).commit();
}

StagedFile::StagedFile(fs::path target, std::string_view bytes) : target_(std::move(target)) {
  fs::path temp = target_;
  temp += temp_suffix();
  write_temp(temp, bytes);
  temp_ = std::move(temp);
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

std::optional<TempOwner> temp_owner(std::string_view name) {
  static constexpr std::string_view mark = ".tmp.";
  const auto at = name.find(mark);
  if (at == std::string_view::npos) return std::nullopt;
  const std::string_view owner = name.substr(at + mark.size());
  const auto dot = owner.rfind('.');
  if (dot == std::string_view::npos) return TempOwner{};
  std::string_view pid_text = owner.substr(dot + 1);
  if (const auto dash = pid_text.find('-'); dash != std::string_view::npos) {
    if (!all_digits(pid_text.substr(dash + 1))) return TempOwner{};
    pid_text = pid_text.substr(0, dash);
  }
  long pid = 0;
  if (!all_digits(pid_text) ||
      std::from_chars(pid_text.data(), pid_text.data() + pid_text.size(), pid).ec != std::errc())
    return TempOwner{};
  return TempOwner{std::string(owner.substr(0, dot)), pid};
}

bool alive_here(const TempOwner& o) {
  return o.pid > 0 && o.host == host_name() &&
         (o.pid == ::getpid() || ::kill(static_cast<pid_t>(o.pid), 0) == 0 || errno == EPERM);
}

bool temp_owner_gone(const fs::path& temp, const TempOwner& o) {
  if (o.pid < 0) return true;
  if (o.host == host_name()) return !alive_here(o);
  std::error_code ec;
  const auto written = fs::last_write_time(temp, ec);
  return !ec && fs::file_time_type::clock::now() - written > std::chrono::hours(24);
}

}  // namespace vaup::base
