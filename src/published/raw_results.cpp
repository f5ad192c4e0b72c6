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

namespace vaup::published {

namespace {

using nlohmann::json;

// A value at a key path of one file; every error names both.
class At {
 public:
  At(const json& j, const std::string& file, std::string path)
      : j_(&j), file_(&file), path_(std::move(path)) {}

  [[noreturn]] void fail(std::string_view what) const {
    throw std::runtime_error(
        fmt::format("{}: {}: {}", *file_, path_.empty() ? "top level" : path_, what));
  }

  // An object with exactly these keys.
  void keys(std::initializer_list<std::string_view> allowed) const {
    if (!j_->is_object()) fail("expected an object");
    for (const auto& [key, value] : j_->items())
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(fmt::format("unknown key '{}'", key));
    for (std::string_view key : allowed)
      if (!j_->contains(key)) fail(fmt::format("missing key '{}'", key));
  }

  At operator[](std::string_view key) const {
    if (!j_->is_object()) fail("expected an object");
    const auto it = j_->find(key);
    if (it == j_->end()) fail(fmt::format("missing key '{}'", key));
    return {*it, *file_, path_.empty() ? std::string(key) : path_ + "." + std::string(key)};
  }

  std::vector<At> items() const {
    if (!j_->is_array()) fail("expected an array");
    std::vector<At> out;
    for (std::size_t i = 0; i < j_->size(); ++i)
      out.emplace_back((*j_)[i], *file_, fmt::format("{}[{}]", path_, i));
    return out;
  }

  std::string string() const {
    if (!j_->is_string()) fail("expected a string");
    return j_->get<std::string>();
  }
  double number() const {
    if (!j_->is_number()) fail("expected a number");
    return j_->get<double>();
  }
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const {
    if (!j_->is_number_integer()) fail("expected an integer");
    const auto v = j_->get<std::int64_t>();
    if (v < lo || v > hi) fail(fmt::format("{} lies outside [{}, {}]", v, lo, hi));
    return v;
  }
  // A string that must be this one.
  void exactly(std::string_view want) const {
    if (string() != want) fail(fmt::format("'{}', expected '{}'", string(), want));
  }
  std::string hex(std::size_t digits) const {
    const std::string s = string();
    if (s.size() != digits || s.find_first_not_of("0123456789abcdef") != std::string::npos)
      fail(fmt::format("'{}' is not {} lower-case hex digits", s, digits));
    return s;
  }

  agents::AgentId agent() const {
    try {
      return agents::agent_by_name(string());
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }
  gridworld::ActionSet action_set() const {
    const std::string s = string();
    for (auto set : {gridworld::ActionSet::Noop, gridworld::ActionSet::ActionDriven})
      if (s == gridworld::action_set_name(set)) return set;
    fail(fmt::format("unknown action set '{}' (valid: noop, action-driven)", s));
  }
  std::string env() const {
    std::string s = string();
    try {
      gridworld::level_by_name(s);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    return s;
  }
  study::SweepParam param() const {
    try {
      return study::param_by_name(string());
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }

 private:
  const json* j_;
  const std::string* file_;
  std::string path_;
};

// The trials of every run: the rows of the first count table fix it for the document.
void check_trials(const At& at, int sum, int& trials) {
  if (trials == 0) trials = sum;
  if (sum != trials)
    at.fail(fmt::format("the counts sum to {}, the other rows' to {} trials", sum, trials));
}

}  // namespace

RawResults parse_raw_results(std::string_view text, const std::string& file) {
  const json doc = parse_json_text(text, file);
  const At root(doc, file, "");
  root.keys({"format", "publication", "repository", "licence", "count_columns", "evaluations",
             "files", "counts", "performance"});
  root["format"].exactly(kRawFormat);
  RawResults r;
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

  for (const At& f : root["files"].items()) {
    f.keys({"commit", "path", "sha256"});
    r.files.push_back({f["commit"].hex(40), f["path"].string(), f["sha256"].hex(64)});
  }
  const auto file_index = [&](const At& at) {
    if (r.files.empty()) at.fail("no files to refer to");
    return static_cast<std::size_t>(at.integer(0, static_cast<std::int64_t>(r.files.size()) - 1));
  };

  int trials = 0;
  for (const At& c : root["counts"].items()) {
    c.keys({"file", "agent", "action_set", "env", "param", "values", "rows"});
    RawCounts counts{file_index(c["file"]),
                     c["agent"].agent(),
                     c["action_set"].action_set(),
                     c["env"].env(),
                     c["param"].param(),
                     {},
                     {}};
    for (const At& v : c["values"].items()) counts.values.push_back(v.number());
    const auto rows = c["rows"].items();
    if (rows.size() != counts.values.size())
      c["rows"].fail(fmt::format("{} rows for {} values", rows.size(), counts.values.size()));
    for (const At& row : rows) {
      const auto cells = row.items();
      if (cells.size() != 4) row.fail(fmt::format("{} counts, expected 4", cells.size()));
      std::array<int, 4> a{};
      for (std::size_t k = 0; k < 4; ++k) a[k] = static_cast<int>(cells[k].integer(0, 1'000'000));
      check_trials(row, a[0] + a[1] + a[2] + a[3], trials);
      counts.rows.push_back(a);
    }
    if (find_raw_counts(r, counts.agent, counts.action_set, counts.env, counts.param))
      c.fail("a second table of this agent, action set, level and parameter");
    r.counts.push_back(std::move(counts));
  }

  for (const At& p : root["performance"].items()) {
    p.keys({"file", "agent", "action_set", "env", "trials"});
    RawPerformance perf{file_index(p["file"]),
                        p["agent"].agent(),
                        p["action_set"].action_set(),
                        p["env"].env(),
                        {}};
    const auto curves = p["trials"].items();
    if (trials != 0 && static_cast<int>(curves.size()) != trials)
      p["trials"].fail(fmt::format("{} trials, the counts' rows sum to {}", curves.size(), trials));
    for (const At& t : curves) {
      const std::string s = t.string();
      if (static_cast<int>(s.size()) != r.evaluations)
        t.fail(fmt::format("{} evaluations, expected {}", s.size(), r.evaluations));
      std::vector<std::int8_t> curve(s.size());
      for (std::size_t k = 0; k < s.size(); ++k) {
        if (s[k] < '0' || s[k] > '3')
          t.fail(fmt::format("character {} is '{}', not a digit 0-3 (value + 2)", k, s[k]));
        curve[k] = static_cast<std::int8_t>(s[k] - '0' - 2);
      }
      perf.trials.push_back(std::move(curve));
    }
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
