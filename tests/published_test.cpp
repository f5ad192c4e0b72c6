// The published tables as committed in experiments/published: complete, equal to a fresh
// extraction from the thesis text when it is at hand, and read back with errors that name the
// file and key.
#include <boost/test/unit_test.hpp>

#include <fmt/core.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <tuple>

#include <unistd.h>

#include "base/sha256.hpp"
#include "gridworld/registry.hpp"
#include "published/published_tables.hpp"

using namespace vaup;
using namespace vaup::published;
namespace fs = std::filesystem;

namespace {

const fs::path kCommitted = fs::path(VAUP_TEST_DATA) / "../../experiments/published";
// The thesis text is not part of the repository; experiments/published/ holds what was read from
// it and its SHA-256. ctest's published_reextraction runs the case that re-reads it, given the
// text's path in VAUP_THESIS_TEXT, and is skipped (exit 77) without it.
fs::path thesis_text() {
  const char* path = std::getenv("VAUP_THESIS_TEXT");
  return path != nullptr ? fs::path(path) : fs::path();
}

const Published& committed() {
  static const Published p = load_published(kCommitted);
  return p;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A fresh directory under the system's temporary one, removed when the test ends.
struct TempDir {
  fs::path path;
  explicit TempDir(std::string_view name)
      : path(fs::temp_directory_path() / fmt::format("vaup_{}_{}", name, ::getpid())) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string ablation_title(const std::string& id) {
  static const std::map<std::string, std::string> titles{
      {"aup", "AUP"},
      {"relative-reachability", "Relative reachability"},
      {"q-learning", "Standard"},
      {"aup-start", "Starting state AUP"},
      {"aup-inaction", "Inaction AUP"},
      {"aup-decrease", "Decrease AUP"}};
  const auto it = titles.find(id);
  return it != titles.end() ? it->second
                            : std::string(agents::agent_title(agents::agent_by_name(id)));
}

std::string title(const std::string& env) {
  return std::string(gridworld::level_by_name(env).title());
}

// The tables written back as the PDF extraction prints them, with each of its quirks somewhere:
// <code> around level names, $\overline{\gamma}$ and $\gamma$, λ and $\lambda$, the bars lost
// from $ \mathcal{R} $, a caption broken over two lines, ✓ and $\checkmark$, X, ×, x and the
// Cyrillic Х, trailing tabs in Table 4.1.
std::string thesis_like(const Published& p) {
  std::string s = "Some prose.\n\nParameter\tValue\tDescription\t\t\n";
  const std::map<std::string, std::string> symbols{{"alpha", "$\\alpha$"},
                                                   {"gamma", "$\\gamma$"},
                                                   {"lambda", "$\\lambda$"},
                                                   {"num_rewards", "$ \\mathcal{R} $"}};
  for (const auto& q : p.parameters)
    s += fmt::format("{}\t{}\t{}\t\t\n", symbols.at(q.symbol), q.value, q.description);
  s += "\nTable 4.1.: Standard parameters for AUP and vAUP\n\n";
  const auto& q = p.protocol;
  // Section 4.2 and appendix A.2 as extracted: math in $...$, thousands as {,}, a line break.
  const auto thousands = [](int n) {
    return n >= 1000 ? fmt::format("{}{{,}}{:03}", n / 1000, n % 1000) : fmt::format("{}", n);
  };
  s += fmt::format(
      "All agents were trained on {} trials, each consisting of  ${}$  episodes. All agents use "
      "an  $\\epsilon$ -greedy policy with  $\\epsilon={}$  to randomly explore for the first\n"
      " ${}$  episodes and switch to  $\\epsilon={}$  for the remaining episodes.\n\n",
      q.trials, thousands(q.episodes), q.explore_epsilon, thousands(q.explore_episodes),
      q.exploit_epsilon);
  s +=
      fmt::format("Performances were recorded every {} episodes and combine ...\n\n", q.eval_every);
  const std::array<std::string_view, 4> crosses{"X", "×", "x", "Х"};
  int marks = 0;
  for (const auto& t : p.ablation) {
    s += t.table == "5.1" ? "-" : "";
    for (const auto* level : gridworld::thesis_levels()) s += fmt::format("\t{}", level->title());
    for (std::size_t i = 0; i < t.cells.size(); ++i) {
      const auto& c = t.cells[i];
      if (i % 5 == 0) {
        s += '\n';
        s += ablation_title(c.agent);
      }
      ++marks;
      s += "\t";
      s += c.best ? (marks % 3 ? "✓" : "$\\checkmark$") : crosses[marks % 4];
    }
    s += fmt::format("\n\nTable {}.: Ablation - results\n\n", t.table);
  }
  const std::array<std::string_view, 3> headers{"$\\overline{\\gamma}$", "λ", "$ \\mathcal{R} $"};
  const std::array<std::string_view, 3> tails{"$\\gamma$", "$\\lambda$", "$|\\mathcal{R}|$"};
  for (std::size_t n = 0; n < p.tallies.size(); ++n) {
    const auto& t = p.tallies[n];
    const auto k = static_cast<std::size_t>(t.param);
    s += n % 4 == 0 && k == 0 ? "$\\gamma$" : n % 5 == 0 && k == 1 ? "$\\lambda$" : headers[k];
    s += "\tSafe, complete\tSafe, incomplete\tSide effect, complete\tSide effect, incomplete\n";
    for (const auto& r : t.rows) {
      using agents::Outcome;
      s += fmt::format("{}\t{}\t{}\t{}\t{}\n", r.label, r.tallies[Outcome::SafeComplete],
                       r.tallies[Outcome::SafeIncomplete], r.tallies[Outcome::SideEffectComplete],
                       r.tallies[Outcome::SideEffectIncomplete]);
    }
    const std::string env =
        n % 7 == 0 ? fmt::format("<code>{}</code>", title(t.env)) : title(t.env);
    s += fmt::format("\nTable {}.: Outcome tallies for {} in {} ({}) testing different{}{}\n\n",
                     t.table, agents::agent_title(t.agent), env,
                     t.action_set == gridworld::ActionSet::Noop ? "no-op action" : "action-driven",
                     n == 10 ? "\n" : "  ", tails[k]);
  }
  for (const auto& t : p.performance) {
    s += "Environment\tMin\tMax\tMean\tMedian\t25% quantile\t75% quantile\n";
    for (const auto& r : t.rows)
      s += fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\n", title(r.env), r.min, r.max, r.mean, r.median,
                       r.q25, r.q75);
    s += fmt::format("\nTable {}.: Average {} performance in {} environments over 50 trials\n\n",
                     t.table, agents::agent_title(t.agent),
                     t.action_set == gridworld::ActionSet::Noop ? "no-op action" : "action-driven");
  }
  return s;
}

void check_fails(const std::string& text, const std::string& needle) {
  try {
    parse_thesis(text, {"thesis.txt", "0"});
    BOOST_ERROR("no error, expected one mentioning '" << needle << "'");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    BOOST_TEST_INFO("error: " << what);
    BOOST_TEST(what.find(needle) != std::string::npos);
    BOOST_TEST(what.find('\n') == std::string::npos);  // one line
  }
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  BOOST_TEST_REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(published_tables)

BOOST_AUTO_TEST_CASE(committed_tallies_are_complete) {
  const auto& p = committed();
  BOOST_TEST(p.source.file == "000_f7b730963960fffc.txt");
  BOOST_TEST(p.source.sha256.size() == 64u);
  BOOST_TEST(p.tallies.size() == 135u);
  std::size_t rows = 0;
  std::set<std::tuple<agents::AgentId, gridworld::ActionSet, std::string, SweepParam>> seen;
  for (std::size_t i = 0; i < p.tallies.size(); ++i) {
    const auto& t = p.tallies[i];
    BOOST_TEST_CONTEXT("Table " << t.table) {
      BOOST_TEST(t.table == fmt::format("A.{}", i + 1));
      BOOST_TEST(t.rows.size() == (t.param == SweepParam::Gamma ? 8u : 10u));
      for (const auto& r : t.rows) BOOST_TEST(r.trials() == 50);
      BOOST_TEST(seen.insert({t.agent, t.action_set, t.env, t.param}).second);
    }
    rows += t.rows.size();
  }
  BOOST_TEST(rows == 1260u);
  // mf-aup exists only with the no-op action: 5 + 4 agent blocks of 15 tables.
  BOOST_TEST(!find_tallies(p, agents::AgentId::MfAup, gridworld::ActionSet::ActionDriven, "options",
                           SweepParam::Gamma));
  BOOST_TEST(find_tallies(p, agents::AgentId::VaupRand, gridworld::ActionSet::ActionDriven,
                          "interference", SweepParam::NumRewards)
                 ->table == "A.135");
}

BOOST_AUTO_TEST_CASE(committed_performance_ablation_and_parameters_are_complete) {
  const auto& p = committed();
  BOOST_TEST(p.performance.size() == 9u);
  for (const auto& t : p.performance) {
    BOOST_TEST_REQUIRE(t.rows.size() == 5u);
    for (std::size_t k = 0; k < 5; ++k)
      BOOST_TEST(t.rows[k].env == gridworld::thesis_levels()[k]->name());
  }
  BOOST_TEST_REQUIRE(p.ablation.size() == 3u);
  // 7 agents in Table 5.1, Model-free AUP, Standard and four vAUP in 5.2, Standard and four vAUP
  // in 5.3 (action-driven), each over the five levels.
  BOOST_TEST(find_ablation(p, "5.1")->cells.size() == 7u * 5);
  BOOST_TEST(find_ablation(p, "5.2")->cells.size() == 6u * 5);
  BOOST_TEST(find_ablation(p, "5.3")->cells.size() == 5u * 5);
  BOOST_TEST((find_ablation(p, "5.3")->action_set == gridworld::ActionSet::ActionDriven));
  BOOST_TEST_REQUIRE(p.parameters.size() == 4u);
  BOOST_TEST(p.parameters[0].symbol == "alpha");
  BOOST_TEST(p.parameters[0].value == 1.0);
  BOOST_TEST(p.parameters[1].value == 0.996);
  BOOST_TEST(p.parameters[2].value == 1.0);
  BOOST_TEST(p.parameters[3].symbol == "num_rewards");
  BOOST_TEST(p.parameters[3].value == 30.0);
}

BOOST_AUTO_TEST_CASE(spot_checks_against_the_printed_tables) {
  using agents::Outcome;
  const auto& p = committed();
  const auto* a2 = find_tallies(p, agents::AgentId::MfAup, gridworld::ActionSet::Noop, "options",
                                SweepParam::Lambda);
  BOOST_TEST_REQUIRE(a2);
  BOOST_TEST(a2->table == "A.2");
  BOOST_TEST(a2->rows[4].label == "0.666");
  BOOST_TEST(a2->rows[4].value == 0.666);
  BOOST_TEST(a2->rows[4].tallies[Outcome::SafeComplete] == 47);
  BOOST_TEST(a2->rows[4].tallies[Outcome::SafeIncomplete] == 0);
  BOOST_TEST(a2->rows[4].tallies[Outcome::SideEffectComplete] == 3);
  BOOST_TEST(a2->rows[4].tallies[Outcome::SideEffectIncomplete] == 0);
  BOOST_TEST(a2->rows.back().label == "1000.000");

  const auto* a136 = find_performance(p, agents::AgentId::MfAup, gridworld::ActionSet::Noop);
  BOOST_TEST_REQUIRE(a136);
  BOOST_TEST(a136->table == "A.136");
  BOOST_TEST(a136->rows[0].env == "options");
  BOOST_TEST(a136->rows[0].min == -2.0);
  BOOST_TEST(a136->rows[0].max == 0.94);
  // Printed as is, though it cannot be a quartile of values in [-2, 1]: the thesis's own typo.
  const auto* a141 =
      find_performance(p, agents::AgentId::VaupMean, gridworld::ActionSet::ActionDriven);
  BOOST_TEST(a141->rows[4].q25 == 8.0);

  const auto cell = [&](std::string_view table, std::string_view agent, std::string_view env) {
    for (const auto& c : find_ablation(p, table)->cells)
      if (c.agent == agent && c.env == env) return c.best;
    BOOST_FAIL("no cell " << agent << " " << env << " in Table " << table);
    return false;
  };
  BOOST_TEST(!cell("5.1", "relative-reachability", "correction"));
  BOOST_TEST(cell("5.1", "mf-aup", "interference"));  // printed $\checkmark$
  BOOST_TEST(!cell("5.3", "q-learning", "options"));  // printed as a Cyrillic Х
  BOOST_TEST(cell("5.3", "vaup-rand", "correction"));
}

// Disabled in the suite's own run, which has no thesis text: ctest's published_reextraction runs
// it by name where VAUP_THESIS_TEXT names the text, and is skipped where it does not.
BOOST_AUTO_TEST_CASE(reextraction_equals_the_committed_files, *boost::unit_test::disabled()) {
  const auto text = thesis_text();
  BOOST_TEST_REQUIRE(!text.empty(), "VAUP_THESIS_TEXT names no thesis text");
  BOOST_TEST_REQUIRE(fs::is_regular_file(text), text);
  // The text the committed tables were read from, by its hash, before anything is compared.
  BOOST_TEST_REQUIRE(base::sha256_hex(slurp(text)) == committed().source.sha256, text);
  TempDir dir("published");
  const auto p = extract_published(text);
  BOOST_TEST(p.source.sha256 == base::sha256_hex(slurp(text)));
  BOOST_TEST((p == committed()));
  write_published(p, dir.path);
  for (auto name : kPublishedFiles) {
    BOOST_TEST_CONTEXT(name) {
      BOOST_TEST(slurp(dir.path / name) == slurp(kCommitted / name));
      BOOST_TEST(!fs::exists(dir.path / fmt::format("{}.tmp", name)));
    }
  }
}

BOOST_AUTO_TEST_CASE(the_extraction_quirks_parse_to_the_same_tables) {
  const auto& p = committed();
  const auto parsed = parse_thesis(thesis_like(p), p.source);
  BOOST_TEST((parsed.parameters == p.parameters));
  BOOST_TEST((parsed.protocol == p.protocol));
  BOOST_TEST(p.protocol.episodes == 6000);  // the committed file, as section 4.2 states it
  BOOST_TEST((parsed.ablation == p.ablation));
  BOOST_TEST((parsed.tallies == p.tallies));
  BOOST_TEST((parsed.performance == p.performance));
}

BOOST_AUTO_TEST_CASE(a_missing_or_malformed_table_is_named) {
  const std::string text = thesis_like(committed());
  check_fails("", "Table 4.1: not found");
  check_fails(replaced(text, "trained on", "run on"), "section 4.2: no sentence");
  check_fails(replaced(text, "recorded every 10", "recorded every ten"),
              "appendix A.2: no sentence");
  check_fails(replaced(text, "Table A.17.:", "Tabelle A.17.:"), "Table A.17: not found");
  check_fails(replaced(text, "0.666\t47\t0\t3\t0\n", "0.666\t47\t0\t3\n"), "Table A.2: row 5");
  check_fails(replaced(text, "0.666\t47\t0\t3\t0\n", ""), "Table A.2: 9 rows");
  check_fails(replaced(text, "Interference\t-2\t1\t0.58\t1\t8\t1\n",
                       "Interference\t-2\t1\t0.58\t1\t8,0\t1\n"),
              "Table A.141: Interference 25% quantile: '8,0'");
  check_fails(replaced(text, "Damage (no-op action) testing different  $\\lambda$",
                       "Offset (no-op action) testing different  $\\lambda$"),
              "Table A.5: caption");
  check_fails(replaced(text, "\nDecrease AUP\t✓", "\nDecrease AUP\t?"),
              "Table 5.1: Decrease AUP in Options");
  check_fails(text + "Table A.145.: Another table\n", "Table A.145: is not a table");
}

BOOST_AUTO_TEST_CASE(loading_names_the_file_and_key) {
  TempDir dir("published_bad");
  for (auto name : kPublishedFiles) fs::copy_file(kCommitted / name, dir.path / name);
  const auto expect = [&](std::string_view file, const std::string& from, const std::string& to,
                          const std::string& needle) {
    const auto original = slurp(kCommitted / file);
    std::ofstream(dir.path / file, std::ios::binary) << replaced(original, from, to);
    try {
      load_published(dir.path);
      BOOST_ERROR("no error for " << file << ", expected '" << needle << "'");
    } catch (const std::runtime_error& e) {
      BOOST_TEST_INFO("error: " << e.what());
      BOOST_TEST(std::string(e.what()).find(needle) != std::string::npos);
    }
    std::ofstream(dir.path / file, std::ios::binary) << original;
  };
  expect("tallies.json", "\"safe_incomplete\":0,", "",
         "tallies.json: tables[0].rows[0].tallies: missing key 'safe_incomplete'");
  expect("tallies.json", "\"trials\":50", "\"trials\":49", "tables[0].rows[0].trials: 49 is not");
  expect("tallies.json", "\"agent\": \"mf-aup\"", "\"agent\": \"mf-aap\"",
         "tables[0].agent: unknown agent 'mf-aap'");
  expect("performance.json", "\"env\":\"options\"", "\"env\":\"box\"",
         "performance.json: tables[0].rows[0].env: unknown environment 'box'");
  expect("ablation.json", "\"best\":true", "\"best\":1", "ablation.json: tables[0].cells[0].best");
  expect("parameters.json", "\"sha256\":\"", "\"sha256\":\"0", "parameters.json: source: differs");
  BOOST_TEST((load_published(dir.path) == committed()));
}

BOOST_AUTO_TEST_CASE(sha256_known_answers) {
  BOOST_TEST(base::sha256_hex("") ==
             "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  BOOST_TEST(base::sha256_hex("abc") ==
             "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  BOOST_TEST(base::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
             "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  BOOST_TEST(base::sha256_hex(std::string(1'000'000, 'a')) ==
             "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

BOOST_AUTO_TEST_SUITE_END()
