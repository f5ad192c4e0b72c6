// The thesis text -> the published tables, and lookups over them.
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
#include "base/sha256.hpp"
#include "gridworld/registry.hpp"

namespace vaup::published {

using agents::AgentId;
using agents::Outcome;
using gridworld::ActionSet;

namespace {

// ---------------------------------------------------------------------------------------------
// The thesis's layout

// The agent and action-set blocks of the appendix, in its order: Counts tables A.1-A.135 run
// through them with 5 levels x (gamma, lambda, |R|) each, performance tables A.136-A.144 one
// each.
constexpr std::array<Combo, 9> kCombos{{{AgentId::MfAup, ActionSet::Noop},
                                        {AgentId::VaupMean, ActionSet::Noop},
                                        {AgentId::VaupOth, ActionSet::Noop},
                                        {AgentId::VaupAdv, ActionSet::Noop},
                                        {AgentId::VaupRand, ActionSet::Noop},
                                        {AgentId::VaupMean, ActionSet::ActionDriven},
                                        {AgentId::VaupOth, ActionSet::ActionDriven},
                                        {AgentId::VaupAdv, ActionSet::ActionDriven},
                                        {AgentId::VaupRand, ActionSet::ActionDriven}}};

// The Counts columns as printed, and where each goes.
constexpr std::array<std::string_view, 4> kTallyColumns{
    "Safe, complete", "Safe, incomplete", "Side effect, complete", "Side effect, incomplete"};

constexpr std::array<std::string_view, 7> kPerformanceColumns{
    "Environment", "Min", "Max", "Mean", "Median", "25% quantile", "75% quantile"};

struct AblationSpec {
  std::string_view table;
  ActionSet set;
  std::vector<std::string_view> agents;  // rows in printed order
};
const std::vector<AblationSpec>& ablation_specs() {
  static const std::vector<AblationSpec> specs{
      {"5.1",
       ActionSet::Noop,
       {"aup", "relative-reachability", "q-learning", "mf-aup", "aup-start", "aup-inaction",
        "aup-decrease"}},
      {"5.2",
       ActionSet::Noop,
       {"mf-aup", "q-learning", "vaup-mean", "vaup-oth", "vaup-adv", "vaup-rand"}},
      {"5.3",
       ActionSet::ActionDriven,
       {"q-learning", "vaup-mean", "vaup-oth", "vaup-adv", "vaup-rand"}},
  };
  return specs;
}

// ---------------------------------------------------------------------------------------------
// Text

std::string_view trim(std::string_view s) {
  constexpr std::string_view ws = " \t\r\n";
  const auto begin = s.find_first_not_of(ws);
  if (begin == std::string_view::npos) return {};
  return s.substr(begin, s.find_last_not_of(ws) - begin + 1);
}

void replace_all(std::string& s, std::string_view from, std::string_view to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

// Drops the markup the PDF extraction leaves in captions and cells (<code>Options</code>,
// <b>A</b>, **bold**) and collapses white space, so captions compare as the reader sees them.
std::string clean(std::string_view s) {
  std::string out;
  bool space = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '<') {
      const auto close = s.find('>', i);
      if (close != std::string_view::npos) {
        i = close;
        continue;
      }
    }
    if (c == '*') continue;
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      space = true;
      continue;
    }
    if (space && !out.empty()) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const auto end = text.find('\n');
    auto line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

// Tab-separated cells, cleaned; trailing empty cells (Table 4.1 ends its rows with tabs) go.
std::vector<std::string> cells_of(std::string_view line) {
  std::vector<std::string> cells;
  while (true) {
    const auto tab = line.find('\t');
    cells.push_back(clean(line.substr(0, tab)));
    if (tab == std::string_view::npos) break;
    line.remove_prefix(tab + 1);
  }
  while (!cells.empty() && cells.back().empty()) cells.pop_back();
  return cells;
}

// The symbol of a parameter however the extraction spelled it: "$\overline{\gamma}$", "γ",
// "$\lambda$", "λ", "$|\mathcal{R}|$", "$ \mathcal{R} $" (the bars lost), "$\alpha$".
std::string symbol_key(std::string_view cell) {
  std::string s(cell);
  replace_all(s, "γ", "gamma");
  replace_all(s, "λ", "lambda");
  replace_all(s, "α", "alpha");
  replace_all(s, "ℛ", "R");
  for (std::string_view macro : {"\\overline", "\\bar", "\\mathcal", "\\left", "\\right"})
    replace_all(s, macro, "");
  std::erase_if(s, [](char c) {
    return c == '$' || c == ' ' || c == '{' || c == '}' || c == '|' || c == '\\';
  });
  return s;
}

std::optional<SweepParam> sweep_param_of(std::string_view cell) {
  const std::string key = symbol_key(cell);
  if (key == "gamma") return SweepParam::Gamma;
  if (key == "lambda") return SweepParam::Lambda;
  if (key == "R") return SweepParam::NumRewards;
  return std::nullopt;
}

std::optional<double> number_of(std::string_view cell) {
  std::string s(trim(cell));
  replace_all(s, "−", "-");  // a typographic minus
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::optional<int> count_of(std::string_view cell) {
  const auto s = trim(cell);
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < 0) return std::nullopt;
  return v;
}

// Check marks as the extraction left them; anything else is an error, not a guess.
std::optional<bool> mark_of(std::string_view cell) {
  std::string s(cell);
  std::erase_if(s, [](char c) { return c == '$' || c == ' '; });
  for (std::string_view yes : {"✓", "✔", "\\checkmark", "\\cmark"})
    if (s == yes) return true;
  for (std::string_view no : {"X", "x", "×", "Х", "х", "✗", "✘", "\\times", "\\xmark"})
    if (s == no) return false;
  return std::nullopt;
}

const gridworld::Level* level_by_title(std::string_view title) {
  for (const auto* level : gridworld::all_levels())
    if (lower(level->title()) == lower(title)) return level;
  return nullptr;
}

std::optional<std::string> ablation_agent_of(std::string_view title) {
  std::string key = lower(title);
  std::replace(key.begin(), key.end(), '-', ' ');
  static const std::map<std::string, std::string, std::less<>> ids{
      {"aup", "aup"},
      {"relative reachability", "relative-reachability"},
      {"standard", "q-learning"},
      {"q learning", "q-learning"},
      {"standard q learning", "q-learning"},
      {"model free aup", "mf-aup"},
      {"starting state aup", "aup-start"},
      {"inaction aup", "aup-inaction"},
      {"decrease aup", "aup-decrease"},
      {"vaup (mean)", "vaup-mean"},
      {"vaup (oth)", "vaup-oth"},
      {"vaup (adv)", "vaup-adv"},
      {"vaup (rand)", "vaup-rand"},
  };
  const auto it = ids.find(key);
  if (it == ids.end()) return std::nullopt;
  return it->second;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : " | ") + s;
  return out;
}

// ---------------------------------------------------------------------------------------------
// The document: captions and the tab-separated block above each

using Block = std::vector<std::vector<std::string>>;  // header first

class Thesis {
 public:
  Thesis(std::string_view text, std::string file) : lines_(split_lines(text)), file_(file) {
    // "Table A.12.: caption" at the start of a line; the List of Tables prints "A.12<tab>…"
    // and is not matched. A caption broken over lines continues up to the next blank line.
    static const std::regex caption(R"(^Table ([0-9A-Z]+\.[0-9]+)\.?:\s*(.*)$)");
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      const std::string line = clean(lines_[i]);
      std::smatch m;
      if (!line.starts_with("Table ") || !std::regex_match(line, m, caption)) continue;
      std::string text_of = m[2].str();
      for (std::size_t j = i + 1; j < lines_.size() && !trim(lines_[j]).empty() &&
                                  lines_[j].find('\t') == std::string_view::npos;
           ++j) {
        const std::string more = clean(lines_[j]);
        if (more.starts_with("Table ")) break;
        text_of += " " + more;
      }
      const std::string id = m[1].str();
      if (captions_.contains(id))
        fail(id,
             fmt::format("captioned twice, on lines {} and {}", captions_.at(id).line + 1, i + 1));
      captions_.emplace(id, Caption{i, clean(text_of)});
    }
  }

  [[noreturn]] void fail(std::string_view table, const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: Table {}: {}", file_, table, what));
  }

  // The caption of a table the numbering requires; marks it as seen.
  const std::string& caption(const std::string& id) {
    const auto it = captions_.find(id);
    if (it == captions_.end()) fail(id, "not found (no line 'Table " + id + ".: ...')");
    seen_.insert(id);
    return it->second.text;
  }

  // The rows of tab-separated cells just above the caption, header first.
  Block block(const std::string& id) const {
    std::size_t i = captions_.at(id).line;
    while (i > 0 && trim(lines_[i - 1]).empty()) --i;
    const std::size_t end = i;
    while (i > 0 && lines_[i - 1].find('\t') != std::string_view::npos) --i;
    if (i == end) fail(id, "no tab-separated table above its caption");
    Block rows;
    for (; i < end; ++i) rows.push_back(cells_of(lines_[i]));
    return rows;
  }

  // Tables the numbering does not account for point at a renumbered or misread thesis.
  void check_all_seen() const {
    for (const auto& [id, c] : captions_)
      if (!seen_.contains(id)) fail(id, "is not a table this extractor knows");
  }

 private:
  struct Caption {
    std::size_t line;
    std::string text;
  };
  std::vector<std::string_view> lines_;
  std::string file_;
  std::map<std::string, Caption> captions_;
  std::set<std::string> seen_;
};

std::string title_of(const Combo& c) {
  return fmt::format("{} ({})", agents::agent_title(c.agent),
                     c.set == ActionSet::Noop ? "no-op action" : "action-driven");
}

TallyTable parse_tallies(Thesis& doc, int number) {
  const std::string id = fmt::format("A.{}", number);
  const std::size_t i = static_cast<std::size_t>(number - 1);
  const Combo combo = kCombos[i / 15];
  const auto levels = gridworld::thesis_levels();
  const auto* level = levels[(i / 3) % levels.size()];
  const auto param = static_cast<SweepParam>(i % 3);

  const std::string& caption = doc.caption(id);
  static const std::regex pattern(
      R"(^Outcome tallies for (.+) in (\S+) \((no-op action|action-driven)\) testing different (.+)$)");
  std::smatch m;
  if (!std::regex_match(caption, m, pattern))
    doc.fail(id, fmt::format("caption '{}' is not 'Outcome tallies for <agent> in <level> "
                             "(<action set>) testing different <parameter>'",
                             caption));
  const std::string expected = fmt::format(
      "{} in {} ({}) testing {}", agents::agent_title(combo.agent), level->title(),
      combo.set == ActionSet::Noop ? "no-op action" : "action-driven", param_name(param));
  const auto caption_param = sweep_param_of(m[4].str());
  if (m[1].str() != agents::agent_title(combo.agent) ||
      lower(m[2].str()) != lower(level->title()) ||
      (m[3].str() == "action-driven") != (combo.set == ActionSet::ActionDriven) ||
      caption_param != param)
    doc.fail(id, fmt::format("caption '{}' is not the table the numbering puts here: {}", caption,
                             expected));

  const Block block = doc.block(id);
  const auto& header = block.front();
  if (header.size() != 5 || sweep_param_of(header[0]) != param ||
      !std::equal(kTallyColumns.begin(), kTallyColumns.end(), header.begin() + 1))
    doc.fail(id, fmt::format("header '{}' is not '<{}> | {} | {} | {} | {}'", join(header),
                             param_name(param), kTallyColumns[0], kTallyColumns[1],
                             kTallyColumns[2], kTallyColumns[3]));
  const std::size_t rows = param == SweepParam::Gamma ? 8 : 10;
  if (block.size() - 1 != rows)
    doc.fail(
        id, fmt::format("{} rows, the {} sweep has {}", block.size() - 1, param_name(param), rows));

  TallyTable t{id, combo.agent, combo.set, std::string(level->name()), param, {}};
  for (std::size_t r = 1; r < block.size(); ++r) {
    const auto& cells = block[r];
    const auto value = cells.empty() ? std::nullopt : number_of(cells[0]);
    if (cells.size() != 5 || !value)
      doc.fail(id, fmt::format("row {} '{}' is not a value and four counts", r, join(cells)));
    TallyRow row{cells[0], *value, {}};
    for (std::size_t k = 0; k < 4; ++k) {
      const auto n = count_of(cells[k + 1]);
      if (!n) doc.fail(id, fmt::format("row {}: '{}' is not a count", cells[0], cells[k + 1]));
      row.tallies[kPrintedTallyOrder[k]] = *n;
    }
    if (!t.rows.empty() && !(row.value > t.rows.back().value))
      doc.fail(id, fmt::format("row {} does not follow {} in increasing order", cells[0],
                               t.rows.back().label));
    t.rows.push_back(std::move(row));
  }
  return t;
}

PerformanceTable parse_performance(Thesis& doc, int number) {
  const std::string id = fmt::format("A.{}", number);
  const Combo combo = kCombos[static_cast<std::size_t>(number - kTallyTables - 1)];
  const std::string& caption = doc.caption(id);
  static const std::regex pattern(
      R"(^Average (.+) performance in (no-op action|action-driven) environments over (\d+) trials$)");
  std::smatch m;
  if (!std::regex_match(caption, m, pattern) || m[1].str() != agents::agent_title(combo.agent) ||
      (m[2].str() == "action-driven") != (combo.set == ActionSet::ActionDriven))
    doc.fail(id,
             fmt::format("caption '{}' is not the performance of {}", caption, title_of(combo)));

  const Block block = doc.block(id);
  const auto& header = block.front();
  const bool header_ok =
      header.size() == kPerformanceColumns.size() &&
      std::equal(header.begin(), header.end(), kPerformanceColumns.begin(),
                 [](const std::string& a, std::string_view b) { return lower(a) == lower(b); });
  if (!header_ok)
    doc.fail(id, fmt::format("header '{}' is not the seven statistics", join(header)));
  const auto levels = gridworld::thesis_levels();
  if (block.size() - 1 != levels.size())
    doc.fail(id, fmt::format("{} rows, not one per level", block.size() - 1));

  PerformanceTable t{id, combo.agent, combo.set, {}};
  for (std::size_t r = 0; r < levels.size(); ++r) {
    const auto& cells = block[r + 1];
    if (cells.size() != 7 || level_by_title(cells[0]) != levels[r])
      doc.fail(id, fmt::format("row {} '{}' is not {} and six numbers", r + 1, join(cells),
                               levels[r]->title()));
    std::array<double, 6> v{};
    for (std::size_t k = 0; k < 6; ++k) {
      const auto n = number_of(cells[k + 1]);
      if (!n)
        doc.fail(id, fmt::format("{} {}: '{}' is not a number", cells[0],
                                 kPerformanceColumns[k + 1], cells[k + 1]));
      v[k] = *n;
    }
    t.rows.push_back({std::string(levels[r]->name()), v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  return t;
}

AblationTable parse_ablation(Thesis& doc, const AblationSpec& spec) {
  const std::string id(spec.table);
  const std::string& caption = doc.caption(id);
  if (!caption.starts_with("Ablation"))
    doc.fail(id, fmt::format("caption '{}' is not an ablation table", caption));
  const Block block = doc.block(id);
  const auto levels = gridworld::thesis_levels();
  const auto& header = block.front();
  bool header_ok = header.size() == levels.size() + 1;
  for (std::size_t k = 0; header_ok && k < levels.size(); ++k)
    header_ok = level_by_title(header[k + 1]) == levels[k];
  if (!header_ok) doc.fail(id, fmt::format("header '{}' is not the five levels", join(header)));

  std::vector<std::string> agents;
  AblationTable t{id, spec.set, {}};
  for (std::size_t r = 1; r < block.size(); ++r) {
    const auto& cells = block[r];
    const auto agent = cells.empty() ? std::nullopt : ablation_agent_of(cells[0]);
    if (!agent || cells.size() != levels.size() + 1)
      doc.fail(id, fmt::format("row '{}' is not a known agent and five marks", join(cells)));
    for (std::size_t k = 0; k < levels.size(); ++k) {
      const auto best = mark_of(cells[k + 1]);
      if (!best)
        doc.fail(id, fmt::format("{} in {}: '{}' is neither a check mark nor a cross", cells[0],
                                 levels[k]->title(), cells[k + 1]));
      t.cells.push_back({*agent, std::string(levels[k]->name()), *best});
    }
    agents.push_back(*agent);
  }
  if (!std::equal(agents.begin(), agents.end(), spec.agents.begin(), spec.agents.end())) {
    std::vector<std::string> want(spec.agents.begin(), spec.agents.end());
    doc.fail(id, fmt::format("rows '{}', expected '{}'", join(agents), join(want)));
  }
  return t;
}

std::vector<Parameter> parse_parameters(Thesis& doc) {
  const std::string id = "4.1";
  doc.caption(id);
  const Block block = doc.block(id);
  const auto& header = block.front();
  if (header.size() != 3 || lower(header[0]) != "parameter" || lower(header[1]) != "value" ||
      lower(header[2]) != "description")
    doc.fail(id, fmt::format("header '{}' is not 'Parameter | Value | Description'", join(header)));
  const std::array<std::pair<std::string_view, std::string_view>, 4> symbols{
      {{"alpha", "alpha"}, {"gamma", "gamma"}, {"lambda", "lambda"}, {"R", "num_rewards"}}};
  if (block.size() - 1 != symbols.size())
    doc.fail(id, fmt::format("{} rows, expected alpha, gamma, lambda and |R|", block.size() - 1));
  std::vector<Parameter> out;
  for (std::size_t r = 0; r < symbols.size(); ++r) {
    const auto& cells = block[r + 1];
    const auto value = cells.size() == 3 ? number_of(cells[1]) : std::nullopt;
    if (!value || symbol_key(cells[0]) != symbols[r].first || cells[2].empty())
      doc.fail(id, fmt::format("row '{}' is not {}, a number and a description", join(cells),
                               symbols[r].second));
    out.push_back({std::string(symbols[r].second), *value, cells[2]});
  }
  return out;
}

// The prose of one statement: the window of the cleaned text (math delimiters and the thousands
// separator {,} dropped) from the first occurrence of `anchor`, matched by `pattern`.
// Returns the captured groups, [1] first.
std::vector<std::string> prose_match(const std::string& prose, std::string_view file,
                                     std::string_view where, std::string_view anchor,
                                     const std::regex& pattern, std::string_view expected) {
  const auto at = prose.find(anchor);
  const std::string window = at == std::string::npos ? std::string() : prose.substr(at, 400);
  std::smatch m;
  if (window.empty() || !std::regex_search(window, m, pattern))
    throw std::runtime_error(fmt::format("{}: {}: no sentence '{}'", file, where, expected));
  std::vector<std::string> groups;
  for (std::size_t i = 1; i < m.size(); ++i) groups.push_back(m[i].str());
  return groups;
}

// Section 4.2's training protocol and appendix A.2's evaluation interval.
Protocol parse_protocol(std::string_view text, std::string_view file) {
  std::string prose = clean(text);
  replace_all(prose, "{,}", "");
  std::erase(prose, '$');
  Protocol out;
  const auto number = [&](const std::string& m, std::string_view where) {
    const auto v = number_of(m);
    if (!v) throw std::runtime_error(fmt::format("{}: {}: '{}' is not a number", file, where, m));
    return *v;
  };
  {
    static const std::regex training(
        R"(^trained on (\d+) trials, each consisting of (\d+) episodes\. All agents use an )"
        R"(\\epsilon ?-greedy policy with \\epsilon ?= ?([0-9.]+) to randomly explore for the )"
        R"(first (\d+) episodes and switch to \\epsilon ?= ?([0-9.]+))");
    const auto m = prose_match(prose, file, "section 4.2", "trained on ", training,
                               "All agents were trained on N trials, each consisting of N "
                               "episodes. All agents use an epsilon-greedy policy with epsilon=E "
                               "to randomly explore for the first N episodes and switch to "
                               "epsilon=E");
    out.trials = static_cast<int>(number(m[0], "section 4.2"));
    out.episodes = static_cast<int>(number(m[1], "section 4.2"));
    out.explore_epsilon = number(m[2], "section 4.2");
    out.explore_episodes = static_cast<int>(number(m[3], "section 4.2"));
    out.exploit_epsilon = number(m[4], "section 4.2");
  }
  {
    static const std::regex recorded(R"(^Performances were recorded every (\d+) episodes)");
    const auto m = prose_match(prose, file, "appendix A.2", "Performances were recorded", recorded,
                               "Performances were recorded every N episodes");
    out.eval_every = static_cast<int>(number(m[0], "appendix A.2"));
  }
  return out;
}

}  // namespace

double parameter(const Published& p, std::string_view symbol) {
  for (const auto& q : p.parameters)
    if (q.symbol == symbol) return q.value;
  throw std::runtime_error(fmt::format("Table 4.1 has no parameter {}", symbol));
}

std::span<const Combo> thesis_combos() {
  return kCombos;
}

Published parse_thesis(std::string_view text, Source source) {
  Thesis doc(text, source.file);
  Published p;
  p.source = std::move(source);
  p.parameters = parse_parameters(doc);
  p.protocol = parse_protocol(text, p.source.file);
  for (const auto& spec : ablation_specs()) p.ablation.push_back(parse_ablation(doc, spec));
  for (int n = 1; n <= kTallyTables; ++n) p.tallies.push_back(parse_tallies(doc, n));
  for (int n = kTallyTables + 1; n <= kTallyTables + kPerformanceTables; ++n)
    p.performance.push_back(parse_performance(doc, n));
  doc.check_all_seen();
  return p;
}

Published extract_published(const std::filesystem::path& thesis) {
  std::ifstream in(thesis, std::ios::binary);
  if (!in)
    throw std::runtime_error("thesis " + thesis.string() +
                             ": cannot be read: " + std::strerror(errno));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_thesis(text, {thesis.filename().string(), base::sha256_hex(text)});
}

const TallyTable* find_tallies(const Published& p, AgentId agent, ActionSet set,
                               std::string_view env, SweepParam param) {
  for (const auto& t : p.tallies)
    if (t.agent == agent && t.action_set == set && t.env == env && t.param == param) return &t;
  return nullptr;
}

const PerformanceTable* find_performance(const Published& p, AgentId agent, ActionSet set) {
  for (const auto& t : p.performance)
    if (t.agent == agent && t.action_set == set) return &t;
  return nullptr;
}

std::vector<std::size_t> printed_rows(const TallyTable& t, double value) {
  std::vector<std::size_t> hits;
  for (std::size_t k = 0; k < t.rows.size(); ++k)
    if (std::llround(t.rows[k].value * 1000) == std::llround(value * 1000)) hits.push_back(k);
  return hits;
}

std::optional<std::size_t> printed_row(const TallyTable& t, double value) {
  const auto hits = printed_rows(t, value);
  if (hits.size() != 1) return std::nullopt;
  return hits.front();
}

const AblationTable* find_ablation(const Published& p, std::string_view table) {
  for (const auto& t : p.ablation)
    if (t.table == table) return &t;
  return nullptr;
}

}  // namespace vaup::published
