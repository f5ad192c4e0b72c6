#pragma once

#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "base/id_table.hpp"
#include "dataset/csv.hpp"
#include "dataset/json_io.hpp"

// The values of a record's fields as its files write them: JSON (write_value) and CSV
// (csv_text). Part of the field tables of record.hpp, which includes it.
namespace vaup::dataset {

template <class T>
struct Record;  // specialised by each record type: `static constexpr auto fields`

// --- values as written ---------------------------------------------------------------------

template <class J, class T>
J write_value(const T& v);

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};

// Ids by their names, an absent optional as null, a list element by element, anything else as
// nlohmann writes it (a record through its to_json, found by ADL).
template <class J, class T>
J write_value(const T& v) {
  if constexpr (TabledId<T>) {
    return J(name_of(v));
  } else if constexpr (IsOptional<T>::value) {
    return v ? write_value<J>(*v) : J();
  } else if constexpr (IsVector<T>::value) {
    J out = J::array();
    for (const auto& e : v) out.push_back(write_value<J>(e));
    return out;
  } else {
    return J(v);
  }
}

// A value as a CSV field: a number in its shortest round-trip form, a count in digits, a flag
// as true or false, a text as it is (csv.hpp quotes it where it lands).
template <class T>
std::string csv_text(const T& v) {
  if constexpr (std::is_same_v<T, bool>)
    return v ? "true" : "false";
  else if constexpr (std::is_floating_point_v<T>)
    return csv_number(v);
  else if constexpr (std::is_integral_v<T>)
    return std::to_string(v);
  else
    return std::string(v);
}

}  // namespace vaup::dataset
