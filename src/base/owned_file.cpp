#include "base/owned_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace vaup::base {

namespace fs = std::filesystem;

EntryKind entry_kind(const fs::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return EntryKind::Absent;
  if (S_ISLNK(st.st_mode)) return EntryKind::Link;
  if (S_ISREG(st.st_mode)) return EntryKind::Regular;
  if (S_ISDIR(st.st_mode)) return EntryKind::Directory;
  return EntryKind::Other;
}

std::string entry_description(const fs::path& path) {
  switch (entry_kind(path)) {
    case EntryKind::Absent:
      return "nothing";
    case EntryKind::Regular:
      return "a file";
    case EntryKind::Link: {
      std::error_code ec;
      const auto target = fs::read_symlink(path, ec);
      return ec ? std::string("a symbolic link") : "a symbolic link to " + target.string();
    }
    case EntryKind::Directory:
      return "a directory";
    case EntryKind::Other:
      return "a device, fifo or socket";
  }
  return "?";
}

std::optional<std::string> read_head(const fs::path& path, std::size_t limit) {
  // O_NONBLOCK: a fifo put where a file was expected must not hang the open.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return std::nullopt;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return std::nullopt;
  }
  // Sized by the file (plus one byte, to see a file that grew), never by the limit.
  const auto size = static_cast<std::size_t>(st.st_size);
  std::string out(std::min(limit, size + 1), '\0');
  std::size_t got = 0;
  while (got < out.size()) {
    const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      return std::nullopt;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  out.resize(got);
  return out;
}

void check_replaceable(const fs::path& path, const std::function<bool(const fs::path&)>& ours,
                       std::string_view whose) {
  const auto kind = entry_kind(path);
  if (kind == EntryKind::Absent) return;
  if (kind == EntryKind::Regular && ours(path)) return;
  const std::string what =
      kind == EntryKind::Regular ? std::string("a file") : entry_description(path);
  throw ForeignFile(path.string() + ": " + what + " not written by " + std::string(whose) +
                    "; vaup replaces only files it wrote: move it away or choose another "
                    "directory");
}

bool remove_if_ours(const fs::path& path, const std::function<bool(const fs::path&)>& ours) {
  if (entry_kind(path) != EntryKind::Regular || !ours(path)) return false;
  return ::unlink(path.c_str()) == 0;
}

std::optional<fs::path> first_link_below(const fs::path& root, const fs::path& relative) {
  fs::path at = root;
  for (const auto& part : relative) {
    if (part == "..") return root / relative;
    at /= part;
    const auto kind = entry_kind(at);
    if (kind == EntryKind::Link) return at;
    if (kind == EntryKind::Absent) return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace vaup::base
