#pragma once

#include <fmt/format.h>

#include <string>

#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "dataset/json_io.hpp"

namespace vaup::cli {

// `--out FILE` checked before the command computes anything (paths::check_writable_file).
inline void check_out_option(const std::string& path) {
  if (!path.empty()) paths::check_writable_file(path, "--out " + path);
}

// `--out FILE` of a command that also prints JSON: the document written atomically as the
// dataset's files are; a write that fails is bad input naming the option, the file and why.
inline void write_out_option(const std::string& path, const dataset::Json& doc) {
  if (path.empty()) return;
  try {
    dataset::write_text_file(path, dataset::dump(doc));
  } catch (const dataset::DatasetError& e) {
    throw UsageError(fmt::format("--out {}: {}", path, e.what()));
  }
}

}  // namespace vaup::cli
