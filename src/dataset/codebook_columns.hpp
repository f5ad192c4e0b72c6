#pragma once

#include <string>
#include <vector>

#include "dataset/record.hpp"

// The codebook's column tables (codebook.md.in's `{{unit_columns}}` ...), each declared where
// its CSV is written, so a column and its row are one entry: the CSV header is made of the
// same ColumnDoc names and csv_docs() fields.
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

// The Markdown table of `rows`: its header, then one row per column, each line but the last
// ending in "\n"; a `|` in a cell is escaped.
std::string column_table(const std::vector<ColumnDoc>& rows);

}  // namespace vaup::dataset
