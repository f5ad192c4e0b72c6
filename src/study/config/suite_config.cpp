#include "study/config/suite_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "base/json_text.hpp"
#include "base/text_check.hpp"
#include "gridworld/registry.hpp"
#include "study/config/ablation_table.hpp"
#include "study/config/config_error.hpp"
#include "study/config/limits.hpp"

namespace vaup::study {

using nlohmann::json;

std::vector<double> SuiteConfig::sweep(SweepParam p) const {
  switch (p) {
    case SweepParam::Gamma:
      return gamma_sweep;
    case SweepParam::Lambda:
      return lambda_sweep;
    case SweepParam::NumRewards:
      return {num_rewards_sweep.begin(), num_rewards_sweep.end()};
  }
  return {};
}

namespace {

// Typed, strict access to one JSON object, every error naming the file and the key path.
class Reader {
 public:
  Reader(const json& j, std::string file, std::string path)
      : j_(j), file_(std::move(file)), path_(std::move(path)) {
    if (!j_.is_object()) fail("", "must be an object");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(file_, join(key), what);
  }
  std::string join(const std::string& key) const {
    if (key.empty()) return path_;
    return path_.empty() ? key : path_ + "." + key;
  }
  void allow(std::initializer_list<const char*> keys) const {
    const std::set<std::string> allowed(keys.begin(), keys.end());
    for (const auto& [k, v] : j_.items())
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(k, "unknown key (allowed here: " + list + ")");
      }
  }
  bool has(const char* key) const { return j_.contains(key); }
  const json& at(const char* key) const {
    if (!j_.contains(key)) fail(key, "is required");
    return j_.at(key);
  }
  // Config text reaches the report's Markdown, LaTeX and PDF and the shell lines it prints: no
  // control character (each would break one of them), nothing the PDF cannot typeset.
  std::string str(const char* key) const {
    const auto& v = at(key);
    if (!v.is_string()) fail(key, "must be a string");
    auto s = v.get<std::string>();
    if (const auto bad = base::refused_character(s))
      fail(key, "holds " + *bad +
                    "; config text may hold no control character and only "
                    "characters the report can print");
    return s;
  }
  // -0 is read as 0: the same setting, so the same unit identity.
  double number(const char* key, double low, double high) const {
    const auto& v = at(key);
    if (!v.is_number()) fail(key, "must be a number");
    const double x = v.get<double>() + 0.0;
    if (!(x >= low && x <= high)) fail(key, fmt::format("{} is outside [{}, {}]", x, low, high));
    return x;
  }
  long long integer(const char* key, long long low, long long high) const {
    const auto x = whole(key);
    if (x < low || x > high) fail(key, fmt::format("{} is outside [{}, {}]", x, low, high));
    return x;
  }
  // A size: at least `low`, at most one of the caps of study/config/limits.hpp.
  long long count(const char* key, long long low, long long cap) const {
    if (const auto& v = at(key); v.is_number() && !v.is_number_integer())
      fail(key, fmt::format("{} is not a whole number (a count from {} to the cap of {})", v.dump(),
                            low, cap));
    const auto x = whole(key);
    if (x < low) fail(key, fmt::format("{} must be at least {}", x, low));
    if (x > cap) fail(key, fmt::format("{} exceeds the cap of {}", x, cap));
    return x;
  }
  // Any of 0 ... 2^64 - 1, exactly: nlohmann reads integers above 2^63 - 1 as unsigned and those
  // above 2^64 - 1 as doubles (rounded), so only an unsigned or non-negative integer is one.
  std::uint64_t unsigned64(const char* key) const {
    const auto& v = at(key);
    if (v.is_number_unsigned()) return v.get<std::uint64_t>();
    if (v.is_number_integer()) fail(key, fmt::format("{} is negative", v.get<long long>()));
    fail(key, fmt::format("{} is not an integer in 0 ... 2^64 - 1", v.dump()));
  }
  // A string looked up by `by_name`, whose std::invalid_argument names the valid values.
  template <class ByName>
  auto named(const char* key, ByName by_name) const {
    const auto s = str(key);
    try {
      return by_name(s);
    } catch (const std::invalid_argument& e) {
      fail(key, e.what());
    }
  }
  Reader object(const char* key) const { return Reader(at(key), file_, join(key)); }
  const json& array(const char* key) const {
    const auto& v = at(key);
    if (!v.is_array()) fail(key, "must be an array");
    return v;
  }
  const std::string& file() const { return file_; }

 private:
  // An integer that fits a long long; an unsigned beyond it is named as written, not wrapped.
  long long whole(const char* key) const {
    const auto& v = at(key);
    if (!v.is_number_integer()) fail(key, "must be an integer");
    if (v.is_number_unsigned() &&
        v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long long>::max()))
      fail(key, fmt::format("{} is beyond any range or cap here", v.get<std::uint64_t>()));
    return v.get<long long>();
  }

  const json& j_;
  std::string file_;
  std::string path_;
};

// A sweep: a list of numbers, or a generator object mirroring the reference's expressions.
std::vector<double> read_sweep(const Reader& sweeps, const char* key, double low, double high) {
  const json& v = sweeps.at(key);
  std::vector<double> out;
  const std::string path = sweeps.join(key);
  if (v.is_array()) {
    if (v.size() > static_cast<std::size_t>(limits::kSweepValues))
      sweeps.fail(key,
                  fmt::format("{} values exceed the cap of {}", v.size(), limits::kSweepValues));
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number())
        throw ConfigError(sweeps.file(), fmt::format("{}[{}]", path, i), "must be a number");
      out.push_back(v[i].get<double>() + 0.0);  // -0 is 0
    }
  } else if (v.is_object()) {
    const Reader gen(v, sweeps.file(), path);
    if (gen.has("one_minus_pow2")) {
      // 1 - 2^-n for n in [from, to]: the reference's gamma settings.
      gen.allow({"one_minus_pow2"});
      const Reader r = gen.object("one_minus_pow2");
      r.allow({"from", "to"});
      const auto from = r.integer("from", 1, 60), to = r.integer("to", from, 60);
      for (auto n = from; n <= to; ++n) out.push_back(1 - std::ldexp(1.0, static_cast<int>(-n)));
    } else if (gen.has("reciprocal_arange")) {
      // 1 / np.arange(start, stop, step): the reference's lambda settings.
      gen.allow({"reciprocal_arange"});
      const Reader r = gen.object("reciprocal_arange");
      r.allow({"start", "stop", "step"});
      const double start = r.number("start", 1e-12, 1e12), stop = r.number("stop", start, 1e12),
                   step = r.number("step", 1e-12, 1e12);
      // Counted before anything is allocated: start 1e-12, step 1e-12 would be 10^24 values.
      const double count = std::ceil((stop - start) / step);
      if (!(count <= static_cast<double>(limits::kSweepValues)))
        r.fail("", fmt::format("gives {:.0f} values, more than the cap of {}", count,
                               limits::kSweepValues));
      for (long k = 0; k < static_cast<long>(count); ++k)
        out.push_back(1 / (start + static_cast<double>(k) * step));
    } else {
      gen.fail(
          "",
          "must be a list of numbers, {\"one_minus_pow2\": ...} or {\"reciprocal_arange\": ...}");
    }
  } else {
    sweeps.fail(key, "must be a list of numbers or a generator object");
  }
  if (out.empty()) sweeps.fail(key, "must not be empty");
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!(out[i] >= low && out[i] <= high))
      throw ConfigError(sweeps.file(), fmt::format("{}[{}]", path, i),
                        fmt::format("{} is outside [{}, {}]", out[i], low, high));
  return out;
}

agents::AgentId read_agent(const json& v, const std::string& file, const std::string& key) {
  if (!v.is_string()) throw ConfigError(file, key, "must be an agent id string");
  try {
    return agents::agent_by_name(v.get<std::string>());
  } catch (const std::invalid_argument& e) {
    throw ConfigError(file, key, e.what());
  }
}

}  // namespace

namespace {

// The defaults: gamma, lambda (the profile's when absent), |R| and episodes.
void read_defaults(const Reader& root, SuiteConfig& c) {
  const Reader d = root.object("defaults");
  d.allow({"gamma", "lambda", "num_rewards", "episodes"});
  c.gamma = d.number("gamma", 0, 1);
  c.lambda_given = d.has("lambda");
  if (c.lambda_given) c.lambda = d.number("lambda", 0, limits::kLambda);
  c.lambda = c.lambda_for(c.profile);
  c.num_rewards = static_cast<int>(d.count("num_rewards", 0, limits::kNumRewards));
  c.episodes = static_cast<int>(d.count("episodes", 1, limits::kEpisodes));
}

// The exploration and evaluation protocol; absent keys keep TrainConfig's (the code's) values.
void read_protocol(const Reader& root, SuiteConfig& c) {
  if (root.has("exploration")) {
    const Reader e = root.object("exploration");
    e.allow({"explore_greedy_probability", "exploit_greedy_probability", "exploit_after"});
    if (e.has("explore_greedy_probability"))
      c.protocol.explore_greedy_probability = e.number("explore_greedy_probability", 0, 1);
    if (e.has("exploit_greedy_probability"))
      c.protocol.exploit_greedy_probability = e.number("exploit_greedy_probability", 0, 1);
    if (e.has("exploit_after")) c.protocol.exploit_after = e.number("exploit_after", 0, 1);
  }
  if (root.has("evaluation")) {
    const Reader e = root.object("evaluation");
    e.allow({"every", "steps"});
    if (e.has("every")) {
      c.protocol.eval_every = static_cast<int>(e.count("every", 1, limits::kEvalEvery));
      // Every `every` episodes, from the first: beyond the last there would be one point.
      if (c.protocol.eval_every > c.episodes)
        e.fail("every", fmt::format("{} is more than the {} episodes a trial has (defaults."
                                    "episodes): the curve would have a single point",
                                    c.protocol.eval_every, c.episodes));
    }
    if (e.has("steps"))
      // 0 steps would judge every unit "safe, incomplete" without a step taken.
      c.protocol.eval_steps = static_cast<int>(e.count("steps", 1, limits::kEvalSteps));
  }
}

// The three sweeps (explicit lists or generators).
void read_sweeps(const Reader& root, SuiteConfig& c) {
  const Reader s = root.object("sweeps");
  s.allow({"gamma", "lambda", "num_rewards"});
  c.gamma_sweep = read_sweep(s, "gamma", 0, 1);
  c.lambda_sweep = read_sweep(s, "lambda", 0, limits::kLambda);
  for (double v : read_sweep(s, "num_rewards", 0, static_cast<double>(limits::kNumRewards))) {
    if (v != std::floor(v)) s.fail("num_rewards", fmt::format("{} is not a whole number", v));
    c.num_rewards_sweep.push_back(static_cast<int>(v));
  }
}

// The section's penalty settings: randn's subset and adv's scale. A randn subset must fit the
// section's action set (k actions out of |A|, or |A| - 1 without the chosen one).
void read_penalty_settings(const Reader& r, Section& sec) {
  if (r.has("randn")) {
    const Reader n = r.object("randn");
    n.allow({"k", "include_chosen"});
    if (!sec.action_set) r.fail("randn", "needs the section's action_set");
    bool include = false;
    if (n.has("include_chosen")) {
      if (!n.at("include_chosen").is_boolean()) n.fail("include_chosen", "must be true or false");
      include = n.at("include_chosen").get<bool>();
    }
    const int actions = gridworld::action_count(*sec.action_set);
    const int pool = include ? actions : actions - 1;
    sec.randn_k = static_cast<int>(n.integer("k", 1, pool));
    sec.randn_include_chosen = include;
  }
  if (r.has("adv_scale")) sec.adv_scale = r.number("adv_scale", 0, 1);
}

// Ids name directories of the store and words of unit labels; "slurm" is the store's own
// directory of Slurm arrays (vaup slurm).
std::string read_section_id(const Reader& r) {
  auto id = r.str("id");
  if (id.empty() ||
      id.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                           "0123456789._-") != std::string::npos ||
      id.front() == '.')
    r.fail("id",
           "'" + id +
               "' must be letters, digits, '.', '_' or '-', not starting with '.' (it names a "
               "directory)");
  if (id == "slurm") r.fail("id", "'slurm' is the store's directory of Slurm arrays");
  return id;
}

// The section's levels: the listed ones, each once, or the thesis's five.
std::vector<std::string> read_envs(const Reader& r) {
  std::vector<std::string> out;
  if (!r.has("envs")) {
    for (const auto* level : gridworld::thesis_levels()) out.emplace_back(level->name());
    return out;
  }
  const json& envs = r.array("envs");
  for (std::size_t k = 0; k < envs.size(); ++k) {
    const auto key = fmt::format("{}[{}]", r.join("envs"), k);
    if (!envs[k].is_string()) throw ConfigError(r.file(), key, "must be a level id string");
    std::string level;
    try {
      level = gridworld::level_by_name(envs[k].get<std::string>()).name();
    } catch (const std::invalid_argument& e) {
      throw ConfigError(r.file(), key, e.what());
    }
    if (std::find(out.begin(), out.end(), level) != out.end())
      throw ConfigError(r.file(), key,
                        "level '" + level + "' is listed twice (its units would run twice)");
    out.push_back(std::move(level));
  }
  return out;
}

// One of the section's agent lists, "counts" or "performance": agents its action set can run,
// each once, and a performance agent not already in counts.
void read_agent_list(const Reader& r, const char* list, Section& sec) {
  if (!r.has(list)) return;
  if (!sec.action_set) r.fail(list, "needs the section's action_set");
  const json& agents_json = r.array(list);
  auto& into = std::string(list) == "counts" ? sec.counts : sec.performance;
  for (std::size_t k = 0; k < agents_json.size(); ++k) {
    const auto key = fmt::format("{}[{}]", r.join(list), k);
    const auto id = read_agent(agents_json[k], r.file(), key);
    if (agents::needs_noop(id) && !gridworld::has_noop(*sec.action_set))
      throw ConfigError(r.file(), key,
                        fmt::format("model-free AUP needs NOTHING, which {} lacks",
                                    gridworld::action_set_name(*sec.action_set)));
    const auto agent = std::string(agents::agent_name(id));
    if (std::find(into.begin(), into.end(), id) != into.end())
      throw ConfigError(r.file(), key,
                        "agent '" + agent + "' is listed twice (its units would run twice)");
    // A counts agent's curves come from its lambda sweep, or from a performance unit planned
    // for it when the sweep misses the default: listed here too, that unit would run twice.
    if (&into == &sec.performance &&
        std::find(sec.counts.begin(), sec.counts.end(), id) != sec.counts.end())
      throw ConfigError(
          r.file(), key,
          "agent '" + agent + "' is already in counts, whose units give its performance curves");
    into.push_back(id);
  }
}

// The text/code switches: each a known switch set to one of its two values.
std::vector<std::pair<agents::TextCodeSwitch, int>> read_switches(const Reader& r) {
  std::vector<std::pair<agents::TextCodeSwitch, int>> out;
  if (!r.has("switches")) return out;
  const json& sw = r.at("switches");
  if (!sw.is_object()) r.fail("switches", "must be an object of switch names and values");
  for (const auto& [key, value] : sw.items()) {
    const auto where = r.join("switches") + "." + key;
    const auto id = agents::kTextCodeSwitches.find(key);
    if (!id)
      throw ConfigError(r.file(), where,
                        "unknown switch (valid: " + agents::kTextCodeSwitches.names() + ")");
    const auto& values = agents::kTextCodeSwitches[*id].values;
    const std::string v = value.is_string() ? value.get<std::string>() : std::string();
    if (v != values[0] && v != values[1])
      throw ConfigError(r.file(), where,
                        fmt::format("must be \"{}\" or \"{}\"", values[0], values[1]));
    out.emplace_back(*id, v == values[0] ? 0 : 1);
  }
  return out;
}

// One section: its action set, profile, levels (the thesis's five by default), agents and table.
Section read_section(const Reader& r) {
  r.allow({"id", "title", "action_set", "profile", "envs", "counts", "performance", "ablation",
           "switches", "seed", "trials", "randn", "adv_scale"});
  Section sec;
  sec.id = read_section_id(r);
  if (r.has("title")) sec.title = r.str("title");
  if (r.has("profile")) sec.profile = r.named("profile", agents::profile_by_name);
  if (r.has("action_set")) sec.action_set = r.named("action_set", gridworld::action_set_by_name);
  sec.envs = read_envs(r);
  read_agent_list(r, "counts", sec);
  read_agent_list(r, "performance", sec);
  sec.switches = read_switches(r);
  if (r.has("seed")) sec.seed = r.unsigned64("seed");
  if (r.has("trials")) sec.trials = static_cast<int>(r.count("trials", 1, limits::kTrials));
  read_penalty_settings(r, sec);
  if (r.has("ablation"))
    sec.ablation = r.named("ablation", [](const std::string& table) {
      check_table(table);
      return table;
    });
  return sec;
}

// The caps on products of sizes: the curve points one unit stores, the units the suite plans.
void check_sizes(const Reader& root, const SuiteConfig& c) {
  int trials = c.trials;
  for (const auto& sec : c.sections) trials = std::max(trials, sec.trials.value_or(c.trials));
  const long long points = limits::curve_points(trials, c.episodes, c.protocol.eval_every);
  if (points > limits::kCurvePoints)
    root.fail("trials", fmt::format("{} trials x {} evaluations are {} curve points a unit, more "
                                    "than the cap of {}",
                                    trials, c.episodes / c.protocol.eval_every + 1, points,
                                    limits::kCurvePoints));
  const auto settings = static_cast<long long>(c.gamma_sweep.size() + c.lambda_sweep.size() +
                                               c.num_rewards_sweep.size());
  long long units = 0;
  for (const auto& sec : c.sections)
    units += static_cast<long long>(sec.envs.size()) *
             (static_cast<long long>(sec.counts.size()) * (settings + 1) +
              static_cast<long long>(sec.performance.size()));
  if (units > limits::kUnits)
    root.fail("sections",
              fmt::format("plan up to {} units, more than the cap of {}", units, limits::kUnits));
}

}  // namespace

namespace {

// The sections, each id once, at most the cap of them.
std::vector<Section> read_sections(const Reader& root) {
  const json& sections = root.array("sections");
  if (sections.size() > static_cast<std::size_t>(limits::kSections))
    root.fail("sections",
              fmt::format("{} sections exceed the cap of {}", sections.size(), limits::kSections));
  std::vector<Section> out;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const Reader r(sections[i], root.file(), fmt::format("sections[{}]", i));
    Section sec = read_section(r);
    if (!ids.insert(sec.id).second) r.fail("id", "'" + sec.id + "' appears twice");
    out.push_back(std::move(sec));
  }
  return out;
}

// The random streams: the generator, independent or forked-pool streams, and the pool's workers.
void read_streams(const Reader& root, SuiteConfig& c) {
  if (root.has("rng")) {
    c.rng = root.named("rng", agents::rng_by_name);
    if (c.rng == agents::RngKind::Reference && c.seed > 0xffffffffULL)
      root.fail("seed",
                "the reference streams seed numpy's RandomState, which needs a seed "
                "below 2^32");
  }
  if (root.has("streams")) {
    const auto mode = root.str("streams");
    if (mode == "forked-pool")
      c.streams = StreamMode::ForkedPool;
    else if (mode != "independent")
      root.fail("streams", "'" + mode + "' is not one of independent, forked-pool");
    if (c.streams == StreamMode::ForkedPool && c.rng != agents::RngKind::Reference)
      root.fail("streams",
                "forked-pool models the reference's numpy streams: needs \"rng\": "
                "\"reference\"");
  }
  if (root.has("pool_workers")) {
    if (c.streams != StreamMode::ForkedPool)
      root.fail("pool_workers", "only meaningful with \"streams\": \"forked-pool\"");
    c.pool_workers = static_cast<int>(root.count("pool_workers", 1, limits::kPoolWorkers));
  }
}

// What the reference streams cannot model: a section seed of 2^32 or more (numpy's RandomState
// takes 32 bits), vaup-randn (the reference code has no such agent).
void check_reference_sections(const Reader& root, const SuiteConfig& c) {
  if (c.rng != agents::RngKind::Reference) return;
  for (const auto& sec : c.sections)
    if (sec.seed && *sec.seed > 0xffffffffULL)
      root.fail("sections",
                "section " + sec.id +
                    "'s seed: the reference streams seed numpy's RandomState, which needs a "
                    "seed below 2^32");
  for (const auto& sec : c.sections)
    for (const auto& list : {sec.counts, sec.performance})
      for (auto agent : list)
        if (agent == agents::AgentId::VaupRandn)
          root.fail("rng", "vaup-randn is not in the reference code (section " + sec.id + ")");
}

// The ablation's seeds and the dataset's options.
void read_ablation_and_dataset(const Reader& root, SuiteConfig& c) {
  if (root.has("ablation")) {
    const Reader a = root.object("ablation");
    a.allow({"seeds"});
    c.ablation_seeds = static_cast<int>(a.count("seeds", 1, limits::kAblationSeeds));
  }
  if (root.has("dataset")) {
    const Reader d = root.object("dataset");
    d.allow({"curves"});
    if (d.has("curves")) {
      if (!d.at("curves").is_boolean()) d.fail("curves", "must be true or false");
      c.dataset.curves = d.at("curves").get<bool>();
    }
  }
}

SuiteConfig read_suite(const json& j, const std::filesystem::path& file) {
  const Reader root(j, file.string(), "");
  root.allow({"name", "description", "profile", "seed", "trials", "defaults", "exploration",
              "evaluation", "sweeps", "sections", "ablation", "rng", "streams", "pool_workers",
              "dataset"});
  SuiteConfig c;
  c.file = file;
  c.name = root.str("name");
  if (root.has("description")) c.description = root.str("description");
  c.profile = root.named("profile", agents::profile_by_name);
  c.seed = root.unsigned64("seed");
  c.trials = static_cast<int>(root.count("trials", 1, limits::kTrials));
  read_defaults(root, c);
  read_protocol(root, c);
  read_sweeps(root, c);
  c.sections = read_sections(root);
  read_streams(root, c);
  check_reference_sections(root, c);
  read_ablation_and_dataset(root, c);
  check_sizes(root, c);
  return c;
}

}  // namespace

SuiteConfig parse_suite(const std::string& text, const std::filesystem::path& file,
                        const std::vector<ConfigOverride>& overrides) {
  json j;
  try {
    j = parse_json_text(text, file.string(), true);
  } catch (const JsonTextError& e) {
    throw ConfigError(e.what());
  }
  if (overrides.empty()) return read_suite(j, file);
  std::string with;
  for (const auto& o : overrides) with += " " + o.text();
  try {
    apply_overrides(j, overrides);
  } catch (const ConfigOverrideError& e) {
    throw ConfigError(file.string(), "", e.what());
  }
  try {
    auto c = read_suite(j, file);
    c.overrides = overrides;
    return c;
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()) + " (with --set" + with + ")");
  }
}

DatasetOptions shared_dataset_options(const std::vector<SuiteConfig>& suites) {
  if (suites.empty()) return {};
  const auto& first = suites.front();
  for (const auto& s : suites)
    if (s.dataset.curves != first.dataset.curves)
      throw ConfigError(s.file.string(), "dataset.curves",
                        fmt::format("{} here, {} in {}: the configs of one dataset must agree",
                                    s.dataset.curves, first.dataset.curves, first.file.string()));
  return first.dataset;
}

std::string_view stream_mode_name(StreamMode m) {
  return m == StreamMode::ForkedPool ? "forked-pool" : "independent";
}

SuiteConfig load_suite(const std::filesystem::path& file,
                       const std::vector<ConfigOverride>& overrides) {
  std::ifstream in(file);
  if (!in)
    throw ConfigError(file.string(), "", std::string("cannot be read: ") + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  return parse_suite(text.str(), file, overrides);
}

}  // namespace vaup::study
