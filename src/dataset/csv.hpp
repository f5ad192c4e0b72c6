#pragma once

#include <string>
#include <string_view>
#include <vector>

// The dataset's CSV files as RFC 4180 has them: records end in CRLF, a field that holds a
// comma, a double quote, CR or LF is enclosed in double quotes with its quotes doubled, every
// other field is written as it is (Python's csv.QUOTE_MINIMAL), and every record has the
// header's number of fields.
namespace vaup::dataset {

// The field as RFC 4180 writes it.
std::string csv_field(std::string_view value);

class CsvWriter {
 public:
  explicit CsvWriter(std::vector<std::string> header);
  // Throws std::logic_error when `fields` is not as long as the header.
  void row(const std::vector<std::string>& fields);
  const std::string& text() const { return text_; }

 private:
  void record(const std::vector<std::string>& fields);
  std::size_t width_;
  std::string text_;
};

// Ids that pandas or R would read as numbers ("5.2", "5.10" as 5.1; a unit key of hex digits
// such as "1234567890123456" or "12e4567890123456") are written with a letter in front:
// sections as "s5.2", unit keys as "k0123456789abcdef". A field that starts with a letter is
// never read as a number, a boolean or a missing value by pandas' read_csv, R's read.csv or
// readr with their default settings; quoting would not help, both infer types after unquoting.
std::string csv_section(std::string_view id);
std::string csv_unit_key(std::string_view key);

// Numbers as the CSVs write them: a double in its shortest round-trip form, nothing for none.
std::string csv_number(double v);

}  // namespace vaup::dataset
