#include "dataset/json_io.hpp"

#include <fmt/format.h>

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

std::optional<OrderedJson> read_json_file(const std::filesystem::path& path, bool required,
                                          std::string_view missing_hint) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    if (!required && err == ENOENT) return std::nullopt;
    throw DatasetError(fmt::format(
        "{}: {}{}", path.string(), err == ENOENT ? "no such file" : std::strerror(err),
        missing_hint.empty() || err != ENOENT ? "" : fmt::format(" ({})", missing_hint)));
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    return OrderedJson::parse(text.str());
  } catch (const OrderedJson::exception& e) {
    throw DatasetError(fmt::format("{}: not JSON: {}", path.string(), e.what()));
  }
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
