#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

// Files written whole or not at all: the bytes go to a temporary beside the target, named for
// its writer (host, process and a number counting the process's writes, so no two writers —
// processes, machines or threads — ever share one), and are renamed over the target only when
// complete. On any failure the temporary is removed and the error names the file and the OS's
// reason ("cannot write x.json.tmp.h.42-7: No space left on device").
namespace vaup::base {

// ".tmp.<host>.<pid>-<n>", n counting this process's writes: the suffix of a new temporary.
std::string temp_suffix();

// Whether write_file_atomically may create the target's directory (and its parents).
enum class Dirs { MustExist, Create };

// Writes `bytes` to `path` atomically; its directory must exist, or is created with
// Dirs::Create. Throws std::runtime_error naming the path (or the directory it could not
// create) and the OS's reason. Every file vaup writes is written through this.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes,
                           Dirs dirs = Dirs::MustExist);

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

// The writer named in a temporary's file name ("<target>.tmp.<host>.<pid>-<n>", or
// "….<host>.<pid>" from before writes were numbered); nullopt when the name is no temporary.
// A temporary whose writer cannot be read has pid -1.
struct TempOwner {
  std::string host;
  long pid = -1;
};
std::optional<TempOwner> temp_owner(std::string_view file_name);

// This host's name, as temporaries carry it.
const std::string& host_name();

// Whether the writer is a live process on this host (this one included).
bool alive_here(const TempOwner& owner);

// Whether a temporary's writer is gone: its process is not alive on this host, it names no
// writer, or it was written on another host more than a day ago (a live writer renames its
// temporary within seconds).
bool temp_owner_gone(const std::filesystem::path& temp, const TempOwner& owner);

}  // namespace vaup::base
