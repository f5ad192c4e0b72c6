#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "agents/outcome.hpp"
#include "dataset/json_io.hpp"

namespace vaup::dataset {

// replicates.json, written by `vaup replicates --write`: every setting that more than one table
// of the datasets shows (the defaults as a row of the lambda table, of the |R| table and as a
// run of their own; a Table 5.1 cell again in Table 5.2), each pair of its runs tested for
// agreement, with the reason the runs differ at all.

// One run of a setting as one table shows it.
struct ReplicateRun {
  std::string source;  // the dataset: "thesis" (report/data) or "extensions-full"
  std::string table;   // where it is shown, e.g. "5.2 counts lambda[5]", "Table 5.1"
  std::string key;     // the unit's key (study::Unit::key()); for an ablation cell its table's
  int best = 0;        // trials (or ablation episodes) with the level's best outcome ...
  int n = 0;           // ... of these
  std::optional<agents::Tallies> tallies;  // the four outcomes; none for an ablation cell
  friend bool operator==(const ReplicateRun&, const ReplicateRun&) = default;
};

struct ReplicatePair {
  std::string setting;  // the setting in words
  ReplicateRun a, b;
  bool same_unit = false;        // one unit shown twice: identical by construction, not tested
  std::optional<double> p;       // Fisher-Freeman-Halton (2 x 4; 2 x 2 for ablation cells)
  std::optional<double> p_holm;  // Holm's adjustment over every tested pair
  bool rejected = false;         // p_holm < alpha
  std::string reason;            // why the two runs differ at all
  friend bool operator==(const ReplicatePair&, const ReplicatePair&) = default;
};

struct Replicates {
  double alpha = 0.05;
  std::vector<std::string> sources;  // the datasets read, as named
  int settings = 0;                  // settings shown by more than one table
  int same_unit = 0;                 // pairs that are one unit shown twice
  int tested = 0;                    // pairs of different units
  int below_alpha = 0;               // of them with p < alpha before adjustment ...
  double expected = 0;  // ... and at most this many so by chance when all agree (alpha x tested)
  int rejected = 0;     // of them rejected after Holm's adjustment
  std::vector<ReplicatePair> pairs;
  friend bool operator==(const Replicates&, const Replicates&) = default;
};

void to_json(OrderedJson& j, const ReplicateRun& r);
void from_json(const OrderedJson& j, ReplicateRun& r);
void to_json(OrderedJson& j, const ReplicatePair& p);
void from_json(const OrderedJson& j, ReplicatePair& p);
void to_json(OrderedJson& j, const Replicates& r);
// Strict, with "format" checked; counts that disagree with the pairs are an error naming the key.
void from_json(const OrderedJson& j, Replicates& r);

inline constexpr std::string_view kReplicatesFile = "replicates.json";

std::string replicates_json(const Replicates& r);

}  // namespace vaup::dataset
