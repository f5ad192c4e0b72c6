#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

// Files written whole or not at all: the bytes go to a temporary beside the target, named for
// its writer (host, process and a per-process counter, so no two writers ever share one), and
// are renamed over the target only when complete. On any failure the temporary is removed and
// the error names the file and the OS's reason ("cannot write x.json: No space left on device").
namespace vaup::base {

// The marker between a target's name and its writer's suffix: "units/a.json.tmp.host.42.7".
inline constexpr std::string_view kTempMarker = ".tmp.";

// Writes `bytes` to `path` atomically; its directory must exist. Throws std::runtime_error
// naming the path and the OS's reason.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// A temporary written now and renamed over its target later, so that a set of files can be
// staged before any of them replaces what is there. Removed when destroyed uncommitted.
class StagedFile {
 public:
  StagedFile(std::filesystem::path target, std::string_view bytes);
  StagedFile(StagedFile&& other) noexcept;
  StagedFile& operator=(StagedFile&&) = delete;
  StagedFile(const StagedFile&) = delete;
  ~StagedFile();
  // Renames the temporary over the target; throws naming both and the OS's reason.
  void commit();
  const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;  // empty once committed or moved from
};

// The writer of a temporary named by this module: its host and process id; nullopt for any
// other name.
struct TempOwner {
  std::string host;
  long pid = 0;
};
std::optional<TempOwner> temp_owner(const std::filesystem::path& temp);

// This host's name, as temporaries carry it.
const std::string& host_name();

// Whether a temporary's writer is gone: it ran on this host and its process no longer exists.
// A temporary of another host is never judged gone (that host may still be writing it).
bool temp_owner_gone(const std::filesystem::path& temp);

}  // namespace vaup::base
