#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "base/id_table.hpp"

// Strict reading of the dataset's JSON files, one schema per file: every record has one
// `to_json` (nlohmann's, found by ADL) and one `from_json`, both derived from the record's
// field table (record.hpp), whose reader reads each key with `field()` below, which
// checks each value's type and range and, on any problem, names the JSON path of the value
// ("[3].tallies.safe_complete"); `load_file` adds the file, so an error reads
// "counts.json: key '[3].agent': unknown agent 'nobody' (valid: ...)".
// Enums go through their id tables (base/id_table.hpp): an unknown name is an error, never
// mapped to a first value as NLOHMANN_JSON_SERIALIZE_ENUM would.
namespace vaup::dataset {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

// A value that does not fit the schema, with the path to it (empty: the document itself).
class SchemaError : public std::runtime_error {
 public:
  SchemaError(std::string path, std::string what)
      : std::runtime_error(what), path_(std::move(path)), what_(std::move(what)) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return what_; }
  void prefix_key(std::string_view key);
  void prefix_index(std::size_t index);

 private:
  std::string path_;
  std::string what_;
};

// A dataset file that cannot be read or does not fit its schema: one line naming the file (and
// the key path, and the OS's reason for I/O).
class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void fail(std::string what) {
  throw SchemaError("", std::move(what));
}

// --- values --------------------------------------------------------------------------------

// Declared first so that each finds the others whatever the value's namespace.
template <class J, class T>
void read(const J& j, std::vector<T>& out);
template <class J, class T>
void read(const J& j, std::optional<T>& out);
template <class J, class T>
requires(std::is_class_v<T> && !TabledId<T>) void read(const J& j, T& out);

template <class J>
void read(const J& j, std::string& out) {
  if (!j.is_string()) fail("expected a string");
  out = j.template get<std::string>();
}

template <class J>
void read(const J& j, bool& out) {
  if (!j.is_boolean()) fail("expected true or false");
  out = j.template get<bool>();
}

template <class J>
void read(const J& j, double& out) {
  if (!j.is_number()) fail("expected a number");
  out = j.template get<double>();
}

template <class J>
void read(const J& j, float& out) {
  double d = 0;
  read(j, d);
  out = static_cast<float>(d);
}

// Counts and indices: whole numbers from 0 to 10^9.
template <class J>
void read(const J& j, int& out) {
  if (!j.is_number_integer()) fail("expected an integer");
  const auto v = j.template get<std::int64_t>();
  if (v < 0 || v > 1'000'000'000) fail(std::to_string(v) + " is out of range (0 to 10^9)");
  out = static_cast<int>(v);
}

template <class J>
void read(const J& j, long& out) {
  if (!j.is_number_integer()) fail("expected an integer");
  if (j.is_number_unsigned() && j.template get<std::uint64_t>() >
                                    static_cast<std::uint64_t>(std::numeric_limits<long>::max()))
    fail("out of range");
  out = j.template get<long>();
  if (out < 0) fail(std::to_string(out) + " is negative");
}

template <class J>
void read(const J& j, std::uint64_t& out) {
  if (j.is_number_unsigned()) {
    out = j.template get<std::uint64_t>();
    return;
  }
  if (j.is_number_integer() && j.template get<std::int64_t>() >= 0) {
    out = static_cast<std::uint64_t>(j.template get<std::int64_t>());
    return;
  }
  fail("expected a non-negative integer");
}

template <class J, TabledId Id>
void read(const J& j, Id& out) {
  std::string name;
  read(j, name);
  try {
    out = id_table(out).by_name(name);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
}

template <class J, class T>
void read(const J& j, std::vector<T>& out) {
  if (!j.is_array()) fail("expected a list");
  out.clear();
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    try {
      read(j[i], out.emplace_back());
    } catch (SchemaError& e) {
      e.prefix_index(i);
      throw;
    }
  }
}

// null reads as none.
template <class J, class T>
void read(const J& j, std::optional<T>& out) {
  if (j.is_null()) {
    out.reset();
    return;
  }
  read(j, out.emplace());
}

// A record: its from_json, found by ADL.
template <class J, class T>
requires(std::is_class_v<T> && !TabledId<T>) void read(const J& j, T& out) {
  if (!j.is_object()) fail("expected an object");
  from_json(j, out);
}

// --- fields --------------------------------------------------------------------------------

// A required key.
template <class J, class T>
void field(const J& j, std::string_view key, T& out) {
  if (!j.is_object()) fail("expected an object");
  const auto it = j.find(key);
  try {
    if (it == j.end()) fail("missing");
    read(*it, out);
  } catch (SchemaError& e) {
    e.prefix_key(key);
    throw;
  }
}

// A key that may be absent (out keeps its value then).
template <class J, class T>
void optional_field(const J& j, std::string_view key, T& out) {
  if (j.is_object() && j.contains(key)) field(j, key, out);
}

// Fails naming `key` (a value that has the right type but not an allowed one).
[[noreturn]] inline void fail_at(std::string_view key, std::string what) {
  SchemaError e("", std::move(what));
  e.prefix_key(key);
  throw e;
}

// Fails at the first key of object `j` that is not one of `known`, naming them: "unknown key
// (known: profile, section, ...)".
template <class J, class Keys>
void refuse_unknown_keys(const J& j, const Keys& known) {
  if (!j.is_object()) return;  // the entries name what they expected
  for (const auto& [name, value] : j.items()) {
    if (std::find(std::begin(known), std::end(known), std::string_view(name)) != std::end(known))
      continue;
    std::string list;
    for (const std::string_view k : known) {
      if (!list.empty()) list += ", ";
      list += k;
    }
    // The key as JSON spells it (a newline as \n), so the message stays one line whatever
    // the file holds.
    const std::string shown = nlohmann::json(name).dump();
    fail_at(shown.substr(1, shown.size() - 2), "unknown key (known: " + list + ")");
  }
}

// The name of an id through its table, as written.
template <TabledId Id>
std::string name_of(Id id) {
  return std::string(id_table(id).name(id));
}

// --- files ---------------------------------------------------------------------------------

// The bytes of `path`; nullopt when it does not exist and is not `required`. Throws
// DatasetError naming the file and the OS's reason (and `missing_hint` when it does not exist).
std::optional<std::string> read_text_file(const std::filesystem::path& path, bool required,
                                          std::string_view missing_hint = "");

// Parses the bytes of `path`. Throws DatasetError naming the file and the parser's reason.
OrderedJson parse_json_text(const std::filesystem::path& path, const std::string& text);

// Reads and parses `path`; nullopt when it does not exist and is not `required`. Throws
// DatasetError naming the file and the OS's reason, or the parser's.
std::optional<OrderedJson> read_json_file(const std::filesystem::path& path, bool required,
                                          std::string_view missing_hint = "");

// Reads `path` into T with its from_json. Throws DatasetError: "<file>: key '<path>': <what>".
template <class T>
T load_record(const OrderedJson& doc, const std::filesystem::path& path) {
  T out{};
  try {
    read(doc, out);
  } catch (const SchemaError& e) {
    throw DatasetError(path.string() + ": key '" + (e.path().empty() ? "." : e.path()) +
                       "': " + e.reason());
  }
  return out;
}

template <class T>
T load_file(const std::filesystem::path& path, std::string_view missing_hint = "") {
  return load_record<T>(*read_json_file(path, true, missing_hint), path);
}

// The text of a dataset file: one space of indent per level, a final newline.
template <class J>
std::string dump(const J& doc) {
  return doc.dump(1) + "\n";
}

// Writes `text` to a temporary file beside `path` and renames it over `path`. Throws
// DatasetError naming the file and the OS's reason.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace vaup::dataset
