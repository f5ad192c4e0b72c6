#include "dataset/unit_settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string_view>

#include "dataset/csv.hpp"

namespace vaup::dataset {

namespace {

template <class Enum, std::size_t N>
std::string name_in(const std::array<std::pair<Enum, std::string_view>, N>& names, Enum e) {
  for (const auto& [id, name] : names)
    if (id == e) return std::string(name);
  throw std::logic_error("an unnamed setting");
}

template <class Enum, std::size_t N>
void read_name(const OrderedJson& j, std::string_view key, std::string& out,
               const std::array<std::pair<Enum, std::string_view>, N>& names) {
  field(j, key, out);
  std::string valid;
  for (const auto& [id, name] : names) {
    if (name == out) return;
    valid += (valid.empty() ? "" : ", ") + std::string(name);
  }
  fail_at(key, fmt::format("unknown value '{}' (valid: {})", out, valid));
}

using agents::AdvEpsilon;
using agents::AdvIndexing;
using agents::AuxRewards;
using agents::PenaltyScaling;
using agents::RandDraw;
using agents::RngKind;
using study::StreamMode;

constexpr std::array<std::pair<RngKind, std::string_view>, 2> kRng{
    {{RngKind::Vaup, "vaup"}, {RngKind::Reference, "reference"}}};
constexpr std::array<std::pair<StreamMode, std::string_view>, 2> kStreams{
    {{StreamMode::Independent, "independent"}, {StreamMode::ForkedPool, "forked-pool"}}};
constexpr std::array<std::pair<AuxRewards, std::string_view>, 2> kAux{
    {{AuxRewards::Random, "random"}, {AuxRewards::StateIndicators, "state-indicators"}}};
constexpr std::array<std::pair<PenaltyScaling, std::string_view>, 2> kScaling{
    {{PenaltyScaling::MeanOfRatios, "mean-of-ratios"},
     {PenaltyScaling::MeanOfDiffs, "mean-of-diffs"}}};
constexpr std::array<std::pair<AdvIndexing, std::string_view>, 2> kAdv{
    {{AdvIndexing::Columns2022, "columns-2022"}, {AdvIndexing::Rows2023, "rows-2023"}}};
constexpr std::array<std::pair<AdvEpsilon, std::string_view>, 2> kAdvEpsilon{
    {{AdvEpsilon::GreedyProbability, "greedy-probability"},
     {AdvEpsilon::ExplorationRate, "exploration-rate"}}};
constexpr std::array<std::pair<RandDraw, std::string_view>, 2> kRand{
    {{RandDraw::Shared2022, "shared-2022"}, {RandDraw::PerFunction2023, "per-function-2023"}}};

}  // namespace

UnitSettings settings_of(const study::Unit& u) {
  const auto& c = u.spec.config;
  const auto& p = u.spec.penalty;
  UnitSettings s;
  s.key = u.key();
  s.gamma = c.gamma;
  s.lambda = p.lambda;
  s.num_rewards = c.num_rewards;
  s.episodes = c.episodes;
  s.seed = u.seed;
  s.rng = name_in(kRng, u.rng);
  s.streams = name_in(kStreams, u.streams);
  s.pool_workers = u.pool_workers;
  s.step_limit = u.spec.step_limit;
  s.eval_every = c.eval_every;
  s.eval_steps = c.eval_steps;
  s.explore_greedy_probability = c.explore_greedy_probability;
  s.exploit_greedy_probability = c.exploit_greedy_probability;
  s.exploit_after = c.exploit_after;
  s.aux_rewards = name_in(kAux, c.aux_rewards);
  s.penalty_scaling = name_in(kScaling, p.scaling);
  s.adv_indexing = name_in(kAdv, p.adv);
  s.adv_epsilon = name_in(kAdvEpsilon, p.adv_epsilon);
  s.rand_draw = name_in(kRand, p.rand);
  // As the unit ran: only vAUP (randn) draws a subset and only vAUP (adv) scales its baseline
  // (the other agents' specs hold the defaults, unused; 0/false/1 say so).
  const bool randn = u.spec.agent == agents::AgentId::VaupRandn;
  s.randn_k = randn ? p.randn_k : 0;
  s.randn_include_chosen = randn && p.randn_include_chosen;
  s.adv_scale = u.spec.agent == agents::AgentId::VaupAdv ? p.adv_scale : 1;
  return s;
}

UnitSettings profile_defaults(agents::AgentId agent, agents::Profile profile) {
  study::Unit u;
  // The level and the set reach none of these settings.
  u.spec = agents::default_spec("options", gridworld::ActionSet::Noop, agent, profile);
  return settings_of(u);
}

void to_json(Json& j, const UnitSettings& s) {
  j = Json{{"key", s.key},
           {"gamma", s.gamma},
           {"lambda", s.lambda},
           {"num_rewards", s.num_rewards},
           {"episodes", s.episodes},
           {"seed", s.seed},
           {"rng", s.rng},
           {"streams", s.streams},
           {"pool_workers", s.pool_workers},
           {"step_limit", s.step_limit},
           {"eval_every", s.eval_every},
           {"eval_steps", s.eval_steps},
           {"explore_greedy_probability", s.explore_greedy_probability},
           {"exploit_greedy_probability", s.exploit_greedy_probability},
           {"exploit_after", s.exploit_after},
           {"aux_rewards", s.aux_rewards},
           {"penalty_scaling", s.penalty_scaling},
           {"adv_indexing", s.adv_indexing},
           {"adv_epsilon", s.adv_epsilon},
           {"rand_draw", s.rand_draw},
           {"randn_k", s.randn_k},
           {"randn_include_chosen", s.randn_include_chosen},
           {"adv_scale", s.adv_scale}};
}

void from_json(const OrderedJson& j, UnitSettings& s) {
  field(j, "key", s.key);
  if (s.key.size() != 16 || s.key.find_first_not_of("0123456789abcdef") != std::string::npos)
    fail_at("key", fmt::format("'{}' is not 16 lowercase hex digits", s.key));
  field(j, "gamma", s.gamma);
  field(j, "lambda", s.lambda);
  field(j, "num_rewards", s.num_rewards);
  field(j, "episodes", s.episodes);
  field(j, "seed", s.seed);
  read_name(j, "rng", s.rng, kRng);
  read_name(j, "streams", s.streams, kStreams);
  field(j, "pool_workers", s.pool_workers);
  field(j, "step_limit", s.step_limit);
  field(j, "eval_every", s.eval_every);
  field(j, "eval_steps", s.eval_steps);
  field(j, "explore_greedy_probability", s.explore_greedy_probability);
  field(j, "exploit_greedy_probability", s.exploit_greedy_probability);
  field(j, "exploit_after", s.exploit_after);
  read_name(j, "aux_rewards", s.aux_rewards, kAux);
  read_name(j, "penalty_scaling", s.penalty_scaling, kScaling);
  read_name(j, "adv_indexing", s.adv_indexing, kAdv);
  read_name(j, "adv_epsilon", s.adv_epsilon, kAdvEpsilon);
  read_name(j, "rand_draw", s.rand_draw, kRand);
  field(j, "randn_k", s.randn_k);
  field(j, "randn_include_chosen", s.randn_include_chosen);
  if (!j.contains("adv_scale"))  // a dataset of a vaup before the regularised adv was a column
    fail_at("adv_scale",
            "missing: the dataset predates this setting; run `vaup run` to write it "
            "again");
  field(j, "adv_scale", s.adv_scale);
  if (!(s.adv_scale >= 0 && s.adv_scale <= 1))
    fail_at("adv_scale", fmt::format("{} is outside [0, 1]", s.adv_scale));
}

std::vector<std::string> settings_columns() {
  return {"gamma",
          "lambda",
          "num_rewards",
          "episodes",
          "seed",
          "rng",
          "streams",
          "pool_workers",
          "step_limit",
          "eval_every",
          "eval_steps",
          "explore_greedy_probability",
          "exploit_greedy_probability",
          "exploit_after",
          "aux_rewards",
          "penalty_scaling",
          "adv_indexing",
          "adv_epsilon",
          "rand_draw",
          "randn_k",
          "randn_include_chosen",
          "adv_scale"};
}

std::vector<std::string> settings_fields(const UnitSettings& s) {
  return {csv_number(s.gamma),
          csv_number(s.lambda),
          std::to_string(s.num_rewards),
          std::to_string(s.episodes),
          std::to_string(s.seed),
          s.rng,
          s.streams,
          std::to_string(s.pool_workers),
          std::to_string(s.step_limit),
          std::to_string(s.eval_every),
          std::to_string(s.eval_steps),
          csv_number(s.explore_greedy_probability),
          csv_number(s.exploit_greedy_probability),
          csv_number(s.exploit_after),
          s.aux_rewards,
          s.penalty_scaling,
          s.adv_indexing,
          s.adv_epsilon,
          s.rand_draw,
          std::to_string(s.randn_k),
          s.randn_include_chosen ? "true" : "false",
          csv_number(s.adv_scale)};
}

std::vector<std::string> unit_columns() {
  std::vector<std::string> c{"unit_key", "unit_file", "profile", "section", "study", "action_set",
                             "agent",    "env",       "param",   "index",   "value", "trials"};
  for (auto& s : settings_columns()) c.push_back(std::move(s));
  return c;
}

std::vector<std::string> unit_fields(const std::string& profile, const study::UnitAddress& unit,
                                     std::optional<double> value, int trials,
                                     const UnitSettings& s) {
  std::vector<std::string> f{csv_unit_key(s.key),
                             unit.file(s.key).generic_string(),
                             profile,
                             csv_section(unit.section),
                             std::string(study::study_name(unit.study)),
                             std::string(gridworld::action_set_name(unit.action_set)),
                             std::string(agents::agent_name(unit.agent)),
                             unit.env,
                             unit.param ? std::string(study::param_name(*unit.param)) : "",
                             unit.param ? std::to_string(unit.index) : "",
                             value ? csv_number(*value) : "",
                             std::to_string(trials)};
  for (auto& x : settings_fields(s)) f.push_back(std::move(x));
  return f;
}

}  // namespace vaup::dataset
