// The codebook (report/data/README.md) is derived: its column tables come from the CSVs' column
// entries (codebook_columns.hpp, doc() in the record tables), the committed file is that text,
// every header column of every CSV has its row and every row its column, and a column without
// its words is refused.
#include <boost/test/unit_test.hpp>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/codebook.hpp"
#include "dataset/codebook_columns.hpp"
#include "dataset/dataset.hpp"
#include "dataset/record.hpp"
#include "dataset_samples.hpp"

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

BOOST_AUTO_TEST_SUITE_END()
