#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "base/id_table.hpp"
#include "dataset/csv.hpp"
#include "dataset/format.hpp"
#include "dataset/json_io.hpp"
#include "dataset/record_codebook.hpp"
#include "dataset/record_values.hpp"

// A dataset record declared once: a table of its fields (each a JSON key, the member it holds
// and whether the key may be absent), from which its JSON writer and its strict reader are
// derived. The reader reads the keys in the table's order with `field()` (json_io.hpp), so a
// missing or mistyped value is named by its path as every reader names it; the writer writes
// them in the same order, ids by their names and an absent optional as null.
//
//   template <> struct Record<Overall> {
//     static constexpr auto fields = std::tuple{key("rows", &Overall::rows), ...};
//   };
//   VAUP_JSON_RECORD(OrderedJson, Overall)
//
// A field marked csv() is also a column of the record's CSV twin (csv_columns, csv_fields),
// named by its key or by csv("name"), and doc(meaning, units) gives its codebook row
// (csv_docs).
// Besides member fields a table may hold the file's "format" key (`format_key`), a key whose
// value is an object of further fields of the same record (`nested`), a key that is not one
// member (`custom_key`), a base record's fields written flat in the same object (`flat`, for
// keys several records share, such as RowKey) and a check of the record read so far
// (`check_record`), each at the place in the table where it is written or run. A reader
// refuses a key none of its table's entries reads (known keys, below).
namespace vaup::dataset {

// Whether a key may be absent from a file, and when it is written.
enum class Presence {
  Required,  // read with field(): absent is an error; always written
  Optional,  // absent leaves the member's default; always written
  NonEmpty,  // absent leaves the member empty; written only when not empty
};

// --- table entries -------------------------------------------------------------------------

struct ReadByField {};  // field() or optional_field(), as the presence says
struct WriteByValue {};
struct NoCheck {};

// A member field. `reader(j, key, member)` reads it when the value needs more than its type's
// read (a level checked against the registry); `writer(out, member)` writes it when its JSON is
// not write_value's; `check(member)` refuses a value of the right type that is not allowed
// (fail(...), which is named at the key).
template <class Owner, class M, class Reader = ReadByField, class Writer = WriteByValue,
          class Check = NoCheck>
struct Field {
  std::string_view key;
  M Owner::*member;
  Presence presence = Presence::Required;
  Reader reader{};
  Writer writer{};
  Check check{};
  bool in_csv = false;          // also a CSV column (csv_columns below) ...
  std::string_view csv_name{};  // ... of this name; empty: the key
  ColumnText column_text{};     // its codebook row's words (doc)
  KeyText key_text{};           // its JSON key's codebook words (key_doc)

  constexpr Field optional() const {
    Field f = *this;
    f.presence = Presence::Optional;
    return f;
  }
  constexpr Field non_empty() const {
    Field f = *this;
    f.presence = Presence::NonEmpty;
    return f;
  }
  constexpr Field csv(std::string_view column = {}) const {
    Field f = *this;
    f.in_csv = true;
    f.csv_name = column;
    return f;
  }
  constexpr Field doc(std::string_view meaning, std::string_view units) const {
    Field f = *this;
    f.column_text = {meaning, units};
    return f;
  }
  constexpr Field key_doc(std::string_view meaning) const { return key_doc({}, meaning); }
  constexpr Field key_doc(std::string_view type, std::string_view meaning) const {
    Field f = *this;
    f.key_text = {type, meaning};
    return f;
  }
  template <class R>
  constexpr Field<Owner, M, R, Writer, Check> read_by(R r) const {
    return {key, member, presence, r, writer, check, in_csv, csv_name, column_text, key_text};
  }
  template <class W>
  constexpr Field<Owner, M, Reader, W, Check> write_by(W w) const {
    return {key, member, presence, reader, w, check, in_csv, csv_name, column_text, key_text};
  }
  template <class C>
  constexpr Field<Owner, M, Reader, Writer, C> check_by(C c) const {
    return {key, member, presence, reader, writer, c, in_csv, csv_name, column_text, key_text};
  }

  void csv_column(std::vector<std::string>& out) const {
    if (in_csv) out.emplace_back(csv_name.empty() ? key : csv_name);
  }
  void csv_field(std::vector<std::string>& out, const Owner& o) const {
    if (in_csv) out.push_back(csv_text(o.*member));
  }
  void csv_doc(std::vector<ColumnDoc>& out) const {
    if (in_csv)
      out.push_back({csv_name.empty() ? key : csv_name, csv_type<M>(), column_text.meaning,
                     column_text.units});
  }

  // A member written by its own writer has no type of its member's: key_doc(type, meaning).
  void key_doc_row(std::vector<KeyDoc>& out) const {
    std::string type(key_text.type);
    if (type.empty() && std::is_same_v<Writer, WriteByValue>) type = json_type<M>();
    out.push_back({std::string(key), std::move(type), std::string(key_text.meaning)});
  }

  template <class J>
  void write(J& j, const Owner& o) const {
    const M& v = o.*member;
    if constexpr (requires { v.empty(); })
      if (presence == Presence::NonEmpty && v.empty()) return;
    if constexpr (std::is_same_v<Writer, WriteByValue>) {
      j[std::string(key)] = write_value<J>(v);
    } else {
      J out;
      writer(out, v);
      j[std::string(key)] = std::move(out);
    }
  }

  template <class J>
  void read(const J& j, Owner& o) const {
    M& v = o.*member;
    if constexpr (std::is_same_v<Reader, ReadByField>) {
      if (presence == Presence::Required)
        field(j, key, v);
      else
        optional_field(j, key, v);
    } else {
      if (presence != Presence::Required && !(j.is_object() && j.contains(key))) return;
      // A reader whose value depends on the fields read before it gets the record too.
      if constexpr (std::is_invocable_v<const Reader&, const J&, std::string_view, M&,
                                        const Owner&>)
        reader(j, key, v, std::as_const(o));
      else
        reader(j, key, v);
    }
    if constexpr (!std::is_same_v<Check, NoCheck>) {
      try {
        check(std::as_const(v));
      } catch (SchemaError& e) {
        e.prefix_key(key);
        throw;
      }
    }
  }
};

template <class Owner, class M>
constexpr Field<Owner, M> key(std::string_view name, M Owner::*member) {
  return {name, member};
}

// A key whose value is always `value` (a file's own format, such as extensions.json's):
// written as it, read as a text that `check(text)` refuses unless it is one this vaup reads.
template <class Check>
struct ConstantKey {
  std::string_view key;
  std::string_view value;
  Check check;

  void key_doc_row(std::vector<KeyDoc>& out) const {
    out.push_back({std::string(key), "string", "`" + std::string(value) + "`"});
  }
  template <class J, class Owner>
  void write(J& j, const Owner&) const {
    j[std::string(key)] = value;
  }
  template <class J, class Owner>
  void read(const J& j, Owner&) const {
    std::string text;
    field(j, key, text);
    try {
      check(std::as_const(text));
    } catch (SchemaError& e) {
      e.prefix_key(key);
      throw;
    }
  }
};

template <class Check>
constexpr ConstantKey<Check> constant_key(std::string_view name, std::string_view value,
                                          Check check) {
  return {name, value, check};
}

// The file's "format": written as kDatasetFormat, read by read_format (format.hpp) with
// `rewrite` saying how to write the file again.
struct FormatKey {
  std::string_view rewrite;
  OlderFormats older = OlderFormats::None;

  void key_doc_row(std::vector<KeyDoc>& out) const {
    out.push_back({"format", "string", "`" + std::string(kDatasetFormat) + "`"});
  }
  template <class J, class Owner>
  void write(J& j, const Owner&) const {
    j["format"] = kDatasetFormat;
  }
  template <class J, class Owner>
  void read(const J& j, Owner&) const {
    read_format(j, rewrite, older);
  }
};

constexpr FormatKey format_key(std::string_view rewrite = {},
                               OlderFormats older = OlderFormats::None) {
  return {rewrite, older};
}

// --- known keys ----------------------------------------------------------------------------

// The keys an entry reads from its record's object, declared by each entry kind: a member
// field, a constant key and a nested object their key, the format "format", a custom key the
// keys it names, a record check none. A record's reader refuses any other key, so the keys it
// knows are its table's and a kind of entry that does not say which keys it reads does not
// compile. A value that is a map by design (its keys are data, such as verification.json's
// "method") is read by its field's reader and stays open.
template <class Owner, class M, class Reader, class Writer, class Check>
void add_known_keys(std::vector<std::string_view>& out,
                    const Field<Owner, M, Reader, Writer, Check>& f) {
  out.push_back(f.key);
}
template <class Check>
void add_known_keys(std::vector<std::string_view>& out, const ConstantKey<Check>& k) {
  out.push_back(k.key);
}
inline void add_known_keys(std::vector<std::string_view>& out, const FormatKey&) {
  out.push_back("format");
}
template <class... Entries>
struct Nested;
template <class... Entries>
void add_known_keys(std::vector<std::string_view>& out, const Nested<Entries...>& n);
template <std::size_t N, class Write, class Read>
struct CustomKey;
template <std::size_t N, class Write, class Read>
void add_known_keys(std::vector<std::string_view>& out, const CustomKey<N, Write, Read>& k);
template <class Check>
struct RecordCheck;
template <class Check>
void add_known_keys(std::vector<std::string_view>&, const RecordCheck<Check>&) {}

// The keys the entries of a table read, in the table's order.
template <class... Entries>
std::vector<std::string_view> known_keys(const std::tuple<Entries...>& entries) {
  std::vector<std::string_view> out;
  std::apply([&](const auto&... e) { (add_known_keys(out, e), ...); }, entries);
  return out;
}

// --- nested objects and custom keys --------------------------------------------------------

// A key whose value is an object of further fields of the same record ("counts": {"ours",
// "published"}); a problem inside it is named below the key ("counts.ours.mixed").
template <class... Entries>
struct Nested {
  std::string_view key;
  std::tuple<Entries...> entries;
  std::string_view meaning{};  // its codebook row's (key_doc); its type is object

  constexpr Nested key_doc(std::string_view words) const {
    Nested n = *this;
    n.meaning = words;
    return n;
  }
  void key_doc_row(std::vector<KeyDoc>& out) const {
    out.push_back({std::string(key), "object", std::string(meaning)});
  }

  template <class J, class Owner>
  void write(J& j, const Owner& o) const {
    J inner = J::object();
    std::apply([&](const auto&... e) { (e.write(inner, o), ...); }, entries);
    j[std::string(key)] = std::move(inner);
  }
  template <class J, class Owner>
  void read(const J& j, Owner& o) const {
    if (!j.is_object()) fail("expected an object");
    const auto it = j.find(key);
    try {
      if (it == j.end()) fail("missing");
      if (!it->is_object()) fail("expected an object");
      refuse_unknown_keys(*it, known_keys(entries));
      std::apply([&](const auto&... e) { (e.read(*it, o), ...); }, entries);
    } catch (SchemaError& e) {
      e.prefix_key(key);
      throw;
    }
  }
};

template <class... Entries>
constexpr Nested<Entries...> nested(std::string_view name, Entries... entries) {
  return {name, std::tuple<Entries...>{entries...}};
}

// A key that is not one member: `write(j, record)` writes it (or leaves it out), `read(j,
// record)` reads it, at its place in the table; `reads("key", ...)` names the keys it reads.
template <std::size_t N, class Write, class Read>
struct CustomKey {
  std::array<std::string_view, N> keys;  // the keys it reads (known_keys below)
  Write write_fn;
  Read read_fn;
  std::array<KeyText, N> texts{};  // each key's codebook words (key_doc), in keys' order

  // The type and meaning of each key it reads: key_doc({{"boolean", "..."}}).
  constexpr CustomKey key_doc(const KeyText (&words)[N]) const {
    CustomKey k = *this;
    for (std::size_t i = 0; i < N; ++i) k.texts[i] = words[i];
    return k;
  }
  void key_doc_row(std::vector<KeyDoc>& out) const {
    for (std::size_t i = 0; i < N; ++i)
      out.push_back(
          {std::string(keys[i]), std::string(texts[i].type), std::string(texts[i].meaning)});
  }

  template <class J, class Owner>
  void write(J& j, const Owner& o) const {
    write_fn(j, o);
  }
  template <class J, class Owner>
  void read(const J& j, Owner& o) const {
    read_fn(j, o);
  }
};

template <std::size_t N>
struct KeyNames {
  std::array<std::string_view, N> names;
};
template <class... Names>
constexpr KeyNames<sizeof...(Names)> reads(Names... names) {
  return {{std::string_view(names)...}};
}

template <std::size_t N, class Write, class Read>
constexpr CustomKey<N, Write, Read> custom_key(KeyNames<N> keys, Write w, Read r) {
  return {keys.names, w, r};
}

// A check of the record as read so far, run at its place in the table; `check(record)` names
// the key it refuses (fail_at).
template <class Check>
struct RecordCheck {
  Check check;

  void key_doc_row(std::vector<KeyDoc>&) const {}  // reads no key
  template <class J, class Owner>
  void write(J&, const Owner&) const {}
  template <class J, class Owner>
  void read(const J&, Owner& o) const {
    check(std::as_const(o));
  }
};

template <class Check>
constexpr RecordCheck<Check> check_record(Check c) {
  return {c};
}

template <class... Entries>
void add_known_keys(std::vector<std::string_view>& out, const Nested<Entries...>& n) {
  out.push_back(n.key);
}
template <std::size_t N, class Write, class Read>
void add_known_keys(std::vector<std::string_view>& out, const CustomKey<N, Write, Read>& k) {
  out.insert(out.end(), k.keys.begin(), k.keys.end());
}

// --- records written flat ------------------------------------------------------------------

// The fields of a base record `Part` of the record (dataset/row_key.hpp's RowKey) written and
// read flat in the record's own object, at this place in the table, by Part's table: one
// entry for keys that several records share, so each is declared once.
template <class Part>
struct Flat {
  void key_doc_row(std::vector<KeyDoc>& out) const {
    auto part = key_docs_of(Record<Part>::fields);
    out.insert(out.end(), part.begin(), part.end());
  }
  template <class J, class Owner>
  void write(J& j, const Owner& o) const {
    const Part& part = o;
    std::apply([&](const auto&... e) { (e.write(j, part), ...); }, Record<Part>::fields);
  }
  template <class J, class Owner>
  void read(const J& j, Owner& o) const {
    Part& part = o;
    std::apply([&](const auto&... e) { (e.read(j, part), ...); }, Record<Part>::fields);
  }
  void csv_column(std::vector<std::string>& out) const {
    const auto add = [&](const auto& e) {
      if constexpr (requires { e.csv_column(out); }) e.csv_column(out);
    };
    std::apply([&](const auto&... e) { (add(e), ...); }, Record<Part>::fields);
  }
  // Part's columns' codebook rows, so a column of a flat part has its row as any other.
  void csv_doc(std::vector<ColumnDoc>& out) const {
    const auto add = [&](const auto& e) {
      if constexpr (requires { e.csv_doc(out); }) e.csv_doc(out);
    };
    std::apply([&](const auto&... e) { (add(e), ...); }, Record<Part>::fields);
  }
  template <class Owner>
  void csv_field(std::vector<std::string>& out, const Owner& o) const {
    const Part& part = o;
    const auto add = [&](const auto& e) {
      if constexpr (requires { e.csv_field(out, part); }) e.csv_field(out, part);
    };
    std::apply([&](const auto&... e) { (add(e), ...); }, Record<Part>::fields);
  }
};

template <class Part>
constexpr Flat<Part> flat() {
  return {};
}

// Its keys are Part's.
template <class Part>
void add_known_keys(std::vector<std::string_view>& out, const Flat<Part>&) {
  std::apply([&](const auto&... e) { (add_known_keys(out, e), ...); }, Record<Part>::fields);
}

// Every entry kind says which rows it gives (key_doc_row), so one that does not compiles no
// codebook.
template <class... Entries>
std::vector<KeyDoc> key_docs_of(const std::tuple<Entries...>& entries) {
  std::vector<KeyDoc> out;
  std::apply([&](const auto&... e) { (e.key_doc_row(out), ...); }, entries);
  return out;
}

// --- records -------------------------------------------------------------------------------

template <class J, class T>
void write_record(J& j, const T& v) {
  j = J::object();
  std::apply([&](const auto&... e) { (e.write(j, v), ...); }, Record<T>::fields);
}

template <class E>
inline constexpr bool kReadsFormat = false;
template <>
inline constexpr bool kReadsFormat<FormatKey> = true;
template <class Check>
inline constexpr bool kReadsFormat<ConstantKey<Check>> = true;

// Reads the table's entries in order. The keys are checked against the table's once the
// format is read (when the table begins with it), so a file of another format is named by its
// format, and before any other entry, so a misspelt key is named as unknown, not as missing.
template <class J, class T>
void read_record(const J& j, T& v) {
  static const std::vector<std::string_view> known = known_keys(Record<T>::fields);
  bool checked = false;
  const auto read_entry = [&](const auto& e) {
    if constexpr (!kReadsFormat<std::decay_t<decltype(e)>>) {
      if (!checked) refuse_unknown_keys(j, known);
      checked = true;
    }
    e.read(j, v);
  };
  std::apply([&](const auto&... e) { (read_entry(e), ...); }, Record<T>::fields);
  if (!checked) refuse_unknown_keys(j, known);
}

// The CSV columns of record T, in the table's order: the keys of the fields marked csv().
template <class T>
std::vector<std::string> csv_columns() {
  std::vector<std::string> out;
  const auto add = [&](const auto& e) {
    if constexpr (requires { e.csv_column(out); }) e.csv_column(out);
  };
  std::apply([&](const auto&... e) { (add(e), ...); }, Record<T>::fields);
  return out;
}

// The fields of `v` under csv_columns<T>().
template <class T>
std::vector<std::string> csv_fields(const T& v) {
  std::vector<std::string> out;
  const auto add = [&](const auto& e) {
    if constexpr (requires { e.csv_field(out, v); }) e.csv_field(out, v);
  };
  std::apply([&](const auto&... e) { (add(e), ...); }, Record<T>::fields);
  return out;
}

}  // namespace vaup::dataset

// The to_json (into J: OrderedJson keeps the table's key order, Json sorts the keys) and the
// from_json of record T, derived from Record<T>::fields; in T's namespace, vaup::dataset.
#define VAUP_JSON_RECORD(J, T)                 \
  void to_json(J& j, const T& v) {             \
    ::vaup::dataset::write_record(j, v);       \
  }                                            \
  void from_json(const OrderedJson& j, T& v) { \
    ::vaup::dataset::read_record(j, v);        \
  }
