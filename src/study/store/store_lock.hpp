#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace vaup::study {

// Thrown when the store is locked by another process and the caller would not wait.
struct StoreBusy : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An advisory lock (flock) on a store's file .vaup-lock, held while the object lives.
// Exclusive: a whole-store run (`vaup run`: it sweeps temporaries, re-stamps units, writes the
// dataset); the holder's pid and host are written in the file, so a refused run can name it.
// Shared: a shard of an array, many of which write their own units into one store at once;
// they exclude whole-store runs, not each other.
class StoreLock {
 public:
  enum class Mode { Exclusive, Shared };
  // With `wait` blocks until the lock is free (saying so once on stderr unless `quiet`);
  // otherwise throws StoreBusy naming the store and, when known, the holder. Throws
  // std::runtime_error with the OS's reason when the lock file cannot be opened.
  StoreLock(const std::filesystem::path& root, Mode mode, bool wait, bool quiet = false);
  ~StoreLock();
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;

  static std::filesystem::path file_of(const std::filesystem::path& root) {
    return root / ".vaup-lock";
  }

 private:
  int fd_ = -1;
  Mode mode_;
};

}  // namespace vaup::study
