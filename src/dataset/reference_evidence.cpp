#include "dataset/reference_evidence.hpp"

#include "agents/agent_id.hpp"
#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "dataset/record.hpp"
#include "gridworld/action.hpp"

namespace vaup::dataset {

template <>
struct Record<TrialExactCheck> {
  using T = TrialExactCheck;
  static constexpr auto fields =
      std::tuple{key("name", &T::name),
                 key("kind", &T::kind).check_by([](const std::string& kind) {
                   if (kind != "trainer" && kind != "planner")
                     fail("'" + kind + "' is not trainer or planner");
                 }),
                 key("what", &T::what),
                 key("identical", &T::identical),
                 key("curve_values", &T::curve_values),
                 key("q_values", &T::q_values),
                 key("reference_seconds", &T::reference_seconds),
                 key("vaup_seconds", &T::vaup_seconds)};
};
VAUP_JSON_RECORD(Json, TrialExactCheck)

template <>
struct Record<TrialExact> {
  using T = TrialExact;
  static constexpr auto fields =
      std::tuple{format_key("run `vaup trial-exact --json --out FILE` to write it again",
                            OlderFormats::Format2),
                 key("runs", &T::runs),
                 key("identical", &T::identical),
                 key("trainer_runs", &T::trainer_runs),
                 key("planner_runs", &T::planner_runs),
                 key("curve_values", &T::curve_values),
                 key("q_values", &T::q_values),
                 key("checks", &T::checks),
                 check_record([](const TrialExact& t) {
                   if (t.runs != static_cast<long>(t.checks.size()))
                     fail_at("runs", std::to_string(t.runs) + " runs but " +
                                         std::to_string(t.checks.size()) + " checks");
                   long identical = 0;
                   for (const auto& c : t.checks) identical += c.identical ? 1 : 0;
                   if (identical != t.identical)
                     fail_at("identical", std::to_string(t.identical) + " but " +
                                              std::to_string(identical) + " checks are identical");
                 })};
};
VAUP_JSON_RECORD(Json, TrialExact)

// An id kept as its name, read through its table so that an unknown one is refused.
template <class Id>
void read_id_name(const OrderedJson& j, std::string_view at, std::string& name) {
  Id id{};
  field(j, at, id);
  name = name_of(id);
}

template <>
struct Record<StreamPair> {
  using T = StreamPair;
  static constexpr auto fields =
      std::tuple{key("agent", &T::agent).read_by(&read_id_name<agents::AgentId>),
                 key("action_set", &T::action_set).read_by(&read_id_name<gridworld::ActionSet>),
                 key("env", &T::env).read_by(&read_level),
                 key("lambda_row", &T::lambda_row),
                 key("rewards_row", &T::rewards_row),
                 key("identical", &T::identical),
                 check_record([](const StreamPair& p) {
                   if (p.identical != (p.lambda_row == p.rewards_row))
                     fail_at("identical", "does not say whether the two rows are the same");
                 })};
};
VAUP_JSON_RECORD(Json, StreamPair)

template <>
struct Record<StreamTest> {
  using T = StreamTest;
  static constexpr auto fields = std::tuple{key("cases", &T::cases),
                                            key("pairs", &T::pairs),
                                            key("identical", &T::identical),
                                            key("expected", &T::expected),
                                            key("p_value", &T::p_value),
                                            check_record([](const StreamTest& t) {
                                              if (t.pairs != static_cast<long>(t.cases.size()))
                                                fail_at("pairs", "is not the number of cases");
                                              if (!(t.p_value >= 0 && t.p_value <= 1))
                                                fail_at("p_value", "is not a probability");
                                            })};
};
VAUP_JSON_RECORD(Json, StreamTest)

template <>
struct Record<SharedStreams> {
  using T = SharedStreams;
  static constexpr auto fields = std::tuple{
      format_key("run `vaup streams --out FILE` to write it again", OlderFormats::Format2),
      key("config", &T::config),
      key("seed", &T::seed),
      key("trials", &T::trials),
      key("episodes", &T::episodes),
      key("workers", &T::workers),
      key("chunksize", &T::chunksize),
      key("published", &T::published),
      key("forked_pool", &T::forked_pool),
      key("independent", &T::independent),
      key("seconds", &T::seconds)};
};
VAUP_JSON_RECORD(Json, SharedStreams)

}  // namespace vaup::dataset
