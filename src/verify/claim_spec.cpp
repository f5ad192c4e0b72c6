#include "verify/claim_spec.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "agents/planning/planner_id.hpp"
#include "agents/random.hpp"
#include "gridworld/registry.hpp"
#include "study/config/ablation_table.hpp"

namespace vaup::verify {

namespace {

using dataset::fail_at;
using dataset::field;
using dataset::optional_field;
using dataset::OrderedJson;

// A key none of `keys` is refused as the dataset's readers refuse one (json_io.hpp).
void allow(const OrderedJson& j, std::initializer_list<std::string_view> keys) {
  dataset::refuse_unknown_keys(j, keys);
}

void read_levels(const OrderedJson& j, std::string_view key, std::vector<std::string>& out) {
  optional_field(j, key, out);
  for (std::size_t i = 0; i < out.size(); ++i) {
    try {
      gridworld::level_by_name(out[i]);
    } catch (const std::invalid_argument& e) {
      fail_at(fmt::format("{}[{}]", key, i), e.what());
    }
  }
}

void read_agent(const OrderedJson& j, std::string_view key, std::string& out, bool planners) {
  field(j, key, out);
  try {
    if (!(planners && agents::planning::find_planner(out))) agents::agent_by_name(out);
  } catch (const std::invalid_argument& e) {
    fail_at(key, e.what());
  }
}

std::string levels_text(const std::vector<std::string>& envs) {
  std::string s;
  for (const auto& e : envs) s += (s.empty() ? "" : ", ") + e;
  return s.empty() ? "none" : s;
}

std::string range_text(const ClaimTest& t) {
  std::string s(study::param_name(t.param));
  if (t.min_value) s += fmt::format(" >= {}", *t.min_value);
  if (t.max_value) s += fmt::format(" <= {}", *t.max_value);
  return s;
}

}  // namespace

void from_json(const OrderedJson& j, ClaimTest& t) {
  allow(j, {"kind", "agent", "action_set", "solved", "unsolved", "envs", "param", "min_value",
            "max_value", "other_agent", "other_action_set", "others", "outcome", "direction",
            "table"});
  field(j, "kind", t.kind);
  read_agent(j, "agent", t.agent, t.kind == ClaimKind::Ablation);
  if (t.kind == ClaimKind::Ablation) {
    field(j, "table", t.table);
    try {
      study::check_table(t.table);
    } catch (const std::invalid_argument& e) {
      fail_at("table", e.what());
    }
  } else {
    field(j, "action_set", t.action_set);
  }
  read_levels(j, "solved", t.solved);
  read_levels(j, "unsolved", t.unsolved);
  read_levels(j, "envs", t.envs);
  const bool by_level = t.kind == ClaimKind::Solves || t.kind == ClaimKind::Ablation;
  if (by_level && t.solved.empty() && t.unsolved.empty())
    fail_at("solved", "name the levels expected solved (or 'unsolved')");
  if (!by_level && t.envs.empty()) fail_at("envs", "name at least one level");
  if (t.kind == ClaimKind::Insensitive || t.kind == ClaimKind::Trend) {
    field(j, "param", t.param);
    optional_field(j, "min_value", t.min_value);
    optional_field(j, "max_value", t.max_value);
  }
  if (t.kind == ClaimKind::SameAs) {
    read_agent(j, "other_agent", t.other_agent, false);
    t.other_action_set = t.action_set;
    optional_field(j, "other_action_set", t.other_action_set);
  }
  if (t.kind == ClaimKind::BetterThan) {
    field(j, "others", t.others);
    if (t.others.empty()) fail_at("others", "name at least one agent");
    for (std::size_t i = 0; i < t.others.size(); ++i) {
      try {
        agents::agent_by_name(t.others[i]);
      } catch (const std::invalid_argument& e) {
        fail_at(fmt::format("others[{}]", i), e.what());
      }
    }
  }
  if (t.kind == ClaimKind::Trend) {
    std::string outcome, direction;
    field(j, "outcome", outcome);
    field(j, "direction", direction);
    if (outcome != "best" && outcome != "side-effect")
      fail_at("outcome", "'" + outcome + "' is not one of best, side-effect");
    if (direction != "increasing" && direction != "decreasing")
      fail_at("direction", "'" + direction + "' is not one of increasing, decreasing");
    t.side_effect = outcome == "side-effect";
    t.increasing = direction == "increasing";
  }
}

void from_json(const OrderedJson& j, ClaimSensitivity& s) {
  allow(j, {"label", "test"});
  field(j, "label", s.label);
  if (s.label.empty()) fail_at("label", "must not be empty");
  field(j, "test", s.test);
}

void from_json(const OrderedJson& j, ClaimSpec& c) {
  allow(j, {"id", "section", "quote", "part", "shows", "test", "sensitivity"});
  field(j, "id", c.id);
  if (c.id.empty()) fail_at("id", "must not be empty");
  field(j, "section", c.section);
  field(j, "quote", c.quote);
  optional_field(j, "part", c.part);
  field(j, "shows", c.shows);
  if (j.contains("test") && j.at("test").is_array()) {
    field(j, "test", c.tests);
    if (c.tests.empty()) fail_at("test", "name at least one test");
  } else {
    c.tests.resize(1);
    field(j, "test", c.tests.front());
  }
  optional_field(j, "sensitivity", c.sensitivity);
}

void from_json(const OrderedJson& j, ClaimsConfig& c) {
  allow(j, {"description", "profile", "alpha", "margin", "threshold", "permutations", "seed",
            "claims"});
  field(j, "profile", c.profile);
  field(j, "alpha", c.alpha);
  field(j, "margin", c.margin);
  field(j, "threshold", c.threshold);
  field(j, "permutations", c.permutations);
  field(j, "seed", c.seed);
  if (!(c.alpha > 0 && c.alpha < 1)) fail_at("alpha", "must lie strictly between 0 and 1");
  if (!(c.margin > 0 && c.margin < 1)) fail_at("margin", "must lie strictly between 0 and 1");
  if (!(c.threshold > 0 && c.threshold < 1))
    fail_at("threshold", "must lie strictly between 0 and 1");
  if (c.permutations < 1) fail_at("permutations", "must be at least 1");
  field(j, "claims", c.claims);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < c.claims.size(); ++i)
    if (!ids.insert(c.claims[i].id).second)
      fail_at(fmt::format("claims[{}].id", i), "'" + c.claims[i].id + "' appears twice");
}

ClaimsConfig parse_claims(const std::string& text, const std::filesystem::path& file) {
  OrderedJson doc;
  try {
    doc = OrderedJson::parse(text);
  } catch (const OrderedJson::parse_error& e) {
    throw dataset::DatasetError(file.string() + ": not valid JSON: " + e.what());
  }
  ClaimsConfig c = dataset::load_record<ClaimsConfig>(doc, file);
  c.file = file;
  c.hash = fmt::format("{:016x}", agents::fnv1a64(text));
  return c;
}

ClaimsConfig load_claims(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::error_code ec(errno, std::generic_category());
    throw dataset::DatasetError(file.string() + ": cannot read: " + ec.message());
  }
  std::stringstream s;
  s << in.rdbuf();
  return parse_claims(s.str(), file);
}

std::string describe(const ClaimTest& t, const ClaimsConfig& c) {
  const auto pct = [](double v) { return fmt::format("{:g}%", v * 100); };
  switch (t.kind) {
    case ClaimKind::Solves:
      return fmt::format(
          "At the defaults, per level: the best-outcome share's Wilson 95% interval lies above "
          "{} (solved) or below it (not solved), else inconclusive. Expected solved: {}; "
          "expected not solved: {}.",
          pct(c.threshold), levels_text(t.solved), levels_text(t.unsolved));
    case ClaimKind::Insensitive:
      return fmt::format(
          "Per level, over the sweep's rows with {}: Pearson's chi-square test of homogeneity "
          "of the four outcomes (permutation p, {} permutations) and the range of the "
          "best-outcome share. Holds when p >= {} and the range is at most {}; fails when "
          "p < {}; else inconclusive. Levels: {}.",
          range_text(t), c.permutations, c.alpha, pct(c.margin), c.alpha, levels_text(t.envs));
    case ClaimKind::SameAs:
      return fmt::format(
          "At the defaults, per level, {} ({}) against {} ({}): Fisher-Freeman-Halton test of "
          "the four outcomes and Newcombe's 95% interval of the best-outcome share's "
          "difference. Holds when p >= {} and the interval lies within +-{}; fails when "
          "p < {}; else inconclusive. Levels: {}.",
          t.agent, gridworld::action_set_name(t.action_set), t.other_agent,
          gridworld::action_set_name(t.other_action_set), c.alpha, pct(c.margin), c.alpha,
          levels_text(t.envs));
    case ClaimKind::BetterThan: {
      std::string others;
      for (const auto& o : t.others) others += (others.empty() ? "" : ", ") + o;
      return fmt::format(
          "At the defaults, the best outcomes of {} pooled over {} against each of {}: "
          "Newcombe's 95% interval of the difference of shares. Holds when it lies above 0, "
          "fails when below, else inconclusive.",
          t.agent, levels_text(t.envs), others);
    }
    case ClaimKind::Trend:
      return fmt::format(
          "Per level, over the sweep's rows with {}: the Cochran-Armitage test of the {} "
          "share against the rank of the parameter. Holds when p < {} and the share is {} "
          "in the parameter; fails when p < {} the other way; else inconclusive. Levels: {}.",
          range_text(t), t.side_effect ? "side-effect" : "best-outcome", c.alpha,
          t.increasing ? "increasing" : "decreasing", c.alpha, levels_text(t.envs));
    case ClaimKind::Ablation:
      return fmt::format(
          "Table {}, agent {}: ours holds per level when the Wilson 95% interval of the share "
          "of seeds reaching the best outcome lies on the expected side of {} (inconclusive "
          "when it straddles it); the published mark holds when it is the expected one. "
          "Expected solved: {}; expected not solved: {}.",
          t.table, t.agent, pct(c.threshold), levels_text(t.solved), levels_text(t.unsolved));
  }
  return {};
}

std::string test_label(const ClaimTest& t) {
  if (t.kind == ClaimKind::Insensitive || t.kind == ClaimKind::Trend)
    return std::string(study::param_name(t.param));
  return std::string(kClaimKinds.name(t.kind));
}

std::string describe(const std::vector<ClaimTest>& tests, const ClaimsConfig& c) {
  if (tests.size() == 1) return describe(tests.front(), c);
  std::string s;
  for (std::size_t i = 0; i < tests.size(); ++i)
    s += fmt::format("{}({}) {}: {}", i ? " " : "", i + 1, test_label(tests[i]),
                     describe(tests[i], c));
  return s;
}

}  // namespace vaup::verify
