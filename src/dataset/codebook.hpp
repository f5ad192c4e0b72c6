#pragma once

#include <filesystem>
#include <string_view>

namespace vaup::dataset {

// The dataset's codebook (every file's columns, types, meanings and encodings): the prose of
// codebook.md.in, embedded at build time so a dataset written anywhere carries it, with its
// column tables filled in from the CSVs' column entries and its key tables from the JSON
// records' key entries (codebook_columns.hpp).
// report/data/README.md is this text.
inline constexpr std::string_view kCodebookFile = "README.md";
std::string_view codebook();

// Writes the codebook into `dir` as README.md unless it already holds these bytes. Throws
// DatasetError naming the file and the OS's reason.
void write_codebook(const std::filesystem::path& dir);

}  // namespace vaup::dataset
