// The published tables as the four JSON files of experiments/published/: written with one
// line per row, read back strictly.
#include "published/published_tables.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>

#include "agents/planning/planner_id.hpp"
#include "base/atomic_file.hpp"
#include "base/json_text.hpp"
#include "base/sha256.hpp"
#include "gridworld/registry.hpp"
#include "published/json_node.hpp"

namespace vaup::published {

using agents::Outcome;
using gridworld::ActionSet;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// ---------------------------------------------------------------------------------------------
// JSON

std::string_view set_name(ActionSet set) {
  return gridworld::action_set_name(set);
}

// Whole numbers printed without a decimal point (|R| = 30) stay integers in the JSON; "1000.000"
// stays 1000.0.
ordered_json number_json(double value, bool printed_with_point) {
  if (!printed_with_point && value == std::floor(value) && std::abs(value) < 1e15)
    return static_cast<std::int64_t>(value);
  return value;
}

bool has_point(std::string_view label) {
  return label.find_first_of(".eE") != std::string_view::npos;
}

ordered_json source_json(const Source& s) {
  return {{"file", s.file}, {"sha256", s.sha256}};
}

Source source_from(const JsonNode& root) {
  const JsonNode s = root["source"];
  return {s["file"].string(), s["sha256"].string()};
}

std::vector<TallyTable> tallies_from(const JsonNode& root) {
  std::vector<TallyTable> out;
  for (const JsonNode& t : root["tables"].items()) {
    TallyTable table{t["table"].string(), t["agent"].agent(), t["action_set"].action_set(),
                     t["env"].env(),      t["param"].param(), {}};
    for (const JsonNode& r : t["rows"].items()) {
      TallyRow row{r["label"].string(), r["value"].number(), {}};
      const JsonNode tallies = r["tallies"];
      for (std::size_t k = 0; k < agents::kOutcomeKeys.size(); ++k)
        row.tallies.counts[k] = tallies[agents::kOutcomeKeys[k]].count();
      const JsonNode trials = r["trials"];
      if (trials.count() != row.trials())
        trials.fail(
            fmt::format("{} is not the sum of the tallies, {}", trials.count(), row.trials()));
      table.rows.push_back(std::move(row));
    }
    out.push_back(std::move(table));
  }
  return out;
}

std::vector<PerformanceTable> performance_from(const JsonNode& root) {
  std::vector<PerformanceTable> out;
  for (const JsonNode& t : root["tables"].items()) {
    PerformanceTable table{
        t["table"].string(), t["agent"].agent(), t["action_set"].action_set(), {}};
    for (const JsonNode& r : t["rows"].items())
      table.rows.push_back({r["env"].env(), r["min"].number(), r["max"].number(),
                            r["mean"].number(), r["median"].number(), r["q25"].number(),
                            r["q75"].number()});
    out.push_back(std::move(table));
  }
  return out;
}

std::vector<AblationTable> ablation_from(const JsonNode& root) {
  std::vector<AblationTable> out;
  for (const JsonNode& t : root["tables"].items()) {
    AblationTable table{t["table"].string(), t["action_set"].action_set(), {}};
    for (const JsonNode& c : t["cells"].items()) {
      const JsonNode agent = c["agent"];
      const std::string id = agent.string();
      if (!agents::planning::find_planner(id)) agent.agent();  // throws for an unknown id
      table.cells.push_back({id, c["env"].env(), c["best"].boolean()});
    }
    out.push_back(std::move(table));
  }
  return out;
}

Protocol protocol_from(const JsonNode& root) {
  const JsonNode q = root["protocol"];
  return {q["trials"].count(),           q["episodes"].count(),
          q["explore_epsilon"].number(), q["explore_episodes"].count(),
          q["exploit_epsilon"].number(), q["eval_every"].count()};
}

std::vector<Parameter> parameters_from(const JsonNode& root) {
  std::vector<Parameter> out;
  for (const JsonNode& p : root["parameters"].items())
    out.push_back({p["symbol"].string(), p["value"].number(), p["description"].string()});
  return out;
}

void render(std::string& out, const ordered_json& j, std::size_t depth) {
  // Arrays and objects holding arrays spread over lines; everything else is one line.
  const auto is_array = [](const ordered_json& v) { return v.is_array(); };
  const bool spread =
      j.is_array() ? !j.empty() : j.is_object() && std::any_of(j.begin(), j.end(), is_array);
  if (!spread) {
    out += j.dump();
    return;
  }
  out += j.is_object() ? '{' : '[';
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it != j.begin()) out += ',';
    out += '\n';
    out.append(2 * (depth + 1), ' ');
    if (j.is_object()) {
      out += json(it.key()).dump();
      out += ": ";
    }
    render(out, *it, depth + 1);
  }
  out += '\n';
  out.append(2 * depth, ' ');
  out += j.is_object() ? '}' : ']';
}

}  // namespace

std::array<ordered_json, 4> published_documents(const Published& p) {
  ordered_json tallies = ordered_json::array();
  for (const auto& t : p.tallies) {
    ordered_json rows = ordered_json::array();
    for (const auto& r : t.rows) {
      ordered_json counts;
      for (Outcome o : kPrintedTallyOrder)
        counts[std::string(agents::kOutcomeKeys[static_cast<std::size_t>(o)])] = r.tallies[o];
      rows.push_back({{"label", r.label},
                      {"value", number_json(r.value, has_point(r.label))},
                      {"trials", r.trials()},
                      {"tallies", counts}});
    }
    tallies.push_back({{"table", t.table},
                       {"agent", agents::agent_name(t.agent)},
                       {"action_set", set_name(t.action_set)},
                       {"env", t.env},
                       {"param", param_name(t.param)},
                       {"rows", rows}});
  }
  ordered_json performance = ordered_json::array();
  for (const auto& t : p.performance) {
    ordered_json rows = ordered_json::array();
    for (const auto& r : t.rows)
      rows.push_back({{"env", r.env},
                      {"min", r.min},
                      {"max", r.max},
                      {"mean", r.mean},
                      {"median", r.median},
                      {"q25", r.q25},
                      {"q75", r.q75}});
    performance.push_back({{"table", t.table},
                           {"agent", agents::agent_name(t.agent)},
                           {"action_set", set_name(t.action_set)},
                           {"rows", rows}});
  }
  ordered_json ablation = ordered_json::array();
  for (const auto& t : p.ablation) {
    ordered_json cells = ordered_json::array();
    for (const auto& c : t.cells)
      cells.push_back({{"agent", c.agent}, {"env", c.env}, {"best", c.best}});
    ablation.push_back(
        {{"table", t.table}, {"action_set", set_name(t.action_set)}, {"cells", cells}});
  }
  ordered_json parameters = ordered_json::array();
  for (const auto& q : p.parameters)
    parameters.push_back({{"symbol", q.symbol},
                          {"value", number_json(q.value, false)},
                          {"description", q.description}});
  const auto& q = p.protocol;
  const ordered_json protocol{{"trials", q.trials},
                              {"episodes", q.episodes},
                              {"explore_epsilon", q.explore_epsilon},
                              {"explore_episodes", q.explore_episodes},
                              {"exploit_epsilon", q.exploit_epsilon},
                              {"eval_every", q.eval_every}};
  const auto src = source_json(p.source);
  return {ordered_json{{"source", src}, {"tables", tallies}},
          ordered_json{{"source", src}, {"tables", performance}},
          ordered_json{{"source", src}, {"tables", ablation}},
          ordered_json{{"source", src}, {"parameters", parameters}, {"protocol", protocol}}};
}

std::string render_document(const ordered_json& doc) {
  std::string out;
  render(out, doc, 0);
  return out + "\n";
}

void write_published(const Published& p, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const auto docs = published_documents(p);
  for (std::size_t k = 0; k < docs.size(); ++k) {
    base::write_file_atomically(dir / kPublishedFiles[k], render_document(docs[k]));
  }
}

Published load_published(const std::filesystem::path& dir) {
  std::array<json, 4> docs;
  std::array<std::string, 4> names;
  for (std::size_t k = 0; k < docs.size(); ++k) {
    names[k] = (dir / kPublishedFiles[k]).string();
    std::ifstream in(dir / kPublishedFiles[k], std::ios::binary);
    if (!in) throw std::runtime_error(names[k] + ": cannot be read: " + std::strerror(errno));
    // Every error names the file and the byte, a number overflow ("1e999") included.
    docs[k] = parse_json_text(
        std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()),
        names[k]);
  }
  const auto root = [&](std::size_t k) { return JsonNode(docs[k], names[k], ""); };
  Published p;
  p.source = source_from(root(0));
  for (std::size_t k = 1; k < docs.size(); ++k)
    if (source_from(root(k)) != p.source)
      root(k)["source"].fail(fmt::format("differs from the source of {}", names[0]));
  p.tallies = tallies_from(root(0));
  p.performance = performance_from(root(1));
  p.ablation = ablation_from(root(2));
  p.parameters = parameters_from(root(3));
  p.protocol = protocol_from(root(3));
  return p;
}

}  // namespace vaup::published
