#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dataset/record.hpp"

// The codebook's column tables (codebook.md.in's `{{unit_columns}}` ...), each declared where
// its CSV is written, so a column and its row are one entry: the CSV header is made of the
// same ColumnDoc names and csv_docs() fields.
// Its key tables (`{{counts_keys}}` ...) are derived from the JSON records' field tables, so a
// key and its row are one entry too: the writer writes, and the reader knows, the same keys.
namespace vaup::dataset {

// The columns counts.csv and performance.csv start with (unit_settings.cpp): the unit's key,
// file and address, its trials and settings (unit_columns()).
std::vector<ColumnDoc> unit_column_docs();
// The four tally columns (counts.cpp), in kTallyColumns' order.
std::vector<ColumnDoc> tally_column_docs();
// counts.csv's columns after the unit columns (counts.cpp): the tallies.
std::vector<ColumnDoc> counts_column_docs();
// performance.csv's columns after the unit columns (performance.cpp): the tallies, the final
// points' mean and the mean curve's statistics.
std::vector<ColumnDoc> performance_column_docs();
// curves.csv's columns (performance.cpp).
std::vector<ColumnDoc> curves_column_docs();

// The codebook's JSON key tables (codebook.md.in's `{{counts_keys}}` ...), each derived from its
// record's field table (key_docs) where the record's JSON is written: a key and its row are one
// entry.
std::vector<KeyDoc> counts_key_docs();       // counts.json (counts.cpp)
std::vector<KeyDoc> counts_row_key_docs();   // a row of it
std::vector<KeyDoc> performance_key_docs();  // performance.json (performance.cpp)
std::vector<KeyDoc> performance_row_key_docs();
std::vector<KeyDoc> ablation_key_docs();        // ablation.json (ablation.cpp)
std::vector<KeyDoc> ablation_table_key_docs();  // a table of it
std::vector<KeyDoc> ablation_cell_key_docs();   // a cell of a table
std::vector<KeyDoc> provenance_key_docs();      // provenance.json (provenance.cpp)
std::vector<KeyDoc> manifest_key_docs();        // manifest.json (manifest.cpp)
std::vector<KeyDoc> verification_key_docs();    // verification.json (verification.cpp)

// The Markdown table of `rows`: its header, then one row per column, each line but the last
// ending in "\n"; a `|` in a cell is escaped.
std::string column_table(const std::vector<ColumnDoc>& rows);

// The Markdown table of `rows` under the header `| <head> | type | meaning |` (head: "key", or
// "row key" and the like for the objects of a list), as column_table makes its own.
std::string key_table(std::string_view head, const std::vector<KeyDoc>& rows);

}  // namespace vaup::dataset
