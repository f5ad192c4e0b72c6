#pragma once

#include <string_view>

#include "dataset/json_io.hpp"

// The version of the dataset's file formats, carried by every JSON file `vaup run`, `vaup
// verify`, `vaup claims`, `vaup differences`, `vaup trial-exact` and `vaup streams` write
// ("format": "vaup-dataset/3"; manifest.json has its own, vaup-manifest/1). A reader accepts only
// the formats it knows, so a file of another vaup is refused by name rather than misread. Format 1
// (no "format" key; counts.json and performance.json top-level lists) had no unit settings, unit
// keys or ddof column; format 2 had the curves in performance.csv in long form (the unit columns
// on every evaluation point), where format 3 has one performance.csv record per unit and the
// curves in curves.csv keyed by unit_key, and may leave the curves out ("dataset": {"curves":
// false}). The JSON files kept their shape from 2 to 3.
namespace vaup::dataset {

inline constexpr std::string_view kDatasetFormat = "vaup-dataset/3";
inline constexpr std::string_view kDatasetFormat2 = "vaup-dataset/2";

// Which older format a reader still takes.
enum class OlderFormats {
  None,
  // Format 2 too: the evidence files written on their own (trial_exact.json,
  // shared_streams.json), whose shape 3 did not change and which are not `vaup run`'s to write.
  Format2,
};

// Fails at "format" unless `j` is an object whose "format" is kDatasetFormat (or, with
// `older` Format2, kDatasetFormat2); a list (format 1's counts.json and performance.json) or an
// object without it is named as format 1, a format 2 file as an older vaup's.
// `rewrite` says how to write the file again (default: `vaup run` and `vaup verify --write`).
void read_format(const OrderedJson& j, std::string_view rewrite = {},
                 OlderFormats older = OlderFormats::None);

}  // namespace vaup::dataset
