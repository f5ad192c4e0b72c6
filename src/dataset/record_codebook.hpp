#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "dataset/record_values.hpp"

// The codebook's rows as the field tables declare them (csv_docs, key_docs); part of the field
// tables of record.hpp, which includes it.
namespace vaup::dataset {

// --- codebook rows -------------------------------------------------------------------------
//
// A CSV column as the codebook (report/data/README.md, derived by codebook.cpp) describes it:
// one row of a `| column | type | meaning | units / encoding |` table. A field marked csv()
// gives its meaning and units with doc(meaning, units); its name is its column's and its type
// is its member's (csv_type). Columns that are not one member (a unit's address, curves.csv)
// are ColumnDoc values where their CSV is written. The words are Markdown as the codebook
// prints them; a `|` in them is escaped where the table is made.

struct ColumnDoc {
  std::string_view name;
  std::string_view type;  // as the codebook prints it: string, integer, number or boolean
  std::string_view meaning;
  std::string_view units;  // units or encoding
};

// What doc() gives a field; its name and type come from the field.
struct ColumnText {
  std::string_view meaning;
  std::string_view units;
};

// A member's type as the codebook prints it, for the types csv_text writes.
template <class T>
constexpr std::string_view csv_type() {
  if constexpr (std::is_same_v<T, bool>)
    return "boolean";
  else if constexpr (std::is_floating_point_v<T>)
    return "number";
  else if constexpr (std::is_integral_v<T>)
    return "integer";
  else if constexpr (std::is_convertible_v<const T&, std::string_view>)
    return "string";
  else
    static_assert(std::is_same_v<T, bool>, "a CSV column of a type the codebook cannot name");
}

// The codebook rows of record T's CSV columns, in csv_columns<T>()'s order. Throws
// std::logic_error naming a column whose field has no doc(): every column has its row.
template <class T>
std::vector<ColumnDoc> csv_docs() {
  std::vector<ColumnDoc> out;
  const auto add = [&](const auto& e) {
    if constexpr (requires { e.csv_doc(out); }) e.csv_doc(out);
  };
  std::apply([&](const auto&... e) { (add(e), ...); }, Record<T>::fields);
  for (const auto& d : out)
    if (d.meaning.empty() || d.units.empty())
      throw std::logic_error("CSV column '" + std::string(d.name) +
                             "' has no codebook row: give its field a doc(meaning, units)");
  return out;
}

// A JSON key as the codebook describes it: one row of a `| key | type | meaning |` table. A
// member field gives its meaning with key_doc(meaning); its name is its key and its type is
// its member's (json_type), or key_doc(type, meaning) names the type where the member is
// written otherwise (by its own writer). A custom key gives the words of each key it reads
// (key_doc({{type, meaning}, ...})), the format key is `vaup-dataset/3`'s own row, and a
// record written flat gives its table's rows at its place: each row is declared where its key
// is. key_docs<T>() lists them in the table's order.
struct KeyDoc {
  std::string name;
  std::string type;  // as the codebook prints it: string, integer, number, boolean, list, ...
  std::string meaning;
};

// What key_doc() gives an entry; an empty type is the member's.
struct KeyText {
  std::string_view type;
  std::string_view meaning;
};

// A member's type as the codebook prints it, for the types write_value writes: an id by its
// name a string, an optional its value's "or null", a list of numbers as such, a record (or a
// map) an object.
template <class T>
struct IsNumberList : std::false_type {};
template <class T, class A>
struct IsNumberList<std::vector<T, A>>
    : std::bool_constant<std::is_arithmetic_v<T> && !std::is_same_v<T, bool>> {};

template <class T>
std::string json_type() {
  if constexpr (IsOptional<T>::value)
    return json_type<typename T::value_type>() + " or null";
  else if constexpr (std::is_same_v<T, bool>)
    return "boolean";
  else if constexpr (std::is_floating_point_v<T>)
    return "number";
  else if constexpr (std::is_integral_v<T>)
    return "integer";
  else if constexpr (TabledId<T> || std::is_convertible_v<const T&, std::string_view>)
    return "string";
  else if constexpr (IsNumberList<T>::value)
    return "list of numbers";
  else if constexpr (IsVector<T>::value)
    return "list";
  else
    return "object";
}

template <class... Entries>
std::vector<KeyDoc> key_docs_of(const std::tuple<Entries...>& entries);

// The codebook rows of record T's JSON keys, in its table's order. Throws std::logic_error
// naming a key whose entry has no key_doc(): every key has its row.
template <class T>
std::vector<KeyDoc> key_docs() {
  auto out = key_docs_of(Record<T>::fields);
  for (const auto& d : out)
    if (d.meaning.empty() || d.type.empty())
      throw std::logic_error("JSON key '" + d.name +
                             "' has no codebook row: give its entry a key_doc(" +
                             (d.type.empty() ? "type, meaning" : "meaning") + ")");
  return out;
}

}  // namespace vaup::dataset
