#include "dataset/json_io.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "base/atomic_file.hpp"

namespace vaup::dataset {

void SchemaError::prefix_key(std::string_view key) {
  if (path_.empty())
    path_ = std::string(key);
  else if (path_.front() == '[')
    path_ = std::string(key) + path_;
  else
    path_ = std::string(key) + "." + path_;
}

void SchemaError::prefix_index(std::size_t index) {
  const auto at = fmt::format("[{}]", index);
  if (path_.empty())
    path_ = at;
  else if (path_.front() == '[')
    path_ = at + path_;
  else
    path_ = at + "." + path_;
}

std::optional<std::string> read_text_file(const std::filesystem::path& path, bool required,
                                          std::string_view missing_hint) {
  const auto fail_with = [&](int err) {
    return DatasetError(fmt::format(
        "{}: {}{}", path.string(), err == ENOENT ? "no such file" : std::strerror(err),
        missing_hint.empty() || err != ENOENT ? "" : fmt::format(" ({})", missing_hint)));
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (!required && errno == ENOENT) return std::nullopt;
    throw fail_with(errno);
  }
  std::string text;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;  // a directory: EISDIR
      ::close(fd);
      throw fail_with(err);
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

OrderedJson parse_json_text(const std::filesystem::path& path, const std::string& text) {
  try {
    return OrderedJson::parse(text);
  } catch (const OrderedJson::exception& e) {
    throw DatasetError(fmt::format("{}: not JSON: {}", path.string(), e.what()));
  }
}

std::optional<OrderedJson> read_json_file(const std::filesystem::path& path, bool required,
                                          std::string_view missing_hint) {
  auto text = read_text_file(path, required, missing_hint);
  if (!text) return std::nullopt;
  return parse_json_text(path, *text);
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  try {
    if (path.has_parent_path()) {
      std::error_code ec;
      std::filesystem::create_directories(path.parent_path(), ec);
      if (ec)
        throw std::runtime_error(
            fmt::format("cannot create {}: {}", path.parent_path().string(), ec.message()));
    }
    base::write_file_atomically(path, text);
  } catch (const std::exception& e) {
    throw DatasetError(e.what());
  }
}

}  // namespace vaup::dataset
