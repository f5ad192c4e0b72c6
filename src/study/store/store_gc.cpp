#include "study/store/store_gc.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "base/atomic_file.hpp"
#include "base/owned_file.hpp"

namespace vaup::study {

namespace fs = std::filesystem;

namespace {

// Whether a .json file of the store reads as JSON; `why` is the OS's reason when it cannot be
// opened (then it is kept: unreadable by us is not unreadable).
bool is_json(const fs::path& p, std::string& why) {
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    why = std::strerror(errno);
    return true;
  }
  return nlohmann::json::accept(in);
}

// `vaup slurm submit`'s scripts and logs, and anything hidden (a .git, an editor's files).
bool never_looked_into(const fs::path& rel) {
  return rel == "slurm" || rel.filename().string().starts_with(".");
}

}  // namespace

std::uintmax_t GcSurvey::bytes() const {
  std::uintmax_t total = 0;
  for (const auto& d : doomed) total += d.bytes;
  return total;
}

GcSurvey survey_gc(const fs::path& root, const std::set<fs::path>* known, bool unreferenced) {
  GcSurvey out;
  std::error_code ec;
  // Nothing is followed: the iterator does not descend into a linked directory, each entry's
  // kind is its own (symlink_status), and its path below the store is lexical (fs::relative
  // would resolve a link to its target, outside the store).
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const auto rel = it->path().lexically_relative(root);
    const auto kind = it->symlink_status(ec).type();
    if (kind == fs::file_type::symlink) {
      out.links.push_back(rel.string() + ": " + base::entry_description(it->path()));
      continue;
    }
    if (kind == fs::file_type::directory && never_looked_into(rel)) {
      it.disable_recursion_pending();
      continue;
    }
    if (kind != fs::file_type::regular) continue;
    const auto name = rel.filename().string();
    const auto bytes = it->file_size(ec);
    if (const auto owner = base::temp_owner(name)) {
      if (base::temp_owner_gone(it->path(), *owner)) {
        out.doomed.push_back(
            {rel, "temporary",
             owner->pid < 0 ? "names no writer"
                            : fmt::format("writer pid {} on {} is gone", owner->pid, owner->host),
             bytes});
      } else {
        ++out.kept_live;
      }
      continue;
    }
    if (rel.parent_path().empty() && name.starts_with(".vaup-")) continue;  // lock, stale record
    // What a store holds is .json (units, ablation tables, seed pieces): no other file is
    // removed, whatever `unreferenced` says.
    if (rel.extension() != ".json" || name.starts_with(".")) continue;
    std::string why;
    if (!is_json(it->path(), why)) {
      out.doomed.push_back({rel, "unreadable", "not valid JSON", bytes});
      continue;
    }
    if (!why.empty()) out.unreadable_by_us.push_back(rel.string() + ": " + why);
    if (known == nullptr || known->count(rel)) continue;
    if (unreferenced)
      out.doomed.push_back({rel, "unreferenced", "no config given plans it", bytes});
    else
      ++out.kept_unreferenced;
  }
  return out;
}

GcRemoved remove_gc(const fs::path& root, const std::vector<GcFile>& doomed) {
  GcRemoved out;
  for (const auto& d : doomed) {
    // Checked again as it is removed: a file only, never a link put there since.
    const auto path = root / d.path;
    if (base::entry_kind(path) != base::EntryKind::Regular) continue;
    if (::unlink(path.c_str()) != 0 && errno != ENOENT)
      throw std::runtime_error(
          fmt::format("cannot remove {}: {}", path.string(), std::strerror(errno)));
    ++out.files;
    out.bytes += d.bytes;
  }
  // Never slurm/ or what it holds (its empty logs/ is where submitted jobs write), nor a hidden
  // directory.
  std::error_code ec;
  std::vector<fs::path> dirs;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    if (it->symlink_status(ec).type() != fs::file_type::directory) continue;
    if (never_looked_into(it->path().lexically_relative(root))) {
      it.disable_recursion_pending();
      continue;
    }
    dirs.push_back(it->path());
  }
  std::sort(dirs.rbegin(), dirs.rend());
  for (const auto& d : dirs)
    if (fs::is_empty(d, ec)) fs::remove(d, ec);
  return out;
}

}  // namespace vaup::study
