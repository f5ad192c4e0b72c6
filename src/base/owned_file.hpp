#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

// What vaup may replace or remove: only a file it wrote, known by its name (callers ask only
// about the names they write) and by its content (a header, a format key, a manifest or marker
// vaup wrote that lists it), reached without following a symbolic link. Anything else is left
// alone and named: a user's file that happens to sit where vaup writes, a link to somewhere
// else, a directory or a device.
namespace vaup::base {

// A file vaup refuses to replace or remove; what() names it and says why.
class ForeignFile : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What is at a path, the last component not followed when it is a symbolic link.
enum class EntryKind { Absent, Regular, Link, Directory, Other };
EntryKind entry_kind(const std::filesystem::path& path);
// "a symbolic link to ../x", "a directory", "a device, fifo or socket".
std::string entry_description(const std::filesystem::path& path);

// Up to `limit` bytes from the start of a regular file, opened without following a link (nullopt
// when it is no regular file or cannot be read).
std::optional<std::string> read_head(const std::filesystem::path& path, std::size_t limit);

// Throws ForeignFile unless `path` is absent or a regular file that `ours` recognises (it is
// called only for a regular file). `whose` completes "not written by ..." ("vaup run").
void check_replaceable(const std::filesystem::path& path,
                       const std::function<bool(const std::filesystem::path&)>& ours,
                       std::string_view whose);

// Removes `path` only when it is a regular file `ours` recognises; true when removed. A link is
// never followed: neither it nor what it points at is removed.
bool remove_if_ours(const std::filesystem::path& path,
                    const std::function<bool(const std::filesystem::path&)>& ours);

// The first component of `relative` below `root` that is a symbolic link, or nullopt (`relative`
// must not climb out with ".."; such a path is reported as itself).
std::optional<std::filesystem::path> first_link_below(const std::filesystem::path& root,
                                                      const std::filesystem::path& relative);

}  // namespace vaup::base
