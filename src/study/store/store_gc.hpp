#pragma once

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace vaup::study {

// What `vaup gc` removes from a store, and what it keeps and why. By default only files of no
// use to anyone: temporaries whose writer is gone (base/atomic_file.hpp) and .json files that
// are not JSON (a killed copy, a full disk). With the files the configs given plan (`known`),
// the other .json files are counted as kept, or with `unreferenced` removed. A symbolic link is
// never followed nor removed (base/owned_file.hpp); `slurm/` and hidden directories are never
// looked into.
struct GcFile {
  std::filesystem::path path;  // relative to the store
  std::string reason;          // "temporary", "unreadable", "unreferenced"
  std::string detail;
  std::uintmax_t bytes = 0;
};

struct GcSurvey {
  std::vector<GcFile> doomed;  // in the order the store's directories list them
  int kept_unreferenced = 0;   // .json files no config given plans, kept without --unreferenced
  int kept_live = 0;           // temporaries whose writer is still there
  std::vector<std::string> unreadable_by_us;  // "path: the OS's reason": kept, not judged
  std::vector<std::string> links;             // "path: what it is": kept, never followed
  std::uintmax_t bytes() const;               // of the doomed files
};

// Looks only, writes nothing. `known`, when not null, holds the store-relative paths the configs
// given plan.
GcSurvey survey_gc(const std::filesystem::path& root, const std::set<std::filesystem::path>* known,
                   bool unreferenced);

struct GcRemoved {
  int files = 0;
  std::uintmax_t bytes = 0;
};

// Removes the doomed files that are still regular files (never a link put there since), then the
// directories left empty, deepest first (never the root, slurm/ or a hidden directory). Throws
// std::runtime_error naming the file and the OS's reason when one cannot be removed.
GcRemoved remove_gc(const std::filesystem::path& root, const std::vector<GcFile>& doomed);

}  // namespace vaup::study
