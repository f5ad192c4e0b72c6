#pragma once

#include <string_view>

#include "dataset/json_io.hpp"

// The version of the dataset's file formats, carried by every JSON file `vaup run`, `vaup
// verify`, `vaup claims`, `vaup differences`, `vaup trial-exact` and `vaup streams` write
// ("format": "vaup-dataset/2"; manifest.json has its own, vaup-manifest/1). A reader accepts only
// the formats it knows, so a file of another vaup is refused by name rather than misread. Format 1
// (no "format" key; counts.json and performance.json top-level lists) had no unit settings, unit
// keys or ddof column.
namespace vaup::dataset {

inline constexpr std::string_view kDatasetFormat = "vaup-dataset/2";

// Fails at "format" unless `j` is an object whose "format" is kDatasetFormat; a list (format 1's
// counts.json and performance.json) or an object without it is named as format 1.
// `rewrite` says how to write the file again (default: `vaup run` and `vaup verify --write`).
void read_format(const OrderedJson& j, std::string_view rewrite = {});

}  // namespace vaup::dataset
