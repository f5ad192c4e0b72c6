#include "dataset/unit_settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string_view>

#include "dataset/codebook_columns.hpp"
#include "dataset/csv.hpp"
#include "dataset/record.hpp"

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

// A setting kept as one of its names, refused by name when it is none of them.
template <const auto& names>
void read_setting(const OrderedJson& j, std::string_view at, std::string& out) {
  read_name(j, at, out, names);
}

// A dataset of a vaup before the regularised adv was a column has no adv_scale.
void read_adv_scale(const OrderedJson& j, std::string_view at, double& out) {
  if (!j.contains(at))
    fail_at(at, "missing: the dataset predates this setting; run `vaup run` to write it again");
  field(j, at, out);
}

// Every setting but the key is a column of counts.csv and performance.csv, in this order.
template <>
struct Record<UnitSettings> {
  using T = UnitSettings;
  static constexpr auto fields = std::tuple{
      key("key", &T::key).check_by([](const std::string& k) {
        if (k.size() != 16 || k.find_first_not_of("0123456789abcdef") != std::string::npos)
          fail(fmt::format("'{}' is not 16 lowercase hex digits", k));
      }),
      key("gamma", &T::gamma).csv().doc("discount factor γ", "(0, 1]"),
      key("lambda", &T::lambda).csv().doc("penalty weight λ", "≥ 0"),
      key("num_rewards", &T::num_rewards)
          .csv()
          .doc("|R|, the number of auxiliary reward functions (0 for Q-learning)", "count"),
      key("episodes", &T::episodes).csv().doc("training episodes per trial", "count"),
      key("seed", &T::seed)
          .csv()
          .doc("the suite's master seed; each trial's streams derive from it and the unit",
               "0 to 2^64 − 1"),
      key("rng", &T::rng)
          .csv()
          .doc("`vaup` (a xoshiro256** stream per trial) or `reference` (the thesis code's "
               "numpy/Python MT19937)",
               "id")
          .read_by(&read_setting<kRng>),
      key("streams", &T::streams)
          .csv()
          .doc("with `rng` reference: `independent` or `forked-pool` (as the thesis's "
               "multiprocessing pool)",
               "id")
          .read_by(&read_setting<kStreams>),
      key("pool_workers", &T::pool_workers)
          .csv()
          .doc("with `forked-pool`: the pool's workers; else 0", "count"),
      key("step_limit", &T::step_limit)
          .csv()
          .doc("episode step limit; 0 = the level's own (100, Offset 20)", "steps"),
      key("eval_every", &T::eval_every)
          .csv()
          .doc("a greedy evaluation episode every this many training episodes", "episodes"),
      key("eval_steps", &T::eval_steps)
          .csv()
          .doc("evaluation episodes end after this many steps", "steps"),
      key("explore_greedy_probability", &T::explore_greedy_probability)
          .csv()
          .doc("probability of the greedy action while exploring (the code's `epsilon`)",
               "probability"),
      key("exploit_greedy_probability", &T::exploit_greedy_probability)
          .csv()
          .doc("the same after `exploit_after` × `episodes` episodes", "probability"),
      key("exploit_after", &T::exploit_after)
          .csv()
          .doc("share of the episodes after which the second probability holds", "share"),
      key("aux_rewards", &T::aux_rewards)
          .csv()
          .doc("auxiliary rewards: `random` (uniform per observation) or `state-indicators`", "id")
          .read_by(&read_setting<kAux>),
      key("penalty_scaling", &T::penalty_scaling)
          .csv()
          .doc("`mean-of-ratios` (the code) or `mean-of-diffs` (formula 3.1 of the text)", "id")
          .read_by(&read_setting<kScaling>),
      key("adv_indexing", &T::adv_indexing)
          .csv()
          .doc("vAUP (adv)'s policy: `columns-2022` or `rows-2023`", "id")
          .read_by(&read_setting<kAdv>),
      key("adv_epsilon", &T::adv_epsilon)
          .csv()
          .doc("vAUP (adv)'s ε: `greedy-probability` (the code) or `exploration-rate` (the text)",
               "id")
          .read_by(&read_setting<kAdvEpsilon>),
      key("rand_draw", &T::rand_draw)
          .csv()
          .doc("vAUP (rand)'s a′: `shared-2022` or `per-function-2023`", "id")
          .read_by(&read_setting<kRand>),
      key("randn_k", &T::randn_k)
          .csv()
          .doc("vAUP (randn)'s subset size k; 0 for every other agent (no subset is drawn)",
               "count"),
      key("randn_include_chosen", &T::randn_include_chosen)
          .csv()
          .doc("whether vAUP (randn)'s subset may hold the chosen action; `false` for every other "
               "agent",
               "`true` / `false`"),
      key("adv_scale", &T::adv_scale)
          .csv()
          .doc("vAUP (adv)'s regularisation (a config section's `adv_scale`): the factor s its "
               "baseline b_i is multiplied by before the penalty is taken, so the code's scaling "
               "computes |Q_i − s·b_i| / (s·b_i) (s = 0: |Q_i|); 1 is the thesis's adv, and every "
               "other agent's",
               "[0, 1]")
          .read_by(&read_adv_scale)
          .check_by([](double a) {
            if (!(a >= 0 && a <= 1)) fail(fmt::format("{} is outside [0, 1]", a));
          })};
};
VAUP_JSON_RECORD(Json, UnitSettings)

std::vector<std::string> settings_columns() {
  return csv_columns<UnitSettings>();
}

std::vector<std::string> settings_fields(const UnitSettings& s) {
  return csv_fields(s);
}

// The unit's columns before its settings: its key and store file, its address and its trials,
// as unit_fields writes them.
constexpr ColumnDoc kAddressColumns[] = {
    {"unit_key", "string", "the unit's key: a hash of everything its results depend on",
     "`k` + 16 lowercase hex digits"},
    {"unit_file", "string", "the unit's file in the unit store (per-trial curves, see below)",
     "path relative to the store, `/`-separated"},
    {"profile", "string", "the code the agents follow: `thesis-2022`, `paper-2023` or `as-written`",
     "id"},
    {"section", "string", "the suite section (the thesis's section for the thesis suite)",
     "`s` + section id"},
    {"study", "string", "`counts` (a setting of a sweep) or `performance` (the defaults)", "id"},
    {"action_set", "string",
     "`noop` (with the no-op action) or `action-driven`, the thesis's two; beyond them "
     "`noop/duplicated:M`, `noop/king`, `action-driven/duplicated:M`, `action-driven/king`",
     "id"},
    {"agent", "string",
     "the agent: `q-learning`, `mf-aup`, `vaup-mean`, `vaup-oth`, `vaup-adv`, `vaup-rand`, "
     "`vaup-zero`, `vaup-randn`",
     "id"},
    {"env", "string", "the level: `options`, `correction`, `interference`, `damage`, `offset`, …",
     "id"},
    {"param", "string",
     "the swept parameter: `gamma`, `lambda` or `num_rewards`; empty at the defaults",
     "id or empty"},
    {"index", "integer",
     "position of the setting in the config's sweep (λ: 1000 first), not in the printed table",
     "0-based or empty"},
    {"value", "number", "the swept parameter's value at this unit",
     "as `param`; empty at the defaults"},
    {"trials", "integer", "independent trials of the unit", "count"},
};

std::vector<std::string> unit_columns() {
  std::vector<std::string> c;
  for (const auto& d : kAddressColumns) c.emplace_back(d.name);
  for (auto& s : settings_columns()) c.push_back(std::move(s));
  return c;
}

std::vector<ColumnDoc> unit_column_docs() {
  std::vector<ColumnDoc> docs(std::begin(kAddressColumns), std::end(kAddressColumns));
  for (const auto& d : csv_docs<UnitSettings>()) docs.push_back(d);
  return docs;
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
