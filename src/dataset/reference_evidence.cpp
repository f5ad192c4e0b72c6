#include "dataset/reference_evidence.hpp"

#include "agents/agent_id.hpp"
#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "gridworld/action.hpp"

namespace vaup::dataset {

void to_json(Json& j, const TrialExactCheck& c) {
  j = Json{{"name", c.name},
           {"kind", c.kind},
           {"what", c.what},
           {"identical", c.identical},
           {"curve_values", c.curve_values},
           {"q_values", c.q_values},
           {"reference_seconds", c.reference_seconds},
           {"vaup_seconds", c.vaup_seconds}};
}

void from_json(const OrderedJson& j, TrialExactCheck& c) {
  field(j, "name", c.name);
  field(j, "kind", c.kind);
  if (c.kind != "trainer" && c.kind != "planner")
    fail_at("kind", "'" + c.kind + "' is not trainer or planner");
  field(j, "what", c.what);
  field(j, "identical", c.identical);
  field(j, "curve_values", c.curve_values);
  field(j, "q_values", c.q_values);
  field(j, "reference_seconds", c.reference_seconds);
  field(j, "vaup_seconds", c.vaup_seconds);
}

void to_json(Json& j, const TrialExact& t) {
  j = Json{{"format", kDatasetFormat},       {"runs", t.runs},
           {"identical", t.identical},       {"trainer_runs", t.trainer_runs},
           {"planner_runs", t.planner_runs}, {"curve_values", t.curve_values},
           {"q_values", t.q_values},         {"checks", t.checks}};
}

void from_json(const OrderedJson& j, TrialExact& t) {
  read_format(j, "run `vaup trial-exact --json --out FILE` to write it again",
              OlderFormats::Format2);
  field(j, "runs", t.runs);
  field(j, "identical", t.identical);
  field(j, "trainer_runs", t.trainer_runs);
  field(j, "planner_runs", t.planner_runs);
  field(j, "curve_values", t.curve_values);
  field(j, "q_values", t.q_values);
  field(j, "checks", t.checks);
  if (t.runs != static_cast<long>(t.checks.size()))
    fail_at("runs",
            std::to_string(t.runs) + " runs but " + std::to_string(t.checks.size()) + " checks");
  long identical = 0;
  for (const auto& c : t.checks) identical += c.identical ? 1 : 0;
  if (identical != t.identical)
    fail_at("identical", std::to_string(t.identical) + " but " + std::to_string(identical) +
                             " checks are identical");
}

void to_json(Json& j, const StreamPair& p) {
  j = Json{
      {"agent", p.agent},           {"action_set", p.action_set},   {"env", p.env},
      {"lambda_row", p.lambda_row}, {"rewards_row", p.rewards_row}, {"identical", p.identical}};
}

void from_json(const OrderedJson& j, StreamPair& p) {
  agents::AgentId agent{};
  field(j, "agent", agent);
  p.agent = name_of(agent);
  gridworld::ActionSet set{};
  field(j, "action_set", set);
  p.action_set = name_of(set);
  read_level(j, "env", p.env);
  field(j, "lambda_row", p.lambda_row);
  field(j, "rewards_row", p.rewards_row);
  field(j, "identical", p.identical);
  if (p.identical != (p.lambda_row == p.rewards_row))
    fail_at("identical", "does not say whether the two rows are the same");
}

void to_json(Json& j, const StreamTest& t) {
  j = Json{{"cases", t.cases},
           {"pairs", t.pairs},
           {"identical", t.identical},
           {"expected", t.expected},
           {"p_value", t.p_value}};
}

void from_json(const OrderedJson& j, StreamTest& t) {
  field(j, "cases", t.cases);
  field(j, "pairs", t.pairs);
  field(j, "identical", t.identical);
  field(j, "expected", t.expected);
  field(j, "p_value", t.p_value);
  if (t.pairs != static_cast<long>(t.cases.size())) fail_at("pairs", "is not the number of cases");
  if (!(t.p_value >= 0 && t.p_value <= 1)) fail_at("p_value", "is not a probability");
}

void to_json(Json& j, const SharedStreams& s) {
  j = Json{
      {"format", kDatasetFormat},     {"config", s.config},       {"seed", s.seed},
      {"trials", s.trials},           {"episodes", s.episodes},   {"workers", s.workers},
      {"chunksize", s.chunksize},     {"published", s.published}, {"forked_pool", s.forked_pool},
      {"independent", s.independent}, {"seconds", s.seconds}};
}

void from_json(const OrderedJson& j, SharedStreams& s) {
  read_format(j, "run `vaup streams --out FILE` to write it again", OlderFormats::Format2);
  field(j, "config", s.config);
  field(j, "seed", s.seed);
  field(j, "trials", s.trials);
  field(j, "episodes", s.episodes);
  field(j, "workers", s.workers);
  field(j, "chunksize", s.chunksize);
  field(j, "published", s.published);
  field(j, "forked_pool", s.forked_pool);
  field(j, "independent", s.independent);
  field(j, "seconds", s.seconds);
}

}  // namespace vaup::dataset
