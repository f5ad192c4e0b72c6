#include "report/report_dataset.hpp"

#include <fmt/core.h>

#include <fstream>
#include <functional>

#include "agents/agent_id.hpp"
#include "agents/planning/planner_id.hpp"
#include "gridworld/registry.hpp"

namespace vaup::report {

// Ordered: the verification's method is shown key by key as written.
using json = nlohmann::ordered_json;

namespace {

// A JSON value with where it came from, so every error names the file and the key path.
class Node {
 public:
  Node(const json& j, const std::string& file, std::string path)
      : j_(j), file_(file), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ReportInputError(
        fmt::format("{}: key '{}': {}", file_, path_.empty() ? "." : path_, what));
  }

  bool has(const char* key) const { return j_.is_object() && j_.contains(key); }
  Node at(const char* key) const {
    if (!j_.is_object()) fail("expected an object");
    const auto it = j_.find(key);
    const std::string path = path_.empty() ? key : path_ + "." + key;
    if (it == j_.end()) Node(j_, file_, path).fail("missing");
    return Node(*it, file_, path);
  }
  std::vector<Node> items() const {
    if (!j_.is_array()) fail("expected a list");
    std::vector<Node> out;
    for (std::size_t i = 0; i < j_.size(); ++i)
      out.emplace_back(j_[i], file_, fmt::format("{}[{}]", path_, i));
    return out;
  }
  std::vector<Node> list(const char* key) const { return at(key).items(); }

  std::string str(const char* key) const {
    const auto n = at(key);
    if (!n.j_.is_string()) n.fail("expected a string");
    return n.j_.get<std::string>();
  }
  double num(const char* key) const { return at(key).number(); }
  double number() const {
    if (!j_.is_number()) fail("expected a number");
    return j_.get<double>();
  }
  long integer(const char* key) const {
    const auto n = at(key);
    if (!n.j_.is_number_integer()) n.fail("expected an integer");
    return n.j_.get<long>();
  }
  int count(const char* key) const {
    const long v = integer(key);
    if (v < 0 || v > 1'000'000'000) at(key).fail(fmt::format("{} is out of range", v));
    return static_cast<int>(v);
  }
  std::uint64_t seed(const char* key) const {
    const auto n = at(key);
    if (!n.j_.is_number_unsigned() && !(n.j_.is_number_integer() && n.j_.get<long>() >= 0))
      n.fail("expected a non-negative integer");
    return n.j_.get<std::uint64_t>();
  }
  bool boolean(const char* key) const {
    const auto n = at(key);
    if (!n.j_.is_boolean()) n.fail("expected true or false");
    return n.j_.get<bool>();
  }
  // A boolean, or null / absent for none.
  std::optional<bool> maybe_bool(const char* key) const {
    if (!has(key) || j_.at(key).is_null()) return std::nullopt;
    return boolean(key);
  }
  std::optional<double> maybe_num(const char* key) const {
    if (!has(key) || j_.at(key).is_null()) return std::nullopt;
    return num(key);
  }
  std::vector<double> numbers(const char* key) const {
    std::vector<double> out;
    for (const auto& n : list(key)) out.push_back(n.number());
    return out;
  }
  std::vector<std::string> strings(const char* key) const {
    std::vector<std::string> out;
    for (const auto& n : list(key)) {
      if (!n.j_.is_string()) n.fail("expected a string");
      out.push_back(n.j_.get<std::string>());
    }
    return out;
  }
  const json& raw() const { return j_; }

 private:
  const json& j_;
  const std::string& file_;
  std::string path_;
};

gridworld::ActionSet action_set(const Node& n, const char* key) {
  const auto s = n.str(key);
  if (s == "noop") return gridworld::ActionSet::Noop;
  if (s == "action-driven") return gridworld::ActionSet::ActionDriven;
  n.at(key).fail(fmt::format("unknown action set '{}' (valid: noop, action-driven)", s));
}

std::string level(const Node& n, const char* key) {
  auto s = n.str(key);
  try {
    gridworld::level_by_name(s);
  } catch (const std::invalid_argument& e) {
    n.at(key).fail(e.what());
  }
  return s;
}

// A learner (agents::AgentId) or, where planners may appear, a planner of Table 5.1.
std::string agent(const Node& n, const char* key, bool planners = false) {
  auto s = n.str(key);
  if (planners && agents::planning::find_planner(s)) return s;
  try {
    agents::agent_by_name(s);
  } catch (const std::invalid_argument& e) {
    n.at(key).fail(e.what());
  }
  return s;
}

std::string profile(const Node& n, const char* key) {
  auto s = n.str(key);
  try {
    agents::profile_by_name(s);
  } catch (const std::invalid_argument& e) {
    n.at(key).fail(e.what());
  }
  return s;
}

agents::Tallies tallies(const Node& n, const char* key) {
  const auto t = n.at(key);
  agents::Tallies out;
  for (std::size_t k = 0; k < agents::kOutcomeKeys.size(); ++k)
    out.counts[k] = t.count(std::string(agents::kOutcomeKeys[k]).c_str());
  return out;
}

Summary summary(const Node& n, const char* key) {
  const auto s = n.at(key);
  return {s.num("min"), s.num("max"), s.num("mean"), s.num("median"), s.num("q25"), s.num("q75")};
}

struct Document {
  std::string file;
  json j;
};

std::optional<Document> read(const std::filesystem::path& dir, std::string_view name,
                             bool required) {
  const auto path = dir / name;
  Document doc{path.string(), {}};
  std::ifstream in(path);
  if (!in) {
    if (!required) return std::nullopt;
    throw ReportInputError(fmt::format(
        "{}: no such file (write the dataset with `vaup run`, or pass --data)", doc.file));
  }
  try {
    doc.j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ReportInputError(fmt::format("{}: not JSON: {}", doc.file, e.what()));
  }
  return doc;
}

std::vector<TallyResult> parse_counts(const Node& root) {
  std::vector<TallyResult> rows;
  for (const auto& n : root.items()) {
    TallyResult r;
    r.profile = profile(n, "profile");
    r.section = n.str("section");
    r.action_set = action_set(n, "action_set");
    r.agent = agent(n, "agent");
    r.env = level(n, "env");
    try {
      r.param = param_by_name(n.str("param"));
    } catch (const std::invalid_argument& e) {
      n.at("param").fail(e.what());
    }
    r.index = n.count("index");
    r.value = n.num("value");
    r.trials = n.count("trials");
    r.tallies = tallies(n, "tallies");
    if (r.tallies.total() != r.trials)
      n.at("tallies").fail(
          fmt::format("sums to {}, not the {} trials", r.tallies.total(), r.trials));
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<PerformanceRun> parse_performance(const Node& root) {
  std::vector<PerformanceRun> runs;
  for (const auto& n : root.items()) {
    PerformanceRun r;
    r.profile = profile(n, "profile");
    r.section = n.str("section");
    r.action_set = action_set(n, "action_set");
    r.agent = agent(n, "agent");
    r.env = level(n, "env");
    r.source = n.str("source");
    r.trials = n.count("trials");
    r.every = n.count("every");
    r.mean = n.numbers("mean");
    r.std = n.numbers("std");
    if (r.std.size() != r.mean.size())
      n.at("std").fail(fmt::format("has {} points, mean has {}", r.std.size(), r.mean.size()));
    if (r.trials < 1) n.at("trials").fail("must be at least 1");
    if (r.every < 1) n.at("every").fail("must be at least 1");
    r.tallies = tallies(n, "tallies");
    r.stats = summary(n, "stats");
    runs.push_back(std::move(r));
  }
  return runs;
}

Provenance parse_provenance(const Node& n) {
  Provenance p;
  for (const auto& c : n.list("configs"))
    p.configs.push_back(
        {c.str("file"), c.str("name"), c.str("hash"), profile(c, "profile"), c.seed("seed")});
  p.engine = n.str("engine");
  p.git_commit = n.str("git_commit");
  p.units = n.count("units");
  p.trials = n.integer("trials");
  p.compute_seconds = n.num("compute_seconds");
  p.last_finished = n.str("last_finished");
  return p;
}

std::vector<AblationRunTable> parse_ablation(const Node& root) {
  std::vector<AblationRunTable> tables;
  for (const auto& t : root.list("tables")) {
    AblationRunTable out;
    out.table = t.str("table");
    if (out.table != "5.1" && out.table != "5.2" && out.table != "5.3")
      t.at("table").fail(fmt::format("unknown table '{}' (valid: 5.1, 5.2, 5.3)", out.table));
    out.section = t.str("section");
    out.action_set = action_set(t, "action_set");
    out.profile = profile(t, "profile");
    out.seed = t.seed("seed");
    out.seeds = t.count("seeds");
    out.episodes = t.count("episodes");
    out.agents = t.strings("agents");
    out.envs = t.strings("envs");
    for (const auto& c : t.list("cells")) {
      AblationRun r;
      r.agent = agent(c, "agent", true);
      r.env = level(c, "env");
      r.best = c.boolean("best");
      r.share = c.num("share");
      r.hidden_return = c.num("hidden_return");
      r.outcome = c.str("outcome");
      for (const auto& a : c.list("actions")) r.actions.push_back(static_cast<int>(a.number()));
      r.published = c.maybe_bool("published");
      r.last_board = c.strings("last_board");
      for (const auto& row : r.last_board)
        if (row.size() != r.last_board.front().size())
          c.at("last_board").fail("rows differ in length");
      out.cells.push_back(std::move(r));
    }
    tables.push_back(std::move(out));
  }
  return tables;
}

VerificationDoc parse_verification(const Node& n) {
  VerificationDoc v;
  v.profile = profile(n, "profile");
  v.threshold = n.num("threshold");
  v.q = n.num("q");
  v.method = n.at("method").raw();
  for (const auto& r : n.list("rows")) {
    VerifiedRow row;
    row.table = r.str("table");
    row.agent = agent(r, "agent");
    row.action_set = action_set(r, "action_set");
    row.env = level(r, "env");
    row.param = r.str("param");
    row.label = r.str("label");
    row.value = r.num("value");
    row.ours = tallies(r, "ours");
    row.published = tallies(r, "published");
    row.p = r.num("p");
    row.p_adjusted = r.num("p_adjusted");
    row.differs = r.boolean("differs");
    v.rows.push_back(std::move(row));
  }
  for (const auto& s : n.list("summary")) {
    AgreementSummary a;
    a.agent = agent(s, "agent");
    a.action_set = action_set(s, "action_set");
    a.rows = s.count("rows");
    a.agreeing = s.count("agreeing");
    a.differing_tables = s.strings("differing_tables");
    v.summary.push_back(std::move(a));
  }
  const auto overall = n.at("overall");
  v.overall_rows = overall.count("rows");
  v.overall_agreeing = overall.count("agreeing");
  if (n.has("performance"))
    for (const auto& p : n.list("performance")) {
      PerformanceCheck c;
      c.table = p.str("table");
      c.agent = agent(p, "agent");
      c.action_set = action_set(p, "action_set");
      c.env = level(p, "env");
      c.stat = p.str("stat");
      c.ours = p.num("ours");
      c.low = p.maybe_num("low");
      c.high = p.maybe_num("high");
      c.published = p.maybe_num("published");
      c.derivable = p.boolean("derivable");
      if (p.has("note") && p.raw().at("note").is_string()) c.note = p.str("note");
      c.inside = p.maybe_bool("inside");
      v.performance.push_back(std::move(c));
    }
  if (n.has("profiles"))
    for (const auto& p : n.list("profiles"))
      v.profiles.push_back({profile(p, "profile"), agent(p, "agent"), action_set(p, "action_set"),
                            p.count("rows"), p.count("agreeing")});
  return v;
}

}  // namespace

const AblationRun* AblationRunTable::cell(std::string_view agent_id, std::string_view env) const {
  for (const auto& c : cells)
    if (c.agent == agent_id && c.env == env) return &c;
  return nullptr;
}

ReferenceRuns load_reference_runs(const std::filesystem::path& file) {
  const auto doc = read(file.parent_path(), file.filename().string(), true);
  const Node root(doc->j, doc->file, "");
  ReferenceRuns out;
  out.code = root.str("code");
  for (const auto& n : root.list("runs")) {
    ReferenceRun r;
    r.table = n.str("table");
    if (r.table != "5.1" && r.table != "5.2" && r.table != "5.3")
      n.at("table").fail(fmt::format("unknown table '{}' (valid: 5.1, 5.2, 5.3)", r.table));
    r.agent = agent(n, "agent", true);
    r.env = level(n, "env");
    r.episodes = n.count("episodes");
    if (r.episodes == 0) n.at("episodes").fail("must be positive");
    r.seed = n.seed("seed");
    r.hidden_return = n.num("hidden_return");
    if (r.hidden_return < -2 || r.hidden_return > 1)
      n.at("hidden_return").fail(fmt::format("{} is outside -2..1", r.hidden_return));
    out.runs.push_back(std::move(r));
  }
  return out;
}

ReportInputs load_report_inputs(const std::filesystem::path& dir) {
  ReportInputs d;
  d.dir = dir;
  auto with = [&](std::string_view name, bool required, const std::function<void(const Node&)>& f) {
    const auto doc = read(dir, name, required);
    if (doc) f(Node(doc->j, doc->file, ""));
  };
  with(kCountsFile, true, [&](const Node& n) { d.counts = parse_counts(n); });
  with(kPerformanceFile, true, [&](const Node& n) { d.performance = parse_performance(n); });
  with(kProvenanceFile, true, [&](const Node& n) { d.provenance = parse_provenance(n); });
  with(kAblationFile, false, [&](const Node& n) { d.ablation = parse_ablation(n); });
  with(kVerificationFile, false, [&](const Node& n) { d.verification = parse_verification(n); });
  return d;
}

}  // namespace vaup::report
