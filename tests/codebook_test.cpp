// The codebook (report/data/README.md) is derived: its column tables come from the CSVs' column
// entries (codebook_columns.hpp, doc() in the record tables) and its key tables from the JSON
// records' entries (key_doc()), the committed file is that text, every header column of every
// CSV has its row and every row its column, every key a file is written with has its row, and a
// column or key without its words is refused.
#include <boost/test/unit_test.hpp>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/codebook.hpp"
#include "dataset/codebook_columns.hpp"
#include "dataset/dataset.hpp"
#include "dataset/record.hpp"
#include "dataset/verification.hpp"
#include "dataset_samples.hpp"
#include "gridworld/action.hpp"

using namespace vaup;

namespace {

std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> out;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The cells of a Markdown table row as GitHub splits it: at every `|` not escaped.
std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '|' && row[i - 1] != '\\') {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return out;
}

// The first cells (unquoted from their code span) of the column table under the heading
// `title` of the codebook.
std::vector<std::string> table_columns(std::string_view book, const std::string& title) {
  const auto lines = lines_of(book);
  std::vector<std::string> out;
  bool in_section = false, in_table = false;
  for (const auto& l : lines) {
    if (l.starts_with("## ")) {
      in_section = l == "## " + title;
      in_table = false;
    } else if (in_section && l == "| column | type | meaning | units / encoding |") {
      in_table = true;
    } else if (in_table && l.starts_with("| `")) {
      const auto end = l.find('`', 3);
      out.push_back(l.substr(3, end - 3));
    } else if (in_table && !l.starts_with("|")) {
      in_table = false;
    }
  }
  return out;
}

// The first cells of the key tables (`| key |` or `| row key |`, as `head` says) under the
// heading `title`.
std::set<std::string> table_keys(std::string_view book, const std::string& title,
                                 const std::string& head) {
  std::set<std::string> out;
  bool in_section = false, in_table = false;
  for (const auto& l : lines_of(book)) {
    if (l.starts_with("## ")) {
      in_section = l == "## " + title;
      in_table = false;
    } else if (in_section && l == "| " + head + " | type | meaning |") {
      in_table = true;
    } else if (in_table && l.starts_with("| `")) {
      out.insert(l.substr(3, l.find('`', 3) - 3));
    } else if (in_table && !l.starts_with("|")) {
      in_table = false;
    }
  }
  return out;
}

std::set<std::string> keys_of(const dataset::Json& object) {
  std::set<std::string> out;
  for (const auto& [k, v] : object.items()) out.insert(k);
  return out;
}

// Every key of `written` (an object) is one of `rows`.
void check_documented(const std::set<std::string>& written, const std::set<std::string>& rows,
                      const std::string& where) {
  BOOST_TEST_REQUIRE(!rows.empty(), where << ": no key table");
  for (const auto& k : written) BOOST_TEST(rows.contains(k), where << ": key '" << k << "'");
}

std::vector<std::string> header_of(const std::string& csv) {
  std::vector<std::string> out;
  const auto line = csv.substr(0, csv.find("\r\n"));
  std::istringstream in(line);
  for (std::string c; std::getline(in, c, ',');) out.push_back(c);
  return out;
}

std::vector<std::string> without_unit_columns(std::vector<std::string> header) {
  const auto unit = dataset::unit_columns();
  BOOST_TEST_REQUIRE(header.size() >= unit.size());
  BOOST_TEST(std::vector<std::string>(header.begin(), header.begin() + unit.size()) == unit,
             boost::test_tools::per_element());
  return {header.begin() + static_cast<std::ptrdiff_t>(unit.size()), header.end()};
}

// A record of one column of each type the codebook names, and one without its words.
struct Sample {
  double number = 0;
  int integer = 0;
  std::uint64_t big = 0;
  bool flag = false;
  std::string text;
};
struct Undocumented {
  int count = 0;
  int hidden = 0;
};
// A record whose first columns are a part's, written flat (as RowKey is).
struct ColumnsPart {
  int trials = 0;
};
struct WithColumnsPart : ColumnsPart {
  int episodes = 0;
};

// A record with an entry of every kind and a key of every type the codebook derives, and two
// whose keys lack their words.
struct Inner {
  int n = 0;
};
struct Place {
  std::string where;
};
struct Keyed : Place {
  std::optional<double> maybe;
  std::vector<double> curve;
  std::vector<std::string> names;
  std::vector<Inner> list;
  bool flag = false;
  std::string text;
  std::uint64_t big = 0;
  gridworld::ActionSet set = gridworld::ActionSet::Noop;
  Inner inner;
  std::optional<Inner> extra;
  int a = 0, b = 0;
  double x = 0, y = 0;
};
struct UndocumentedCustom {
  double x = 0;
};
struct UntypedWriter {
  std::vector<std::string> pairs;  // written as an object by its own writer
};
void write_pairs(dataset::Json& out, const std::vector<std::string>&) {
  out = dataset::Json::object();
}

}  // namespace

namespace vaup::dataset {
template <>
struct Record<Sample> {
  using T = Sample;
  static constexpr auto fields =
      std::tuple{key("number", &T::number).csv().doc("a number", "share"),
                 key("integer", &T::integer).csv("count").doc("a count", "count"),
                 key("big", &T::big).csv().doc("a seed", "0 to 2^64 − 1"),
                 key("flag", &T::flag).csv().doc("a flag", "`true` / `false`"),
                 key("text", &T::text).csv().doc("a name", "id")};
};
template <>
struct Record<Place> {
  using T = Place;
  static constexpr auto fields = std::tuple{key("where", &T::where).key_doc("a place")};
};
template <>
struct Record<Keyed> {
  using T = Keyed;
  static constexpr auto fields =
      std::tuple{format_key(),
                 key("maybe", &T::maybe).optional().key_doc("a number or none"),
                 key("curve", &T::curve).key_doc("numbers"),
                 key("names", &T::names).key_doc("names"),
                 key("list", &T::list).key_doc("records"),
                 key("flag", &T::flag).key_doc("a flag"),
                 key("text", &T::text).key_doc("a text"),
                 key("big", &T::big).key_doc("a seed"),
                 key("set", &T::set).key_doc("an id"),
                 key("inner", &T::inner).key_doc("a record"),
                 key("extra", &T::extra).optional().key_doc("a record or none"),
                 flat<Place>(),
                 nested("pair", key("a", &T::a), key("b", &T::b)).key_doc("`a` and `b`"),
                 custom_key(
                     reads("x", "y"), [](Json&, const T&) {}, [](const OrderedJson&, T&) {})
                     .key_doc({{"number", "x | y"}, {"number or null", "y"}}),
                 check_record([](const T&) {})};
};
template <>
struct Record<UndocumentedCustom> {
  using T = UndocumentedCustom;
  static constexpr auto fields = std::tuple{custom_key(
      reads("x"), [](Json&, const T&) {}, [](const OrderedJson&, T&) {})};
};
template <>
struct Record<UntypedWriter> {
  using T = UntypedWriter;
  static constexpr auto fields =
      std::tuple{key("pairs", &T::pairs).write_by(&write_pairs).key_doc("each name's text")};
};
template <>
struct Record<ColumnsPart> {
  using T = ColumnsPart;
  static constexpr auto fields = std::tuple{key("trials", &T::trials).csv().doc("trials", "count")};
};
template <>
struct Record<WithColumnsPart> {
  using T = WithColumnsPart;
  static constexpr auto fields =
      std::tuple{flat<ColumnsPart>(), key("episodes", &T::episodes).csv().doc("episodes", "count")};
};
template <>
struct Record<Undocumented> {
  using T = Undocumented;
  static constexpr auto fields =
      std::tuple{key("hidden", &T::hidden), key("count", &T::count).csv()};
};
}  // namespace vaup::dataset

BOOST_AUTO_TEST_SUITE(codebook)

BOOST_AUTO_TEST_CASE(the_committed_codebook_is_the_derived_one) {
  const std::string path = VAUP_SOURCE_DIR "/report/data/README.md";
  std::ifstream in(path, std::ios::binary);
  BOOST_TEST_REQUIRE(in.good(), path << ": cannot be read");
  const std::string committed{std::istreambuf_iterator<char>(in), {}};
  const std::string derived{dataset::codebook()};
  if (committed == derived) return;
  const auto a = lines_of(committed), b = lines_of(derived);
  std::size_t k = 0;
  while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
  BOOST_ERROR(path << " is not the codebook this vaup derives (src/dataset/codebook.md.in and the"
                   << " CSVs' doc() entries); first difference at line " << k + 1
                   << ":\n  committed: " << (k < a.size() ? a[k] : "(end)")
                   << "\n  derived:   " << (k < b.size() ? b[k] : "(end)")
                   << "\n`cmake --build build --target codebook` writes the derived one.");
}

BOOST_AUTO_TEST_CASE(every_csv_column_has_its_row_under_its_file) {
  const auto book = dataset::codebook();
  const auto d = test::sample_dataset();
  BOOST_TEST_REQUIRE(d.performance.has_value());
  BOOST_TEST(table_columns(book, "The unit columns") == dataset::unit_columns(),
             boost::test_tools::per_element());
  BOOST_TEST(table_columns(book, "`counts.csv`") ==
                 without_unit_columns(header_of(dataset::counts_csv(d.counts))),
             boost::test_tools::per_element());
  BOOST_TEST(table_columns(book, "`performance.csv`") ==
                 without_unit_columns(header_of(dataset::performance_csv(*d.performance))),
             boost::test_tools::per_element());
  BOOST_TEST(table_columns(book, "`curves.csv`") == header_of(dataset::curves_csv(*d.performance)),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(every_table_row_has_the_cells_of_its_header) {
  // A `|` left bare in a cell splits it: GitHub then drops the cells past the header's.
  std::size_t header = 0;
  int rows = 0;
  for (const auto& l : lines_of(dataset::codebook())) {
    if (!l.starts_with("|")) {
      header = 0;
      continue;
    }
    const auto n = cells_of(l).size();
    if (header == 0) header = n;
    BOOST_TEST(n == header, l);
    ++rows;
  }
  BOOST_TEST(rows > 100);
}

BOOST_AUTO_TEST_CASE(a_column_row_is_its_name_type_meaning_and_units) {
  const auto docs = dataset::csv_docs<Sample>();
  BOOST_TEST_REQUIRE(docs.size() == 5U);
  // The type as the member's: what csv_text writes it as.
  BOOST_TEST(docs[0].type == "number");
  BOOST_TEST(docs[1].type == "integer");
  BOOST_TEST(docs[1].name == "count");  // the column's name, not the key
  BOOST_TEST(docs[2].type == "integer");
  BOOST_TEST(docs[3].type == "boolean");
  BOOST_TEST(docs[4].type == "string");
  BOOST_TEST(dataset::column_table(docs) ==
             "| column | type | meaning | units / encoding |\n"
             "|---|---|---|---|\n"
             "| `number` | number | a number | share |\n"
             "| `count` | integer | a count | count |\n"
             "| `big` | integer | a seed | 0 to 2^64 − 1 |\n"
             "| `flag` | boolean | a flag | `true` / `false` |\n"
             "| `text` | string | a name | id |");
}

BOOST_AUTO_TEST_CASE(a_flat_part_s_columns_have_their_rows_at_its_place) {
  BOOST_TEST(
      dataset::csv_columns<WithColumnsPart>() == (std::vector<std::string>{"trials", "episodes"}),
      boost::test_tools::per_element());
  const auto docs = dataset::csv_docs<WithColumnsPart>();
  BOOST_TEST_REQUIRE(docs.size() == 2U);
  BOOST_TEST(docs[0].name == "trials");
  BOOST_TEST(docs[1].name == "episodes");
}

BOOST_AUTO_TEST_CASE(a_bar_in_a_cell_is_escaped) {
  const std::string table =
      dataset::column_table({{"num_rewards", "integer", "|R|, the number", "count"}});
  BOOST_TEST(table.substr(table.rfind('\n') + 1) ==
             "| `num_rewards` | integer | \\|R\\|, the number | count |");
}

BOOST_AUTO_TEST_CASE(a_csv_column_without_its_words_is_refused) {
  try {
    dataset::csv_docs<Undocumented>();
    BOOST_ERROR("a CSV column without doc() was given a row");
  } catch (const std::logic_error& e) {
    BOOST_TEST(std::string(e.what()) ==
               "CSV column 'count' has no codebook row: give its field a doc(meaning, units)");
  }
}

BOOST_AUTO_TEST_CASE(a_key_row_is_its_key_type_and_meaning_in_the_table_order) {
  const auto docs = dataset::key_docs<Keyed>();
  std::vector<std::string> names, types;
  for (const auto& d : docs) {
    names.push_back(d.name);
    types.push_back(d.type);
  }
  // One row per key the reader knows, in the table's order: a flat record's and a custom key's
  // keys at their place, a nested object as one key, a record check none.
  const auto known = dataset::known_keys(dataset::Record<Keyed>::fields);
  BOOST_TEST(names == std::vector<std::string>(known.begin(), known.end()),
             boost::test_tools::per_element());
  // The type as the member's: what write_value writes it as.
  const std::vector<std::string> expected{"string",           // format
                                          "number or null",   // std::optional<double>
                                          "list of numbers",  // std::vector<double>
                                          "list",             // std::vector<std::string>
                                          "list",             // std::vector<Inner>
                                          "boolean",
                                          "string",
                                          "integer",         // std::uint64_t
                                          "string",          // an id, by its name
                                          "object",          // a record
                                          "object or null",  // std::optional<Inner>
                                          "string",          // the flat record's text
                                          "object",          // nested
                                          "number",
                                          "number or null"};
  BOOST_TEST(types == expected, boost::test_tools::per_element());
  BOOST_TEST(docs[0].meaning == "`" + std::string(dataset::kDatasetFormat) + "`");
  BOOST_TEST(dataset::key_table("row key", {docs.begin() + 11, docs.end()}) ==
             "| row key | type | meaning |\n"
             "|---|---|---|\n"
             "| `where` | string | a place |\n"
             "| `pair` | object | `a` and `b` |\n"
             "| `x` | number | x \\| y |\n"
             "| `y` | number or null | y |");
}

BOOST_AUTO_TEST_CASE(a_json_key_without_its_words_is_refused) {
  const auto refused = [](auto docs, const std::string& message) {
    try {
      docs();
      BOOST_ERROR("a key without its words was given a row");
    } catch (const std::logic_error& e) {
      BOOST_TEST(std::string(e.what()) == message);
    }
  };
  refused(dataset::key_docs<Undocumented>,
          "JSON key 'hidden' has no codebook row: give its entry a key_doc(meaning)");
  refused(dataset::key_docs<UndocumentedCustom>,
          "JSON key 'x' has no codebook row: give its entry a key_doc(type, meaning)");
  // A member written by its own writer has no type of its member's to print.
  refused(dataset::key_docs<UntypedWriter>,
          "JSON key 'pairs' has no codebook row: give its entry a key_doc(type, meaning)");
}

BOOST_AUTO_TEST_CASE(every_key_a_file_is_written_with_has_its_row_under_its_file) {
  const auto book = dataset::codebook();
  const auto d = test::sample_dataset();
  BOOST_TEST_REQUIRE(d.performance.has_value());
  BOOST_TEST_REQUIRE(d.provenance.has_value());
  BOOST_TEST_REQUIRE(d.ablation.has_value());
  const auto counts = dataset::Json::parse(dataset::counts_json(d.counts));
  check_documented(keys_of(counts), table_keys(book, "`counts.json`", "key"), "counts.json");
  check_documented(keys_of(counts.at("rows").at(0)), table_keys(book, "`counts.json`", "row key"),
                   "counts.json rows");
  for (const bool curves : {true, false}) {
    const auto perf = dataset::Json::parse(dataset::performance_json(*d.performance, curves));
    check_documented(keys_of(perf), table_keys(book, "`performance.json`", "key"),
                     "performance.json");
    check_documented(keys_of(perf.at("rows").at(0)),
                     table_keys(book, "`performance.json`", "row key"), "performance.json rows");
  }
  auto partial = *d.provenance;
  partial.sections = {"s5.2"};
  partial.only = "counts";
  for (const auto& p : {*d.provenance, partial})
    check_documented(keys_of(dataset::Json::parse(dataset::provenance_json(p))),
                     table_keys(book, "`provenance.json`", "key"), "provenance.json");
  const auto ablation = dataset::Json::parse(dataset::ablation_json(*d.ablation));
  check_documented(keys_of(ablation), table_keys(book, "`ablation.json`", "key"), "ablation.json");
  BOOST_TEST_REQUIRE(!ablation.at("tables").empty());
  const auto& table = ablation.at("tables").at(0);
  check_documented(keys_of(table), table_keys(book, "`ablation.json`", "table key"),
                   "ablation.json tables");
  BOOST_TEST_REQUIRE(!table.at("cells").empty());
  check_documented(keys_of(table.at("cells").at(0)),
                   table_keys(book, "`ablation.json`", "cell key"), "ablation.json cells");
  check_documented(keys_of(dataset::Json::parse(dataset::manifest_json(
                       dataset::make_manifest({{"counts.json", "{}"}}, "0123456789abcdef")))),
                   table_keys(book, "`manifest.json`", "key"), "manifest.json");
  // Every key of verification.json is written, an absent optional as null: each row is one.
  const auto verification =
      keys_of(dataset::Json::parse(dataset::verification_json(dataset::Verification{})));
  BOOST_TEST(verification == table_keys(book, "`verification.json`", "key"),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_SUITE_END()
