#pragma once

#include <string>
#include <vector>

#include "dataset/json_io.hpp"

namespace vaup::dataset {

// The published tables checked against the thesis code's raw results
// (verify::check_transcription): the record of verification.json's "transcription".

// A printed number that is not what the raw results give.
struct TranscriptionCell {
  std::string table;   // "A.141"
  std::string row;     // the printed row: its label ("0.370") or level ("interference")
  std::string column;  // a tally key ("safe_complete") or a statistic ("q25")
  double printed = 0;
  double raw = 0;
  friend bool operator==(const TranscriptionCell&, const TranscriptionCell&) = default;
};

struct Transcription {
  std::string file;                         // the raw-results file, as named
  std::string publication;                  // its publication, thesis-2022
  std::vector<std::string> commits;         // the reference repository's commits it holds
  std::vector<std::string> stored_columns;  // the count columns in the order the code stores
  int tally_tables = 0;                     // printed tally tables compared
  int tally_tables_equal = 0;               // every count equal to the raw table's
  // Tables printed with their rows in the reverse of the code's sweep order (rows are compared
  // by value whatever the order).
  std::vector<std::string> reversed_tables;
  int performance_cells = 0;        // printed performance statistics compared
  int performance_cells_equal = 0;  // within `tolerance` of the raw trials' averaged statistic
  double tolerance = 0;             // half a unit of the printed last decimal
  std::vector<TranscriptionCell> differing;
  friend bool operator==(const Transcription&, const Transcription&) = default;
};

void to_json(OrderedJson& j, const TranscriptionCell& c);
void from_json(const OrderedJson& j, TranscriptionCell& c);
void to_json(OrderedJson& j, const Transcription& t);
void from_json(const OrderedJson& j, Transcription& t);

}  // namespace vaup::dataset
