// The raw-results documents of experiments/published/raw/, read strictly: every key known,
// every value of its type and range, every block consistent with the others.
#include "published/raw_results.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <stdexcept>

#include "base/json_text.hpp"
#include "gridworld/registry.hpp"
#include "published/json_node.hpp"

namespace vaup::published {

namespace {

using nlohmann::json;

// The trials of every run: the rows of the first count table fix it for the document.
void check_trials(const JsonNode& at, int sum, int& trials) {
  if (trials == 0) trials = sum;
  if (sum != trials)
    at.fail(fmt::format("the counts sum to {}, the other rows' to {} trials", sum, trials));
}

// The document's header: its publication, repository, licence, count columns and evaluations.
void read_header(const JsonNode& root, RawResults& r) {
  root["format"].exactly(kRawFormat);
  r.publication = root["publication"].string();
  if (r.publication != "thesis-2022" && r.publication != "paper-2023")
    root["publication"].fail(
        fmt::format("unknown publication '{}' (valid: thesis-2022, paper-2023)", r.publication));
  r.repository = root["repository"].string();
  r.licence = root["licence"].string();
  const auto columns = root["count_columns"].items();
  if (columns.size() != kRawCountColumns.size())
    root["count_columns"].fail(
        fmt::format("{} columns, expected {}", columns.size(), kRawCountColumns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k) columns[k].exactly(kRawCountColumns[k]);
  r.evaluations = static_cast<int>(root["evaluations"].integer(1, 1'000'000));
}

std::size_t file_index(const RawResults& r, const JsonNode& at) {
  if (r.files.empty()) at.fail("no files to refer to");
  return static_cast<std::size_t>(at.integer(0, static_cast<std::int64_t>(r.files.size()) - 1));
}

RawCounts read_counts(const JsonNode& c, const RawResults& r, int& trials) {
  c.keys({"file", "agent", "action_set", "env", "param", "values", "rows"});
  RawCounts counts{file_index(r, c["file"]),
                   c["agent"].agent(),
                   c["action_set"].action_set(),
                   c["env"].env(),
                   c["param"].param(),
                   {},
                   {}};
  for (const JsonNode& v : c["values"].items()) counts.values.push_back(v.number());
  const auto rows = c["rows"].items();
  if (rows.size() != counts.values.size())
    c["rows"].fail(fmt::format("{} rows for {} values", rows.size(), counts.values.size()));
  for (const JsonNode& row : rows) {
    const auto cells = row.items();
    if (cells.size() != 4) row.fail(fmt::format("{} counts, expected 4", cells.size()));
    std::array<int, 4> a{};
    for (std::size_t k = 0; k < 4; ++k) a[k] = static_cast<int>(cells[k].integer(0, 1'000'000));
    check_trials(row, a[0] + a[1] + a[2] + a[3], trials);
    counts.rows.push_back(a);
  }
  return counts;
}

// One trial's curve, stored as one digit per evaluation (value + 2).
std::vector<std::int8_t> read_curve(const JsonNode& t, int evaluations) {
  const std::string s = t.string();
  if (static_cast<int>(s.size()) != evaluations)
    t.fail(fmt::format("{} evaluations, expected {}", s.size(), evaluations));
  std::vector<std::int8_t> curve(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k] < '0' || s[k] > '3')
      t.fail(fmt::format("character {} is '{}', not a digit 0-3 (value + 2)", k, s[k]));
    curve[k] = static_cast<std::int8_t>(s[k] - '0' - 2);
  }
  return curve;
}

RawPerformance read_performance(const JsonNode& p, const RawResults& r, int trials) {
  p.keys({"file", "agent", "action_set", "env", "trials"});
  RawPerformance perf{file_index(r, p["file"]),
                      p["agent"].agent(),
                      p["action_set"].action_set(),
                      p["env"].env(),
                      {}};
  const auto curves = p["trials"].items();
  if (trials != 0 && static_cast<int>(curves.size()) != trials)
    p["trials"].fail(fmt::format("{} trials, the counts' rows sum to {}", curves.size(), trials));
  for (const JsonNode& t : curves) perf.trials.push_back(read_curve(t, r.evaluations));
  return perf;
}

}  // namespace

RawResults parse_raw_results(std::string_view text, const std::string& file) {
  const json doc = parse_json_text(text, file);
  const JsonNode root(doc, file, "");
  root.keys({"format", "publication", "repository", "licence", "count_columns", "evaluations",
             "files", "counts", "performance"});
  RawResults r;
  read_header(root, r);
  for (const JsonNode& f : root["files"].items()) {
    f.keys({"commit", "path", "sha256"});
    r.files.push_back({f["commit"].hex(40), f["path"].string(), f["sha256"].hex(64)});
  }
  int trials = 0;
  for (const JsonNode& c : root["counts"].items()) {
    auto counts = read_counts(c, r, trials);
    if (find_raw_counts(r, counts.agent, counts.action_set, counts.env, counts.param))
      c.fail("a second table of this agent, action set, level and parameter");
    r.counts.push_back(std::move(counts));
  }
  for (const JsonNode& p : root["performance"].items()) {
    auto perf = read_performance(p, r, trials);
    if (find_raw_performance(r, perf.agent, perf.action_set, perf.env))
      p.fail("a second block of this agent, action set and level");
    r.performance.push_back(std::move(perf));
  }
  return r;
}

RawResults load_raw_results(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(name + ": cannot be read: " + std::strerror(errno));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw std::runtime_error(name + ": cannot be read: " + std::strerror(errno));
  return parse_raw_results(text, name);
}

const RawCounts* find_raw_counts(const RawResults& r, agents::AgentId agent,
                                 gridworld::ActionSet set, std::string_view env,
                                 study::SweepParam param) {
  for (const auto& c : r.counts)
    if (c.agent == agent && c.action_set == set && c.env == env && c.param == param) return &c;
  return nullptr;
}

const RawPerformance* find_raw_performance(const RawResults& r, agents::AgentId agent,
                                           gridworld::ActionSet set, std::string_view env) {
  for (const auto& p : r.performance)
    if (p.agent == agent && p.action_set == set && p.env == env) return &p;
  return nullptr;
}

}  // namespace vaup::published
