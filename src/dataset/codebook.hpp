#pragma once

#include <filesystem>
#include <string_view>

namespace vaup::dataset {

// The dataset's codebook (report/data/README.md: every file's columns, types, meanings and
// encodings), embedded at build time so a dataset written anywhere carries it.
inline constexpr std::string_view kCodebookFile = "README.md";
std::string_view codebook();

// Writes the codebook into `dir` as README.md unless that is the source tree's own codebook
// (report/data of the tree this vaup was built from) or already holds these bytes. Throws
// DatasetError naming the file and the OS's reason.
void write_codebook(const std::filesystem::path& dir);

}  // namespace vaup::dataset
