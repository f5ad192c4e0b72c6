#include "dataset/csv.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace vaup::dataset {

std::string csv_field(std::string_view value) {
  if (value.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(value);
  std::string out;
  out.reserve(value.size() + 2);
  out.push_back('"');
  for (char c : value) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

CsvWriter::CsvWriter(std::vector<std::string> header) : width_(header.size()) {
  record(header);
}

void CsvWriter::row(const std::vector<std::string>& fields) {
  if (fields.size() != width_)
    throw std::logic_error(
        fmt::format("a CSV record of {} fields under a header of {}", fields.size(), width_));
  record(fields);
}

void CsvWriter::record(const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) text_ += ',';
    text_ += csv_field(fields[i]);
  }
  text_ += "\r\n";
}

std::string csv_section(std::string_view id) {
  std::string out(1, 's');
  out.append(id);
  return out;
}

std::string csv_unit_key(std::string_view key) {
  std::string out(1, 'k');
  out.append(key);
  return out;
}

std::string csv_number(double v) {
  // fmt's shortest form round-trips the double exactly.
  return fmt::format("{}", v);
}

}  // namespace vaup::dataset
